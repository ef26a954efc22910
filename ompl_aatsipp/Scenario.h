#ifndef OMPL_AATSIPP_SCENARIO_H
#define OMPL_AATSIPP_SCENARIO_H

#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_aatsipp
{
    /** @brief Thrown when a scenario, plan or parameter is invalid; the message names the field and value. */
    class ScenarioError : public std::invalid_argument
    {
    public:
        using std::invalid_argument::invalid_argument;
    };

    /** @brief A grid cell: col counts from the left, row from the top (AA-SIPP-m's x and y). */
    struct Cell
    {
        int col = 0;
        int row = 0;
        bool operator==(const Cell &o) const { return col == o.col && row == o.row; }
        bool operator!=(const Cell &o) const { return !(*this == o); }
    };

    /** @brief A point in the workspace frame: metres, x to the right, y up, origin at the grid's lower-left corner. */
    struct Point2
    {
        double x = 0.0;
        double y = 0.0;
    };

    /** @brief A pose at a time: metres, radians (counter-clockwise from +x), seconds. */
    struct TimedPose
    {
        double t = 0.0;
        double x = 0.0;
        double y = 0.0;
        double yaw = 0.0;
    };

    /** @brief Occupancy grid of square cells; row 0 is the top row as in the map files. */
    class Grid
    {
    public:
        Grid() = default;
        /** @brief An all-free grid; throws ScenarioError on non-positive sizes. */
        Grid(int width, int height, double cellSize = 1.0);

        int width() const { return width_; }
        int height() const { return height_; }
        double cellSize() const { return cellSize_; }

        bool contains(Cell c) const { return c.col >= 0 && c.row >= 0 && c.col < width_ && c.row < height_; }
        /** @brief Cells outside the grid count as blocked. */
        bool isBlocked(Cell c) const { return !contains(c) || blocked_[index(c)] != 0; }
        void setBlocked(Cell c, bool blocked);
        std::size_t index(Cell c) const { return static_cast<std::size_t>(c.row) * width_ + c.col; }
        Cell cellOf(std::size_t index) const { return {static_cast<int>(index % width_), static_cast<int>(index / width_)}; }
        std::size_t numCells() const { return blocked_.size(); }
        std::size_t numBlocked() const;

        /** @brief Centre of a cell in the workspace frame (y up). */
        Point2 center(Cell c) const { return {(c.col + 0.5) * cellSize_, (height_ - c.row - 0.5) * cellSize_}; }
        /** @brief The cell containing a workspace point (points on a shared border go to the higher col / lower row). */
        Cell cellAt(Point2 p) const;
        /** @brief Cell whose centre is p within tol metres, if any. */
        std::optional<Cell> cellCenteredAt(Point2 p, double tol = 1e-6) const;

        /** @brief Lower-left corner of a cell in the workspace frame. */
        Point2 cellMin(Cell c) const { return {c.col * cellSize_, (height_ - c.row - 1) * cellSize_}; }

    private:
        int width_ = 0;
        int height_ = 0;
        double cellSize_ = 1.0;
        std::vector<std::uint8_t> blocked_;
    };

    /** @brief The planning robot: an open disk that waits, turns in place and translates. */
    struct RobotSpec
    {
        double radius = 0.5;                   ///< m
        double moveSpeed = 1.0;                ///< m/s, translation speed
        double rotationSpeed = 3.14159265358979323846;  ///< rad/s, turn-in-place speed
        Cell start;
        Cell goal;
        double startHeading = 0.0;             ///< rad
        std::optional<double> goalHeading;     ///< rad; empty = any heading at the goal
    };

    /**
     * @brief A dynamic obstacle: an open disk following a piecewise-linear trajectory.
     *
     * Waypoints start at t = 0, times never decrease, and the obstacle stays at the last waypoint
     * forever after. Between waypoints position and yaw are interpolated linearly.
     */
    struct DynamicObstacle
    {
        std::string id;
        double radius = 0.5;  ///< m
        std::vector<TimedPose> waypoints;

        /** @brief Pose at time t (clamped to the first/last waypoint). */
        TimedPose at(double t) const;
        /** @brief Time of the last waypoint, after which the obstacle rests. */
        double endTime() const { return waypoints.empty() ? 0.0 : waypoints.back().t; }
    };

    /** @brief Planner settings a scenario file may carry (AA-SIPP-m's `<algorithm>` block). */
    struct PlannerSettings
    {
        bool anyAngle = true;      ///< false = SIPP
        bool planForTurns = true;  ///< false = AA-SIPP (turns take no time)
        int connectedness = 2;     ///< 2^k neighbourhood as in AA-SIPP-m: 2 = 4 moves, 3 = 8, 4 = 16, 5 = 32
        double inflate = 0.0;      ///< m, extra clearance required from dynamic obstacles
    };

    /** @brief Settings that replace a scenario's (or an instance's) own for one query; an empty field keeps theirs. */
    struct PlannerSettingsOverrides
    {
        std::optional<bool> anyAngle;
        std::optional<bool> planForTurns;
        std::optional<int> connectedness;
        std::optional<double> inflate;  ///< m

        /** @brief `base` with every given field replaced. */
        PlannerSettings over(PlannerSettings base) const;
    };

    /** @brief Everything a query needs: grid, robot, dynamic obstacles and suggested planner settings. */
    struct Scenario
    {
        std::string name;
        Grid grid;
        RobotSpec robot;
        std::vector<DynamicObstacle> obstacles;
        PlannerSettings settings;

        /** @brief Workspace positions of the robot's start and goal cells. */
        Point2 startPoint() const { return grid.center(robot.start); }
        Point2 goalPoint() const { return grid.center(robot.goal); }

        /**
         * @brief Throws ScenarioError naming the first inconsistent field: sizes, speeds and radii
         * positive and finite, start/goal inside the grid and free, the robot fitting its cells,
         * obstacle trajectories starting at t = 0 with non-decreasing finite times, starting free of walls.
         */
        void validate() const;
    };

    /** @brief A planned trajectory: a waypoint at every wait/turn/translate boundary, ending at rest. */
    struct Plan
    {
        std::vector<TimedPose> waypoints;
        /** @brief Arrival time at the goal (time of the last waypoint). */
        double cost() const { return waypoints.empty() ? 0.0 : waypoints.back().t; }
        /** @brief Pose at time t, linear between waypoints and clamped to the first and last (as DynamicObstacle::at). */
        TimedPose at(double t) const;
        /**
         * @brief The section [waypoints[k - 1], waypoints[k]] that holds time t, as its end index k:
         * the first k >= 1 with t <= waypoints[k].t, so a time two sections share belongs to the
         * earlier one. 0 at or before the first waypoint's time (and with fewer than two
         * waypoints), waypoints.size() after the last one's.
         */
        std::size_t sectionAt(double t) const;
    };

    /** @brief Heading difference in [0, pi]. */
    double angularDistance(double a, double b);
    /** @brief Angle wrapped into [-pi, pi), the range of OMPL's SO2StateSpace. */
    double wrapAngle(double a);
}

#endif
