#include "ompl_aatsipp/detail/ContinuousCollision.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp::detail
{
    namespace
    {
        Point2 lerp(Point2 a, Point2 b, double u) { return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)}; }

        Point2 lerp(const TimedPose &a, const TimedPose &b, double t)
        {
            return lerp(Point2{a.x, a.y}, Point2{b.x, b.y}, (t - a.t) / (b.t - a.t));
        }

        // Calls f(lo, hi, d0, d1) for every closed piece [lo, hi] of the robot's span on which both
        // points move linearly; d0 and d1 are robot minus obstacle position at lo and hi. Stops
        // early when f returns true.
        template <typename F>
        bool forEachLinearPiece(const LinearMotion &robot, const DynamicObstacle &obstacle, F &&f)
        {
            const double T0 = robot.t0, T1 = robot.t1;
            const auto visit = [&](double lo, double hi, Point2 o0, Point2 o1) {
                return f(lo, hi, sub(robot.at(lo), o0), sub(robot.at(hi), o1));
            };
            const auto &w = obstacle.waypoints;
            if (w.empty())
                return visit(T0, T1, {0.0, 0.0}, {0.0, 0.0});

            // Resting at the first waypoint until its time.
            if (T0 <= w.front().t)
            {
                const double hi = std::min(T1, w.front().t);
                if (visit(T0, hi, {w.front().x, w.front().y}, {w.front().x, w.front().y}))
                    return true;
            }
            // Sections [w[k].t, w[k+1].t] that meet [T0, T1]; zero-length sections are covered by
            // their neighbours' closed ends.
            auto it = std::lower_bound(w.begin(), w.end(), T0, [](const TimedPose &p, double t) { return p.t < t; });
            std::size_t k = it == w.begin() ? 0 : static_cast<std::size_t>(it - w.begin()) - 1;
            for (; k + 1 < w.size() && w[k].t <= T1; ++k)
            {
                const TimedPose &a = w[k], &b = w[k + 1];
                if (b.t <= a.t || b.t < T0)
                    continue;
                const double lo = std::max(T0, a.t), hi = std::min(T1, b.t);
                if (visit(lo, hi, lerp(a, b, lo), lerp(a, b, hi)))
                    return true;
            }
            // Resting at the last waypoint forever.
            if (T1 >= w.back().t)
            {
                const double lo = std::max(T0, w.back().t);
                if (visit(lo, T1, {w.back().x, w.back().y}, {w.back().x, w.back().y}))
                    return true;
            }
            return false;
        }
    }

    Point2 LinearMotion::at(double t) const
    {
        if (t1 <= t0 || t <= t0)
            return p0;
        if (t >= t1)
            return p1;
        return lerp(p0, p1, (t - t0) / (t1 - t0));
    }

    Approach closestApproach(const LinearMotion &robot, const DynamicObstacle &obstacle)
    {
        Approach best{std::numeric_limits<double>::infinity(), robot.t0};
        forEachLinearPiece(robot, obstacle, [&](double lo, double hi, Point2 d0, Point2 d1) {
            const Point2 w = sub(d1, d0);
            const double ww = dot(w, w);
            const double s = ww > 0.0 ? std::clamp(-dot(d0, w) / ww, 0.0, 1.0) : 0.0;
            const double d = norm(lerp(d0, d1, s));
            if (d < best.distance)
                best = {d, lo + s * (hi - lo)};
            return false;
        });
        return best;
    }

    std::optional<double> firstTimeWithin(const LinearMotion &robot, const DynamicObstacle &obstacle, double threshold)
    {
        if (threshold <= 0.0)
            return std::nullopt;
        const double R2 = threshold * threshold;
        std::optional<double> first;
        forEachLinearPiece(robot, obstacle, [&](double lo, double hi, Point2 d0, Point2 d1) {
            const double c = dot(d0, d0) - R2;
            if (c < 0.0)
            {
                first = lo;
                return true;
            }
            // |d0 + s w|^2 = R^2 with s in [0, 1]: a s^2 + 2 b s + c = 0.
            const Point2 w = sub(d1, d0);
            const double a = dot(w, w), b = dot(d0, w);
            if (a == 0.0 || b >= 0.0)
                return false;
            const double disc = b * b - a * c;
            if (disc <= 0.0)
                return false;
            // Smaller root in the cancellation-free form c / (-b + sqrt(disc)).
            const double s = c / (-b + std::sqrt(disc));
            if (s >= 1.0)
                return false;
            first = lo + s * (hi - lo);
            return true;
        });
        return first;
    }

    Box positionBox(const DynamicObstacle &obstacle, double t0, double t1)
    {
        // The pieces of a robot resting at the origin: robot minus obstacle is minus the obstacle.
        constexpr double kInf = std::numeric_limits<double>::infinity();
        Box box{{kInf, kInf}, {-kInf, -kInf}};
        const auto add = [&](Point2 d) {
            box.lo = {std::min(box.lo.x, -d.x), std::min(box.lo.y, -d.y)};
            box.hi = {std::max(box.hi.x, -d.x), std::max(box.hi.y, -d.y)};
        };
        forEachLinearPiece(LinearMotion{t0, {0.0, 0.0}, t1, {0.0, 0.0}}, obstacle, [&](double, double, Point2 d0, Point2 d1) {
            add(d0);
            add(d1);
            return false;
        });
        return box;
    }
}
