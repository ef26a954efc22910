#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "control/Tracker.h"

using namespace ompl_aatsipp::control;

namespace
{
    template <typename F>
    std::string messageOf(F &&f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "(no exception)";
    }

    template <typename Params>
    std::string invalid(Params params)
    {
        return messageOf([&] { params.validate(); });
    }

    const double kNaN = std::numeric_limits<double>::quiet_NaN();
    const double kInf = std::numeric_limits<double>::infinity();
}

TEST(TrackerParams, RejectsBadValuesNamingFieldAndLimit)
{
    EXPECT_NO_THROW(TrackerParams().validate());
    TrackerParams p;
    p.aMax = -1.0;
    EXPECT_EQ(invalid(p), "TrackerParams.aMax must be > 0, got -1");
    p.aMax = 0.0;
    EXPECT_EQ(invalid(p), "TrackerParams.aMax must be > 0, got 0");
    p.aMax = kNaN;
    EXPECT_EQ(invalid(p), "TrackerParams.aMax must be > 0, got nan");
    p.aMax = kInf;
    EXPECT_EQ(invalid(p), "TrackerParams.aMax must be finite, got inf");
    p = TrackerParams();
    p.vMax = kNaN;
    EXPECT_EQ(invalid(p), "TrackerParams.vMax must be > 0, got nan");
    p = TrackerParams();
    p.lambda1 = 4.0;
    EXPECT_EQ(invalid(p), "TrackerParams.lambda1 must be < 0 (a stable pole), got 4");
    p = TrackerParams();
    p.lambda2 = 0.0;
    EXPECT_EQ(invalid(p), "TrackerParams.lambda2 must be < 0 (a stable pole), got 0");
    p.lambda2 = kNaN;
    EXPECT_EQ(invalid(p), "TrackerParams.lambda2 must be < 0 (a stable pole), got nan");
    p = TrackerParams();
    p.infeasiblePolicy = static_cast<InfeasibleSegmentPolicy>(7);
    EXPECT_EQ(invalid(p), "TrackerParams.infeasiblePolicy must be a listed InfeasibleSegmentPolicy, got 7");
}

TEST(IntegratorParams, RejectsBadValuesNamingFieldAndLimit)
{
    EXPECT_NO_THROW(IntegratorParams().validate());
    IntegratorParams p;
    p.step = 0.0;
    EXPECT_EQ(invalid(p), "IntegratorParams.step must be > 0, got 0");
    p = IntegratorParams();
    p.sampleStep = kNaN;
    EXPECT_EQ(invalid(p), "IntegratorParams.sampleStep must be > 0, got nan");
    p = IntegratorParams();
    p.settleTime = -1.0;
    EXPECT_EQ(invalid(p), "IntegratorParams.settleTime must be >= 0, got -1");
    p = IntegratorParams();
    p.absTolerance = -1e-9;
    EXPECT_EQ(invalid(p), "IntegratorParams.absTolerance must be > 0, got -1.0000000000000001e-09");
    p = IntegratorParams();
    p.relTolerance = kInf;
    EXPECT_EQ(invalid(p), "IntegratorParams.relTolerance must be finite, got inf");
    p = IntegratorParams();
    p.method = static_cast<IntegrationMethod>(3);
    EXPECT_EQ(invalid(p), "IntegratorParams.method must be a listed IntegrationMethod, got 3");
}

TEST(Tracker, RefusesBadParametersAndKeepsTheOldOnes)
{
    TrackerParams bad;
    bad.lambda1 = 1.0;
    EXPECT_EQ(messageOf([&] { Tracker t(bad); }), "TrackerParams.lambda1 must be < 0 (a stable pole), got 1");
    Tracker tracker;
    TrackerParams fast;
    fast.aMax = 15.0;
    tracker.setTrackerParams(fast);
    EXPECT_THROW(tracker.setTrackerParams(bad), std::invalid_argument);
    EXPECT_EQ(tracker.trackerParams().aMax, 15.0);
    EXPECT_EQ(tracker.trackerParams().lambda1, -4.0);
    IntegratorParams coarse;
    coarse.sampleStep = -0.1;
    EXPECT_THROW(tracker.setIntegratorParams(coarse), std::invalid_argument);
    EXPECT_EQ(tracker.integratorParams().sampleStep, IntegratorParams().sampleStep);
    CollisionCheckParams loose;
    loose.depthTolerance = -1.0;
    EXPECT_THROW(tracker.setCollisionCheckParams(loose), std::invalid_argument);
}

TEST(Tracker, RefusesBadPlansNamingTheWaypoint)
{
    const Tracker tracker;
    EXPECT_EQ(messageOf([&] { tracker.execute({}); }), "PlannedPath is empty: at least one waypoint is needed");
    const PlannedPath backwards{{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 0.0, 0.0}, {0.5, 2.0, 0.0, 0.0}};
    EXPECT_EQ(messageOf([&] { tracker.execute(backwards); }),
              "PlannedPath[2].t = 0.5 is earlier than PlannedPath[1].t = 1: waypoint times must be non-decreasing");
    const PlannedPath hole{{0.0, 0.0, 0.0, 0.0}, {1.0, kNaN, 0.0, 0.0}};
    EXPECT_EQ(messageOf([&] { tracker.execute(hole); }), "PlannedPath[1].x must be finite, got nan");
    const PlannedPath endless{{0.0, 0.0, 0.0, 0.0}, {kInf, 1.0, 0.0, 0.0}};
    EXPECT_EQ(messageOf([&] { tracker.execute(endless); }), "PlannedPath[1].t must be finite, got inf");
    MotionState initial;
    initial.velocity.y() = kNaN;
    EXPECT_EQ(messageOf([&] { tracker.execute({{0.0, 0.0, 0.0, 0.0}}, initial); }),
              "initial state velocity[1] must be finite, got nan");
    // Equal times are a zero-duration segment, not an error.
    EXPECT_NO_THROW(tracker.execute({{0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 0.0, 0.0}}));
    // A grid that would not fit in memory is refused up front.
    IntegratorParams tiny;
    tiny.sampleStep = 1e-9;
    EXPECT_THROW(Tracker(TrackerParams(), tiny).execute({{0.0, 0.0, 0.0, 0.0}, {1e3, 1.0, 0.0, 0.0}}),
                 std::invalid_argument);
}
