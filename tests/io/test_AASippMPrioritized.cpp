#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "TempDir.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/AASippMWriter.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

namespace
{
    std::string refusal(const AASippMInstance &inst)
    {
        try
        {
            prioritizedOptions(inst);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(accepted)";
    }
}

TEST(AASippMPrioritized, AlgorithmTagsBecomeTheOptions)
{
    AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example.xml"));
    // The authors' example: fifo, rescheduling random, start safe interval 3, time limit 60 s.
    PrioritizedOptions o = prioritizedOptions(inst);
    EXPECT_EQ(o.order, PrioritizedOptions::Order::AsGiven);
    EXPECT_TRUE(o.reorderOnFailure);
    EXPECT_EQ(o.reorder, PrioritizedOptions::Reorder::Shuffle);
    EXPECT_EQ(o.startSafeInterval, 3.0);
    EXPECT_EQ(o.timeLimit, 60.0);
    EXPECT_EQ(o.settings.anyAngle, inst.settings.anyAngle);
    EXPECT_EQ(o.settings.planForTurns, inst.settings.planForTurns);
    EXPECT_EQ(o.settings.connectedness, inst.settings.connectedness);
    EXPECT_EQ(o.settings.inflate, inst.settings.inflate);

    const std::pair<const char *, PrioritizedOptions::Order> orders[] = {{"fifo", PrioritizedOptions::Order::AsGiven},
                                                                         {"shortest_first", PrioritizedOptions::Order::ShortestFirst},
                                                                         {"longest_first", PrioritizedOptions::Order::LongestFirst},
                                                                         {"random", PrioritizedOptions::Order::Random}};
    for (const auto &[tag, order] : orders)
    {
        inst.searchOptions.prioritization = tag;
        EXPECT_EQ(prioritizedOptions(inst).order, order) << tag;
    }
    inst.searchOptions.rescheduling = "no";
    EXPECT_FALSE(prioritizedOptions(inst).reorderOnFailure);
    inst.searchOptions.rescheduling = "rules";
    o = prioritizedOptions(inst);
    EXPECT_TRUE(o.reorderOnFailure);
    EXPECT_EQ(o.reorder, PrioritizedOptions::Reorder::FailedFirst);
    inst.searchOptions.timeLimit = -1.0;
    EXPECT_EQ(prioritizedOptions(inst).timeLimit, std::numeric_limits<double>::infinity());
    inst.searchOptions.startSafeInterval = 0.0;
    EXPECT_EQ(prioritizedOptions(inst).startSafeInterval, 0.0);
}

TEST(AASippMPrioritized, PrioritizationNamesGiveTheirOrderAndOthersAreRefused)
{
    EXPECT_EQ(prioritizationOrder("fifo"), PrioritizedOptions::Order::AsGiven);
    EXPECT_EQ(prioritizationOrder("shortest_first"), PrioritizedOptions::Order::ShortestFirst);
    EXPECT_EQ(prioritizationOrder("longest_first"), PrioritizedOptions::Order::LongestFirst);
    EXPECT_EQ(prioritizationOrder("random"), PrioritizedOptions::Order::Random);
    for (const std::string bad : {"", "FIFO", "shortest"})
    {
        try
        {
            prioritizationOrder(bad);
            ADD_FAILURE() << "'" << bad << "' was accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_EQ(std::string(e.what()), "prioritization '" + bad + "' is not one of fifo, shortest_first, longest_first, random");
        }
    }
}

TEST(AASippMPrioritized, TagsWithoutACounterpartAreRefusedByName)
{
    const AASippMInstance ok = readAASippM(dataPath("aa-sipp-m/all_in_one_example.xml"));
    const std::string name = "AA-SIPP-m instance '" + ok.name + "': ";
    AASippMInstance inst = ok;
    inst.searchOptions.waitBeforeMove = 2.0;
    EXPECT_EQ(refusal(inst), name + "<waitbeforemove> = '2' has no counterpart in this planner (0 only: agents move as soon as their plan says)");
    inst = ok;
    inst.searchOptions.timeLimit = 0.0;
    EXPECT_EQ(refusal(inst), name + "<timelimit> = '0' leaves no time (give a positive number of seconds, or a negative one for none)");
    inst = ok;
    inst.searchOptions.timeLimit = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(refusal(inst), name + "<timelimit> = 'nan' is not a number");
    inst = ok;
    inst.searchOptions.startSafeInterval = -1.0;
    EXPECT_EQ(refusal(inst), name + "<startsafeinterval> = '-1' is not a finite number >= 0");
    inst = ok;
    inst.searchOptions.prioritization = "by_size";
    EXPECT_EQ(refusal(inst), name + "<prioritization> = 'by_size' is not one of fifo, shortest_first, longest_first, random");
    inst = ok;
    inst.searchOptions.rescheduling = "always";
    EXPECT_EQ(refusal(inst), name + "<rescheduling> = 'always' is not one of no, rules, random");
}

TEST(AASippMPrioritized, TheAuthorsExamplePlansEveryAgentAndItsLogReadsBack)
{
    // The bundled instance as AA-SIPP-m runs it: every agent planned, each plan valid among the
    // file's obstacles and every other agent, and the log written as AA-SIPP-m writes one.
    const AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example.xml"));
    const std::vector<RobotTask> tasks = robotTasks(inst);
    ASSERT_EQ(tasks.size(), inst.agents.size());
    for (std::size_t i = 0; i < tasks.size(); ++i)
        EXPECT_EQ(tasks[i].id, inst.agents[i].id);
    const PrioritizedOptions opt = prioritizedOptions(inst);
    const PrioritizedResult r = planPrioritized(inst.grid, inst.obstacles, tasks, opt);
    ASSERT_TRUE(r.allSolved()) << r.solved << " of " << tasks.size();
    std::vector<Plan> plans;
    for (std::size_t i = 0; i < tasks.size(); ++i)
    {
        Scenario s = scenarioForAgent(inst, i, false);
        for (std::size_t k = 0; k < tasks.size(); ++k)
            if (k != i)
                s.obstacles.push_back(asObstacle(tasks[k].id, tasks[k].robot.radius, *r.plans[k]));
        VerifierOptions vo;
        vo.instantaneousTurns = !opt.settings.planForTurns;
        const VerificationReport v = verifyPlan(s, *r.plans[i], vo);
        EXPECT_TRUE(v.valid) << "agent " << tasks[i].id << ": " << (v.violations.empty() ? "" : v.violations.front());
        plans.push_back(*r.plans[i]);
    }
    TempDir dir;
    const std::string path = dir.path("log.xml");
    writeAASippMLog(path, inst.grid, inst.agents, plans);
    const std::vector<LoggedPath> back = readAASippMLog(path, inst.grid);
    ASSERT_EQ(back.size(), tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i)
    {
        EXPECT_TRUE(back[i].pathFound) << i;
        EXPECT_NEAR(back[i].duration, plans[i].cost(), 1e-9) << i;
    }
}
