#ifndef OMPL_AATSIPP_RENDER_ONLINEOVERLAY_H
#define OMPL_AATSIPP_RENDER_ONLINEOVERLAY_H

#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::render
{
    /** @brief One planner call of a closed-loop run, as the animation page marks it. */
    struct ReplanMark
    {
        double time = 0.0;     ///< s, when the call was made; its prediction is in force from then until the next call's time
        Point2 robot;          ///< the robot's true centre at `time`, m (workspace coordinates)
        std::string reason;    ///< why the call was made (e.g. initial, conflict_ahead, braking_stop)
        double latency = 0.0;  ///< s of wall time the call took
        bool solved = false;   ///< the call found a plan
        /// the obstacles' predicted trajectories the planner was given, in the scenario's order (one
        /// per scenario obstacle, or none: no predicted disks while this call's prediction is in force)
        std::vector<DynamicObstacle> predicted;
    };

    /**
     * @brief What a closed-loop run adds to the animation page: where the obstacles really were,
     * where the planner was told they would be, and when and why it was called.
     *
     * Plain data, filled by whoever ran the loop (the online library's user, `aatsipp run
     * --online`); the render module knows nothing of the loop itself.
     */
    struct OnlineOverlay
    {
        /// the obstacles' true trajectories, in the scenario's order (one per scenario obstacle);
        /// the page's obstacle disks follow them instead of the scenario's known trajectories
        std::vector<DynamicObstacle> trueObstacles;
        std::vector<ReplanMark> replans;  ///< every planner call, in time order (the initial plan first)
    };
}

#endif
