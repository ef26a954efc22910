#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ScenarioFixtures.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_aatsipp;

namespace
{
    struct Query
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<AATSIPP> planner;
        ob::PlannerStatus status;
        Plan plan;
    };

    /** A planner on a SpaceInformation and problem definition of its own for the scenario. */
    Query plannerFor(const Scenario &s)
    {
        Query q;
        q.si = createSpaceInformation(std::make_shared<Scenario>(s));
        q.pdef = createProblemDefinition(q.si);
        q.planner = std::make_shared<AATSIPP>(q.si);
        q.planner->setProblemDefinition(q.pdef);
        return q;
    }

    Query solve(const Scenario &s, const std::map<std::string, std::string> &params = {}, double seconds = 5.0)
    {
        Query q = plannerFor(s);
        EXPECT_TRUE(q.planner->params().setParams(params, false));
        q.planner->setup();
        q.status = q.planner->solve(seconds);
        if (q.status == ob::PlannerStatus::EXACT_SOLUTION)
            q.plan = toPlan(*q.pdef->getSolutionPath()->as<og::PathGeometric>());
        return q;
    }

    Scenario open(int w, int h, Cell start, Cell goal)
    {
        Scenario s;
        s.grid = Grid(w, h);
        s.robot.start = start;
        s.robot.goal = goal;
        return s;
    }

    /** A long serpentine corridor on an n x n grid, from (0, 0) to (0, n - 2). */
    Scenario serpentine(int n)
    {
        Scenario s = open(n, n, {0, 0}, {0, n - 2});
        for (int r = 1; r < n; r += 2)
            for (int c = (r % 4 == 1 ? 0 : 1); c < (r % 4 == 1 ? n - 1 : n); ++c)
                s.grid.setBlocked({c, r}, true);
        return s;
    }
    /** The closest the plan (uniform motion between waypoints) comes to an obstacle's centre after `from`, sampled every 1 ms; and when. */
    std::pair<double, double> closestApproachAfter(const Plan &plan, const DynamicObstacle &o, double from)
    {
        const std::vector<TimedPose> &w = plan.waypoints;
        std::pair<double, double> best{std::numeric_limits<double>::infinity(), from};
        for (double t = from; t < w.back().t; t += 1e-3)
        {
            const auto next = std::find_if(w.begin(), w.end(), [t](const TimedPose &p) { return p.t >= t; });
            const TimedPose &b = *next, &a = next == w.begin() ? b : *(next - 1);
            const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
            const TimedPose q = o.at(t);
            const double d = std::hypot(a.x + u * (b.x - a.x) - q.x, a.y + u * (b.y - a.y) - q.y);
            if (d < best.first)
                best = {d, t};
        }
        return best;
    }
}

TEST(AATSIPP, ParametersAreDeclaredAndRefuseBadValues)
{
    const Query q = solve(open(5, 5, {0, 0}, {4, 4}));
    const ob::ParamSet &p = q.planner->params();
    for (const char *name : {"any_angle", "plan_for_turns", "connectedness", "inflate", "acceleration", "waive_inflation_at_ends",
                             "arrival_tolerance"})
        EXPECT_TRUE(p.hasParam(name)) << name;
    // The search's tuning is a code-level option; the robot's radius and speeds are the scenario's.
    for (const char *name : {"grid_heuristic", "greedy_tie_expansions", "relative_arrival_tolerance", "move_speed", "rotation_speed",
                             "robot_radius"})
        EXPECT_FALSE(p.hasParam(name)) << name;
    EXPECT_EQ(q.planner->getTuning().greedyTieExpansions, 256u);
    EXPECT_TRUE(q.planner->getTuning().gridHeuristic);
    SearchTuning tuning;
    tuning.greedyTieExpansions = 0;
    q.planner->setTuning(tuning);
    EXPECT_EQ(q.planner->getTuning().greedyTieExpansions, 0u);
    EXPECT_EQ(p.getParam("arrival_tolerance")->getValue(), "0.05");
    EXPECT_TRUE(q.planner->params().setParam("arrival_tolerance", "0"));
    EXPECT_EQ(q.planner->getArrivalTolerance(), 0.0);
    EXPECT_THROW(q.planner->setArrivalTolerance(std::nan("")), ompl::Exception);
    EXPECT_EQ(q.planner->getRelativeArrivalTolerance(), 0.03);
    EXPECT_EQ(q.planner->getTuning().relativeArrivalTolerance, 0.03);
    q.planner->setRelativeArrivalTolerance(0.0);
    EXPECT_EQ(q.planner->getRelativeArrivalTolerance(), 0.0);
    for (double bad : {std::nan(""), -0.01, 1.5, std::numeric_limits<double>::infinity()})
    {
        EXPECT_THROW(q.planner->setRelativeArrivalTolerance(bad), ompl::Exception) << bad;
        SearchTuning refused = q.planner->getTuning();
        refused.relativeArrivalTolerance = bad;
        EXPECT_THROW(q.planner->setTuning(refused), ompl::Exception) << bad;
    }
    EXPECT_EQ(q.planner->getRelativeArrivalTolerance(), 0.0);  // a refused value is not kept
    EXPECT_EQ(q.planner->getTuning().relativeToleranceAfter, 1000u);
    EXPECT_EQ(q.planner->getTuning().diveWindow, 1.0);
    for (double bad : {std::nan(""), -1.0})
    {
        SearchTuning refused = q.planner->getTuning();
        refused.diveWindow = bad;
        EXPECT_THROW(q.planner->setTuning(refused), ompl::Exception) << bad;
    }
    EXPECT_EQ(q.planner->getTuning().diveWindow, 1.0);
    Scenario fast = open(5, 5, {0, 0}, {4, 0});  // the scenario's speed times the plan
    fast.robot.moveSpeed = 2.0;
    EXPECT_NEAR(solve(fast).plan.cost(), 2.0, 1e-9);
    EXPECT_THROW(q.planner->setConnectedness(6), ompl::Exception);
    EXPECT_THROW(q.planner->setInflate(-0.1), ompl::Exception);
    EXPECT_THROW(q.planner->setInflate(std::nan("")), ompl::Exception);
    fast.robot.moveSpeed = -1.0;
    EXPECT_THROW(createSpaceInformation(std::make_shared<const Scenario>(fast)), ScenarioError);
    EXPECT_EQ(q.planner->getConnectedness(), 2u);
    EXPECT_EQ(q.planner->getInflate(), 0.0);
}

TEST(AATSIPP, KeepsItsCheckersInflationUntilSetAndPlansForTheScenariosRobot)
{
    Scenario s = open(9, 5, {0, 2}, {8, 2});
    DynamicObstacle o;  // parked beside the straight line: 0.5 + 0.5 from the robot's centre at x = 4.5 leaves 0.5 m
    o.id = "parked";
    o.waypoints = {{0.0, 4.5, 4.0, 0.0}};
    s.obstacles.push_back(o);
    Query q;
    q.si = createSpaceInformation(std::make_shared<const Scenario>(s), 0.6);  // more than the 0.5 m the straight line leaves
    q.pdef = createProblemDefinition(q.si);
    q.planner = std::make_shared<AATSIPP>(q.si);
    q.planner->setProblemDefinition(q.pdef);
    EXPECT_DOUBLE_EQ(q.planner->getInflate(), 0.6);  // the checker's
    q.planner->setup();
    ASSERT_EQ(q.planner->solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const Plan detour = toPlan(*q.pdef->getSolutionPath()->as<og::PathGeometric>());
    EXPECT_GT(detour.cost(), 8.0 + 1e-6);
    VerifierOptions clearance;
    clearance.inflate = 0.6;
    EXPECT_TRUE(verifyPlan(s, detour, clearance).valid);
    EXPECT_TRUE(q.pdef->getSolutionPath()->as<og::PathGeometric>()->check());  // the checker agrees

    q.planner->setInflate(0.0);  // set: the planner's own from now on
    q.planner->clear();
    q.pdef->clearSolutionPaths();
    ASSERT_EQ(q.planner->solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(q.planner->getSolutionCost(), 8.0, 1e-9);
}

TEST(AATSIPP, EmptyGridStraightLineAndPathWaypoints)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    s.robot.startHeading = std::atan2(-7.0, 13.0);
    const Query q = solve(s);
    ASSERT_EQ(q.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(q.plan.cost(), std::hypot(13.0, 7.0), 1e-9);
    ASSERT_EQ(q.plan.waypoints.size(), 2u);
    EXPECT_TRUE(q.pdef->getSolutionPath()->as<og::PathGeometric>()->check());
}

TEST(AATSIPP, SippAndAaSippConfigurationsByName)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    const Query sipp = solve(s, {{"any_angle", "0"}, {"plan_for_turns", "0"}, {"connectedness", "3"}});
    ASSERT_EQ(sipp.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(sipp.plan.cost(), 6.0 + 7.0 * std::sqrt(2.0), 1e-9);
    EXPECT_FALSE(sipp.planner->getAnyAngle());
    const Query aa = solve(s, {{"plan_for_turns", "0"}});
    EXPECT_NEAR(aa.plan.cost(), std::hypot(13.0, 7.0), 1e-9);
}

TEST(AATSIPP, StatusCodes)
{
    Scenario s = open(5, 5, {0, 0}, {4, 4});
    for (int r = 0; r < 5; ++r)
        s.grid.setBlocked({2, r}, true);
    Query q = solve(s);
    EXPECT_EQ(q.status, ob::PlannerStatus::ABORT);
    EXPECT_TRUE(q.planner->searchExhausted());

    // Start in collision with an obstacle at t = 0.
    Scenario c = open(5, 5, {0, 0}, {4, 4});
    DynamicObstacle o;
    o.id = "x";
    o.radius = 0.5;
    o.waypoints = {{0.0, 1.0, 4.5, 0.0}};
    c.obstacles.push_back(o);
    EXPECT_EQ(solve(c).status, ob::PlannerStatus::INVALID_START);

    // Goal not at a cell centre.
    Scenario g = open(5, 5, {0, 0}, {4, 4});
    auto si = createSpaceInformation(std::make_shared<Scenario>(g));
    auto pdef = createProblemDefinition(si);
    ob::ScopedState<TimeAugmentedStateSpace> off(si);
    off->set(2.2, 2.5, 0.0, 0.0);
    pdef->setGoalState(off);
    AATSIPP planner(si);
    planner.setProblemDefinition(pdef);
    EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
}

TEST(AATSIPP, HonoursTheTerminationCondition)
{
    const Query q = plannerFor(serpentine(200));
    EXPECT_EQ(q.planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
}

namespace
{
    /** Threads of this process (Linux). */
    int threadCount()
    {
        std::ifstream in("/proc/self/status");
        for (std::string line; std::getline(in, line);)
            if (line.rfind("Threads:", 0) == 0)
                return std::stoi(line.substr(8));
        return -1;
    }

    /** Counts the process's threads whenever OMPL logs, i.e. inside solve() when the planner reports its plan. */
    class ThreadCountingHandler : public ompl::msg::OutputHandler
    {
    public:
        void log(const std::string &, ompl::msg::LogLevel, const char *, int) override { threads.push_back(threadCount()); }
        std::vector<int> threads;
    };
}

TEST(AATSIPP, SolveWithATimeLimitStartsNoThreadAndHonoursTheLimit)
{
    const Query q = plannerFor(open(20, 20, {0, 0}, {19, 17}));
    AATSIPP &planner = *q.planner;
    planner.setup();

    ThreadCountingHandler handler;
    ompl::msg::OutputHandler *previous = ompl::msg::getOutputHandler();
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    const int before = threadCount();
    // A limit of 1 s or more: solveWithin() polls the clock from the search.
    const ob::PlannerStatus own = planner.solveWithin(2.0);
    const std::vector<int> ownThreads = handler.threads;
    handler.threads.clear();
    planner.clear();
    q.pdef->clearSolutionPaths();
    // solve(double), the base class's whatever the static type, runs the search beside OMPL's evaluation thread.
    const ob::PlannerStatus base = planner.solve(2.0);
    const std::vector<int> baseThreads = handler.threads;
    ompl::msg::setLogLevel(level);
    ompl::msg::useOutputHandler(previous);

    ASSERT_GT(before, 0);
    EXPECT_EQ(own, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(base, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(ownThreads.empty());
    ASSERT_FALSE(baseThreads.empty());
    for (int n : ownThreads)
        EXPECT_EQ(n, before);
    for (int n : baseThreads)
        EXPECT_EQ(n, before + 1);

    // The limit still holds: a long serpentine is not searched through in 0.1 ms.
    const Query maze = plannerFor(serpentine(200));
    AATSIPP &slow = *maze.planner;
    slow.setup();
    EXPECT_EQ(slow.solveWithin(1e-4), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(slow.searchExhausted());
    EXPECT_EQ(slow.solveWithin(60.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(AATSIPP, RepeatedSolveClearAndPlannerData)
{
    Scenario s = open(10, 10, {0, 0}, {9, 9});
    s.robot.goalHeading = 0.0;
    auto si = createSpaceInformation(std::make_shared<Scenario>(s));
    auto pdef = createProblemDefinition(si);
    AATSIPP planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = planner.getSolutionCost();
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    EXPECT_GT(data.numVertices(), 1u);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.properties.count("expansions INTEGER"), 1u);
    planner.clear();
    pdef->clearSolutionPaths();
    ASSERT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.getSolutionCost(), first);
    EXPECT_GT(planner.getExpansions(), 0u);
}

// Seeded sweep: plans pass the independent verifier, respect the obstacle-free lower bound,
// and the configurations are ordered SIPP >= AA-SIPP (both without turns).
TEST(AATSIPP, RandomScenariosPassTheVerifier)
{
    std::mt19937 rng(1234);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int solved = 0;
    for (int k = 0; k < 40; ++k)
    {
        Scenario s = open(14, 10, {0, 0}, {13, 9});
        for (int c = 0; c < 14; ++c)
            for (int r = 0; r < 10; ++r)
                if (unit(rng) < 0.15)
                    s.grid.setBlocked({c, r}, true);
        s.grid.setBlocked(s.robot.start, false);
        s.grid.setBlocked(s.robot.goal, false);
        s.robot.startHeading = unit(rng) * 6.28 - 3.14;
        if (unit(rng) < 0.5)
            s.robot.goalHeading = unit(rng) * 6.28 - 3.14;
        for (int i = 0; i < 6; ++i)
        {
            DynamicObstacle o;
            o.id = std::to_string(i);
            o.radius = 0.3 + 0.2 * unit(rng);
            double t = 0.0;
            auto freeCell = [&] {
                for (;;)
                {
                    const Cell c{static_cast<int>(unit(rng) * 14), static_cast<int>(unit(rng) * 10)};
                    if (!s.grid.isBlocked(c) && c != s.robot.start)
                        return c;
                }
            };
            Point2 p = s.grid.center(freeCell());
            o.waypoints.push_back({t, p.x, p.y, 0.0});
            for (int m = 0; m < 3; ++m)
            {
                const Point2 q = s.grid.center(freeCell());
                t += std::hypot(q.x - p.x, q.y - p.y) / (0.5 + unit(rng));
                o.waypoints.push_back({t, q.x, q.y, 0.0});
                p = q;
            }
            s.obstacles.push_back(o);
        }
        const double inflate = k % 3 == 0 ? 0.1 : 0.0;
        const std::string inf = std::to_string(inflate);
        Query aat;
        try
        {
            aat = solve(s, {{"inflate", inf}, {"waive_inflation_at_ends", "0"}});
        }
        catch (const ScenarioError &)
        {
            continue;  // an obstacle generated inside a wall: not a query
        }
        if (aat.status != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        ++solved;
        VerifierOptions vo;
        vo.inflate = inflate;
        const VerificationReport v = verifyPlan(s, aat.plan, vo);
        EXPECT_TRUE(v.valid) << "instance " << k << ": " << (v.violations.empty() ? "" : v.violations.front());
        const Point2 a = s.startPoint(), b = s.goalPoint();
        EXPECT_GE(aat.plan.cost() + 1e-9, std::hypot(a.x - b.x, a.y - b.y) / s.robot.moveSpeed);

        const Query aa = solve(s, {{"inflate", inf}, {"plan_for_turns", "0"}, {"waive_inflation_at_ends", "0"}});
        const Query sipp = solve(s, {{"inflate", inf}, {"plan_for_turns", "0"}, {"any_angle", "0"}, {"waive_inflation_at_ends", "0"}});
        ASSERT_EQ(aa.status, ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_EQ(sipp.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GE(sipp.plan.cost() + 1e-9, aa.plan.cost()) << "instance " << k;
        EXPECT_GE(aat.plan.cost() + 1e-9, aa.plan.cost()) << "instance " << k;
        vo.instantaneousTurns = true;
        EXPECT_TRUE(verifyPlan(s, aa.plan, vo).valid) << "instance " << k;
        EXPECT_TRUE(verifyPlan(s, sipp.plan, vo).valid) << "instance " << k;
    }
    EXPECT_GE(solved, 20);
}

TEST(AATSIPP, SolveTwiceWithoutClearPlansAgainAndHugeValuesAreRefused)
{
    const Query q = plannerFor(open(10, 10, {0, 0}, {9, 9}));
    AATSIPP &planner = *q.planner;
    ASSERT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = planner.getSolutionCost();
    ASSERT_EQ(planner.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.getSolutionCost(), first);
    EXPECT_THROW(planner.setInflate(1e300), ompl::Exception);
    Scenario huge = open(10, 10, {0, 0}, {9, 9});  // the radius and the speed are the scenario's, refused there
    huge.robot.radius = 1e300;
    EXPECT_THROW(createSpaceInformation(std::make_shared<const Scenario>(huge)), ScenarioError);
    huge.robot.radius = 0.5;
    huge.robot.moveSpeed = 1e7;
    EXPECT_THROW(createSpaceInformation(std::make_shared<const Scenario>(huge)), ScenarioError);
    EXPECT_EQ(planner.getInflate(), 0.0);
}

TEST(AATSIPP, OnePlannerServesManyTasksAsFreshPlannersDo)
{
    // Tasks on one SpaceInformation, answered in turn by one planner (clear() between them, its
    // table and cached move windows kept), plan as early as a fresh planner on each task's own
    // scenario, and every plan verifies.
    std::mt19937 rng(5);
    Scenario base = test::randomScenario(rng, 12, 9, 1.0, 0.35, 6);
    const auto si = createSpaceInformation(std::make_shared<const Scenario>(base));
    auto shared = std::make_shared<AATSIPP>(si);
    std::uniform_int_distribution<int> col(0, 11), row(0, 8);
    int compared = 0;
    for (int k = 0; k < 300; ++k)
    {
        Scenario task = base;
        task.robot.start = {col(rng), row(rng)};
        task.robot.goal = {col(rng), row(rng)};
        if (task.grid.isBlocked(task.robot.start) || task.grid.isBlocked(task.robot.goal))
            continue;
        try
        {
            task.validate();
        }
        catch (const ScenarioError &)
        {
            continue;  // e.g. the robot does not fit at that start
        }
        const auto pdef = createProblemDefinition(si, task.robot);
        shared->clear();
        shared->setProblemDefinition(pdef);
        const ompl::base::PlannerStatus reused = shared->solve(5.0);

        const auto own = createSpaceInformation(std::make_shared<const Scenario>(task));
        const auto ownPdef = createProblemDefinition(own);
        AATSIPP fresh(own);
        fresh.setProblemDefinition(ownPdef);
        const ompl::base::PlannerStatus alone = fresh.solve(5.0);
        ASSERT_EQ(reused == ompl::base::PlannerStatus::EXACT_SOLUTION, alone == ompl::base::PlannerStatus::EXACT_SOLUTION)
            << "task " << k;
        if (alone != ompl::base::PlannerStatus::EXACT_SOLUTION)
            continue;
        const Plan a = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        const Plan b = toPlan(*ownPdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        EXPECT_EQ(a.cost(), b.cost()) << "task " << k;
        EXPECT_TRUE(verifyPlan(task, a).valid) << "task " << k;
        ++compared;
    }
    EXPECT_GT(compared, 25);
}

TEST(PlanScenario, LayersTheRequestOverTheScenarioSettings)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    s.settings.connectedness = 3;
    s.settings.planForTurns = false;
    const auto scenario = std::make_shared<const Scenario>(s);
    const PlanOutcome asFiled = planScenario(scenario);
    ASSERT_TRUE(asFiled.plan);
    EXPECT_EQ(asFiled.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(asFiled.settings.connectedness, 3);
    EXPECT_FALSE(asFiled.settings.planForTurns);
    EXPECT_NEAR(asFiled.plan->cost(), std::hypot(13.0, 7.0), 1e-9);  // AA-SIPP: turns take no time
    EXPECT_TRUE(verifierOptionsFor(asFiled).instantaneousTurns);
    EXPECT_TRUE(verifyPlan(s, *asFiled.plan, verifierOptionsFor(asFiled)).valid);

    PlanRequest request;
    request.settings.anyAngle = false;
    request.acceleration = 2.0;
    const PlanOutcome sipp = planScenario(scenario, request);
    ASSERT_TRUE(sipp.plan);
    EXPECT_FALSE(sipp.settings.anyAngle);
    EXPECT_EQ(sipp.settings.connectedness, 3);  // the scenario's, where the request is silent
    EXPECT_EQ(sipp.acceleration, 2.0);
    EXPECT_GT(sipp.plan->cost(), 6.0 + 7.0 * std::sqrt(2.0));  // ramps at 2 m/s^2 take longer than uniform motion
    EXPECT_EQ(verifierOptionsFor(sipp).acceleration, 2.0);
    EXPECT_TRUE(verifyPlan(s, *sipp.plan, verifierOptionsFor(sipp)).valid);

    request.settings.connectedness = 7;
    EXPECT_THROW(planScenario(scenario, request), ompl::Exception);
    s.robot.goal = {30, 30};
    EXPECT_THROW(planScenario(std::make_shared<const Scenario>(s)), ScenarioError);
}

TEST(AATSIPP, InflationInMoveChecksOnlyKeepsTheWaitsThatContactAllows)
{
    // An obstacle passes 1.1 m from a cell's centre (contact at 1.0 m, inflated contact at 1.2 m):
    // the paper's delta cuts the cell's safe interval while it passes, AA-SIPP-m's leaves it whole.
    Scenario s = open(7, 5, {3, 2}, {3, 4});
    DynamicObstacle o;
    o.id = "passing";
    o.waypoints = {{0.0, 0.5, 3.6, 0.0}, {6.0, 6.5, 3.6, 0.0}};
    s.obstacles.push_back(o);
    SafeIntervalTable table(s, 0.5, 1.0, 0.2);
    EXPECT_EQ(table.inflationScope(), InflationScope::WaitsAndMoves);
    const std::vector<Interval> inflated = table.cellIntervals({3, 2});
    ASSERT_EQ(inflated.size(), 2u);
    const std::vector<Interval> moveBefore = table.edgeUnsafeDepartures({3, 2}, {4, 2});
    table.setInflationScope(InflationScope::MovesOnly);
    ASSERT_EQ(table.cellIntervals({3, 2}).size(), 1u);
    EXPECT_EQ(table.cellIntervals({3, 2}).front().begin, 0.0);
    const std::vector<Interval> moveAfter = table.edgeUnsafeDepartures({3, 2}, {4, 2});
    ASSERT_EQ(moveAfter.size(), moveBefore.size());  // moves keep the margin
    for (std::size_t k = 0; k < moveAfter.size(); ++k)
    {
        EXPECT_EQ(moveAfter[k].begin, moveBefore[k].begin);
        EXPECT_EQ(moveAfter[k].end, moveBefore[k].end);
    }
    table.setInflationScope(InflationScope::WaitsAndMoves);
    EXPECT_EQ(table.cellIntervals({3, 2}).size(), 2u);

    // Seeded sweep, SIPP exact: safe intervals only grow, the moves stay, so every query solved
    // with the margin at rest is solved without it, never later; and some arrive earlier. The
    // obstacles move like the robot, between cell centres, so rows and columns pass one cell apart.
    std::mt19937 rng(77);
    std::uniform_int_distribution<int> col(0, 11), row(0, 8), len(1, 5), dir(0, 3);
    int compared = 0;
    for (int k = 0; k < 40; ++k)
    {
        Scenario r = open(12, 9, {0, 4}, {11, 4});
        for (int i = 0; i < 10; ++i)
        {
            DynamicObstacle m;
            m.id = "o" + std::to_string(i);
            Cell c{col(rng), row(rng)};
            double t = 0.0;
            m.waypoints.push_back({t, r.grid.center(c).x, r.grid.center(c).y, 0.0});
            for (int leg = 0; leg < 4; ++leg)
            {
                const int d = dir(rng), n = len(rng);
                const Cell next{std::clamp(c.col + (d == 0 ? n : d == 1 ? -n : 0), 0, 11),
                                std::clamp(c.row + (d == 2 ? n : d == 3 ? -n : 0), 0, 8)};
                t += std::abs(next.col - c.col) + std::abs(next.row - c.row);
                c = next;
                m.waypoints.push_back({t, r.grid.center(c).x, r.grid.center(c).y, 0.0});
            }
            r.obstacles.push_back(m);
        }
        try
        {
            r.validate();
        }
        catch (const ScenarioError &)
        {
            continue;
        }
        const std::map<std::string, std::string> sipp = {
            {"any_angle", "0"}, {"plan_for_turns", "0"}, {"connectedness", "3"}, {"arrival_tolerance", "0"},
            {"inflate", "0.2"}, {"waive_inflation_at_ends", "0"}};
        std::map<std::string, std::string> movesOnly = sipp;
        movesOnly["inflate_waits"] = "0";
        const Query both = solve(r, sipp), moves = solve(r, movesOnly);
        if (both.status != ob::PlannerStatus::EXACT_SOLUTION)
            continue;
        ASSERT_EQ(moves.status, ob::PlannerStatus::EXACT_SOLUTION) << "scenario " << k;
        EXPECT_LE(moves.plan.cost(), both.plan.cost() + 1e-9) << "scenario " << k;
        VerifierOptions contact;
        contact.instantaneousTurns = true;
        EXPECT_TRUE(verifyPlan(r, moves.plan, contact).valid) << "scenario " << k;
        ++compared;
    }
    EXPECT_GE(compared, 10);

    // A corridor (the bottom row) blocked by `blocker` until t = 6, while `passing` sweeps the
    // row above it: with the margin at rest no cell of the corridor can be waited in while it
    // passes; in move checks only, the robot waits at its start, touching it, and then goes.
    Scenario corridor = open(6, 3, {0, 2}, {5, 2});
    DynamicObstacle blocker, passing;
    blocker.id = "blocker";
    blocker.waypoints = {{0.0, 2.5, 0.5, 0.0}, {6.0, 2.5, 0.5, 0.0}, {7.0, 2.5, 1.5, 0.0}, {8.0, 2.5, 2.5, 0.0}};
    passing.id = "passing";
    passing.waypoints = {{0.0, 5.5, 1.5, 0.0}, {5.0, 0.5, 1.5, 0.0}, {6.0, 0.5, 2.5, 0.0}};
    corridor.obstacles = {blocker, passing};
    const std::map<std::string, std::string> params = {{"inflate", "0.2"}, {"waive_inflation_at_ends", "0"}};
    std::map<std::string, std::string> movesOnly = params;
    movesOnly["inflate_waits"] = "0";
    const Query both = solve(corridor, params), moves = solve(corridor, movesOnly);
    ASSERT_EQ(moves.status, ob::PlannerStatus::EXACT_SOLUTION);
    VerifierOptions contact;
    EXPECT_TRUE(verifyPlan(corridor, moves.plan, contact).valid);
    EXPECT_LT(moves.plan.cost(), both.status == ob::PlannerStatus::EXACT_SOLUTION ? both.plan.cost() : 1e9);
}

TEST(AATSIPP, AnObstacleBesideTheStartIsCheckedAtContactOnlyUntilItLeavesTheStartsReach)
{
    // An obstacle touches the robot's start at t = 0, waits 1 s, then drives ahead of it along row
    // 2, turns up column 4 and parks there: no plan keeps the inflation from it at the start, but
    // once it is farther than the inflated distance (1.3 m at t = 1.3 s) every plan does.
    Scenario s = test::openRoom(9, 5, 0.5);
    s.robot.start = {0, 2};
    s.robot.goal = {8, 2};
    s.obstacles.push_back(test::obstacle(
        "leaver", 0.5, {{0.0, 1.5, 2.5, 0.0}, {1.0, 1.5, 2.5, 0.0}, {4.0, 4.5, 2.5, 0.0}, {6.0, 4.5, 4.5, 0.0}}));
    const auto scenario = std::make_shared<const Scenario>(s);
    PlanRequest request;
    request.settings.inflate = 0.3;
    request.arrivalTolerance = 0.0;
    const PlanOutcome out = planScenario(scenario, request);
    ASSERT_TRUE(out.plan.has_value());
    const auto [closest, closestAt] = closestApproachAfter(*out.plan, s.obstacles[0], 1.3 + 1e-5);
    EXPECT_GE(closest, 1.3 - 1e-6) << "at t = " << closestAt;
}

TEST(AATSIPP, AStartWaiverThatEndsFallsBackToTheWholeWayWhenItLeavesNoPlan)
{
    // A corridor (row 1) with a niche above column 4: an obstacle beside the start drives ahead of
    // the robot and parks in the niche, 1 m from the corridor's centre line, within the inflated
    // distance (0.4 + 0.4 + 0.3) but beyond contact. With the inflation after it has left the
    // start, no plan passes it; at contact on its whole way, the robot passes beneath it.
    Scenario s = test::openRoom(9, 2, 0.4);
    for (int c = 0; c < 9; ++c)
        s.grid.setBlocked({c, 0}, c != 4);
    s.robot.start = {0, 1};
    s.robot.goal = {8, 1};
    s.obstacles.push_back(test::obstacle("parker", 0.4, {{0.0, 1.5, 0.5, 0.0}, {3.0, 4.5, 0.5, 0.0}, {4.0, 4.5, 1.5, 0.0}}));
    const auto scenario = std::make_shared<const Scenario>(s);
    PlanRequest request;
    request.settings.inflate = 0.3;
    const PlanOutcome out = planScenario(scenario, request);
    ASSERT_TRUE(out.plan.has_value());
    const double closest = closestApproachAfter(*out.plan, s.obstacles[0], 4.0).first;
    EXPECT_LT(closest, 1.1 - 1e-6) << "passes the parked obstacle within the inflation";
    EXPECT_GE(closest, 0.8 - 1e-6);
}
