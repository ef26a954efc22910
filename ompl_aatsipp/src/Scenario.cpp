#include "ompl_aatsipp/Scenario.h"

#include <algorithm>
#include <cmath>
#include <numeric>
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

        // Plans are timed in doubles from t = 0. Within this horizon a clock reading resolves
        // 1.2e-7 s, finer than any duration the planner and the verifier compare; at 6.7e275 s a
        // 0.4 s turn vanishes next to the clock.
        constexpr double kHorizon = 1e9;   // s
        constexpr double kShortest = 1e-6; // s, the shortest move or half turn
        constexpr double kPi = 3.14159265358979323846;

        // Linear between waypoints, clamped to the first and the last; yaw along the shorter turn.
        TimedPose interpolate(const std::vector<TimedPose> &waypoints, double t)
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

        // Headings are wrapped to [-pi, pi); past 1e6 rad the wrap loses the precision that the plan
        // verifier checks headings to (8.6e176 rad + 1 rad is 8.6e176 rad).
        void requireHeading(double v, const std::string &field)
        {
            if (!std::isfinite(v) || std::abs(v) > 1e6)
                throw ScenarioError(field + " must be a finite angle within +-1e6 rad, got " + str(v));
        }

        std::string nameOf(const std::vector<DynamicObstacle> &obstacles, std::size_t i)
        {
            return "obstacle " + (obstacles[i].id.empty() ? std::to_string(i) : "'" + obstacles[i].id + "'");
        }

        // Two bodies cannot share space: obstacles must be apart (touching is fine) at t = 0.
        // Sweep along x so thousands of obstacles cost n log n, not n^2.
        void requireApartAtStart(const std::vector<DynamicObstacle> &obstacles)
        {
            std::vector<std::size_t> order(obstacles.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            const auto x = [&](std::size_t i) { return obstacles[i].waypoints.front().x; };
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x(a) != x(b) ? x(a) < x(b) : a < b; });
            double maxRadius = 0.0;
            for (const DynamicObstacle &o : obstacles)
                maxRadius = std::max(maxRadius, o.radius);
            for (std::size_t k = 0; k < order.size(); ++k)
                for (std::size_t m = k + 1; m < order.size() && x(order[m]) - x(order[k]) < obstacles[order[k]].radius + maxRadius; ++m)
                {
                    const std::size_t a = std::min(order[k], order[m]), b = std::max(order[k], order[m]);
                    const TimedPose &pa = obstacles[a].waypoints.front(), &pb = obstacles[b].waypoints.front();
                    const double d = std::hypot(pa.x - pb.x, pa.y - pb.y);
                    if (d < obstacles[a].radius + obstacles[b].radius - 1e-9)
                        throw ScenarioError(nameOf(obstacles, a) + " and " + nameOf(obstacles, b) + " overlap at t = 0: centres " +
                                            str(d) + " m apart, radii " + str(obstacles[a].radius) + " + " +
                                            str(obstacles[b].radius) + " m");
                }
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

    TimedPose DynamicObstacle::at(double t) const { return interpolate(waypoints, t); }

    TimedPose Plan::at(double t) const { return interpolate(waypoints, t); }

    std::size_t Plan::sectionAt(double t) const
    {
        if (waypoints.size() < 2 || t <= waypoints.front().t)
            return 0;
        const auto end = std::lower_bound(waypoints.begin() + 1, waypoints.end(), t,
                                          [](const TimedPose &w, double time) { return w.t < time; });
        return static_cast<std::size_t>(end - waypoints.begin());
    }

    PlannerSettings PlannerSettingsOverrides::over(PlannerSettings base) const
    {
        if (anyAngle)
            base.anyAngle = *anyAngle;
        if (planForTurns)
            base.planForTurns = *planForTurns;
        if (connectedness)
            base.connectedness = *connectedness;
        if (inflate)
            base.inflate = *inflate;
        return base;
    }

    void Scenario::validate() const
    {
        if (grid.width() <= 0 || grid.height() <= 0)
            throw ScenarioError("grid is empty (width " + std::to_string(grid.width()) + ", height " +
                                std::to_string(grid.height()) + ")");
        requirePositive(robot.radius, "robot.radius");
        requirePositive(robot.moveSpeed, "robot.moveSpeed");
        requirePositive(robot.rotationSpeed, "robot.rotationSpeed");
        const double extentX = grid.width() * grid.cellSize(), extentY = grid.height() * grid.cellSize();
        const double diagonal = std::hypot(extentX, extentY);
        if (diagonal / robot.moveSpeed > kHorizon)
            throw ScenarioError("robot.moveSpeed " + str(robot.moveSpeed) + " m/s is too slow: crossing the grid's " +
                                str(diagonal) + " m diagonal takes longer than the 1e9 s time horizon");
        if (kPi / robot.rotationSpeed > kHorizon)
            throw ScenarioError("robot.rotationSpeed " + str(robot.rotationSpeed) +
                                " rad/s is too slow: a half turn takes longer than the 1e9 s time horizon");
        // And the other end: at 7e44 m/s a move lasts 1e-45 s, which vanishes next to a clock at 7 s.
        if (grid.cellSize() / robot.moveSpeed < kShortest)
            throw ScenarioError("robot.moveSpeed " + str(robot.moveSpeed) + " m/s is too fast: crossing a " +
                                str(grid.cellSize()) + " m cell takes less than a microsecond");
        if (kPi / robot.rotationSpeed < kShortest)
            throw ScenarioError("robot.rotationSpeed " + str(robot.rotationSpeed) +
                                " rad/s is too fast: a half turn takes less than a microsecond");
        requireHeading(robot.startHeading, "robot.startHeading");
        if (robot.goalHeading)
            requireHeading(*robot.goalHeading, "robot.goalHeading");
        if (!std::isfinite(settings.inflate) || settings.inflate < 0.0)
            throw ScenarioError("settings.inflate must be a non-negative finite number, got " + str(settings.inflate));
        if (settings.inflate > diagonal)
            throw ScenarioError("settings.inflate " + str(settings.inflate) + " m is larger than the grid's " + str(diagonal) +
                                " m diagonal");
        if (settings.connectedness < 2 || settings.connectedness > 5)
            throw ScenarioError("settings.connectedness must be 2..5, got " + std::to_string(settings.connectedness));

        // A disk wider than the grid fits nowhere; saying so before the cell search also keeps
        // absurd radii (1e300 m) away from the search's integer cell arithmetic.
        const auto fitsNowhere = [&](double radius) { return 2.0 * radius > std::min(extentX, extentY); };
        const auto checkCell = [&](Cell c, const std::string &what) {
            if (!grid.contains(c))
                throw ScenarioError(what + " " + str(c) + " is outside the " + std::to_string(grid.width()) + "x" +
                                    std::to_string(grid.height()) + " grid");
            if (grid.isBlocked(c))
                throw ScenarioError(what + " " + str(c) + " is a blocked cell");
            const Point2 p = grid.center(c);
            if (fitsNowhere(robot.radius) || detail::sweptDiskHitsBlocked(grid, p, p, robot.radius))
                throw ScenarioError("robot of radius " + str(robot.radius) + " m does not fit at " + what + " " + str(c) +
                                    ": it overlaps a blocked cell or the grid border");
        };
        checkCell(robot.start, "robot.start");
        checkCell(robot.goal, "robot.goal");

        for (std::size_t i = 0; i < obstacles.size(); ++i)
        {
            const DynamicObstacle &o = obstacles[i];
            const std::string name = nameOf(obstacles, i);
            requirePositive(o.radius, name + " radius");
            if (o.waypoints.empty())
                throw ScenarioError(name + " has no trajectory");
            if (o.waypoints.front().t != 0.0)
                throw ScenarioError(name + " trajectory must start at t = 0, starts at t = " + str(o.waypoints.front().t));
            for (std::size_t k = 0; k < o.waypoints.size(); ++k)
            {
                const TimedPose &w = o.waypoints[k];
                // The waypoint's name is spelled out only for a message: thousands of waypoints pass.
                const auto at = [&] { return name + " waypoint " + std::to_string(k); };
                if (!(std::isfinite(w.t) && std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.yaw)))
                {
                    requireFinite(w.t, at() + " time");
                    requireFinite(w.x, at() + " x");
                    requireFinite(w.y, at() + " y");
                    requireFinite(w.yaw, at() + " yaw");
                }
                if (w.t > kHorizon)
                    throw ScenarioError(at() + " time " + str(w.t) + " s is beyond the 1e9 s time horizon");
                if (k > 0 && w.t < o.waypoints[k - 1].t)
                    throw ScenarioError(at() + " goes back in time: t = " + str(w.t) + " after t = " + str(o.waypoints[k - 1].t));
                // Cells outside the grid are walls: a centre beyond them is a unit or frame error.
                if (w.x < 0.0 || w.x > extentX || w.y < 0.0 || w.y > extentY)
                    throw ScenarioError(at() + " (" + str(w.x) + ", " + str(w.y) + ") m is outside the grid's " + str(extentX) +
                                        " x " + str(extentY) + " m workspace");
                // An obstacle that crosses its own diameter in less than a microsecond (1e100 m/s,
                // or a move over 1e-320 s) would be unsafe for windows shorter than the planner's
                // 1e-12 s resolution of time, which it takes for touches.
                if (const TimedPose *p = k > 0 ? &o.waypoints[k - 1] : nullptr; p != nullptr && w.t > p->t)
                {
                    const double speed = std::hypot(w.x - p->x, w.y - p->y) / (w.t - p->t);
                    if (!(speed <= 2.0 * o.radius / 1e-6))
                        throw ScenarioError(at() + " is reached from waypoint " + std::to_string(k - 1) + " at " + str(speed) +
                                            " m/s, faster than the obstacle's diameter (" + str(2.0 * o.radius) +
                                            " m) per microsecond");
                }
            }
            const TimedPose &w0 = o.waypoints.front();
            if (fitsNowhere(o.radius) || detail::sweptDiskHitsBlocked(grid, {w0.x, w0.y}, {w0.x, w0.y}, o.radius))
                throw ScenarioError(name + " starts inside a blocked cell or the grid border at (" + str(w0.x) + ", " +
                                    str(w0.y) + ") m");
        }
        requireApartAtStart(obstacles);
    }

    double wrapAngle(double a)
    {
        // [-pi, pi), the range of OMPL's SO2StateSpace.
        if (a >= -M_PI && a < M_PI)
            return a;
        // One turn off, the common case: a -+ 2 pi is exact there (Sterbenz), as is fmod's result.
        if (a >= M_PI && a < 3.0 * M_PI)
            return a - 2.0 * M_PI;
        if (a < -M_PI && a > -3.0 * M_PI)
            return a + 2.0 * M_PI;
        a = std::fmod(a, 2.0 * M_PI);
        if (a < -M_PI)
            a += 2.0 * M_PI;
        else if (a >= M_PI)
            a -= 2.0 * M_PI;
        return a;
    }

    double angularDistance(double a, double b) { return std::abs(wrapAngle(b - a)); }
}
