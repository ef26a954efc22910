// The stock OMPL workflows on this project's space: SimpleSetup (solve, simplifySolution),
// PathGeometric::check() by the model a path was planned with, and ompl::tools::Benchmark with
// a clean log.
#include <algorithm>
#include <cmath>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/PlannerRegistry.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_aatsipp;
using ompl_aatsipp::test::kPi;

namespace
{
    // 8 x 3 cells of 1 m, robot 0.4 m at 1 m/s and pi/2 rad/s, from (0, 2) heading east to (7, 2)
    // heading north. Obstacle "parked" rests in the cell above the start (1 m away: within
    // 0.8 m + an inflate of 0.5 m, so an inflated planner must waive it); obstacle "crossing"
    // passes through the robot's row, so plans wait.
    std::shared_ptr<const Scenario> corridor()
    {
        Scenario s = test::openRoom(8, 3, 0.4, 1.0);
        s.robot.startHeading = 0.0;
        s.robot.goalHeading = kPi / 2.0;
        s.obstacles.push_back(test::obstacle("parked", 0.4, {{0.0, 0.5, 1.5, 0.0}}));
        s.obstacles.push_back(test::obstacle("crossing", 0.4, {{0.0, 3.5, 2.5, -kPi / 2.0}, {2.0, 3.5, 0.5, -kPi / 2.0}, {4.0, 3.5, 2.5, kPi / 2.0}}));
        return std::make_shared<const Scenario>(s);
    }

    // Counts OMPL's error and warning lines (and keeps them for the failure message).
    class CountingHandler : public ompl::msg::OutputHandler
    {
    public:
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN)
                lines += text + "\n";
        }
        std::string lines;
    };

    double arrival(const og::PathGeometric &path)
    {
        return TimeAugmentedStateSpace::getStateTime(path.getState(path.getStateCount() - 1));
    }

    VerificationReport verifyAsPlanned(const Scenario &scenario, const og::PathGeometric &path, const AATSIPP &planner)
    {
        VerifierOptions options;
        options.instantaneousTurns = !planner.getPlanForTurns();
        options.inflate = planner.getInflate();
        Scenario unwaived = scenario;
        unwaived.obstacles.clear();
        std::vector<DynamicObstacle> waived;
        for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
        {
            const auto &w = planner.getWaivedObstacles();
            (std::find(w.begin(), w.end(), i) != w.end() ? waived : unwaived.obstacles).push_back(scenario.obstacles[i]);
        }
        VerificationReport report = verifyPlan(unwaived, toPlan(path), options);
        Scenario contact = scenario;
        contact.obstacles = waived;
        options.inflate = 0.0;
        const VerificationReport c = verifyPlan(contact, toPlan(path), options);
        report.valid = report.valid && c.valid;
        return report;
    }
}

TEST(SimpleSetup, CreateSimpleSetupSolvesAndSimplifiesWithinTheSpaceTimeConstraints)
{
    const auto scenario = corridor();
    for (const char *name : {kAATSIPPName, kAASIPPName, kSIPPName})
    {
        SCOPED_TRACE(name);
        const og::SimpleSetupPtr ss = createSimpleSetup(scenario);
        ss->setPlanner(defaultPlannerRegistry().allocate(name, ss->getSpaceInformation()));
        ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        const auto &planner = *ss->getPlanner()->as<AATSIPP>();
        const double before = arrival(ss->getSolutionPath());
        const std::size_t statesBefore = ss->getSolutionPath().getStateCount();
        EXPECT_TRUE(ss->getSolutionPath().check());
        ss->simplifySolution(1.0);
        const og::PathGeometric &after = ss->getSolutionPath();
        // Simplification only drops waypoints whose motion the validator accepts directly: the
        // arrival stays, and the path still keeps every constraint it was planned with.
        EXPECT_DOUBLE_EQ(arrival(after), before);
        EXPECT_LE(after.getStateCount(), statesBefore);
        EXPECT_TRUE(after.check());
        const VerificationReport rep = verifyAsPlanned(*scenario, after, planner);
        EXPECT_TRUE(rep.valid) << (rep.violations.empty() ? "" : rep.violations.front());
    }
}

TEST(SimpleSetup, PlainSetStartAndGoalStatesWorks)
{
    const auto scenario = corridor();
    auto ss = std::make_shared<og::SimpleSetup>(createSpaceInformation(scenario));
    ob::ScopedState<TimeAugmentedStateSpace> start(ss->getStateSpace()), goal(ss->getStateSpace());
    start->set(0.5, 0.5, 0.0, 0.0);
    goal->set(7.5, 0.5, kPi / 2.0, 0.0);  // the goal's time is free for AATSIPP
    ss->setStartAndGoalStates(start, goal, 1e-6);
    ss->setPlanner(allocateAATSIPP(ss->getSpaceInformation()));
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double before = arrival(ss->getSolutionPath());
    ss->simplifySolution(1.0);
    EXPECT_DOUBLE_EQ(arrival(ss->getSolutionPath()), before);
    EXPECT_TRUE(ss->getSolutionPath().check());
}

// OMPL 1.5's SimpleSetup makes its path simplifier in setGoal() (and setStartAndGoalStates(),
// setGoalState()) only: after assigning a problem definition it has none, and simplifySolution()
// would dereference null. setGoal() with the assigned goal makes it.
TEST(SimpleSetup, AssignedProblemDefinitionNeedsSetGoalForTheSimplifier)
{
    const auto scenario = corridor();
    const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
    og::SimpleSetup ss(si);
    ss.getProblemDefinition() = createProblemDefinition(si);
    EXPECT_EQ(ss.getPathSimplifier(), nullptr);
    ss.setGoal(ss.getProblemDefinition()->getGoal());
    ASSERT_NE(ss.getPathSimplifier(), nullptr);
    ss.setPlanner(allocateAATSIPP(si));
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double before = arrival(ss.getSolutionPath());
    ss.simplifySolution(1.0);
    EXPECT_DOUBLE_EQ(arrival(ss.getSolutionPath()), before);
    EXPECT_TRUE(ss.getSolutionPath().check());
}

// The shared SpaceInformation times turns (the scenario plans for them) and demands no
// inflation; each path is judged by its own planner's model.
TEST(SimpleSetup, EachPathIsCheckedByTheModelItWasPlannedWith)
{
    const auto scenario = corridor();
    const og::SimpleSetupPtr ss = createSimpleSetup(scenario);
    const ob::SpaceInformationPtr &si = ss->getSpaceInformation();

    auto aasipp = allocateAASIPP(si);
    ss->setPlanner(aasipp);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &zeroTimeTurns = ss->getSolutionPath();
    EXPECT_TRUE(zeroTimeTurns.check());
    // The same waypoints on the shared SpaceInformation: its validator refuses a turn in no time.
    EXPECT_FALSE(toPath(si, toPlan(zeroTimeTurns)).check());
    EXPECT_TRUE(dynamic_cast<const TimeAugmentedMotionValidator &>(*zeroTimeTurns.getSpaceInformation()->getMotionValidator())
                    .getInstantaneousTurns());

    auto inflated = std::make_shared<AATSIPP>(si);
    inflated->setInflate(0.5);
    ss->setPlanner(inflated);
    ss->clear();
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(inflated->getWaivedObstacles(), std::vector<std::size_t>{0});
    const og::PathGeometric &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    const auto *checker = dynamic_cast<const FclValidityChecker *>(path.getSpaceInformation()->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    EXPECT_DOUBLE_EQ(checker->getInflate(), 0.5);
    EXPECT_EQ(checker->getWaivedObstacles(), std::vector<std::size_t>{0});
    // Without the waiver the start itself is within 0.5 m of the parked obstacle's contact distance.
    auto strict = std::make_shared<ob::SpaceInformation>(si->getStateSpace());
    strict->setStateValidityChecker(std::make_shared<FclValidityChecker>(strict, scenario, 0.5));
    strict->setMotionValidator(std::make_shared<TimeAugmentedMotionValidator>(strict));
    strict->setup();
    EXPECT_FALSE(toPath(strict, toPlan(path)).check());
    EXPECT_EQ(dynamic_cast<const FclValidityChecker &>(*si->getStateValidityChecker()).getInflate(), 0.0)
        << "the shared checker is untouched";
}

// With acceleration the path's validator times every move by the trapezoidal profile: the path
// passes, and a path planned with uniform motion is refused by it as too fast.
TEST(SimpleSetup, AccelerationAwarePathsAreCheckedWithTheirProfile)
{
    const auto scenario = corridor();
    const og::SimpleSetupPtr ss = createSimpleSetup(scenario);
    auto planner = std::make_shared<AATSIPP>(ss->getSpaceInformation());
    planner->setAcceleration(2.0);
    ss->setPlanner(planner);
    ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = ss->getSolutionPath();
    EXPECT_TRUE(path.check());
    const auto &validator = dynamic_cast<const TimeAugmentedMotionValidator &>(*path.getSpaceInformation()->getMotionValidator());
    EXPECT_DOUBLE_EQ(validator.getAcceleration(), 2.0);
    VerifierOptions options;
    options.acceleration = 2.0;
    options.inflate = 0.0;
    const VerificationReport rep = verifyPlan(*scenario, toPlan(path), options);
    EXPECT_TRUE(rep.valid) << (rep.violations.empty() ? "" : rep.violations.front());

    const og::SimpleSetupPtr uniform = createSimpleSetup(scenario);
    uniform->setPlanner(allocateAATSIPP(uniform->getSpaceInformation()));
    ASSERT_EQ(uniform->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(toPath(path.getSpaceInformation(), toPlan(uniform->getSolutionPath())).check());
}

// ompl::tools::Benchmark as a user runs it, with no events: every configuration's paths are
// "correct", and neither the console nor the log reports an error, a failed sanity check or NaN.
TEST(SimpleSetup, BenchmarkRunHasCorrectSolutionsAndACleanLog)
{
    const auto scenario = corridor();
    const og::SimpleSetupPtr ss = createSimpleSetup(scenario);
    ss->getStateSpace()->as<TimeAugmentedStateSpace>()->setTimeBounds(0.0, 100.0);
    ss->getSpaceInformation()->setup();
    ompl::tools::Benchmark b(*ss, "corridor");
    for (const char *name : {kAATSIPPName, kAASIPPName, kSIPPName})
        b.addPlanner(defaultPlannerRegistry().allocate(name, ss->getSpaceInformation()));
    auto inflated = std::make_shared<AATSIPP>(ss->getSpaceInformation());
    inflated->setName("AATSIPP inflate 0.5");
    inflated->setInflate(0.5);
    b.addPlanner(inflated);
    auto accelerated = std::make_shared<AATSIPP>(ss->getSpaceInformation());
    accelerated->setName("AATSIPP acceleration 2");
    accelerated->setAcceleration(2.0);
    b.addPlanner(accelerated);

    CountingHandler handler;
    ompl::msg::OutputHandler *previous = ompl::msg::getOutputHandler();
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::tools::Benchmark::Request req(5.0, 4096.0, 2, 0.05, false, false, true);
    b.benchmark(req);
    std::ostringstream log;
    b.saveResultsToStream(log);
    ompl::msg::useOutputHandler(previous);
    ompl::msg::setLogLevel(level);

    EXPECT_EQ(handler.lines, "") << "OMPL warned or reported errors";
    // The setup section (OMPL's <<<| ... |>>>), where SpaceInformation::printProperties() writes.
    const std::string all = log.str();
    const std::size_t from = all.find("<<<|"), to = all.find("|>>>");
    ASSERT_TRUE(from != std::string::npos && to != std::string::npos && from < to);
    const std::string text = all.substr(from, to - from);
    EXPECT_EQ(text.find("DID NOT PASS"), std::string::npos);
    EXPECT_NE(text.find("sanity checks for state space passed"), std::string::npos);
    std::smatch bad;
    EXPECT_FALSE(std::regex_search(text, bad, std::regex("\\b(-?nan|-?inf)\\b", std::regex::icase)))
        << "'" << bad.str() << "' in the log at " << bad.position();

    const auto &exp = b.getRecordedExperimentData();
    ASSERT_EQ(exp.planners.size(), 5u);
    for (const auto &p : exp.planners)
    {
        ASSERT_EQ(p.runs.size(), 2u) << p.name;
        for (const auto &run : p.runs)
        {
            EXPECT_EQ(run.at("solved BOOLEAN"), "1") << p.name;
            EXPECT_EQ(run.at("correct solution BOOLEAN"), "1") << p.name;
            EXPECT_EQ(run.at("simplified correct solution BOOLEAN"), "1") << p.name;
        }
    }
}
