#ifndef OMPL_AATSIPP_BENCHMARKS_SCALE_SYNTHETIC_SCENARIO_H
#define OMPL_AATSIPP_BENCHMARKS_SCALE_SYNTHETIC_SCENARIO_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

// Large scenarios built directly, without the prioritized planner that would take minutes to
// make 2,000 collision-free obstacles: used by the scale study, the termination benchmark and
// tests/ompl_aatsipp/test_Termination.cpp, so all three measure the same instances.
namespace ompl_aatsipp::scale
{
    struct SyntheticOptions
    {
        int width = 1024;
        int height = 1024;
        double blockedFraction = 0.1;    ///< each cell blocked with this probability
        std::size_t numObstacles = 2000;
        int waypoints = 8;               ///< per obstacle, the first included
        int hop = 16;                    ///< cells: each leg ends at most this far from where it starts, per axis
        double radius = 0.4;             ///< m, robot and obstacles (1 m cells)
        double obstacleSpeed = 1.0;      ///< m/s
        std::uint32_t seed = 1;
    };

    /**
     * A random grid, the robot going from the bottom-left to the top-right corner, and obstacles on
     * random piecewise-linear trajectories between free cell centres: distinct free start cells
     * (so no two overlap at t = 0), legs at constant speed, a pause at some waypoints, never
     * stopping on the robot's start or goal. Later legs may cross walls, which the planner allows.
     * Deterministic for a seed (std::mt19937 and libstdc++'s distributions).
     */
    inline Scenario syntheticScenario(const SyntheticOptions &o)
    {
        std::mt19937 rng(o.seed);
        Scenario s;
        s.name = "synthetic " + std::to_string(o.width) + "x" + std::to_string(o.height) + ", " +
                 std::to_string(o.numObstacles) + " obstacles, seed " + std::to_string(o.seed);
        s.grid = Grid(o.width, o.height, 1.0);
        s.robot.radius = o.radius;
        s.robot.start = {0, o.height - 1};
        s.robot.goal = {o.width - 1, 0};
        std::bernoulli_distribution blocked(o.blockedFraction);
        for (int r = 0; r < o.height; ++r)
            for (int c = 0; c < o.width; ++c)
                s.grid.setBlocked({c, r}, blocked(rng));
        s.grid.setBlocked(s.robot.start, false);
        s.grid.setBlocked(s.robot.goal, false);

        std::vector<std::uint8_t> taken(s.grid.numCells(), 0);
        taken[s.grid.index(s.robot.start)] = taken[s.grid.index(s.robot.goal)] = 1;
        std::uniform_int_distribution<int> col(0, o.width - 1), row(0, o.height - 1), step(-o.hop, o.hop);
        std::uniform_real_distribution<double> pause(0.0, 2.0);
        std::bernoulli_distribution pauses(0.3);
        const auto freeCell = [&](Cell c) { return s.grid.contains(c) && !s.grid.isBlocked(c); };
        for (std::size_t i = 0; i < o.numObstacles; ++i)
        {
            Cell at;
            for (std::size_t tries = 0;; ++tries)
            {
                at = {col(rng), row(rng)};
                if (freeCell(at) && !taken[s.grid.index(at)])
                    break;
                if (tries > 100 * s.grid.numCells())
                    throw ScenarioError("syntheticScenario: no free cell left for obstacle " + std::to_string(i));
            }
            taken[s.grid.index(at)] = 1;
            DynamicObstacle ob;
            ob.id = "s" + std::to_string(i);
            ob.radius = o.radius;
            double t = 0.0;
            Point2 p = s.grid.center(at);
            ob.waypoints.push_back({t, p.x, p.y, 0.0});
            for (int k = 1; k < o.waypoints; ++k)
            {
                Cell next = at;
                for (int tries = 0; tries < 64; ++tries)
                {
                    const Cell c{std::clamp(at.col + step(rng), 0, o.width - 1), std::clamp(at.row + step(rng), 0, o.height - 1)};
                    if (freeCell(c) && c != s.robot.start && c != s.robot.goal)
                    {
                        next = c;
                        break;
                    }
                }
                const Point2 q = s.grid.center(next);
                const double yaw = std::atan2(q.y - p.y, q.x - p.x);
                t += std::hypot(q.x - p.x, q.y - p.y) / o.obstacleSpeed;
                ob.waypoints.push_back({t, q.x, q.y, yaw});
                if (pauses(rng))
                {
                    t += pause(rng);
                    ob.waypoints.push_back({t, q.x, q.y, yaw});
                }
                at = next;
                p = q;
            }
            s.obstacles.push_back(std::move(ob));
        }
        return s;
    }
}

#endif
