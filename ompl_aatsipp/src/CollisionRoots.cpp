#include "CollisionRoots.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::detail
{
    namespace
    {
        // Squared distance between the closed segments [a, b] and [c, d].
        double segmentDistance2(Point2 a, Point2 b, Point2 c, Point2 d)
        {
            const Point2 r = sub(b, a), s = sub(d, c), w = sub(c, a);
            const double denom = r.x * s.y - r.y * s.x;
            if (denom != 0.0)
            {
                const double t = (w.x * s.y - w.y * s.x) / denom, u = (w.x * r.y - w.y * r.x) / denom;
                if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0)
                    return 0.0;  // they cross
            }
            return std::min({pointSegmentDistance2(a, c, d), pointSegmentDistance2(b, c, d), pointSegmentDistance2(c, a, b),
                             pointSegmentDistance2(d, a, b)});
        }
    }

    void moveUnsafe(const ObstacleSection &s, Point2 p, Point2 u, double D, std::vector<Interval> &out)
    {
        // Departure sigma (relative to s.t0) and elapsed time e in [0, D]: the centre offset is
        // d = c + v sigma + B e with B = v - u, over the window 0 <= sigma + e <= T.
        const Point2 c = sub(s.a, p);
        const Point2 B = sub(s.v, u);
        const double R2 = s.R * s.R;
        const double T = s.t1 - s.t0;

        // Cheap rejection: if the two paths never come within R in space, they never do in time.
        const bool rests = s.v.x == 0.0 && s.v.y == 0.0;
        const Point2 q = add(p, scale(u, D));
        const Point2 sEnd = sectionEnd(s);
        // Bounding boxes R or more apart on an axis: the segments are at least R apart.
        if (std::min(p.x, q.x) - std::max(s.a.x, sEnd.x) >= s.R || std::min(s.a.x, sEnd.x) - std::max(p.x, q.x) >= s.R ||
            std::min(p.y, q.y) - std::max(s.a.y, sEnd.y) >= s.R || std::min(s.a.y, sEnd.y) - std::max(p.y, q.y) >= s.R)
            return;

        if (rests)
        {
            // Resting obstacle: elapsed times in contact form one open interval (e1, e2) (empty
            // when the path never comes within R, so no distance test first).
            double e1, e2;
            if (!crossing(c, B, R2, e1, e2))
                return;
            const double lo = std::max(e1, 0.0), hi = std::min(e2, D);
            if (hi - lo <= kMinLength)
                return;
            out.push_back({std::isfinite(s.t0) ? s.t0 - hi : -kInf, std::isfinite(s.t1) ? s.t1 - lo : kInf});
            return;
        }
        if (segmentDistance2(p, q, s.a, sEnd) >= R2)
            return;

        auto offset = [&](double sigma, double e) { return add(add(c, scale(s.v, sigma)), scale(B, e)); };
        double lo = kInf, hi = -kInf;
        auto take = [&](double sigma) {
            lo = std::min(lo, sigma);
            hi = std::max(hi, sigma);
        };

        const double vs[4][2] = {{0.0, 0.0}, {T, 0.0}, {T - D, D}, {-D, D}};
        const Point2 at[4] = {offset(vs[0][0], vs[0][1]), offset(vs[1][0], vs[1][1]), offset(vs[2][0], vs[2][1]),
                              offset(vs[3][0], vs[3][1])};
        for (int k = 0; k < 4; ++k)
        {
            const double *P = vs[k], *Q = vs[(k + 1) % 4];
            const Point2 dP = at[k];
            if (dot(dP, dP) < R2 - 1e-12)
                take(P[0]);
            double l1, l2;
            if (!crossing(dP, sub(at[(k + 1) % 4], dP), R2, l1, l2))
                continue;
            // A root at a vertex may land a rounding error outside the edge; the vertex is then an extreme.
            for (double l : {l1, l2})
                if (l >= -1e-9 && l <= 1.0 + 1e-9)
                    take(P[0] + std::clamp(l, 0.0, 1.0) * (Q[0] - P[0]));
        }

        // Extremes of the collision ellipse along sigma, where it is bounded (v and B independent).
        const double BB = dot(B, B);
        const double cross = s.v.x * B.y - s.v.y * B.x;
        if (BB > 0.0 && std::abs(cross) > 1e-12 * std::sqrt(dot(s.v, s.v) * BB))
        {
            const Point2 cp = sub(c, scale(B, dot(B, c) / BB));
            const Point2 vp = sub(s.v, scale(B, dot(B, s.v) / BB));
            double x1, x2;
            if (crossing(cp, vp, R2, x1, x2))
                for (double sigma : {x1, x2})
                {
                    const double e = -dot(B, add(c, scale(s.v, sigma))) / BB;
                    if (e >= -1e-9 && e <= D + 1e-9 && sigma + e >= -1e-9 && sigma + e <= T + 1e-9)
                        take(sigma);
                }
        }

        if (hi - lo > kMinLength)
            out.push_back({s.t0 + lo, s.t0 + hi});
    }

    void capsuleUnsafe(const ObstacleSection &s, Point2 A, Point2 B, double off0, double off1, std::vector<Interval> &out)
    {
        // Times the obstacle is within R of the stretch [A, B], then the departures whose window
        // [tau + off0, tau + off1] meets them. The capsule is convex, so the union of the times
        // inside its two end disks and its rectangle is one interval.
        const double R2 = s.R * s.R;
        double b = kInf, e = -kInf;
        if (s.v.x == 0.0 && s.v.y == 0.0)
        {
            if (pointSegmentDistance2(s.a, A, B) < R2 - 1e-12)
            {
                b = s.t0;
                e = s.t1;
            }
        }
        else
        {
            const auto take = [&](double x1, double x2) {
                b = std::min(b, x1);
                e = std::max(e, x2);
            };
            double x1, x2;
            if (crossing(sub(s.a, A), s.v, R2, x1, x2))
                take(x1, x2);
            if (crossing(sub(s.a, B), s.v, R2, x1, x2))
                take(x1, x2);
            const Point2 ab = sub(B, A);
            const double len = norm(ab);
            if (len > 0.0)
            {
                const Point2 ax{ab.x / len, ab.y / len}, nx{-ax.y, ax.x};
                const Point2 w = sub(s.a, A);
                // along in (0, len) and |across| < R, both linear in time since the section start
                double lo = -kInf, hi = kInf;
                const auto slab = [&](double c0, double c1, double min, double max) {
                    if (c1 == 0.0)
                    {
                        if (c0 <= min || c0 >= max)
                            lo = kInf;
                        return;
                    }
                    double ta = (min - c0) / c1, tb = (max - c0) / c1;
                    if (ta > tb)
                        std::swap(ta, tb);
                    lo = std::max(lo, ta);
                    hi = std::min(hi, tb);
                };
                slab(dot(w, ax), dot(s.v, ax), 0.0, len);
                slab(dot(w, nx), dot(s.v, nx), -s.R, s.R);
                if (hi - lo > kMinLength)
                    take(lo, hi);
            }
            b = std::max(s.t0 + b, s.t0);
            e = std::min(s.t0 + e, s.t1);
        }
        if (e - b > kMinLength)
            out.push_back({b - off1, e - off0});
    }

    void sectionDepartures(const ObstacleSection &s, const RobotMove &m, std::vector<Interval> &out)
    {
        const MotionTiming::Phases &ph = m.phases;
        if (ph.rampTime == 0.0)
        {
            moveUnsafe(s, m.a, scale(m.dir, m.speed), m.length / m.speed, out);
            return;
        }
        const Point2 p1 = add(m.a, scale(m.dir, ph.rampDistance)), p2 = sub(m.b, scale(m.dir, ph.rampDistance));
        const double D = 2.0 * ph.rampTime + ph.cruiseTime;
        capsuleUnsafe(s, m.a, p1, 0.0, ph.rampTime, out);
        capsuleUnsafe(s, p2, m.b, ph.rampTime + ph.cruiseTime, D, out);
        if (ph.cruiseTime > 0.0)
        {
            // The cruise's departures, appended as found, then shifted back by the first ramp.
            const std::size_t first = out.size();
            moveUnsafe(s, p1, scale(m.dir, ph.peakSpeed), ph.cruiseTime, out);
            for (std::size_t k = first; k < out.size(); ++k)
                out[k] = {out[k].begin - ph.rampTime, out[k].end - ph.rampTime};
        }
    }

    void mergeIntervals(std::vector<Interval> &v)
    {
        std::sort(v.begin(), v.end(), [](const Interval &a, const Interval &b) { return a.begin < b.begin; });
        std::size_t n = 0;
        for (const Interval &i : v)
        {
            if (i.end <= i.begin)
                continue;
            if (n > 0 && i.begin <= v[n - 1].end)
                v[n - 1].end = std::max(v[n - 1].end, i.end);
            else
                v[n++] = i;
        }
        v.resize(n);
    }
}
