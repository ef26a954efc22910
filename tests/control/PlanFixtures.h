#ifndef OMPL_AATSIPP_TESTS_CONTROL_PLANFIXTURES_H
#define OMPL_AATSIPP_TESTS_CONTROL_PLANFIXTURES_H

#include <cmath>
#include <random>

#include "control/Waypoint.h"

namespace ompl_aatsipp::control::test
{
    /**
     * @brief A plan shaped like AAt-SIPP's: waits, turns in place at `turnRate` and any-angle
     * translations between cell centres at `speed`, each ending at rest; seeded, at least
     * `duration` seconds long.
     */
    inline PlannedPath gridPlan(unsigned seed, double duration, double speed = 1.0, double turnRate = M_PI)
    {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> action(0, 3);
        std::uniform_int_distribution<int> cells(-3, 3);
        std::uniform_real_distribution<double> wait(0.2, 2.0);
        PlannedPath plan{{0.0, 10.5, 10.5, 0.0}};
        while (plan.back().t < duration)
        {
            Waypoint w = plan.back();
            if (action(rng) == 0)
            {
                w.t += wait(rng);
                plan.push_back(w);
                continue;
            }
            int dx = 0;
            int dy = 0;
            while (dx == 0 && dy == 0)
            {
                dx = cells(rng);
                dy = cells(rng);
            }
            const double heading = std::atan2(dy, dx);
            const double turn = std::remainder(heading - w.yaw, 2.0 * M_PI);
            if (std::abs(turn) > 1e-12)
            {
                w.t += std::abs(turn) / turnRate;
                w.yaw = heading;
                plan.push_back(w);
            }
            w.t += std::hypot(dx, dy) / speed;
            w.x += dx;
            w.y += dy;
            plan.push_back(w);
        }
        return plan;
    }
}

#endif
