#include "ompl_aatsipp/Scenario.h"

#include <cmath>
#include <sstream>

#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp
{
    namespace
    {
        std::string str(double v)
        {
            std::ostringstream s;
            s.precision(10);
            s << v;
            return s.str();
        }

        std::string str(Cell c) { return "(col " + std::to_string(c.col) + ", row " + std::to_string(c.row) + ")"; }

        void requirePositive(double v, const std::string &field)
        {
            if (!std::isfinite(v) || v <= 0.0)
                throw ScenarioError(field + " must be a positive finite number, got " + str(v));
        }

        void requireFinite(double v, const std::string &field)
        {
            if (!std::isfinite(v))
                throw ScenarioError(field + " must be finite, got " + str(v));
        }
    }

    Grid::Grid(int width, int height, double cellSize) : width_(width), height_(height), cellSize_(cellSize)
    {
        if (width <= 0 || height <= 0)
            throw ScenarioError("grid size must be positive, got width " + std::to_string(width) + " and height " +
                                std::to_string(height));
        requirePositive(cellSize, "grid cell size");
        blocked_.assign(static_cast<std::size_t>(width) * height, 0);
    }

    void Grid::setBlocked(Cell c, bool blocked)
    {
        if (!contains(c))
            throw ScenarioError("cell " + str(c) + " is outside the " + std::to_string(width_) + "x" +
                                std::to_string(height_) + " grid");
        blocked_[index(c)] = blocked ? 1 : 0;
    }

    std::size_t Grid::numBlocked() const
    {
        std::size_t n = 0;
        for (auto b : blocked_)
            n += b;
        return n;
    }

    Cell Grid::cellAt(Point2 p) const
    {
        return {static_cast<int>(std::floor(p.x / cellSize_)), height_ - 1 - static_cast<int>(std::floor(p.y / cellSize_))};
    }

    std::optional<Cell> Grid::cellCenteredAt(Point2 p, double tol) const
    {
        const Cell c = cellAt(p);
        const Point2 q = center(c);
        if (std::abs(q.x - p.x) <= tol && std::abs(q.y - p.y) <= tol)
            return c;
        return std::nullopt;
    }

    TimedPose DynamicObstacle::at(double t) const
    {
        if (waypoints.empty())
            return {t, 0.0, 0.0, 0.0};
        if (t <= waypoints.front().t)
            return {t, waypoints.front().x, waypoints.front().y, waypoints.front().yaw};
        if (t >= waypoints.back().t)
            return {t, waypoints.back().x, waypoints.back().y, waypoints.back().yaw};
        // Binary search for the section containing t.
        std::size_t lo = 0, hi = waypoints.size() - 1;
        while (hi - lo > 1)
        {
            const std::size_t mid = (lo + hi) / 2;
            (waypoints[mid].t <= t ? lo : hi) = mid;
        }
        const TimedPose &a = waypoints[lo], &b = waypoints[hi];
        const double dt = b.t - a.t;
        const double u = dt > 0.0 ? (t - a.t) / dt : 1.0;
        return {t, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.yaw + u * wrapAngle(b.yaw - a.yaw)};
    }

    void Scenario::validate() const
    {
        if (grid.width() <= 0 || grid.height() <= 0)
            throw ScenarioError("grid is empty (width " + std::to_string(grid.width()) + ", height " +
                                std::to_string(grid.height()) + ")");
        requirePositive(robot.radius, "robot.radius");
        requirePositive(robot.moveSpeed, "robot.moveSpeed");
        requirePositive(robot.rotationSpeed, "robot.rotationSpeed");
        requireFinite(robot.startHeading, "robot.startHeading");
        if (robot.goalHeading)
            requireFinite(*robot.goalHeading, "robot.goalHeading");
        if (!std::isfinite(settings.inflate) || settings.inflate < 0.0)
            throw ScenarioError("settings.inflate must be a non-negative finite number, got " + str(settings.inflate));
        if (settings.connectedness < 2 || settings.connectedness > 5)
            throw ScenarioError("settings.connectedness must be 2..5, got " + std::to_string(settings.connectedness));

        const auto checkCell = [&](Cell c, const std::string &what) {
            if (!grid.contains(c))
                throw ScenarioError(what + " " + str(c) + " is outside the " + std::to_string(grid.width()) + "x" +
                                    std::to_string(grid.height()) + " grid");
            if (grid.isBlocked(c))
                throw ScenarioError(what + " " + str(c) + " is a blocked cell");
            const Point2 p = grid.center(c);
            if (detail::sweptDiskHitsBlocked(grid, p, p, robot.radius))
                throw ScenarioError("robot of radius " + str(robot.radius) + " m does not fit at " + what + " " + str(c) +
                                    ": it overlaps a blocked cell or the grid border");
        };
        checkCell(robot.start, "robot.start");
        checkCell(robot.goal, "robot.goal");

        for (std::size_t i = 0; i < obstacles.size(); ++i)
        {
            const DynamicObstacle &o = obstacles[i];
            const std::string name = "obstacle " + (o.id.empty() ? std::to_string(i) : "'" + o.id + "'");
            requirePositive(o.radius, name + " radius");
            if (o.waypoints.empty())
                throw ScenarioError(name + " has no trajectory");
            if (o.waypoints.front().t != 0.0)
                throw ScenarioError(name + " trajectory must start at t = 0, starts at t = " + str(o.waypoints.front().t));
            for (std::size_t k = 0; k < o.waypoints.size(); ++k)
            {
                const TimedPose &w = o.waypoints[k];
                const std::string at = name + " waypoint " + std::to_string(k);
                requireFinite(w.t, at + " time");
                requireFinite(w.x, at + " x");
                requireFinite(w.y, at + " y");
                requireFinite(w.yaw, at + " yaw");
                if (k > 0 && w.t < o.waypoints[k - 1].t)
                    throw ScenarioError(at + " goes back in time: t = " + str(w.t) + " after t = " + str(o.waypoints[k - 1].t));
            }
            const TimedPose &w0 = o.waypoints.front();
            if (detail::sweptDiskHitsBlocked(grid, {w0.x, w0.y}, {w0.x, w0.y}, o.radius))
                throw ScenarioError(name + " starts inside a blocked cell or the grid border at (" + str(w0.x) + ", " +
                                    str(w0.y) + ") m");
        }
    }

    double wrapAngle(double a)
    {
        // [-pi, pi), the range of OMPL's SO2StateSpace.
        a = std::fmod(a, 2.0 * M_PI);
        if (a < -M_PI)
            a += 2.0 * M_PI;
        else if (a >= M_PI)
            a -= 2.0 * M_PI;
        return a;
    }

    double angularDistance(double a, double b) { return std::abs(wrapAngle(b - a)); }
}
