#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "control/SegmentReference.h"

using ompl_aatsipp::control::InfeasibleSegmentPolicy;
using ompl_aatsipp::control::MotionState;
using ompl_aatsipp::control::ProfileCase;
using ompl_aatsipp::control::SegmentReference;
using ompl_aatsipp::control::ThreePhaseProfile;
using ompl_aatsipp::control::TrackerParams;

namespace
{
    void expectAtRest(const MotionState &s)
    {
        EXPECT_EQ(s.velocity.x(), 0.0);
        EXPECT_EQ(s.velocity.y(), 0.0);
        EXPECT_EQ(s.velocity.z(), 0.0);
    }

    void expectContinuousAt(const SegmentReference &r, double t)
    {
        const double delta = 1e-9 * (r.endTime() - r.startTime());
        const double lo = t - delta;
        const double hi = t + delta;
        const MotionState a = r.evaluate(lo);
        const MotionState b = r.evaluate(hi);
        const double scale = r.start().head<2>().norm() + r.distance() + 1.0;
        EXPECT_LT((a.position - b.position).head<2>().norm(), (hi - lo) * (r.peakSpeed() + 1.0) + 1e-13 * scale);
        EXPECT_LT((a.velocity - b.velocity).head<2>().norm(),
                  (hi - lo) * (r.peakAcceleration() + 1.0) + 1e-9 * (r.peakSpeed() + 1.0));
    }
}

TEST(SegmentReference, BoundaryConditionsHoldExactlyOverDirectionsAndDurations)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 3000; ++i)
    {
        TrackerParams params;
        params.aMax = std::pow(10.0, 2.0 * unit(rng) - 0.5);
        params.vMax = 0.5 + unit(rng);
        params.infeasiblePolicy = unit(rng) < 0.5 ? InfeasibleSegmentPolicy::MinimumPeakAcceleration
                                                  : InfeasibleSegmentPolicy::PaperMaxVelocity;
        const double t0 = 50.0 * unit(rng);
        const double duration = std::pow(10.0, 3.0 * unit(rng) - 1.5);
        const Eigen::Vector3d start(70.0 * unit(rng), 46.0 * unit(rng), 6.0 * unit(rng) - 3.0);
        const double theta = 2.0 * M_PI * unit(rng);
        const double length = unit(rng) < 0.1 ? 1e-7 * unit(rng) : 5.0 * unit(rng);
        const Eigen::Vector3d goal(start.x() + length * std::cos(theta), start.y() + length * std::sin(theta),
                                   start.z() + 4.0 * unit(rng) - 2.0);
        const SegmentReference r(t0, t0 + duration, start, goal, params);
        SCOPED_TRACE(testing::Message() << "case " << i);

        const MotionState a = r.evaluate(t0);
        const MotionState b = r.evaluate(t0 + duration);
        EXPECT_EQ(a.position, start);
        EXPECT_EQ(b.position, goal);
        expectAtRest(a);
        expectAtRest(b);
        for (std::size_t k = 0; k < r.breakpoints().count; ++k)
            expectContinuousAt(r, r.breakpoints().times[k]);
        // The reference stays on the segment from start to goal.
        for (int k = 1; k < 10; ++k)
        {
            const MotionState s = r.evaluate(t0 + duration * k / 10.0);
            const Eigen::Vector2d offset = s.position.head<2>() - start.head<2>();
            const Eigen::Vector2d chord = goal.head<2>() - start.head<2>();
            EXPECT_LT(std::abs(offset.x() * chord.y() - offset.y() * chord.x()), 1e-12 * (1.0 + chord.norm()));
        }
    }
}

TEST(SegmentReference, EqualsThePapersPerAxisProfiles)
{
    // Per axis with a_max,x = a_max |cos theta|, v_max,x = v_max |cos theta| (and sin for y), as
    // the paper writes it: the line-based reference must coincide with it.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int infeasible = 0;
    for (int i = 0; i < 500; ++i)
    {
        TrackerParams params;
        params.aMax = 1.0 + 14.0 * unit(rng);
        params.vMax = 1.0;
        params.infeasiblePolicy = i % 2 ? InfeasibleSegmentPolicy::PaperMaxVelocity
                                        : InfeasibleSegmentPolicy::MinimumPeakAcceleration;
        const double duration = 0.2 + 3.0 * unit(rng);
        const Eigen::Vector3d start(10.0 * unit(rng), 10.0 * unit(rng), 0.0);
        const double theta = 0.1 + (M_PI / 2.0 - 0.2) * unit(rng) + (M_PI / 2.0) * (i % 4);
        const double length = 3.0 * unit(rng) + 0.1;
        const Eigen::Vector3d goal(start.x() + length * std::cos(theta), start.y() + length * std::sin(theta), 0.0);
        const SegmentReference r(1.0, 1.0 + duration, start, goal, params);
        const double c = std::abs(std::cos(theta));
        const double s = std::abs(std::sin(theta));
        const ThreePhaseProfile px(1.0, 1.0 + duration, start.x(), goal.x(), params.aMax * c, params.vMax * c,
                                   params.infeasiblePolicy);
        const ThreePhaseProfile py(1.0, 1.0 + duration, start.y(), goal.y(), params.aMax * s, params.vMax * s,
                                   params.infeasiblePolicy);
        // D_x = cos^2 theta D: same sign on both axes.
        EXPECT_EQ(px.profileCase(), r.spatialProfile().profileCase());
        EXPECT_EQ(py.profileCase(), r.spatialProfile().profileCase());
        EXPECT_NEAR(px.discriminant(), c * c * r.spatialProfile().discriminant(), 1e-9 * std::abs(px.discriminant()) + 1e-12);
        if (r.spatialProfile().profileCase() != ProfileCase::Feasible)
            ++infeasible;
        for (int k = 0; k <= 40; ++k)
        {
            const double t = 1.0 + duration * k / 40.0;
            const MotionState m = r.evaluate(t);
            EXPECT_NEAR(m.position.x(), px.evaluate(t).position, 1e-12 * 20.0);
            EXPECT_NEAR(m.position.y(), py.evaluate(t).position, 1e-12 * 20.0);
            EXPECT_NEAR(m.velocity.x(), px.evaluate(t).velocity, 1e-9);
            EXPECT_NEAR(m.velocity.y(), py.evaluate(t).velocity, 1e-9);
            EXPECT_NEAR(m.acceleration.x(), px.evaluate(t).acceleration, 1e-7 * (1.0 + px.peakAcceleration()));
            EXPECT_NEAR(m.acceleration.y(), py.evaluate(t).acceleration, 1e-7 * (1.0 + py.peakAcceleration()));
        }
    }
    EXPECT_GT(infeasible, 20);
}

TEST(SegmentReference, NearlyAxisAlignedAndDriftOnlySegmentsStayFiniteAndSmall)
{
    TrackerParams params;
    // Axis-aligned: x* is exactly x0 throughout (the paper's dx = 0 case).
    const SegmentReference aligned(0.0, 1.0, {2.0, 3.0, 0.0}, {2.0, 4.0, 0.0}, params);
    for (int k = 0; k <= 100; ++k)
    {
        const MotionState s = aligned.evaluate(k / 100.0);
        EXPECT_EQ(s.position.x(), 2.0);
        EXPECT_EQ(s.velocity.x(), 0.0);
    }
    // Nearly axis-aligned: dx = 1e-13 with a_max,x ~ 5e-13; the x motion is tiny and finite.
    const SegmentReference diagonal(0.0, 1.0, {2.0, 3.0, 0.0}, {2.0 + 1e-13, 4.0, 0.0}, params);
    for (int k = 0; k <= 100; ++k)
    {
        const MotionState s = diagonal.evaluate(k / 100.0);
        EXPECT_TRUE(s.position.allFinite() && s.velocity.allFinite() && s.acceleration.allFinite());
        EXPECT_LE(std::abs(s.position.x() - 2.0), 2e-13);
        EXPECT_LE(std::abs(s.acceleration.x()), 1e-11);
    }
    // Drift only: a wait whose actual start is 1e-12 m off the planned cell; theta is the drift's.
    // The paper's profile still ramps at a_max, for t_r ~ 1e-13 s.
    const SegmentReference drift(0.0, 2.0, {5.0 + 1e-12, 5.0 - 1e-12, 0.0}, {5.0, 5.0, 0.0}, params);
    EXPECT_EQ(drift.spatialProfile().profileCase(), ProfileCase::Feasible);
    EXPECT_NEAR(drift.direction(), 0.75 * M_PI, 1e-3);
    EXPECT_LE(drift.peakAcceleration(), params.aMax * (1.0 + 1e-9));
    EXPECT_LT(drift.peakSpeed(), 1e-12);
    EXPECT_GT(drift.spatialProfile().rampTime(), 0.0);
    EXPECT_EQ(drift.evaluate(2.0).position, Eigen::Vector3d(5.0, 5.0, 0.0));
    // A drift of 1e-300 m: no underflow to NaN.
    const SegmentReference tiny(0.0, 2.0, {1e-300, 0.0, 0.0}, {0.0, 0.0, 0.0}, params);
    EXPECT_TRUE(tiny.evaluate(1.0).position.allFinite());
    EXPECT_EQ(tiny.evaluate(2.0).position.x(), 0.0);
}

TEST(SegmentReference, YawIsTheCubicWithZeroEndRates)
{
    TrackerParams params;
    const SegmentReference r(2.0, 4.0, {0.0, 0.0, 1.0}, {0.0, 0.0, 2.5}, params);
    EXPECT_EQ(r.spatialProfile().profileCase(), ProfileCase::AtRest);
    EXPECT_EQ(r.breakpoints().count, 0u);
    EXPECT_DOUBLE_EQ(r.evaluate(3.0).position.z(), 1.75);
    // Peak rate 3/2 * turn / T at the middle.
    EXPECT_DOUBLE_EQ(r.evaluate(3.0).velocity.z(), 1.5 * 1.5 / 2.0);
    EXPECT_EQ(r.evaluate(2.0).velocity.z(), 0.0);
    EXPECT_EQ(r.evaluate(4.0).velocity.z(), 0.0);
    EXPECT_EQ(r.evaluate(4.0).position.z(), 2.5);
    // Acceleration 6 turn / T^2 at the start.
    EXPECT_DOUBLE_EQ(r.evaluate(2.0).acceleration.z(), 6.0 * 1.5 / 4.0);
}
