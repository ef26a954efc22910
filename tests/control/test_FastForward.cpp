#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "control/Tracker.h"
#include "PlanFixtures.h"
#include "TestWorkspace.h"

using namespace ompl_aatsipp::control;
using ompl_aatsipp::control::test::gridPlan;
using ompl_aatsipp::control::test::MovingDisk;
using ompl_aatsipp::control::test::TestWorkspace;

namespace
{
    // A 2 m move, a wait of `wait` seconds where the robot ends up, a 3 m move: the wait starts
    // with the robot still lagging behind the plan.
    PlannedPath moveWaitMove(double wait)
    {
        return {{0.0, 0.5, 0.5, 0.0}, {2.0, 2.5, 0.5, 0.0}, {2.0 + wait, 2.5, 0.5, 0.0}, {5.0 + wait, 5.5, 0.5, 0.0}};
    }

    IntegratorParams stepping(bool fastForward, std::size_t maxSamples = 100000)
    {
        IntegratorParams p;
        p.fastForward = fastForward;
        p.maxSamples = maxSamples;
        return p;
    }

    double maxGap(const ExecutionReport &a, const ExecutionReport &b, bool velocity)
    {
        double gap = 0.0;
        for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
        {
            const MotionState &x = a.samples[i].executed;
            const MotionState &y = b.samples[i].executed;
            gap = std::max(gap, velocity ? (x.velocity - y.velocity).norm() : (x.position - y.position).norm());
        }
        return gap;
    }

    // Same grid, same motion to `tolerance`, same collisions and success.
    void expectSameExecution(const ExecutionReport &fast, const ExecutionReport &full, double tolerance)
    {
        ASSERT_EQ(fast.samples.size(), full.samples.size());
        for (std::size_t i = 0; i < fast.samples.size(); ++i)
            ASSERT_EQ(fast.samples[i].t, full.samples[i].t) << i;
        EXPECT_LT(maxGap(fast, full, false), tolerance);
        EXPECT_LT(maxGap(fast, full, true), tolerance);
        EXPECT_NEAR(fast.rmse1, full.rmse1, tolerance);
        EXPECT_NEAR(fast.rmse2, full.rmse2, tolerance);
        EXPECT_NEAR(fast.limits.executedMaxSpeed, full.limits.executedMaxSpeed, tolerance);
        EXPECT_NEAR(fast.limits.executedMaxAcceleration, full.limits.executedMaxAcceleration, tolerance);
        EXPECT_EQ(fast.success, full.success);
        ASSERT_EQ(fast.collision.has_value(), full.collision.has_value());
        if (!fast.collision)
            return;
        const CollisionReport &a = *fast.collision;
        const CollisionReport &b = *full.collision;
        ASSERT_EQ(a.collisions.size(), b.collisions.size());
        for (std::size_t i = 0; i < a.collisions.size(); ++i)
        {
            EXPECT_EQ(a.collisions[i].obstacleId, b.collisions[i].obstacleId);
            EXPECT_NEAR(a.collisions[i].startTime, b.collisions[i].startTime, 1e-3);
            EXPECT_NEAR(a.collisions[i].endTime, b.collisions[i].endTime, 1e-3);
            EXPECT_NEAR(a.collisions[i].depth, b.collisions[i].depth, 1e-4);
        }
        EXPECT_NEAR(a.minDynamicClearance, b.minDynamicClearance, 1e-4);
        EXPECT_NEAR(a.minStaticClearance, b.minStaticClearance, 1e-4);
    }
}

// The plan's duration does not reach the work: a wait of 1e5 s and one of 1e9 s (the time
// horizon) take the same steps, a few seconds' worth per segment, and the same samples.
TEST(FastForward, WaitsOf1e5And1e9SecondsTakeBoundedSteps)
{
    std::vector<ExecutionReport> reports;
    for (double wait : {1e5, 1e9})
    {
        const PlannedPath plan = moveWaitMove(wait);
        TestWorkspace workspace;
        workspace.disks.push_back(MovingDisk{"parked", 0.5, {{0.0, 2.5, 3.0}, {10.0, 2.5, 3.0}}});
        const ExecutionReport report = Tracker().execute(plan, &workspace);
        EXPECT_TRUE(report.samplesCapped);
        EXPECT_LE(report.samples.size(), IntegratorParams().maxSamples + plan.size() + 2);
        // Moves of 5 s and two settling stretches of 30 / 4 s, at 5 ms a step.
        EXPECT_LT(report.integratorSteps, 6000u) << wait;
        EXPECT_GT(report.fastForwardedTime, wait - 20.0);
        EXPECT_TRUE(report.success);
        EXPECT_EQ(report.samples.back().t, plan.back().t);
        EXPECT_LT((report.samples.back().executed.position.head<2>() - Eigen::Vector2d(5.5, 0.5)).norm(), 0.1);
        reports.push_back(report);
    }
    EXPECT_NEAR(static_cast<double>(reports[0].integratorSteps), static_cast<double>(reports[1].integratorSteps), 200.0);
    // After the wait, the robot has settled at the plan's pose: the last move is the same.
    const Eigen::Vector3d end0 = reports[0].samples.back().executed.position;
    const Eigen::Vector3d end1 = reports[1].samples.back().executed.position;
    EXPECT_LT((end0 - end1).norm(), 1e-8);
}

// Far from the origin a position carries fewer digits than the tolerance asks for; the wait is
// crossed all the same.
TEST(FastForward, AWaitFarFromTheOriginIsCrossedToo)
{
    PlannedPath plan = moveWaitMove(1e9);
    for (Waypoint &w : plan)
        w.x += 1e7;
    const ExecutionReport report = Tracker().execute(plan);
    EXPECT_LT(report.integratorSteps, 6000u);
    EXPECT_GT(report.fastForwardedTime, 1e9 - 20.0);
    EXPECT_LT(std::abs(report.samples.back().executed.position.x() - (1e7 + 5.5)), 0.1);
}

// On ordinary plans (waits, turns, moves, with and without feed-forward) the closed form gives
// what stepping everywhere gives, to RK4's own accuracy at the default step (the closed form is
// exact; RK4 leaves up to 6e-7 rad/s of yaw rate after a turn).
TEST(FastForward, MatchesFullIntegrationOnOrdinaryPlans)
{
    for (unsigned seed : {1u, 2u, 3u})
        for (bool feedForward : {false, true})
        {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << ", feed-forward " << feedForward);
            TrackerParams params;
            params.feedForward = feedForward;
            const PlannedPath plan = gridPlan(seed, 60.0);
            TestWorkspace workspace;
            workspace.disks.push_back(MovingDisk{"crossing", 0.5, {{0.0, 6.5, 10.5}, {30.0, 14.5, 10.5}, {60.0, 6.5, 12.5}}});
            workspace.hasWall = true;
            workspace.wallX = 14.0;
            const ExecutionReport fast = Tracker(params, stepping(true)).execute(plan, &workspace);
            const ExecutionReport full = Tracker(params, stepping(false)).execute(plan, &workspace);
            // Without feed-forward the robot lags behind each move and a wait of 2 s is too short to
            // settle to 1e-9; with it, the robot never leaves the reference.
            if (feedForward)
            {
                EXPECT_GT(fast.fastForwardedTime, 10.0);
                EXPECT_LT(fast.integratorSteps, full.integratorSteps);
            }
            expectSameExecution(fast, full, 1e-6);
        }
    // A capped grid: a 2,000 s wait sampled at 1,000 points.
    const PlannedPath plan = moveWaitMove(2000.0);
    TestWorkspace workspace;
    workspace.disks.push_back(MovingDisk{"passing", 0.5, {{0.0, 2.5, 5.0}, {1000.0, 2.5, 5.0}, {1010.0, 2.5, -5.0}}});
    const ExecutionReport fast = Tracker(TrackerParams(), stepping(true, 1000)).execute(plan, &workspace);
    const ExecutionReport full = Tracker(TrackerParams(), stepping(false, 1000)).execute(plan, &workspace);
    EXPECT_TRUE(fast.samplesCapped);
    EXPECT_GT(fast.fastForwardedTime, 1900.0);
    EXPECT_LT(10 * fast.integratorSteps, full.integratorSteps);
    expectSameExecution(fast, full, 1e-6);
    ASSERT_EQ(fast.collision->collisions.size(), 1u);
}

// An obstacle crosses the waiting robot at t = 5e4 s, in the middle of a wait sampled every
// 1e4 s: the check against its linear sections finds the contact at its time.
TEST(FastForward, ACollisionDuringALongWaitIsFoundAtItsTime)
{
    for (double wait : {1e5, 1e9})
    {
        SCOPED_TRACE(wait);
        const PlannedPath plan = moveWaitMove(wait);
        TestWorkspace workspace;
        // Through the robot's wait at (2.5, 0.5) at 1 m/s, centres closest at t = 5e4 s.
        workspace.disks.push_back(MovingDisk{"crossing", 0.5, {{5e4 - 5.0, 2.5, 5.5}, {5e4 + 5.0, 2.5, -4.5}}});
        const ExecutionReport report = Tracker().execute(plan, &workspace);
        ASSERT_TRUE(report.collision);
        EXPECT_FALSE(report.success);
        ASSERT_EQ(report.collision->collisions.size(), 1u);
        const CollisionRecord &c = report.collision->collisions.front();
        EXPECT_EQ(c.obstacleId, "crossing");
        // The wait's reference drifts from where the robot stopped, lagging, to the planned pose
        // over the whole wait: at 5e4 s the robot is `offset` short of the obstacle's line x = 2.5.
        const auto before = std::lower_bound(report.samples.begin(), report.samples.end(), 5e4,
                                             [](const TrajectorySample &s, double t) { return s.t < t; });
        ASSERT_NE(before, report.samples.end());
        const double offset = std::abs(before->executed.position.x() - 2.5);
        EXPECT_GT(offset, 0.01);
        EXPECT_NEAR(before->executed.position.y(), 0.5, 1e-9);
        // In contact while the centres are closer than 1 m, to depthTolerance / (1 m/s).
        const double half = std::sqrt(1.0 - offset * offset);
        EXPECT_NEAR(c.startTime, 5e4 - half, 1e-3);
        EXPECT_NEAR(c.endTime, 5e4 + half, 1e-3);
        EXPECT_NEAR(c.deepestTime, 5e4, 1e-3);
        EXPECT_NEAR(c.depth, 1.0 - offset, 1e-4);
        EXPECT_NEAR(report.collision->minDynamicClearance, offset - 1.0, 1e-4);
        EXPECT_LT(report.integratorSteps, 6000u);
    }
}
