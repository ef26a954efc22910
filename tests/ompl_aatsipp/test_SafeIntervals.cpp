#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "ObstacleIndex.h"  // private to the library: ompl_aatsipp/src is on this test's include path
#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/SafeIntervals.h"

using namespace ompl_aatsipp;

namespace
{
    Scenario emptyScenario(int w, int h)
    {
        Scenario s;
        s.grid = Grid(w, h);
        s.robot.start = {0, 0};
        s.robot.goal = {w - 1, h - 1};
        return s;
    }

    DynamicObstacle mover(std::string id, double radius, std::vector<TimedPose> wps)
    {
        DynamicObstacle o;
        o.id = std::move(id);
        o.radius = radius;
        o.waypoints = std::move(wps);
        return o;
    }

    bool inside(const std::vector<Interval> &v, double t)
    {
        for (const Interval &i : v)
            if (t > i.begin && t < i.end)
                return true;
        return false;
    }

    // Minimum centre distance minus the collision distance over a translation departing at tau,
    // computed independently: split at the obstacle's waypoint times and minimise each linear piece.
    double exactGap(const Scenario &s, double robotRadius, double inflate, Point2 a, Point2 b, double speed, double tau)
    {
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        const double D = len / speed;
        const auto robot = [&](double t) {
            const double u = D > 0 ? std::clamp((t - tau) / D, 0.0, 1.0) : 0.0;
            return Point2{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
        };
        double best = 1e300;
        for (const auto &o : s.obstacles)
        {
            std::vector<double> cuts = {tau, tau + D};
            for (const auto &w : o.waypoints)
                if (w.t > tau && w.t < tau + D)
                    cuts.push_back(w.t);
            std::sort(cuts.begin(), cuts.end());
            for (std::size_t k = 0; k + 1 < cuts.size() || k == 0; ++k)
            {
                const double t0 = cuts[k], t1 = k + 1 < cuts.size() ? cuts[k + 1] : cuts[k];
                const TimedPose o0 = o.at(t0), o1 = o.at(t1);
                const Point2 r0 = robot(t0), r1 = robot(t1);
                const Point2 d0{o0.x - r0.x, o0.y - r0.y};
                const Point2 dd{(o1.x - r1.x) - d0.x, (o1.y - r1.y) - d0.y};
                const double q = dd.x * dd.x + dd.y * dd.y;
                const double u = q > 0 ? std::clamp(-(d0.x * dd.x + d0.y * dd.y) / q, 0.0, 1.0) : 0.0;
                best = std::min(best, std::hypot(d0.x + u * dd.x, d0.y + u * dd.y) - (robotRadius + o.radius + inflate));
                if (cuts.size() == 1)
                    break;
            }
        }
        return best;
    }
}

TEST(SafeIntervals, ObstaclePassingACellGivesTheHandComputedInterval)
{
    Scenario s = emptyScenario(10, 3);
    // Along the middle row (y = 1.5) from x = 0.5 to x = 9.5 at 1 m/s.
    s.obstacles.push_back(mover("0", 0.5, {{0.0, 0.5, 1.5, 0.0}, {9.0, 9.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const auto &iv = table.cellIntervals({5, 1});  // centre x = 5.5: contact while |x - 5.5| < 1, t in (4, 6)
    ASSERT_EQ(iv.size(), 2u);
    EXPECT_NEAR(iv[0].begin, 0.0, 1e-12);
    EXPECT_NEAR(iv[0].end, 4.0, 1e-9);
    EXPECT_NEAR(iv[1].begin, 6.0, 1e-9);
    EXPECT_TRUE(std::isinf(iv[1].end));
    // The row above is touched (distance exactly 1 = 2r) but never entered: always safe.
    const auto &above = table.cellIntervals({5, 0});
    ASSERT_EQ(above.size(), 1u);
    EXPECT_EQ(above[0].begin, 0.0);
}

TEST(SafeIntervals, InflateWidensTheUnsafeInterval)
{
    Scenario s = emptyScenario(10, 3);
    s.obstacles.push_back(mover("0", 0.5, {{0.0, 0.5, 1.5, 0.0}, {9.0, 9.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.2);
    const auto &iv = table.cellIntervals({5, 1});
    ASSERT_EQ(iv.size(), 2u);
    EXPECT_NEAR(iv[0].end, 3.8, 1e-9);
    EXPECT_NEAR(iv[1].begin, 6.2, 1e-9);
    // With inflate the neighbouring row is now too close: 1.0 < 1.2, unsafe while |x - 5.5| < sqrt(1.2^2 - 1).
    const auto &above = table.cellIntervals({5, 0});
    ASSERT_EQ(above.size(), 2u);
    EXPECT_NEAR(above[0].end, 5.0 - std::sqrt(1.44 - 1.0), 1e-9);
}

TEST(SafeIntervals, ObstacleParkedForeverLeavesOnlyAFiniteInterval)
{
    Scenario s = emptyScenario(10, 3);
    s.obstacles.push_back(mover("0", 0.5, {{0.0, 0.5, 1.5, 0.0}, {3.0, 3.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const auto &iv = table.cellIntervals({3, 1});  // obstacle arrives at t = 3, within 1 m from t = 2
    ASSERT_EQ(iv.size(), 1u);
    EXPECT_NEAR(iv[0].end, 2.0, 1e-9);
    EXPECT_TRUE(table.cellIntervals({0, 1}).back().end == std::numeric_limits<double>::infinity());
}

TEST(SafeIntervals, ObstacleTouchingAtTimeZeroLeavesTheInstantZero)
{
    Scenario s = emptyScenario(10, 3);
    // From x = 0.5 along the middle row at 1 m/s: it touches a robot at (1,1) at t = 0 and closes in.
    s.obstacles.push_back(mover("0", 0.5, {{0.0, 0.5, 1.5, 0.0}, {9.0, 9.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const auto &touched = table.cellIntervals({1, 1});
    ASSERT_EQ(touched.size(), 2u);
    EXPECT_EQ(touched[0].begin, 0.0);
    EXPECT_EQ(touched[0].end, 0.0);
    EXPECT_NEAR(touched[1].begin, 2.0, 1e-9);
    // The cell it starts on is overlapped at t = 0: no safe instant there.
    const auto &overlapped = table.cellIntervals({0, 1});
    ASSERT_FALSE(overlapped.empty());
    EXPECT_GT(overlapped[0].begin, 0.0);
    // With inflate the robot at (1,1) is within the margin at t = 0 already.
    SafeIntervalTable inflated(s, 0.5, 1.0, 0.2);
    EXPECT_GT(inflated.cellIntervals({1, 1})[0].begin, 0.0);
}

TEST(SafeIntervals, EarliestSafeDepartureSkipsUnsafeIntervals)
{
    const std::vector<Interval> unsafe = {{1.0, 2.0}, {3.0, 5.0}};
    EXPECT_EQ(SafeIntervalTable::earliestSafeDeparture(unsafe, 0.5, 10.0), 0.5);
    EXPECT_EQ(SafeIntervalTable::earliestSafeDeparture(unsafe, 1.5, 10.0), 2.0);
    EXPECT_EQ(SafeIntervalTable::earliestSafeDeparture(unsafe, 2.0, 10.0), 2.0);
    EXPECT_EQ(SafeIntervalTable::earliestSafeDeparture(unsafe, 3.5, 10.0), 5.0);
    EXPECT_TRUE(std::isinf(SafeIntervalTable::earliestSafeDeparture(unsafe, 3.5, 4.0)));
}

// Seeded sweep: the closed-form unsafe departure sets agree with dense sampling of the motion.
TEST(SafeIntervals, EdgeUnsafeDeparturesAgreeWithSampling)
{
    std::mt19937 rng(20190701);
    std::uniform_real_distribution<double> pos(0.5, 11.5), dur(0.5, 6.0), rad(0.2, 0.6), unit(0.0, 1.0);
    int checked = 0, unsafeSeen = 0;
    for (int sc = 0; sc < 60; ++sc)
    {
        Scenario s = emptyScenario(12, 12);
        const int nObs = 1 + static_cast<int>(unit(rng) * 3);
        for (int i = 0; i < nObs; ++i)
        {
            std::vector<TimedPose> wps;
            double t = 0.0;
            Point2 p{pos(rng), pos(rng)};
            wps.push_back({t, p.x, p.y, 0.0});
            for (int k = 0; k < 3; ++k)
            {
                t += dur(rng);
                if (unit(rng) < 0.3)  // a wait
                    wps.push_back({t, p.x, p.y, 0.0});
                else
                {
                    p = {pos(rng), pos(rng)};
                    wps.push_back({t, p.x, p.y, 0.0});
                }
            }
            s.obstacles.push_back(mover(std::to_string(i), rad(rng), wps));
        }
        const double speed = 0.5 + unit(rng) * 1.5, radius = rad(rng), inflate = unit(rng) < 0.5 ? 0.0 : 0.1;
        const detail::ObstacleIndex index(s, radius, MotionTiming{speed, 1.0, 0.0}, inflate);
        for (int e = 0; e < 10; ++e)
        {
            const Point2 a{std::floor(pos(rng)) + 0.5, std::floor(pos(rng)) + 0.5};
            const Point2 b{std::floor(pos(rng)) + 0.5, std::floor(pos(rng)) + 0.5};
            const auto unsafe = index.unsafeDepartures(a, b);
            for (int k = 0; k < 60; ++k)
            {
                const double tau = unit(rng) * 22.0;
                const double gap = exactGap(s, radius, inflate, a, b, speed, tau);
                if (gap < -1e-7)
                {
                    EXPECT_TRUE(inside(unsafe, tau)) << "scenario " << sc << " edge " << e << " tau " << tau;
                    ++unsafeSeen;
                }
                if (inside(unsafe, tau))
                {
                    EXPECT_LT(gap, 1e-7) << "scenario " << sc << " edge " << e << " tau " << tau;
                }
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, 60 * 10 * 60);
    EXPECT_GT(unsafeSeen, 200);
}

TEST(SafeIntervals, RestIntervalsAgreeWithSampling)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> pos(0.5, 9.5), unit(0.0, 1.0);
    Scenario s = emptyScenario(10, 10);
    for (int i = 0; i < 5; ++i)
        s.obstacles.push_back(mover(std::to_string(i), 0.4,
                                    {{0.0, pos(rng), pos(rng), 0.0}, {5.0, pos(rng), pos(rng), 0.0},
                                     {9.0, pos(rng), pos(rng), 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    for (int k = 0; k < 4000; ++k)
    {
        const Cell c{static_cast<int>(unit(rng) * 10), static_cast<int>(unit(rng) * 10)};
        const double t = unit(rng) * 12.0;
        const Point2 p = s.grid.center(c);
        double gap = 1e300;
        for (const auto &o : s.obstacles)
        {
            const TimedPose q = o.at(t);
            gap = std::min(gap, std::hypot(q.x - p.x, q.y - p.y) - 0.9);
        }
        bool safe = false;
        for (const Interval &i : table.cellIntervals(c))
            safe = safe || (t >= i.begin && t <= i.end);
        if (gap > 1e-9)
        {
            EXPECT_TRUE(safe) << "cell " << c.col << "," << c.row << " t " << t;
        }
        if (gap < -1e-9)
        {
            EXPECT_FALSE(safe) << "cell " << c.col << "," << c.row << " t " << t;
        }
    }
}

// Regression: the latest unsafe departure sits at a vertex of the (departure, elapsed) window
// where the obstacle arrives exactly touching the robot's start; a root at 1 + rounding error
// must still count. Found by the prioritized planner's pairwise verification.
TEST(SafeIntervals, UnsafeDepartureEndingAtAWindowVertex)
{
    Scenario s = emptyScenario(4, 8);
    const double T = std::sqrt(37.0);  // from (0.5, 6.5) to (1.5, 0.5) at 1 m/s
    s.obstacles.push_back(mover("0", 0.5, {{0.0, 0.5, 6.5, 0.0}, {T, 1.5, 0.5, 0.0}, {T + 5.0, 3.5, 0.5, 0.0}}));
    const detail::ObstacleIndex index(s, 0.5, MotionTiming{1.0, 1.0, 0.0}, 0.0);
    const auto unsafe = index.unsafeDepartures({0.5, 0.5}, {0.5, 1.5});
    ASSERT_FALSE(unsafe.empty());
    EXPECT_NEAR(unsafe.back().end, T, 1e-6);
    EXPECT_TRUE(inside(unsafe, T - 0.3));
    EXPECT_LT(exactGap(s, 0.5, 0.0, {0.5, 0.5}, {0.5, 1.5}, 1.0, T - 0.3), 0.0);
}

// Acceleration-aware edges: the trapezoidal motion is checked exactly on the cruise and
// conservatively on the ramps. Against a fine sampling of the true motion, no collision may be
// missed, and no departure may be refused unless the true clearance is below the ramp length.
TEST(SafeIntervals, TrapezoidalEdgesAreConservativeAndTight)
{
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> pos(0.5, 9.5), unit(0.0, 1.0);
    int refusedTight = 0, collisions = 0;
    for (int sc = 0; sc < 30; ++sc)
    {
        Scenario s = emptyScenario(10, 10);
        for (int i = 0; i < 3; ++i)
            s.obstacles.push_back(mover(std::to_string(i), 0.5,
                                        {{0.0, pos(rng), pos(rng), 0.0}, {4.0 + 4 * unit(rng), pos(rng), pos(rng), 0.0},
                                         {12.0, pos(rng), pos(rng), 0.0}}));
        const MotionTiming timing{1.0, M_PI, unit(rng) < 0.5 ? 5.0 : 15.0};
        const detail::ObstacleIndex index(s, 0.5, timing, 0.0);
        for (int e = 0; e < 8; ++e)
        {
            const Point2 a{std::floor(pos(rng)) + 0.5, std::floor(pos(rng)) + 0.5};
            const Point2 b{std::floor(pos(rng)) + 0.5, std::floor(pos(rng)) + 0.5};
            const double L = std::hypot(b.x - a.x, b.y - a.y);
            if (L == 0.0)
                continue;
            const double D = timing.moveDuration(L), ramp = timing.phases(L).rampDistance;
            const auto unsafe = index.unsafeDepartures(a, b);
            for (int k = 0; k < 40; ++k)
            {
                const double tau = unit(rng) * 16.0;
                double gap = 1e300;
                for (int n = 0; n <= 4000; ++n)
                {
                    const double t = D * n / 4000.0, d = timing.distanceAt(L, t) / L;
                    const Point2 r{a.x + d * (b.x - a.x), a.y + d * (b.y - a.y)};
                    for (const auto &o : s.obstacles)
                    {
                        const TimedPose q = o.at(tau + t);
                        gap = std::min(gap, std::hypot(q.x - r.x, q.y - r.y) - 1.0);
                    }
                }
                // Sampling error: relative speed <= 1 + ~3 m/s over D / 4000 s.
                const double slack = 4.0 * D / 4000.0;
                if (gap < -slack)
                {
                    ++collisions;
                    EXPECT_TRUE(inside(unsafe, tau)) << "missed: scenario " << sc << " edge " << e << " tau " << tau;
                }
                if (inside(unsafe, tau))
                {
                    EXPECT_LT(gap, ramp + slack) << "too loose: scenario " << sc << " edge " << e << " tau " << tau;
                    refusedTight += gap > 0.0;
                }
            }
        }
    }
    EXPECT_GT(collisions, 50);
    std::printf("departures refused although the true motion is clear (within the ramp bound): %d\n", refusedTight);
}
