#ifndef OMPL_AATSIPP_IO_AASIPPM_H
#define OMPL_AATSIPP_IO_AASIPPM_H

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

/**
 * @file
 * Reading the XML files of AA-SIPP-m, the authors' multi-agent planner (Yakovlev, Andreychuk,
 * "Any-Angle Pathfinding for Multiple Agents Based on SIPP Algorithm", ICAPS 2017), so that
 * its instances and logged solutions can be planned and compared here. Conventions and
 * defaults are listed in docs/file-formats.md.
 */
namespace ompl_aatsipp::io
{
    /**
     * @brief One agent of an AA-SIPP-m task, converted to SI units.
     *
     * Missing attributes come from <defaultparameters>, then from AA-SIPP-m's defaults:
     * size 0.5 cells, movespeed 1 cell per time unit, rotationspeed 1 (180 degrees per time unit),
     * start.heading 0, goal.heading -1 (any heading).
     */
    struct AASippMAgent
    {
        std::string id;
        Cell start;
        Cell goal;
        double startHeading = 0.0;           ///< rad, counter-clockwise from +x in the y-up frame
        std::optional<double> goalHeading;   ///< rad; empty = any heading (goal.heading = -1)
        double radius = 0.5;                 ///< m: size * cell size
        double moveSpeed = 1.0;              ///< m/s: movespeed * cell size
        double rotationSpeed = 3.14159265358979323846;  ///< rad/s: rotationspeed * pi
    };

    /** @brief The robot an agent describes. */
    RobotSpec toRobotSpec(const AASippMAgent &agent);
    /** @brief The agent a robot describes, for writing it to AA-SIPP-m files. */
    AASippMAgent toAASippMAgent(const RobotSpec &robot, std::string id);

    /** @brief The <algorithm> tags that PlannerSettings has no field for, kept so an instance can be rewritten or compared. */
    struct AASippMSearchOptions
    {
        std::string rescheduling = "no";     ///< no, rules or random
        std::string prioritization = "fifo"; ///< fifo, shortest_first, longest_first or random
        double startSafeInterval = 0.0;      ///< time units
        double timeLimit = -1.0;             ///< s; negative = none
        double waitBeforeMove = 0.0;         ///< time units
    };

    /** @brief One agent's entry in an AA-SIPP-m <log>. */
    struct LoggedPath
    {
        AASippMAgent agent;                  ///< the agent as the log restates it
        bool pathFound = false;              ///< <path pathfound=...>
        double duration = 0.0;               ///< s: AA-SIPP-m's cost, the arrival time at the goal
        std::optional<double> runtime;       ///< s of planning time as logged
        /**
         * @brief The logged sections as a trajectory: id "agent <id>", radius of the agent,
         * a waypoint at t = 0 and at the end of every section. Empty when no path was found.
         */
        DynamicObstacle trajectory;
    };

    /** @brief A whole AA-SIPP-m instance: map, task, configuration, obstacles and, when present, a log. */
    struct AASippMInstance
    {
        std::string name;                    ///< stem of the all-in-one or task file
        Grid grid;
        std::vector<AASippMAgent> agents;
        PlannerSettings settings;            ///< from <algorithm>; see readAASippM() for the mapping
        AASippMSearchOptions searchOptions;
        std::vector<DynamicObstacle> obstacles;  ///< ids are the <obstacle> ids
        std::vector<LoggedPath> log;         ///< in file order; empty without a <log>
    };

    /** @brief The files of a split instance; empty paths are absent files (map and task are required). */
    struct AASippMFiles
    {
        std::string map;        ///< holds <map>, or is a ROS map_server .yaml/.yml (readRosMap(), 1 m cells)
        std::string task;       ///< holds <agents>
        std::string config;     ///< holds <algorithm> (and <options>, ignored)
        std::string obstacles;  ///< holds <dynamicobstacles>
        std::string log;        ///< holds <log>
    };

    /**
     * @brief Reads a file holding <agents>, <map> and optionally <algorithm>, <options>,
     * <dynamicobstacles> and <log> under <root>.
     *
     * Positions are cells (x = column, y = row from the top), mapped to the cell centre in
     * metres; headings are degrees in the y-up frame; speeds and sizes are scaled by the cell
     * size (<grid cellsize="...">, default 1). <algorithm> maps to PlannerSettings as
     * allowanyangle -> anyAngle, connectedness -> connectedness, planforturns -> planForTurns,
     * inflatecollisionintervals (cells) -> inflate (m, the clearance delta of the AAt-SIPP paper).
     * Unknown tags are ignored; the known ones must parse. Throws FormatError naming file, line,
     * field and value.
     */
    AASippMInstance readAASippM(const std::string &allInOnePath);
    /** @brief Reads a split instance; see readAASippM(const std::string &). */
    AASippMInstance readAASippM(const AASippMFiles &files);

    /** @brief The <map> of an AA-SIPP-m file (a map file or an all-in-one file). */
    Grid readAASippMMap(const std::string &path);
    /** @brief The <log> of a file, with positions taken in the given grid's cells. */
    std::vector<LoggedPath> readAASippMLog(const std::string &path, const Grid &grid);
    /**
     * @brief The split files a log names in <taskfilename>, <mapfilename>, <configfilename> and
     * <obstaclesfilename> (relative to the log), with the log itself as AASippMFiles::log.
     */
    AASippMFiles filesNamedByLog(const std::string &logPath);

    /**
     * @brief The query of one agent: the instance's grid, settings and obstacles, that agent as
     * the robot and, if replayEarlierLoggedAgents, the logged trajectories of agents
     * 0..agentIndex-1 (matched by id, those without a found path skipped) as further obstacles.
     *
     * This is AA-SIPP-m's prioritised planning in file order ("fifo" with one try), so the
     * agent's cost can be compared with its logged duration. Throws ScenarioError when the index
     * is out of range or an earlier agent has no log entry. The result is not validated.
     */
    Scenario scenarioForAgent(const AASippMInstance &instance, std::size_t agentIndex,
                              bool replayEarlierLoggedAgents = false);
}

#endif
