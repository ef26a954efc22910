#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "OnlineFixtures.h"
#include "../ompl_aatsipp/ScenarioFixtures.h"
#include "control/Tracker.h"
#include "online/OnlineExecutor.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/ScenarioSetup.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::online;

namespace
{
    struct LoopRun
    {
        std::unique_ptr<World> world;
        OnlineResult result;
    };

    OnlineOptions loopOptions(double aMax = 5.0)
    {
        OnlineOptions o;
        o.tracker.aMax = aMax;
        o.tracker.feedForward = true;
        o.maxDuration = 60.0;
        return o;
    }

    LoopRun runLoop(const std::shared_ptr<const Scenario> &known, const std::string &disturbance, std::uint64_t seed,
                const PredictorOptions &po = PredictorOptions{}, const OnlineOptions &oo = loopOptions())
    {
        LoopRun r;
        WorldOptions wo;
        wo.disturbance = parseDisturbance(disturbance);
        wo.seed = seed;
        wo.obstacleTracker = oo.tracker;
        r.world = std::make_unique<World>(known, wo);
        SensorOptions so;
        so.seed = seed;
        so.noise = wo.disturbance.kind == DisturbanceKind::Noise ? wo.disturbance.value : 0.0;
        Sensor sensor(*r.world, so);
        Predictor predictor(known->obstacles, po);
        r.result = OnlineExecutor(known, oo).run(*r.world, sensor, predictor);
        return r;
    }

    /** The open-loop tracking-aware plan: acceleration = a_max, inflate = the bound (0 with feed-forward) + 1 mm. */
    Plan nominalPlan(const std::shared_ptr<const Scenario> &s, double aMax)
    {
        auto si = createSpaceInformation(s);
        auto pdef = createProblemDefinition(si);
        AATSIPP planner(si);
        planner.applySettings(s->settings);
        planner.setAcceleration(aMax);
        planner.setInflate(1e-3);
        planner.setProblemDefinition(pdef);
        planner.setup();
        EXPECT_EQ(planner.solve(5.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        return toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
    }

    /** The first seed (of 40; 0 for none) whose delay:3 puts the obstacles into the nominal plan's way. */
    std::uint64_t collidingDelaySeed(const std::shared_ptr<const Scenario> &s, const Plan &nominal)
    {
        for (std::uint64_t seed = 1; seed <= 40; ++seed)
        {
            WorldOptions wo;
            wo.disturbance = parseDisturbance("delay:3");
            wo.seed = seed;
            const World w(s, wo);
            const ScenarioWorkspace truth(w.truth());
            control::TrackerParams tp = loopOptions().tracker;
            if (!control::Tracker(tp).execute(toPlannedPath(nominal), &truth).success)
                return seed;
        }
        return 0;
    }

    class OnlineExecutorTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
        std::shared_ptr<const Scenario> room = std::make_shared<const Scenario>(test::crossingRoom());
    };
}

TEST_F(OnlineExecutorTest, WithoutDisturbanceItReproducesTheNominalTrackingAwareExecution)
{
    const Plan nominal = nominalPlan(room, 5.0);
    control::TrackerParams tp = loopOptions().tracker;
    const control::ExecutionReport open = control::Tracker(tp).execute(toPlannedPath(nominal), nullptr);

    const LoopRun r = runLoop(room, "none", 1, PredictorOptions::exact());
    ASSERT_TRUE(r.result.arrived);
    EXPECT_TRUE(r.result.success);
    EXPECT_EQ(r.result.replans(), 0u);
    ASSERT_EQ(r.result.executed.waypoints.size(), nominal.waypoints.size());
    for (std::size_t k = 0; k < nominal.waypoints.size(); ++k)
    {
        EXPECT_NEAR(r.result.executed.waypoints[k].t, nominal.waypoints[k].t, 1e-9);
        EXPECT_NEAR(r.result.executed.waypoints[k].x, nominal.waypoints[k].x, 1e-9);
        EXPECT_NEAR(r.result.executed.waypoints[k].y, nominal.waypoints[k].y, 1e-9);
    }
    const auto &a = r.result.execution.samples, &b = open.samples;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
    {
        EXPECT_NEAR(a[k].t, b[k].t, 1e-12);
        EXPECT_NEAR((a[k].executed.position - b[k].executed.position).norm(), 0.0, 1e-9) << "sample " << k;
    }
    EXPECT_NEAR(r.result.arrival, nominal.cost(), 1e-9);
    // The default belief, with its margin, also arrives collision-free without replanning.
    const LoopRun d = runLoop(room, "none", 1);
    EXPECT_TRUE(d.result.success);
    EXPECT_EQ(d.result.replans(), 0u);
}

TEST_F(OnlineExecutorTest, ADelayThatMakesTheNominalPlanCollideIsReplannedAround)
{
    const Plan nominal = nominalPlan(room, 5.0);
    const std::uint64_t seed = collidingDelaySeed(room, nominal);
    ASSERT_NE(seed, 0u) << "no delay of the first 40 seeds makes the nominal plan collide";

    const LoopRun r = runLoop(room, "delay:3", seed);
    ASSERT_TRUE(r.result.arrived);
    EXPECT_TRUE(r.result.success) << r.result.execution.collision->collisions.size() << " collisions";
    EXPECT_GE(r.result.replans(), 1u);
    EXPECT_TRUE(r.result.allVerified());
    for (const ReplanRecord &p : r.result.plans)
    {
        EXPECT_TRUE(p.solved);
        EXPECT_TRUE(p.verified) << p.verification;
    }
    EXPECT_TRUE(r.result.execution.limits.referenceWithinLimits);
    EXPECT_TRUE(r.result.execution.limits.executedWithinLimits);
    EXPECT_LE(r.result.execution.limits.executedMaxSpeed, 1.0 + 1e-6);
    EXPECT_LE(r.result.execution.limits.executedMaxAcceleration, 5.0 + 1e-6);
    EXPECT_GT(r.result.arrival, nominal.cost());  // it had to wait for the late obstacle
    EXPECT_GT(r.result.latency.max, 0.0);
    EXPECT_LE(r.result.latency.p50, r.result.latency.p99);
    EXPECT_LE(r.result.latency.p99, r.result.latency.max);
}

TEST_F(OnlineExecutorTest, EveryPlannerCallKeepsThePredictionItWasGiven)
{
    const std::uint64_t seed = collidingDelaySeed(room, nominalPlan(room, 5.0));
    ASSERT_NE(seed, 0u);
    const LoopRun r = runLoop(room, "delay:3", seed);
    ASSERT_GE(r.result.replans(), 1u);
    ASSERT_EQ(r.result.predicted.size(), r.result.plans.size());
    for (std::size_t k = 0; k < r.result.plans.size(); ++k)
    {
        const std::vector<DynamicObstacle> &p = r.result.predicted[k];
        ASSERT_EQ(p.size(), room->obstacles.size());
        EXPECT_EQ(p[0].id, room->obstacles[0].id);
        ASSERT_FALSE(p[0].waypoints.empty());
        // From the reading the plan was made after on, not from t = 0.
        EXPECT_LE(p[0].waypoints.front().t, r.result.plans[k].time + 1e-9);
        EXPECT_GT(p[0].waypoints.front().t, r.result.plans[k].time - 0.1 - 1e-9) << "call " << k;
    }
    // A replan's prediction has seen the delay: at its time it puts the obstacle within the
    // position tolerance of its true place, where the known schedule does not.
    const double t = r.result.plans[1].time;
    const TimedPose known = room->obstacles[0].at(t), predicted = r.result.predicted[1][0].at(t);
    const Point2 truth = r.world->obstaclePosition(0, t);
    const double knownError = std::hypot(known.x - truth.x, known.y - truth.y);
    const double predictedError = std::hypot(predicted.x - truth.x, predicted.y - truth.y);
    const double tolerance = PredictorOptions{}.positionTolerance;
    EXPECT_GT(knownError, tolerance + 1e-6);
    EXPECT_LE(predictedError, tolerance + 1e-6);
}

TEST_F(OnlineExecutorTest, EveryDisturbanceStaysWithinTheLimits)
{
    for (const char *d : {"executed", "delay:1", "speed:0.2", "noise:0.05"})
    {
        const LoopRun r = runLoop(room, d, 3);
        EXPECT_TRUE(r.result.arrived) << d;
        EXPECT_TRUE(r.result.success) << d;
        EXPECT_TRUE(r.result.allVerified()) << d;
        EXPECT_TRUE(r.result.execution.limits.referenceWithinLimits) << d;
        EXPECT_TRUE(r.result.execution.limits.executedWithinLimits) << d;
    }
}

TEST_F(OnlineExecutorTest, ASeedReproducesTheRunExactly)
{
    const LoopRun a = runLoop(room, "noise:0.05", 21), b = runLoop(room, "noise:0.05", 21), c = runLoop(room, "noise:0.05", 22);
    ASSERT_EQ(a.result.execution.samples.size(), b.result.execution.samples.size());
    for (std::size_t k = 0; k < a.result.execution.samples.size(); ++k)
        ASSERT_EQ(a.result.execution.samples[k].executed.position, b.result.execution.samples[k].executed.position);
    ASSERT_EQ(a.result.plans.size(), b.result.plans.size());
    for (std::size_t k = 0; k < a.result.plans.size(); ++k)
    {
        EXPECT_EQ(a.result.plans[k].startTime, b.result.plans[k].startTime);
        EXPECT_EQ(a.result.plans[k].arrival, b.result.plans[k].arrival);
    }
    EXPECT_NE(a.result.execution.samples.front().executed.position, c.result.execution.samples.front().executed.position);
}

TEST_F(OnlineExecutorTest, OnePlannerUpdatedIncrementallyPlansAsANewPlannerPerCall)
{
    OnlineOptions incremental = loopOptions();
    incremental.incrementalUpdate = true;
    for (const char *d : {"delay:3", "speed:0.2", "executed"})
        for (std::uint64_t seed = 1; seed <= 4; ++seed)
        {
            const LoopRun a = runLoop(room, d, seed), b = runLoop(room, d, seed, PredictorOptions{}, incremental);
            ASSERT_EQ(a.result.plans.size(), b.result.plans.size()) << d << " seed " << seed;
            EXPECT_TRUE(test::sameWaypoints(a.result.executed.waypoints, b.result.executed.waypoints)) << d << " seed " << seed;
        }
}

TEST_F(OnlineExecutorTest, AMoveThatPassesNoCellCentreBrakesToRestOffTheGridAndGoesOnFromThere)
{
    // The robot's one move, (0.5, 2.5) to (7.5, 4.5), passes no cell centre; an obstacle crosses
    // it from the top well before the robot in the known schedule, and late under a delay.
    Scenario s = test::crossingRoom();
    s.robot.goal = {7, 0};
    s.obstacles[0].waypoints = {{0.0, 4.0, 4.5, -1.5707963267948966}, {4.0, 4.0, 0.5, -1.5707963267948966}};
    const auto known = std::make_shared<const Scenario>(s);
    const Grid &grid = known->grid;
    std::uint64_t seed = 0;
    LoopRun r;
    for (std::uint64_t k = 1; k <= 40 && seed == 0; ++k)
    {
        r = runLoop(known, "delay:3", k);
        for (const ReplanRecord &p : r.result.plans)
            if (p.reason == ReplanReason::BrakingOffGrid && p.solved)
                seed = k;
    }
    ASSERT_NE(seed, 0u) << "no delay of the first 40 seeds makes the robot brake off the grid";
    ASSERT_TRUE(r.result.arrived);
    EXPECT_TRUE(r.result.success) << r.result.execution.collision->collisions.size() << " collisions";
    EXPECT_TRUE(r.result.allVerified());
    EXPECT_TRUE(r.result.execution.limits.referenceWithinLimits);
    EXPECT_TRUE(r.result.execution.limits.executedWithinLimits);
    // The robot came to rest at a point of its first line that is no cell centre, where the plan
    // made for it starts.
    const ReplanRecord *off = nullptr;
    for (const ReplanRecord &p : r.result.plans)
        if (p.reason == ReplanReason::BrakingOffGrid && p.solved)
            off = &p;
    const TimedPose *stop = nullptr;
    for (const TimedPose &w : r.result.executed.waypoints)
        if (std::abs(w.t - off->startTime) < 1e-9)
            stop = &w;
    ASSERT_NE(stop, nullptr) << "no executed waypoint at the off-grid plan's start " << off->startTime;
    EXPECT_FALSE(grid.cellCenteredAt({stop->x, stop->y}));
    EXPECT_NEAR((stop->y - 2.5) * 7.0, (stop->x - 0.5) * 2.0, 1e-6) << "off the first move's line";
    EXPECT_GT(stop->x, 0.5);
    EXPECT_LT(stop->x, 7.5);

    // Without it, the same run carries the move on to the end of the line.
    OnlineOptions carried = loopOptions();
    carried.brakeOffGrid = false;
    const LoopRun c = runLoop(known, "delay:3", seed, PredictorOptions{}, carried);
    for (const ReplanRecord &p : c.result.plans)
        EXPECT_NE(p.reason, ReplanReason::BrakingOffGrid);
    for (const TimedPose &w : c.result.executed.waypoints)
        EXPECT_TRUE(grid.cellCenteredAt({w.x, w.y})) << "at (" << w.x << ", " << w.y << ") at t = " << w.t;
}

TEST_F(OnlineExecutorTest, AConflictBeyondTheCurrentMoveIsReplannedFromTheMovesEndWithoutBraking)
{
    // Corridors: the robot goes 12 m along row 0 (the top one), turns, and goes down column 12 across row 3,
    // along which an obstacle crosses column 12 from 6 m away, long before the robot in the known
    // schedule and late under a delay, so the conflict is seen during the robot's first move but
    // lies beyond its end.
    Scenario s;
    s.grid = Grid(19, 6, 1.0);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 19; ++c)
            s.grid.setBlocked({c, r}, !(r == 0 && c <= 12) && c != 12 && !(r == 3 && c >= 6));
    s.robot.radius = 0.4;
    s.robot.start = {0, 0};
    s.robot.goal = {12, 5};
    s.obstacles.push_back(test::straightObstacle("crosser", {6.5, 2.5}, {1.0, 0.0}, 1.0, 12.0, 0.4));
    s.obstacles[0].waypoints.insert(s.obstacles[0].waypoints.begin() + 1, {1.0, 6.5, 2.5, 0.0});
    for (std::size_t k = 2; k < s.obstacles[0].waypoints.size(); ++k)
        s.obstacles[0].waypoints[k].t += 1.0;
    const auto known = std::make_shared<const Scenario>(s);
    std::uint64_t seed = 0;
    LoopRun r;
    const ReplanRecord *first = nullptr;
    for (std::uint64_t k = 1; k <= 40 && seed == 0; ++k)
    {
        r = runLoop(known, "delay:14", k);
        first = r.result.plans.size() > 1 ? &r.result.plans[1] : nullptr;
        if (first && first->conflictObstacle == "crosser" && first->conflictTime > 13.0 && first->time < 12.0)
            seed = k;
    }
    ASSERT_NE(seed, 0u) << "no delay of the first 40 seeds brings the obstacle into the robot's way beyond its first move";
    ASSERT_TRUE(r.result.arrived);
    EXPECT_TRUE(r.result.success);
    EXPECT_TRUE(r.result.allVerified());
    // The plan in force keeps the margin to the move's end: the new plan starts there, and the
    // robot does not stop on its way along row 0.
    EXPECT_EQ(first->reason, ReplanReason::ConflictAhead);
    EXPECT_TRUE(first->solved);
    for (const ReplanRecord &p : r.result.plans)
        EXPECT_NE(p.reason, ReplanReason::BrakingStop) << "at t = " << p.time;
    for (const TimedPose &w : r.result.executed.waypoints)
    {
        if (w.y > 5.0)
        {
            EXPECT_TRUE(w.x < 0.5 + 1e-6 || w.x > 12.5 - 1e-6) << "stopped at (" << w.x << ", " << w.y << ") at t = " << w.t;
        }
    }
}

TEST_F(OnlineExecutorTest, NoPlannerCallRepeatsAFailedOneWithTheSameStartAndReadings)
{
    // A dead end that an obstacle drives into and holds for 145 s: no plan exists at first, and
    // the robot tries again once per reading until the obstacle has left.
    Scenario s;
    s.grid = Grid(8, 3, 1.0);
    for (int c = 0; c < 8; ++c)
        for (int r = 0; r < 3; ++r)
            s.grid.setBlocked({c, r}, r != 1 || c == 0 || c == 7);
    s.robot.start = {1, 1};
    s.robot.goal = {3, 1};
    DynamicObstacle o;
    o.id = "intruder";
    o.radius = 0.5;
    o.waypoints = {{0.0, 6.5, 1.5, M_PI}, {5.0, 1.5, 1.5, M_PI}, {150.0, 1.5, 1.5, 0.0}, {155.0, 6.5, 1.5, 0.0}};
    s.obstacles.push_back(o);
    const auto known = std::make_shared<const Scenario>(s);
    OnlineOptions oo = loopOptions();
    oo.maxDuration = 200.0;
    oo.classifyFailures = false;
    const LoopRun r = runLoop(known, "none", 1, PredictorOptions{}, oo);
    ASSERT_TRUE(r.result.arrived);
    ASSERT_GT(r.result.plans.size(), 2u);
    EXPECT_FALSE(r.result.plans.front().solved);
    EXPECT_GT(r.result.arrival, 150.0);
    // Every retry after a call that found no plan comes with a new reading (10 Hz).
    for (std::size_t k = 1; k < r.result.plans.size(); ++k)
    {
        if (!r.result.plans[k - 1].solved && r.result.plans[k].reason == ReplanReason::Retry)
        {
            EXPECT_GE(r.result.plans[k].time, r.result.plans[k - 1].time + 0.1 - 1e-9) << "call " << k;
        }
    }
}
