#ifndef OMPL_AATSIPP_TESTS_SCENARIO_FIXTURES_H
#define OMPL_AATSIPP_TESTS_SCENARIO_FIXTURES_H

#include <memory>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/detail/Geometry.h"

// Tiny scenarios built in code, shared by the tests of the OMPL layer.
namespace ompl_aatsipp::test
{
    constexpr double kPi = 3.14159265358979323846;

    /** An all-free grid with a robot of the given radius starting bottom-left, goal bottom-right. */
    inline Scenario openRoom(int width, int height, double radius = 0.4, double cellSize = 1.0)
    {
        Scenario s;
        s.name = "open room";
        s.grid = Grid(width, height, cellSize);
        s.robot.radius = radius;
        s.robot.moveSpeed = 1.0;
        s.robot.rotationSpeed = kPi / 2.0;
        s.robot.start = {0, height - 1};
        s.robot.goal = {width - 1, height - 1};
        return s;
    }

    /** The same waypoints: time, position and heading of each equal. */
    inline bool sameWaypoints(const std::vector<TimedPose> &a, const std::vector<TimedPose> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t w = 0; w < a.size(); ++w)
            if (a[w].t != b[w].t || a[w].x != b[w].x || a[w].y != b[w].y || a[w].yaw != b[w].yaw)
                return false;
        return true;
    }

    inline DynamicObstacle obstacle(std::string id, double radius, std::vector<TimedPose> waypoints)
    {
        DynamicObstacle o;
        o.id = std::move(id);
        o.radius = radius;
        o.waypoints = std::move(waypoints);
        return o;
    }

    /**
     * A random grid (about a quarter blocked, start and goal kept free) with a few obstacles on
     * random piecewise-linear trajectories that start free of walls. Deterministic for a seed.
     */
    inline Scenario randomScenario(std::mt19937 &rng, int width, int height, double cellSize, double radius,
                                   int numObstacles)
    {
        Scenario s = openRoom(width, height, radius, cellSize);
        std::bernoulli_distribution blocked(0.25);
        for (int row = 0; row < height; ++row)
            for (int col = 0; col < width; ++col)
                if (Cell{col, row} != s.robot.start && Cell{col, row} != s.robot.goal && blocked(rng))
                    s.grid.setBlocked({col, row}, true);
        std::uniform_real_distribution<double> ux(0.0, width * cellSize), uy(0.0, height * cellSize);
        std::uniform_real_distribution<double> dt(0.3, 3.0), ur(0.15, 0.5);
        for (int k = 0; k < numObstacles; ++k)
        {
            DynamicObstacle o;
            o.id = "o" + std::to_string(k);
            o.radius = ur(rng);
            double t = 0.0;
            for (int w = 0; w < 6; ++w)
            {
                Point2 p{ux(rng), uy(rng)};
                // Only the first waypoint must be free of walls and of the other obstacles
                // (Scenario::validate refuses overlaps at t = 0); later ones may pass through them.
                const auto overlapsOthers = [&](Point2 q) {
                    for (const DynamicObstacle &other : s.obstacles)
                        if (std::hypot(other.waypoints.front().x - q.x, other.waypoints.front().y - q.y) < other.radius + o.radius)
                            return true;
                    return false;
                };
                while (w == 0 && (detail::sweptDiskHitsBlocked(s.grid, p, p, o.radius) || overlapsOthers(p)))
                    p = {ux(rng), uy(rng)};
                o.waypoints.push_back({t, p.x, p.y, 0.0});
                t += dt(rng);
            }
            s.obstacles.push_back(o);
        }
        return s;
    }

    /** Runs f and expects it to throw E with a message containing every one of `parts`. */
    template <typename E, typename F>
    void expectThrowWith(F &&f, const std::vector<std::string> &parts)
    {
        try
        {
            f();
            ADD_FAILURE() << "expected an exception";
        }
        catch (const E &e)
        {
            const std::string what = e.what();
            for (const std::string &p : parts)
                EXPECT_NE(what.find(p), std::string::npos) << "message \"" << what << "\" lacks \"" << p << "\"";
        }
    }
}

#endif
