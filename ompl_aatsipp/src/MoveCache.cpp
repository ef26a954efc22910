#include "MoveCache.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr std::size_t kMaxCachedMoves = std::size_t{1} << 20;  // moves whose examined span is kept
    }

    double MoveCache::earliestSafeDeparture(Cell from, Cell to, double lo, double hi)
    {
        if (!(lo <= hi))
            return kInf;
        const ObstacleIndex &index = index_;  // the lambdas below reach it in one step
        const Grid &grid = index.grid();
        const Point2 a = grid.center(from), b = grid.center(to);
        if (from == to)
            return earliestOutside(index.unsafeAtRest(a), lo, hi);
        const RobotMove m = makeMove(a, b, index.timing());
        // Many departures the search asks about are safe at lo itself: one that keeps every
        // obstacle clearly beyond its distance is the answer, found from the closest approach of
        // each section active during the move, without a window (departsClear).
        // The move's unsafe departures are kept per move, exact for every departure tau whose
        // whole motion [tau, tau + D] lies in the examined span [A, B] of time: the sections
        // active at some time of the span are all in.
        if (windowIndex_.size() > kMaxCachedMoves)
            clear();  // bounded across many queries
        EdgeWindow &w = window(static_cast<std::uint64_t>(grid.index(from)) << 32 | grid.index(to));
        if (!(w.A <= lo && lo + m.duration <= w.B) && m.phases.rampTime == 0.0 && worthTryingClear())
        {
            const bool clear = departsClear(from, to, m, lo);
            clearHits_ += clear;
            if (clear)
                return lo;
        }
        const auto extend = [&](double A, double B) {
            // Grows the span to cover [A, B] (and any gap to the old span): adds the sections
            // active in the new span that were not active in the old one.
            if (B < w.A || A > w.B)
            {
                // Disjoint from the old span: start afresh rather than examine the gap.
                w.unsafe.clear();
                w.A = 1.0;
                w.B = 0.0;
            }
            const bool had = w.A <= w.B;
            if (had)
            {
                A = std::min(A, w.A);
                B = std::max(B, w.B);
            }
            const SectionMarks marks = index.startVisit();
            const std::size_t before = w.unsafe.size();
            index.forEachTouchedCell(from, to, [&](std::size_t idx) {
                index.forEachEntryMeeting(idx, A, B, [&](const BucketEntry &e) {
                    if (!marks.mark(e.section))
                        return;
                    if (!had || e.t1 < w.A || e.t0 > w.B)
                        sectionDepartures(index.section(e.section), m, w.unsafe);
                });
            });
            if (w.unsafe.size() != before)
                mergeIntervals(w.unsafe);
            w.A = A;
            w.B = B;
        };
        double t = lo;
        if (!(w.A <= lo && lo + m.duration <= w.B))
            extend(lo, lo + m.duration + std::max(m.duration, 1.0));
        for (;;)
        {
            t = earliestOutside(w.unsafe, t, hi);
            if (!(t <= hi))
                return kInf;
            if (t + m.duration <= w.B)
                return t;
            extend(w.A, std::max(w.B, t + m.duration) + (w.B - w.A));
        }
    }

    bool MoveCache::departsClear(Cell from, Cell to, const RobotMove &m, double tau) const
    {
        // The closest approach of each section to the robot during [tau, tau + D], against its
        // distance plus a margin: a departure that clears every section by the margin lies
        // outside each section's unsafe departures (open intervals found to within rounding,
        // far below the margin), so it is what the window would return. Sections near the
        // margin leave the answer to the window. The margin is 5e-7 m plus what 1e-9 s moves
        // the two disks apart at their relative speed: within kLatest of 0 a time's rounding is
        // under 1e-10 s. Motions further from 0 are left to the window, which works relative to
        // each section's start (a move of 1 s does not change a time of 1e299 s).
        constexpr double kLatest = 1e6;  // s
        const ObstacleIndex &index = index_;  // the lambdas below reach it in one step
        const double moveSpeed = index.timing().moveSpeed;
        const double D = m.length / moveSpeed, end = tau + D;
        if (!(tau > -kLatest && end < kLatest))
            return false;
        const Point2 u = scale(m.dir, moveSpeed);
        bool clear = true;
        const SectionMarks marks = index.startVisit();
        index.forEachTouchedCell(from, to, [&](std::size_t idx) {
            return index.forEachEntryMeeting(idx, tau, end, [&](const BucketEntry &e) {
                if (!marks.mark(e.section))
                    return false;
                const ObstacleSection &s = index.section(e.section);
                const double T0 = std::max(s.t0, tau), T1 = std::min(s.t1, end);
                if (T0 > T1)
                    return false;
                const bool rests = s.v.x == 0.0 && s.v.y == 0.0;  // t0 may be -inf then
                const Point2 at = rests ? s.a : add(s.a, scale(s.v, T0 - s.t0));
                const Point2 d = sub(at, add(m.a, scale(u, T0 - tau)));
                const Point2 w = sub(s.v, u);
                const double ww = dot(w, w);
                const double k = ww > 0.0 ? std::clamp(-dot(d, w) / ww, 0.0, T1 - T0) : 0.0;
                const Point2 c = add(d, scale(w, k));
                const double margin = 5e-7 + 1e-9 * (std::abs(w.x) + std::abs(w.y));
                clear = dot(c, c) > (s.R + margin) * (s.R + margin);
                return !clear;
            });
        });
        return clear;
    }

    bool MoveCache::worthTryingClear()
    {
        // A failed try costs its sections again in the window: tried while at least a quarter of
        // the recent tries answered (one in 16 is tried anyway, to notice a change), the counts
        // halved every 1,024 tries. Only the cost depends on it, never an answer.
        if (++clearCalls_ == 1024)
        {
            clearCalls_ /= 2;
            clearTries_ /= 2;
            clearHits_ /= 2;
        }
        if (4 * clearHits_ < clearTries_ && clearCalls_ % 16 != 0)
            return false;
        ++clearTries_;
        return true;
    }

    MoveCache::EdgeWindow &MoveCache::window(std::uint64_t key)
    {
        bool inserted;
        const std::uint32_t k = windowIndex_.findOrInsert(key, static_cast<std::uint32_t>(windowIndex_.size()), inserted);
        if (!inserted)
            return windowPool_[k];
        if (windowPool_.size() <= k)
            windowPool_.emplace_back();
        EdgeWindow &w = windowPool_[k];
        w.A = 1.0;
        w.B = 0.0;
        w.unsafe.clear();
        return w;
    }
}
