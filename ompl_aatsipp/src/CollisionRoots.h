#ifndef OMPL_AATSIPP_SRC_COLLISION_ROOTS_H
#define OMPL_AATSIPP_SRC_COLLISION_ROOTS_H

// Private to the library (not installed): the closed-form unsafe times of a disk robot against
// one linear piece of an obstacle's motion, at rest, on a uniform move and on a ramp's stretch.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp::detail
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kMinLength = 1e-12;  // shorter unsafe or safe intervals are touches, not overlaps
    // A departure this little after its unsafe departures begin is a touch found with rounding
    // (a robot that follows an obstacle at its own speed): the overlap it allows is a few nm.
    constexpr double kContactTime = 1e-9;  // s

    inline Point2 add(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
    inline Point2 scale(Point2 a, double k) { return {a.x * k, a.y * k}; }

    /** One linear piece of an obstacle's motion: position a + v (t - t0) for t in [t0, t1]. */
    struct ObstacleSection
    {
        Point2 a, v;
        double t0, t1;  // t1 may be +inf (resting after the last waypoint)
        double R;       // collision distance: robotRadius + obstacle radius + inflate
        double Rplain;  // the same without inflate
        std::uint32_t obstacle;
    };

    /** The rest after an obstacle's last waypoint: at rest, for ever. */
    inline bool restsForEver(const ObstacleSection &s) { return s.v.x == 0.0 && s.v.y == 0.0 && !std::isfinite(s.t1); }

    inline Point2 sectionEnd(const ObstacleSection &s)
    {
        return s.v.x == 0.0 && s.v.y == 0.0 ? s.a : add(s.a, scale(s.v, s.t1 - s.t0));
    }

    /**
     * Parameters x where |d0 + x e| = sqrt(R2), the line entering and leaving the open disk:
     * false when it misses or only grazes it (a touch, allowed for open disks). Computed from
     * the perpendicular offset, which does not suffer the cancellation of b^2 - ac.
     */
    inline bool crossing(Point2 d0, Point2 e, double R2, double &x1, double &x2)
    {
        const double ee = dot(e, e);
        if (ee == 0.0)
            return false;
        const double x0 = -dot(d0, e) / ee;
        const Point2 perp = add(d0, scale(e, x0));
        const double h2 = R2 - dot(perp, perp);
        if (h2 <= 1e-12)
            return false;
        const double w = std::sqrt(h2 / ee);
        x1 = x0 - w;
        x2 = x0 + w;
        return true;
    }

    /** A translation from a to b and its timing, shared by every section test of one query. */
    struct RobotMove
    {
        Point2 a, b, dir;
        double length;
        double speed;  // the timing's move speed, the speed of a move without ramps
        MotionTiming::Phases phases;
        double duration;
    };

    inline RobotMove makeMove(Point2 a, Point2 b, const MotionTiming &timing)
    {
        RobotMove m;
        m.a = a;
        m.b = b;
        m.length = norm(sub(b, a));
        m.dir = m.length > 0.0 ? Point2{(b.x - a.x) / m.length, (b.y - a.y) / m.length} : Point2{0.0, 0.0};
        m.speed = timing.moveSpeed;
        m.phases = timing.phases(m.length);
        m.duration = timing.moveDuration(m.length);
        return m;
    }

    /** Appends the unsafe times (an open interval) of a robot resting at p that section s causes. */
    inline void restUnsafe(const ObstacleSection &s, Point2 p, std::vector<Interval> &out)
    {
        const Point2 w = sub(s.a, p);
        if (s.v.x == 0.0 && s.v.y == 0.0)
        {
            if (dot(w, w) < s.R * s.R - 1e-12)
                out.push_back({s.t0, s.t1});
            return;
        }
        double x1, x2;
        if (!crossing(w, s.v, s.R * s.R, x1, x2))
            return;
        const double b = s.t0 + std::max(x1, 0.0), e = std::min(s.t0 + x2, s.t1);
        if (e - b > kMinLength)
            out.push_back({b, e});
    }

    /**
     * Appends the unsafe departures (an open interval) of a uniform move from p at velocity u
     * for `duration` seconds that section s causes: the projection on the departure axis of the
     * intersection of the section's time window and the collision ellipse in (departure,
     * elapsed) coordinates, whose extremes are among a few closed-form candidates.
     */
    void moveUnsafe(const ObstacleSection &s, Point2 p, Point2 u, double duration, std::vector<Interval> &out);

    /**
     * Appends the departures tau for which the obstacle comes within its distance of the
     * stretch [A, B] during [tau + off0, tau + off1]: a ramp checked as the robot being anywhere
     * on its stretch for its duration.
     */
    void capsuleUnsafe(const ObstacleSection &s, Point2 A, Point2 B, double off0, double off1, std::vector<Interval> &out);

    /**
     * Appends the unsafe departures of move m that section s causes: exact on a uniform move
     * and on the cruise of a trapezoidal one, conservative on its ramps.
     */
    void sectionDepartures(const ObstacleSection &s, const RobotMove &m, std::vector<Interval> &out);

    /** Sorts intervals and merges those that overlap or touch, dropping empty ones. */
    void mergeIntervals(std::vector<Interval> &v);

    /** Earliest time in [lo, hi] that is not inside one of the sorted, disjoint, open `unsafe` intervals; +inf if none. */
    inline double earliestOutside(const std::vector<Interval> &unsafe, double lo, double hi)
    {
        double t = lo;
        // Unsafe intervals are sorted and disjoint; their ends are safe (touching), and so is a
        // time within kContactTime after a begin, the rounding of a touch.
        auto it = std::upper_bound(unsafe.begin(), unsafe.end(), t, [](double x, const Interval &i) { return x < i.end; });
        for (; it != unsafe.end() && it->begin < t - kContactTime; ++it)
            t = it->end;
        return t <= hi ? t : kInf;
    }
}

#endif
