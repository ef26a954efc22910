#include <gtest/gtest.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/AASippM.h"

using namespace ompl_aatsipp;

namespace
{
    double planCost(const Scenario &s)
    {
        auto scenario = std::make_shared<const Scenario>(s);
        auto si = createSpaceInformation(scenario);
        auto pdef = createProblemDefinition(si);
        AATSIPP planner(si);
        planner.applySettings(s.settings);
        planner.setProblemDefinition(pdef);
        if (planner.solve(10.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
            return -1.0;
        VerifierOptions vo;
        vo.instantaneousTurns = !s.settings.planForTurns;
        const Plan plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        EXPECT_TRUE(verifyPlan(s, plan, vo).valid);
        return plan.cost();
    }
}

// Agent k of the authors' example plans among the file's obstacles and the logged paths of
// agents 0..k-1, with the same options; its cost is compared with the log's duration
// (docs/aa-sipp-m-comparison.md explains each row).
TEST(AASippMComparison, ReplayedLogAgreesWithTheAuthorsPlanner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const io::AASippMInstance inst = io::readAASippM(OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/all_in_one_example_log.xml");
    ASSERT_EQ(inst.log.size(), 7u);
    std::vector<double> ours;
    for (std::size_t k = 0; k < inst.log.size(); ++k)
        ours.push_back(planCost(io::scenarioForAgent(inst, k, true)));
    // Agents 0, 1, 2: the same cost to the log's printed precision.
    for (std::size_t k : {0u, 1u, 2u})
        EXPECT_NEAR(ours[k], inst.log[k].duration, 1e-4) << "agent " << k;
    // Agent 3: the log's path turned by mirrored headings (moves down the map); along the same
    // path with the true headings the cost is 17.2429 s, which is ours.
    EXPECT_NEAR(ours[3], 17.24288, 1e-4);
    // Agent 4 finds a cheaper path than the logged one re-costed with true headings (275.2001 s).
    EXPECT_LT(ours[4], 275.2001);
    // Agents 5 and 6: other any-angle shortcuts, at most 2.5 % dearer than the logged path re-costed.
    EXPECT_LE(ours[5], 119.83047 * 1.025);
    EXPECT_LE(ours[6], 58.0844 * 1.025);
}

TEST(AASippMComparison, SplitExampleSolvesEveryAgent)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    io::AASippMFiles files;
    files.map = OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/map_example.xml";
    files.task = OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/task_example.xml";
    files.config = OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/config_example.xml";
    files.obstacles = OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/obstacles_example.xml";
    const io::AASippMInstance inst = io::readAASippM(files);
    for (std::size_t k = 0; k < inst.agents.size(); ++k)
        EXPECT_GT(planCost(io::scenarioForAgent(inst, k, false)), 0.0) << "agent " << k;
}
