#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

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
    double maxPositionGap(const ExecutionReport &a, const ExecutionReport &b)
    {
        EXPECT_EQ(a.samples.size(), b.samples.size());
        double gap = 0.0;
        for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i)
            gap = std::max(gap, (a.samples[i].executed.position - b.samples[i].executed.position).norm());
        return gap;
    }

    IntegratorParams rk4(double step, double sampleStep = 0.01)
    {
        IntegratorParams p;
        p.step = step;
        p.sampleStep = sampleStep;
        return p;
    }
}

TEST(Tracker, ControlLawIsThePapers)
{
    TrackerParams params;  // l1 = -4, l2 = -5: u = -9 (v - v*) - 20 (q - q*)
    MotionState reference;
    reference.position = {1.0, 2.0, 0.5};
    reference.velocity = {0.5, 0.0, -1.0};
    reference.acceleration = {3.0, -2.0, 1.0};
    const Eigen::Vector3d u = Tracker::control(params, {1.1, 1.8, 0.5}, {0.3, 0.2, -1.0}, reference);
    EXPECT_NEAR(u.x(), -9.0 * (0.3 - 0.5) - 20.0 * (1.1 - 1.0), 1e-12);
    EXPECT_NEAR(u.y(), -9.0 * 0.2 - 20.0 * (1.8 - 2.0), 1e-12);
    EXPECT_NEAR(u.z(), 0.0, 1e-12);
    params.feedForward = true;
    const Eigen::Vector3d f = Tracker::control(params, {1.1, 1.8, 0.5}, {0.3, 0.2, -1.0}, reference);
    EXPECT_NEAR((f - u - reference.acceleration).norm(), 0.0, 1e-12);
}

TEST(Tracker, ErrorDecaysAtThePoleRates)
{
    // A wait: the reference is the pose itself, so e = x - x0 solves e'' - (l1 + l2) e' + l1 l2 e = 0
    // with e(0) = 0, e'(0) = v0: e(t) = v0 (e^{l1 t} - e^{l2 t}) / (l1 - l2).
    for (const auto &[l1, l2] : {std::pair{-4.0, -5.0}, std::pair{-2.0, -7.0}, std::pair{-0.5, -3.0}})
    {
        TrackerParams params;
        params.lambda1 = l1;
        params.lambda2 = l2;
        const Tracker tracker(params, rk4(0.001));
        const PlannedPath plan{{0.0, 1.0, 2.0, 0.3}, {3.0, 1.0, 2.0, 0.3}};
        MotionState initial;
        initial.position = {1.0, 2.0, 0.3};
        initial.velocity = {0.4, -0.3, 0.2};
        const ExecutionReport report = tracker.execute(plan, initial);
        for (const TrajectorySample &s : report.samples)
        {
            const double shape = (std::exp(l1 * s.t) - std::exp(l2 * s.t)) / (l1 - l2);
            const Eigen::Vector3d expected = initial.position + initial.velocity * shape;
            EXPECT_NEAR((s.executed.position - expected).norm(), 0.0, 1e-10) << "l = " << l1 << ", " << l2 << ", t = " << s.t;
        }
    }
}

TEST(Tracker, WithFeedForwardTheErrorIsTheHomogeneousSolutionOnAMovingSegment)
{
    TrackerParams params;
    params.feedForward = true;
    params.lambda1 = -3.0;
    params.lambda2 = -6.0;
    const Tracker tracker(params, rk4(0.001));
    const PlannedPath plan{{0.0, 0.0, 0.0, 0.0}, {4.0, 3.0, 1.0, 1.0}};
    MotionState initial;
    initial.velocity = {0.5, -0.2, 0.3};
    const ExecutionReport report = tracker.execute(plan, initial);
    for (const TrajectorySample &s : report.samples)
    {
        if (s.t > 4.0)
            break;
        const double shape = (std::exp(-3.0 * s.t) - std::exp(-6.0 * s.t)) / 3.0;
        const Eigen::Vector3d error = s.executed.position - s.reference.position;
        EXPECT_NEAR((error - initial.velocity * shape).norm(), 0.0, 1e-9) << "t = " << s.t;
    }
    // Without feed-forward the reference's own acceleration drives the error (the paper's lag).
    params.feedForward = false;
    const ExecutionReport lagging = Tracker(params, rk4(0.001)).execute(plan);
    const ExecutionReport exact = Tracker([&] { auto p = params; p.feedForward = true; return p; }(), rk4(0.001)).execute(plan);
    EXPECT_GT(lagging.rmse2, 1e-3);
    EXPECT_LT(exact.rmse2, 1e-9);
}

TEST(Tracker, Rk4ErrorShrinksAtFourthOrderAndAdaptiveAgrees)
{
    const PlannedPath plan = gridPlan(3, 12.0);
    MotionState initial;
    initial.position = {plan[0].x, plan[0].y, plan[0].yaw};
    initial.velocity = {0.3, -0.4, 0.5};
    TrackerParams params;
    const ExecutionReport truth = Tracker(params, rk4(1e-4, 0.05)).execute(plan, initial);
    double previous = 0.0;
    for (double step : {0.05, 0.025, 0.0125})
    {
        const double error = maxPositionGap(Tracker(params, rk4(step, 0.05)).execute(plan, initial), truth);
        std::cout << "RK4 step " << step << " s: max position error " << error << " m\n";
        if (previous > 0.0)
        {
            EXPECT_GT(previous / error, 12.0);  // 2^4 = 16 for a fourth-order method
            EXPECT_LT(previous / error, 20.0);
        }
        previous = error;
    }
    IntegratorParams adaptive = rk4(0.01, 0.05);
    adaptive.method = IntegrationMethod::DormandPrince5;
    adaptive.absTolerance = 1e-12;
    adaptive.relTolerance = 1e-12;
    const double gap = maxPositionGap(Tracker(params, adaptive).execute(plan, initial), truth);
    std::cout << "DormandPrince5 (tol 1e-12) vs RK4 1e-4 s: " << gap << " m\n";
    EXPECT_LT(gap, 1e-9);
}

TEST(Tracker, DefaultStepHalvingChangesRmseByLessThan1e6)
{
    // The measurement behind IntegratorParams::step's default (docs/controller.md).
    for (double aMax : {5.0, 8.0, 15.0})
    {
        TrackerParams params;
        params.aMax = aMax;
        const PlannedPath plan = gridPlan(1, 100.0);
        const IntegratorParams defaults;
        const ExecutionReport full = Tracker(params, defaults).execute(plan);
        const ExecutionReport half = Tracker(params, rk4(defaults.step / 2.0, defaults.sampleStep)).execute(plan);
        const double change1 = std::abs(full.rmse1 - half.rmse1);
        const double change2 = std::abs(full.rmse2 - half.rmse2);
        std::cout << "a_max " << aMax << ": step " << defaults.step << " s RMSE1 " << full.rmse1 << " RMSE2 "
                  << full.rmse2 << "; halving changes RMSE1 by " << change1 << ", RMSE2 by " << change2
                  << ", positions by at most " << maxPositionGap(full, half) << " m\n";
        EXPECT_LT(change1, 1e-6);
        EXPECT_LT(change2, 1e-6);
    }
}

TEST(Tracker, LargeAccelerationWithFeedForwardFollowsThePlan)
{
    TrackerParams params;
    params.aMax = 1e4;
    params.vMax = 1.0;
    params.feedForward = true;
    const PlannedPath plan = gridPlan(5, 30.0);
    const ExecutionReport report = Tracker(params).execute(plan);
    // The reference differs from the plan only during ramps of t_r ~ v / a = 1e-4 s.
    EXPECT_LT(report.rmse1, 1e-4);
    EXPECT_LT(report.maxDeviation1, 1e-3);
    EXPECT_LT(report.rmse2, 1e-9);
    // And without feed-forward the paper's law lags behind by much more.
    params.feedForward = false;
    EXPECT_GT(Tracker(params).execute(plan).rmse1, 10.0 * report.rmse1);
}

TEST(Tracker, ReportsWhenTheReferenceExceedsTheLimits)
{
    TrackerParams params;  // a_max = 5, v_max = 1: a 1 m cell in 1 s needs v = (5 - sqrt 5) / 2 > 1
    const PlannedPath cell{{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 0.0, 0.0}};
    const ExecutionReport report = Tracker(params).execute(cell);
    EXPECT_NEAR(report.limits.referenceMaxSpeed, 0.5 * (5.0 - std::sqrt(5.0)), 1e-12);
    EXPECT_NEAR(report.limits.referenceMaxAcceleration, 5.0, 1e-12);
    EXPECT_FALSE(report.limits.referenceWithinLimits);
    EXPECT_EQ(report.limits.infeasibleSegments, 0u);
    EXPECT_GT(report.limits.executedMaxSpeed, 1.0);
    EXPECT_FALSE(report.limits.executedWithinLimits);

    // 1 m in 0.5 s: D = 0.25 * 25 - 20 < 0; the least peak acceleration is 4 * 1 / 0.25 = 16 m/s^2.
    const PlannedPath rushed{{0.0, 0.0, 0.0, 0.0}, {0.5, 1.0, 0.0, 0.0}};
    const ExecutionReport fast = Tracker(params).execute(rushed);
    EXPECT_EQ(fast.limits.infeasibleSegments, 1u);
    EXPECT_EQ(fast.segments[0].profileCase, ProfileCase::InfeasibleMinimumAcceleration);
    EXPECT_NEAR(fast.limits.referenceMaxAcceleration, 16.0, 1e-9);
    EXPECT_NEAR(fast.samples.back().reference.position.x(), 1.0, 0.0);

    // A generous a_max and v_max with a slow move stays within both.
    params.aMax = 15.0;
    params.vMax = 2.0;
    const PlannedPath slow{{0.0, 0.0, 0.0, 0.0}, {2.0, 1.0, 0.0, 0.0}};
    const ExecutionReport easy = Tracker(params).execute(slow);
    EXPECT_TRUE(easy.limits.referenceWithinLimits);
    EXPECT_TRUE(easy.limits.executedWithinLimits);
}

TEST(Tracker, EachSegmentStartsFromTheActualStateOnTheGrid)
{
    IntegratorParams integrator;
    integrator.settleTime = 1.0;
    PlannedPath plan = gridPlan(9, 20.0);
    plan.insert(plan.begin() + 3, plan[3]);  // a zero-duration segment
    const ExecutionReport report = Tracker(TrackerParams(), integrator).execute(plan);
    EXPECT_EQ(report.segments.size(), plan.size() - 1);  // plan.size() - 2 real segments + the settle hold
    EXPECT_DOUBLE_EQ(report.samples.back().t, plan.back().t + 1.0);
    for (std::size_t i = 1; i < report.samples.size(); ++i)
    {
        EXPECT_GT(report.samples[i].t, report.samples[i - 1].t);
        EXPECT_LE(report.samples[i].t - report.samples[i - 1].t, integrator.sampleStep * (1.0 + 1e-9));
    }
    for (const SegmentSummary &segment : report.segments)
    {
        const auto at = std::find_if(report.samples.begin(), report.samples.end(),
                                     [&](const TrajectorySample &s) { return s.t == segment.t0; });
        ASSERT_NE(at, report.samples.end()) << "segment start " << segment.t0 << " is not a grid point";
        EXPECT_EQ(at->segment, segment.index);
        EXPECT_EQ(at->reference.velocity, Eigen::Vector3d::Zero());
        if (segment.index + 1 == plan.size())
        {
            // The settle hold continues the last reference: it rests at the planned goal.
            EXPECT_EQ(at->reference.position.head<2>(), Eigen::Vector2d(plan.back().x, plan.back().y));
            continue;
        }
        EXPECT_EQ(at->reference.position, at->executed.position) << "t = " << segment.t0;
        EXPECT_EQ(segment.goal.head<2>(), Eigen::Vector2d(plan[segment.index + 1].x, plan[segment.index + 1].y));
    }
}

TEST(Tracker, TurnsTakeTheShortWayRound)
{
    const PlannedPath plan{{0.0, 0.0, 0.0, 3.1}, {1.0, 0.0, 0.0, -3.1}};
    TrackerParams params;
    params.feedForward = true;
    const ExecutionReport report = Tracker(params).execute(plan);
    const double expected = 3.1 + (2.0 * M_PI - 6.2);
    EXPECT_NEAR(report.samples.back().reference.position.z(), expected, 1e-12);
    EXPECT_NEAR(report.samples.back().planned.z(), expected, 1e-12);
    EXPECT_LT(report.maxYawDeviation2, 1e-9);
}

TEST(Tracker, SingleWaypointHoldsItsPose)
{
    IntegratorParams integrator;
    integrator.settleTime = 2.0;
    MotionState initial;
    initial.position = {1.0, 1.0, 0.0};
    initial.velocity = {1.0, 0.0, 0.0};
    const ExecutionReport report = Tracker(TrackerParams(), integrator).execute({{5.0, 1.0, 1.0, 0.0}}, initial);
    EXPECT_DOUBLE_EQ(report.samples.front().t, 5.0);
    EXPECT_DOUBLE_EQ(report.samples.back().t, 7.0);
    EXPECT_LT((report.samples.back().executed.position - Eigen::Vector3d(1.0, 1.0, 0.0)).norm(), 0.01);
    const ExecutionReport still = Tracker().execute({{5.0, 1.0, 1.0, 0.0}});
    EXPECT_EQ(still.samples.size(), 1u);
    EXPECT_EQ(still.rmse1, 0.0);
}

TEST(Tracker, HundredSecondPlanRunsWellUnder50Milliseconds)
{
    const PlannedPath plan = gridPlan(2, 100.0);
    const Tracker tracker;
    double best = 1e9;
    std::size_t samples = 0;
    for (int run = 0; run < 5; ++run)
    {
        const auto start = std::chrono::steady_clock::now();
        const ExecutionReport report = tracker.execute(plan);
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        samples = report.samples.size();
    }
    std::cout << "100 s plan (" << plan.size() << " waypoints, " << samples << " samples, RK4 step "
              << tracker.integratorParams().step << " s): best of 5 " << best << " ms\n";
#ifdef NDEBUG
    EXPECT_LT(best, 50.0);
#endif

    // For the record: the adaptive integrator, and the collision check against the paper's 128 obstacles.
    IntegratorParams adaptive;
    adaptive.method = IntegrationMethod::DormandPrince5;
    const Tracker dopri5(TrackerParams(), adaptive);
    TestWorkspace workspace;
    for (unsigned i = 0; i < 128; ++i)
    {
        const PlannedPath walk = gridPlan(100 + i, 100.0);
        MovingDisk disk{"obstacle" + std::to_string(i), 0.5, {}};
        for (const Waypoint &w : walk)
            disk.keys.push_back({w.t, w.x + 10.0 * (i % 8), w.y + 5.0 * (i / 8)});
        workspace.disks.push_back(disk);
    }
    auto bestOf = [&](auto &&run) {
        double fastest = 1e9;
        for (int r = 0; r < 3; ++r)
        {
            const auto start = std::chrono::steady_clock::now();
            run();
            fastest = std::min(fastest, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        return fastest;
    };
    const double adaptiveMs = bestOf([&] { dopri5.execute(plan); });
    const ExecutionReport executed = tracker.execute(plan);
    const double checkMs = bestOf([&] { checkCollisions(executed.samples, workspace); });
    std::cout << "DormandPrince5 (tolerances 1e-10): " << adaptiveMs << " ms; collision check against "
              << workspace.disks.size() << " moving disks: " << checkMs << " ms\n";
}

// Memory follows the sample budget, not the plan's duration: a wait of 1e4 s is sampled more
// coarsely and the report says so; a plan beyond the step budget is refused before any work.
TEST(Tracker, ALongPlanStaysWithinTheSampleAndStepBudgets)
{
    const PlannedPath wait = {{0.0, 0.5, 0.5, 0.0}, {1e4, 0.5, 0.5, 0.0}, {1e4 + 2.0, 2.5, 0.5, 0.0}};
    IntegratorParams budget;
    budget.maxSamples = 1000;
    budget.step = 0.01;
    const ExecutionReport report = Tracker(TrackerParams(), budget).execute(wait);
    EXPECT_TRUE(report.samplesCapped);
    EXPECT_LE(report.samples.size(), budget.maxSamples + wait.size() + 2);
    EXPECT_GT(report.sampleStep, (1e4 + 2.0) / 1000.0);
    EXPECT_EQ(report.samples.back().t, 1e4 + 2.0);
    for (std::size_t i = 1; i < report.samples.size(); ++i)
        EXPECT_LE(report.samples[i].t - report.samples[i - 1].t, report.sampleStep * (1.0 + 1e-12));

    const ExecutionReport uncapped = Tracker().execute(gridPlan(2, 10.0));
    EXPECT_FALSE(uncapped.samplesCapped);
    EXPECT_EQ(uncapped.sampleStep, IntegratorParams().sampleStep);

    // Stepping everywhere, the same plan needs 1e6 steps: more than the budget.
    IntegratorParams stepped = budget;
    stepped.fastForward = false;
    stepped.maxSteps = 1e5;
    try
    {
        Tracker(TrackerParams(), stepped).execute(wait);
        ADD_FAILURE() << "a plan beyond the step budget was executed";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind("the plan needs more than IntegratorParams.maxSteps = 100000 RK4 steps at "
                                              "IntegratorParams.step = 0.01 s (the robot does not settle at t = 998.8",
                                              0),
                  0u)
            << e.what();
    }
}

// Where positions are 1e20 m, clearances are rounding noise; the bisection of each sample
// interval is bounded, so the check ends.
TEST(Tracker, AWaypointFarAwayEndsTheCollisionCheck)
{
    const PlannedPath far = {{0.0, 0.5, 0.5, 0.0}, {1.0, 1e20, 0.5, 0.0}, {2.0, 0.5, 0.5, 0.0}};
    TestWorkspace workspace;
    workspace.disks.push_back(MovingDisk{"near", 0.5, {{0.0, 3.0, 3.0}, {2.0, 3.0, 3.0}}});
    const auto start = std::chrono::steady_clock::now();
    const ExecutionReport report = Tracker().execute(far, &workspace);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
    EXPECT_TRUE(report.collision.has_value());
}
