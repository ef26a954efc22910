#ifndef OMPL_AATSIPP_RENDER_ANIMATION_H
#define OMPL_AATSIPP_RENDER_ANIMATION_H

#include <cstddef>
#include <string>

#include "control/ExecutionReport.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/render/OnlineOverlay.h"

/**
 * @file
 * Pictures where people would rather look than read: a self-contained HTML page that plays a
 * scenario back over time. The page needs no network and no files besides itself.
 */
namespace ompl_aatsipp::render
{
    /** @brief How the animation page looks. */
    struct AnimationOptions
    {
        std::string title;                    ///< page title; empty = the scenario's name
        double timeStep = 0.02;               ///< s, resolution of the time slider; > 0
        double endMargin = 1.0;               ///< s shown after the robot's last motion; >= 0
        std::size_t maxExecutedSamples = 4000;  ///< the executed motion is thinned to at most this many samples; >= 2
        double pixelsPerMetre = 14.0;         ///< initial drawing scale of the map; > 0
    };

    /**
     * @brief An HTML page that animates the grid, the dynamic obstacles, the planned robot and
     * the executed robot over time, with a time slider, play/pause, a speed choice and the
     * collisions of the execution marked on the map, on the timeline and, while they last, on the
     * robot and the obstacle involved.
     *
     * `plan` and `execution` may be null (nothing of that kind is drawn). The SVG holds one
     * `<circle class="obstacle">` per dynamic obstacle (`id="obstacle-<index>"`, `data-id` = its
     * id) whose `cx`/`cy` the page's script sets to the obstacle's position at the slider's time,
     * in scene coordinates: metres, x to the right, y down from the map's top edge. The URL
     * fragment `#t=<seconds>` moves the slider to that time on load and `#play` starts playing
     * (what the browser test uses). Throws std::invalid_argument for an option out of range.
     */
    std::string animationHtml(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const AnimationOptions &options = {});

    /**
     * @brief The same page for a closed-loop run: the obstacle disks follow the obstacles' true
     * trajectories (`online.trueObstacles`), and each obstacle also gets a dashed
     * `<circle class="obstacle-predicted" id="predicted-<index>">` at the position the
     * prediction in force at the slider's time puts it (that of the last planner call at or
     * before it; the first call's before it). Every planner call is marked on the timeline
     * (`<rect class="replan" id="replan-tick-<k>">`) and on the map at the robot's position
     * (`<g class="replan" id="replan-<k>">`, with `transform="translate(x y)"`), both with
     * `data-time` (s), `data-reason` and `data-latency` (ms); the map mark of the call in force
     * has the class `current`. Throws std::invalid_argument for an option out of range or an
     * overlay that does not match the scenario (see OnlineOverlay).
     */
    std::string animationHtml(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const OnlineOverlay &online, const AnimationOptions &options = {});
}

#endif
