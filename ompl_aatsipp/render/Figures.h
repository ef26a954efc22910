#ifndef OMPL_AATSIPP_RENDER_FIGURES_H
#define OMPL_AATSIPP_RENDER_FIGURES_H

#include <optional>
#include <string>

#include "control/ExecutionReport.h"
#include "ompl_aatsipp/Scenario.h"

/**
 * @file
 * Static SVG figures of a plan and its execution.
 */
namespace ompl_aatsipp::render
{
    /** @brief How the path figure looks. */
    struct PathFigureOptions
    {
        std::string title;                  ///< caption above the map; empty = the scenario's name
        bool obstacleTrajectories = true;   ///< draw every dynamic obstacle's path (dashed) and its start disk, as the paper's Fig. 1
        double pixelsPerMetre = 12.0;       ///< drawing scale; > 0
    };

    /**
     * @brief The map with the blocked cells, the dynamic obstacles, the planned path (waypoints
     * marked), the executed path and the collisions of the execution, start and goal. `plan` and
     * `execution` may be null. Throws std::invalid_argument for an option out of range.
     */
    std::string pathFigureSvg(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const PathFigureOptions &options = {});

    /** @brief How the tracking figure looks. */
    struct TrackingFigureOptions
    {
        std::string title = "Executed x(t), reference x*(t) and planned x(t)";  ///< caption above the panels
        bool yaw = true;                  ///< a third panel for the heading
        std::optional<double> from;       ///< s, start of the time window; empty = the first sample
        std::optional<double> to;         ///< s, end of the time window; empty = the last sample
        double width = 900.0;             ///< px; > 0
        double panelHeight = 220.0;       ///< px per panel; > 0
        std::size_t maxPoints = 2500;     ///< samples per curve at most (thinned evenly); >= 2
    };

    /**
     * @brief One panel per axis (x, y and, if asked, yaw) with the executed motion x(t) (solid,
     * wide), the reference x*(t) of section 3.2 (dotted) and the planned motion (dashed), squares
     * at the segment boundaries: the paper's Fig. 2 for every axis. Throws std::invalid_argument
     * when the report has no samples, the window holds none, or an option is out of range.
     */
    std::string trackingFigureSvg(const control::ExecutionReport &execution, const TrackingFigureOptions &options = {});
}

#endif
