#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/base/ScopedState.h>

#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

namespace
{
    // An open 12x9 room with obstacles on random piecewise-linear paths between cell centres,
    // starting in distinct cells (so they never overlap at t = 0).
    Scenario room(std::mt19937 &rng)
    {
        Scenario s;
        s.grid = Grid(12, 9);
        s.robot.start = {0, 0};
        s.robot.goal = {11, 8};
        std::uniform_int_distribution<int> col(0, 11), row(0, 8);
        std::uniform_real_distribution<double> speed(0.3, 1.5);
        std::vector<Cell> starts;
        for (int i = 0; i < 5; ++i)
        {
            Cell c{col(rng), row(rng)};
            while (std::find(starts.begin(), starts.end(), c) != starts.end() || c == s.robot.start)
                c = {col(rng), row(rng)};
            starts.push_back(c);
            DynamicObstacle o;
            o.id = std::to_string(i);
            o.radius = 0.5;
            double t = 0.0;
            Point2 p = s.grid.center(c);
            o.waypoints.push_back({t, p.x, p.y, 0.0});
            for (int k = 0; k < 4; ++k)
            {
                const Point2 q = s.grid.center({col(rng), row(rng)});
                t += std::hypot(q.x - p.x, q.y - p.y) / speed(rng) + 0.01;
                o.waypoints.push_back({t, q.x, q.y, 0.0});
                p = q;
            }
            s.obstacles.push_back(o);
        }
        return s;
    }

    bool inside(const std::vector<Interval> &v, double t, double margin)
    {
        for (const Interval &i : v)
            if (t > i.begin + margin && t < i.end - margin)
                return true;
        return false;
    }

    bool nearBoundary(const std::vector<Interval> &v, double t, double margin)
    {
        for (const Interval &i : v)
            if (std::abs(t - i.begin) < margin || std::abs(t - i.end) < margin)
                return true;
        return false;
    }
}

// The three independent collision models agree: the planner's closed-form safe intervals, the
// FCL validity checker / exact motion validator, and the plan verifier.
TEST(Agreement, IntervalsCheckerAndVerifierAgreeOnRandomProbes)
{
    std::mt19937 rng(314);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int rest = 0, moves = 0, unsafeMoves = 0;
    for (int sc = 0; sc < 20; ++sc)
    {
        const Scenario s = room(rng);
        auto si = createSpaceInformation(std::make_shared<Scenario>(s));
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        ob::ScopedState<TimeAugmentedStateSpace> a(si), b(si);
        for (int k = 0; k < 200; ++k, ++rest)
        {
            const Cell c{static_cast<int>(unit(rng) * 12), static_cast<int>(unit(rng) * 9)};
            const double t = unit(rng) * 25.0;
            const Point2 p = s.grid.center(c);
            a->set(p.x, p.y, 0.0, t);
            const bool checker = si->isValid(a.get());
            bool safe = false;
            for (const Interval &i : table.cellIntervals(c))
                safe = safe || (t >= i.begin && t <= i.end);
            if (!nearBoundary(table.cellIntervals(c), t, 1e-6))
            {
                EXPECT_EQ(checker, safe) << "scenario " << sc << " cell " << c.col << "," << c.row << " t " << t;
            }
        }
        const auto mv = std::dynamic_pointer_cast<TimeAugmentedMotionValidator>(si->getMotionValidator());
        ASSERT_TRUE(mv);
        for (int k = 0; k < 100; ++k, ++moves)
        {
            const Cell c{static_cast<int>(unit(rng) * 12), static_cast<int>(unit(rng) * 9)};
            const Cell d{std::clamp(c.col + static_cast<int>(unit(rng) * 7) - 3, 0, 11),
                         std::clamp(c.row + static_cast<int>(unit(rng) * 7) - 3, 0, 8)};
            if (c == d)
                continue;
            const Point2 p = s.grid.center(c), q = s.grid.center(d);
            const double yaw = std::atan2(q.y - p.y, q.x - p.x), D = std::hypot(q.x - p.x, q.y - p.y);
            const double tau = unit(rng) * 20.0;
            const auto &unsafe = table.edgeUnsafeDepartures(c, d);
            if (nearBoundary(unsafe, tau, 1e-6))
                continue;
            const bool intervalsSafe = !inside(unsafe, tau, 0.0);
            a->set(p.x, p.y, yaw, tau);
            b->set(q.x, q.y, yaw, tau + D);
            const bool validator = mv->checkMotion(a.get(), b.get());
            // The verifier on a one-move plan between the same cells.
            Scenario one = s;
            one.robot.start = c;
            one.robot.goal = d;
            one.robot.startHeading = yaw;
            Plan plan;
            plan.waypoints = {{tau, p.x, p.y, yaw}, {tau + D, q.x, q.y, yaw}};
            VerificationReport v = verifyPlan(one, plan);
            bool verifierMoveSafe = true;
            for (const std::string &msg : v.violations)
                verifierMoveSafe = verifierMoveSafe && msg.rfind("segment 0", 0) != 0;
            EXPECT_EQ(validator, intervalsSafe) << "scenario " << sc << " move " << k << " tau " << tau;
            EXPECT_EQ(verifierMoveSafe, intervalsSafe) << "scenario " << sc << " move " << k << " tau " << tau;
            unsafeMoves += !intervalsSafe;
        }
    }
    EXPECT_EQ(rest, 20 * 200);
    EXPECT_GT(unsafeMoves, 200);
    EXPECT_GT(moves - unsafeMoves, 200);
}
