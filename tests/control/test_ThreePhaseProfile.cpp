#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "control/ThreePhaseProfile.h"

using ompl_aatsipp::control::InfeasibleSegmentPolicy;
using ompl_aatsipp::control::ProfileCase;
using ompl_aatsipp::control::ProfilePoint;
using ompl_aatsipp::control::ThreePhaseProfile;

namespace
{
    // Left and right limits at a phase change must agree: position to rounding, velocity too
    // (the acceleration may jump).
    void expectContinuousAt(const ThreePhaseProfile &p, double t)
    {
        const double scale = std::abs(p.startPosition()) + std::abs(p.endPosition() - p.startPosition()) + 1.0;
        const double delta = 1e-9 * (p.endTime() - p.startTime());
        const double lo = t - delta;
        const double hi = t + delta;
        const ProfilePoint before = p.evaluate(lo);
        const ProfilePoint after = p.evaluate(hi);
        EXPECT_NEAR(before.position, after.position, (hi - lo) * (p.peakSpeed() + 1.0) + 1e-13 * scale) << "t = " << t;
        EXPECT_NEAR(before.velocity, after.velocity,
                    (hi - lo) * (p.peakAcceleration() + 1.0) + 1e-9 * (p.peakSpeed() + 1.0))
            << "t = " << t;
    }
}

TEST(ThreePhaseProfile, PaperCruiseSpeedMatchesHandComputedValues)
{
    // T = 2, dx = 1, a = 2: D = 4 * 4 - 4 * 1 * 2 = 8, v = (4 - sqrt(8)) / 2 = 2 - sqrt(2).
    EXPECT_DOUBLE_EQ(ThreePhaseProfile::discriminant(2.0, 1.0, 2.0), 8.0);
    EXPECT_NEAR(ThreePhaseProfile::paperCruiseSpeed(2.0, 1.0, 2.0), 0.58578643762690485, 1e-15);
    // Towards a smaller x_f the speed is the same, negative.
    EXPECT_NEAR(ThreePhaseProfile::paperCruiseSpeed(2.0, -1.0, 2.0), -0.58578643762690485, 1e-15);
    // T = 10, dx = 3, a = 1: D = 100 - 12 = 88, v = (10 - 9.3808315196468591) / 2.
    EXPECT_DOUBLE_EQ(ThreePhaseProfile::discriminant(10.0, 3.0, 1.0), 88.0);
    EXPECT_NEAR(ThreePhaseProfile::paperCruiseSpeed(10.0, 3.0, 1.0), 0.30958424017657045, 1e-15);
    // The paper's experiment: a 1 m cell at 1 m/s (T = 1) with a_max = 5: D = 5, v = (5 - sqrt 5) / 2 > v_max = 1.
    EXPECT_NEAR(ThreePhaseProfile::paperCruiseSpeed(1.0, 1.0, 5.0), 1.3819660112501051, 1e-15);
    // D = 0: T = 2, dx = 2, a = 2 gives v = T a / 2 = 2 (triangular).
    EXPECT_DOUBLE_EQ(ThreePhaseProfile::discriminant(2.0, 2.0, 2.0), 0.0);
    EXPECT_DOUBLE_EQ(ThreePhaseProfile::paperCruiseSpeed(2.0, 2.0, 2.0), 2.0);
    // D < 0: T = 1, dx = 1, a = 2: D = 4 - 8 = -4.
    EXPECT_DOUBLE_EQ(ThreePhaseProfile::discriminant(1.0, 1.0, 2.0), -4.0);
    EXPECT_TRUE(std::isnan(ThreePhaseProfile::paperCruiseSpeed(1.0, 1.0, 2.0)));
    EXPECT_EQ(ThreePhaseProfile::paperCruiseSpeed(1.0, 0.0, 2.0), 0.0);

    // The profile uses the same speed (computed without cancellation) and t_r = v / a.
    const ThreePhaseProfile p(3.0, 5.0, 4.0, 5.0, 2.0, 10.0);
    EXPECT_EQ(p.profileCase(), ProfileCase::Feasible);
    EXPECT_NEAR(p.cruiseVelocity(), 0.58578643762690485, 1e-15);
    EXPECT_NEAR(p.rampTime(), 0.58578643762690485 / 2.0, 1e-15);
    EXPECT_DOUBLE_EQ(p.discriminant(), 8.0);
    const ThreePhaseProfile back(3.0, 5.0, 5.0, 4.0, 2.0, 10.0);
    EXPECT_NEAR(back.cruiseVelocity(), -0.58578643762690485, 1e-15);
    // Mid-cruise the position is x0 + a t_r^2 / 2 + v (t - t0 - t_r); at the mid-time it is halfway (symmetry).
    EXPECT_NEAR(p.evaluate(4.0).position, 4.5, 1e-15);
    EXPECT_NEAR(back.evaluate(4.0).position, 4.5, 1e-15);
}

TEST(ThreePhaseProfile, BoundaryConditionsHoldExactlyOverSeededSweep)
{
    std::mt19937 rng(20190415);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int cases[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4000; ++i)
    {
        const double t0 = 100.0 * unit(rng) - 50.0;
        const double duration = std::pow(10.0, 4.0 * unit(rng) - 2.5);  // 3 ms .. 30 s
        const double q0 = 200.0 * unit(rng) - 100.0;
        const double displacement = (unit(rng) < 0.1 ? 1e-9 : 1.0) * (20.0 * unit(rng) - 10.0);
        const double aMax = std::pow(10.0, 3.0 * unit(rng) - 1.0);
        const double vMax = std::pow(10.0, 2.0 * unit(rng) - 1.0);
        const auto policy = unit(rng) < 0.5 ? InfeasibleSegmentPolicy::MinimumPeakAcceleration
                                            : InfeasibleSegmentPolicy::PaperMaxVelocity;
        const double tf = t0 + duration;
        const double qf = q0 + displacement;
        const ThreePhaseProfile p(t0, tf, q0, qf, aMax, vMax, policy);
        ++cases[static_cast<int>(p.profileCase())];
        SCOPED_TRACE(testing::Message() << "case " << i << " T=" << duration << " dq=" << displacement << " a=" << aMax);

        const ProfilePoint start = p.evaluate(t0);
        const ProfilePoint end = p.evaluate(tf);
        EXPECT_EQ(start.position, q0);
        EXPECT_EQ(start.velocity, 0.0);
        EXPECT_EQ(end.position, qf);
        EXPECT_EQ(end.velocity, 0.0);
        EXPECT_LE(2.0 * p.rampTime(), p.endTime() - p.startTime());
        expectContinuousAt(p, p.accelerationEnd());
        expectContinuousAt(p, p.decelerationStart());

        if (p.profileCase() == ProfileCase::Feasible)
        {
            // Within the acceleration limit, cruise speed from the paper's formula, no overshoot.
            EXPECT_LE(p.peakAcceleration(), aMax * (1.0 + 1e-9));
            // As written, (T a - sqrt(D)) / 2 cancels to an absolute error of a few eps T a; the
            // profile's form does not.
            const double realized = p.endTime() - p.startTime();
            EXPECT_NEAR(p.cruiseVelocity(), ThreePhaseProfile::paperCruiseSpeed(realized, qf - q0, aMax),
                        1e-12 * std::abs(p.cruiseVelocity()) + 1e-15 * realized * aMax);
        }
        if (p.profileCase() == ProfileCase::InfeasibleMinimumAcceleration)
        {
            EXPECT_NEAR(p.peakAcceleration(), 4.0 * std::abs(displacement) / (duration * duration),
                        1e-9 * p.peakAcceleration());
        }
        for (int k = 1; k < 20; ++k)
        {
            const double t = t0 + duration * k / 20.0;
            const ProfilePoint q = p.evaluate(t);
            if (p.profileCase() != ProfileCase::InfeasiblePaperVelocity)
            {
                // Monotone towards q_f.
                EXPECT_GE(q.velocity * displacement, 0.0);
                EXPECT_LE(std::abs(q.position - q0), std::abs(displacement) * (1.0 + 1e-12) + 1e-12 * std::abs(q0));
            }
            EXPECT_LE(std::abs(q.velocity), p.peakSpeed() * (1.0 + 1e-9) + 1e-300);
            EXPECT_LE(std::abs(q.acceleration), p.peakAcceleration() * (1.0 + 1e-9) + 1e-300);
            // Velocity is the derivative of position.
            const double h = 1e-6 * duration;
            const double slope = (p.evaluate(t + h).position - p.evaluate(t - h).position) / (2.0 * h);
            const double rounding = 1e-15 * (std::abs(q0) + std::abs(displacement)) / h;
            EXPECT_NEAR(slope, q.velocity, p.peakAcceleration() * h + rounding + 1e-9 * p.peakSpeed());
        }
    }
    // The sweep covers feasible and infeasible segments under both policies.
    EXPECT_GT(cases[static_cast<int>(ProfileCase::Feasible)], 100);
    EXPECT_GT(cases[static_cast<int>(ProfileCase::InfeasibleMinimumAcceleration)], 100);
    EXPECT_GT(cases[static_cast<int>(ProfileCase::InfeasiblePaperVelocity)], 100);
}

TEST(ThreePhaseProfile, InfeasibleSegmentFollowsThePolicy)
{
    // T = 1, dx = 1, a = 2: D = -4, no motion within 2 m/s^2 reaches x_f at rest in 1 s.
    const ThreePhaseProfile least(0.0, 1.0, 0.0, 1.0, 2.0, 0.3);
    EXPECT_EQ(least.profileCase(), ProfileCase::InfeasibleMinimumAcceleration);
    EXPECT_DOUBLE_EQ(least.rampTime(), 0.5);
    EXPECT_DOUBLE_EQ(least.peakAcceleration(), 4.0);  // 4 |dx| / T^2, the least possible
    EXPECT_DOUBLE_EQ(least.peakSpeed(), 2.0);
    EXPECT_DOUBLE_EQ(least.evaluate(0.5).position, 0.5);

    // The paper: v = v_max = 0.3, t_r = 0.15; the cubic must cover what is left and overshoots both limits.
    const ThreePhaseProfile paper(0.0, 1.0, 0.0, 1.0, 2.0, 0.3, InfeasibleSegmentPolicy::PaperMaxVelocity);
    EXPECT_EQ(paper.profileCase(), ProfileCase::InfeasiblePaperVelocity);
    EXPECT_DOUBLE_EQ(paper.rampTime(), 0.15);
    EXPECT_DOUBLE_EQ(paper.cruiseVelocity(), 0.3);
    EXPECT_GT(paper.peakSpeed(), 0.3);
    EXPECT_GT(paper.peakAcceleration(), 2.0);
    EXPECT_EQ(paper.evaluate(1.0).position, 1.0);
    EXPECT_EQ(paper.evaluate(1.0).velocity, 0.0);

    // With v_max / a_max > T / 2 the paper's ramps overlap: the least-acceleration profile is used.
    const ThreePhaseProfile overlap(0.0, 1.0, 0.0, 1.0, 2.0, 5.0, InfeasibleSegmentPolicy::PaperMaxVelocity);
    EXPECT_EQ(overlap.profileCase(), ProfileCase::InfeasibleMinimumAcceleration);

    // a_max,x = 0 with dx != 0 (a move along y that drifted in x) is infeasible, and tiny.
    const ThreePhaseProfile drift(0.0, 2.0, 0.0, 1e-12, 0.0, 1.0);
    EXPECT_EQ(drift.profileCase(), ProfileCase::InfeasibleMinimumAcceleration);
    EXPECT_DOUBLE_EQ(drift.peakAcceleration(), 1e-12);
    EXPECT_EQ(drift.evaluate(2.0).position, 1e-12);
}

TEST(ThreePhaseProfile, NoDisplacementRestsAtTheStart)
{
    const ThreePhaseProfile p(1.0, 2.0, 3.0, 3.0, 5.0, 1.0);
    EXPECT_EQ(p.profileCase(), ProfileCase::AtRest);
    for (double t : {0.0, 1.0, 1.3, 2.0, 7.0})
    {
        EXPECT_EQ(p.evaluate(t).position, 3.0);
        EXPECT_EQ(p.evaluate(t).velocity, 0.0);
        EXPECT_EQ(p.evaluate(t).acceleration, 0.0);
    }
    EXPECT_EQ(p.peakSpeed(), 0.0);
}

TEST(ThreePhaseProfile, RejectsBadArgumentsByMessage)
{
    try
    {
        ThreePhaseProfile(1.0, 1.0, 0.0, 1.0, 1.0, 1.0);
        FAIL() << "zero duration accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "ThreePhaseProfile tf must be > 1, got 1");
    }
    EXPECT_THROW(ThreePhaseProfile(0.0, 1.0, NAN, 1.0, 1.0, 1.0), std::invalid_argument);
    EXPECT_THROW(ThreePhaseProfile(0.0, 1.0, 0.0, 1.0, -1.0, 1.0), std::invalid_argument);
}
