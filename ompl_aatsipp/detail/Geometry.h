#ifndef OMPL_AATSIPP_DETAIL_GEOMETRY_H
#define OMPL_AATSIPP_DETAIL_GEOMETRY_H

#include <algorithm>
#include <cmath>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    inline double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
    inline Point2 sub(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
    // Hot path: hypot's care for overflow is not needed for distances in metres.
    inline double norm(Point2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

    /** Upper-right corner of a cell in the workspace frame. */
    inline Point2 cellMax(const Grid &grid, Cell c)
    {
        const Point2 lo = grid.cellMin(c);
        return {lo.x + grid.cellSize(), lo.y + grid.cellSize()};
    }

    /** Distance from point p to the closed axis-aligned box [lo, hi]. */
    inline double pointBoxDistance(Point2 p, Point2 lo, Point2 hi)
    {
        const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
        const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
        return std::sqrt(dx * dx + dy * dy);
    }

    /** Distance from point p to the closed segment [a, b]. */
    inline double pointSegmentDistance(Point2 p, Point2 a, Point2 b)
    {
        const Point2 ab = sub(b, a);
        const double len2 = dot(ab, ab);
        double u = len2 > 0.0 ? dot(sub(p, a), ab) / len2 : 0.0;
        u = std::clamp(u, 0.0, 1.0);
        return norm(sub(p, {a.x + u * ab.x, a.y + u * ab.y}));
    }

    /** True if the closed segment [a, b] meets the closed box [lo, hi] (Liang-Barsky clipping). */
    inline bool segmentHitsBox(Point2 a, Point2 b, Point2 lo, Point2 hi)
    {
        double t0 = 0.0, t1 = 1.0;
        const double d[2] = {b.x - a.x, b.y - a.y};
        const double s[2] = {a.x, a.y};
        const double l[2] = {lo.x, lo.y};
        const double h[2] = {hi.x, hi.y};
        for (int k = 0; k < 2; ++k)
        {
            if (d[k] == 0.0)
            {
                if (s[k] < l[k] || s[k] > h[k])
                    return false;
                continue;
            }
            double ta = (l[k] - s[k]) / d[k], tb = (h[k] - s[k]) / d[k];
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    /** Distance between the closed segment [a, b] and the closed box [lo, hi]. */
    inline double segmentBoxDistance(Point2 a, Point2 b, Point2 lo, Point2 hi)
    {
        if (segmentHitsBox(a, b, lo, hi))
            return 0.0;
        // Disjoint convex sets in 2D: the closest pair has a vertex of one of them.
        double d = std::min(pointBoxDistance(a, lo, hi), pointBoxDistance(b, lo, hi));
        d = std::min(d, pointSegmentDistance(lo, a, b));
        d = std::min(d, pointSegmentDistance(hi, a, b));
        d = std::min(d, pointSegmentDistance({lo.x, hi.y}, a, b));
        d = std::min(d, pointSegmentDistance({hi.x, lo.y}, a, b));
        return d;
    }

    /** Squared distance from p to the closed segment [a, b]. */
    inline double pointSegmentDistance2(Point2 p, Point2 a, Point2 b)
    {
        const Point2 ab = sub(b, a), ap = sub(p, a);
        const double len2 = dot(ab, ab);
        const double u = len2 > 0.0 ? std::clamp(dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
        const Point2 d{ap.x - u * ab.x, ap.y - u * ab.y};
        return dot(d, d);
    }

    /** Squared distance between the closed segment [a, b] and the closed box [lo, hi], without square roots. */
    inline double segmentBoxDistance2(Point2 a, Point2 b, Point2 lo, Point2 hi)
    {
        const auto pointBox2 = [&](Point2 p) {
            const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
            const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
            return dx * dx + dy * dy;
        };
        if (a.x == b.x && a.y == b.y)
            return pointBox2(a);
        if (segmentHitsBox(a, b, lo, hi))
            return 0.0;
        return std::min({pointBox2(a), pointBox2(b), pointSegmentDistance2(lo, a, b), pointSegmentDistance2(hi, a, b),
                         pointSegmentDistance2({lo.x, hi.y}, a, b), pointSegmentDistance2({hi.x, lo.y}, a, b)});
    }

    /**
     * floor(v) clamped to the whole numbers [lo, hi], as an int. Clamped in double before the
     * conversion (a far-away point must not overflow the int cast); the floor from truncation,
     * one lower for a negative non-integer (cheaper than std::floor without SSE4.1).
     */
    inline int floorIndex(double v, double lo, double hi)
    {
        const double c = std::clamp(v, lo, hi);
        const int i = static_cast<int>(c);
        return i - (static_cast<double>(i) > c ? 1 : 0);
    }

    /**
     * The band of cells within `range` of the segment [a, b], column by column: the columns
     * [c0, c1] (in or out of the grid), and for one column the rows [rTop, rBot] (false when the
     * column holds none). forEachCellNear walks it; the safe-interval table walks it over one
     * block of cells at a time, and both see the same cells.
     */
    struct CellBand
    {
        CellBand(const Grid &grid, Point2 a, Point2 b, double range)
          : a_(a), dx_(b.x - a.x), dy_(b.y - a.y), range_(range), cs_(grid.cellSize()), H_(grid.height())
        {
            const double xmin = std::min(a.x, b.x) - range, xmax = std::max(a.x, b.x) + range;
            c0 = floorIndex(xmin / cs_, -1.0, grid.width() + 1.0);
            c1 = floorIndex(xmax / cs_, -2.0, static_cast<double>(grid.width()));
        }
        bool rows(int col, int &rTop, int &rBot) const { return rows(col, col, rTop, rBot); }
        /** The rows of the columns colFrom to colTo together (the union of theirs, or more). */
        bool rows(int colFrom, int colTo, int &rTop, int &rBot) const
        {
            double u0 = 0.0, u1 = 1.0;
            if (dx_ != 0.0)
            {
                double ua = (colFrom * cs_ - range_ - a_.x) / dx_, ub = ((colTo + 1) * cs_ + range_ - a_.x) / dx_;
                if (ua > ub)
                    std::swap(ua, ub);
                u0 = std::max(u0, ua);
                u1 = std::min(u1, ub);
                if (u0 > u1)
                    return false;
            }
            const double ya = a_.y + u0 * dy_, yb = a_.y + u1 * dy_;
            const double ylo = std::min(ya, yb) - range_, yhi = std::max(ya, yb) + range_;
            // y = (H - row - 1) * cs .. (H - row) * cs  =>  row = H - 1 - floor(y / cs), clamped
            // to [-1, H + 1] for the top row and [-2, H] for the bottom one
            const int H = static_cast<int>(H_);
            rTop = H - 1 - floorIndex(yhi / cs_, -2.0, H_);
            rBot = H - 1 - floorIndex(ylo / cs_, -1.0, H_ + 1.0);
            return true;
        }
        int c0, c1;

    private:
        Point2 a_;
        double dx_, dy_, range_, cs_, H_;
    };

    // Calls f(cell) for every cell (in or out of the grid) whose box may lie within `range`
    // of the segment [a, b]; stops early when f returns true.
    template <typename F>
    bool forEachCellNear(const Grid &grid, Point2 a, Point2 b, double range, F &&f)
    {
        const CellBand band(grid, a, b, range);
        for (int col = band.c0; col <= band.c1; ++col)
        {
            int rTop, rBot;
            if (!band.rows(col, rTop, rBot))
                continue;
            for (int row = rTop; row <= rBot; ++row)
                if (f(Cell{col, row}))
                    return true;
        }
        return false;
    }

    /**
     * True if an open disk of the given radius swept along [a, b] overlaps the interior of a
     * blocked cell (cells outside the grid count as blocked). Touching a cell's border is allowed.
     */
    bool sweptDiskHitsBlocked(const Grid &grid, Point2 a, Point2 b, double radius);

    /** Smallest distance from the segment [a, b] to a blocked cell, searched within `range` metres. */
    double clearanceToBlocked(const Grid &grid, Point2 a, Point2 b, double range);
}

#endif
