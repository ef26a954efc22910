#include "ompl_aatsipp/detail/Geometry.h"

#include <cmath>
#include <limits>

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr double kTouchTolerance = 1e-9;

        // Calls f(cell) for every cell (in or out of the grid) whose box may lie within `range`
        // of the segment [a, b]; stops early when f returns true.
        template <typename F>
        bool forCellsNearSegment(const Grid &grid, Point2 a, Point2 b, double range, F &&f)
        {
            const double cs = grid.cellSize();
            const double H = grid.height();
            const double xmin = std::min(a.x, b.x) - range, xmax = std::max(a.x, b.x) + range;
            const int c0 = std::max(-1, static_cast<int>(std::floor(xmin / cs)));
            const int c1 = std::min(grid.width(), static_cast<int>(std::floor(xmax / cs)));
            const double dx = b.x - a.x, dy = b.y - a.y;
            for (int col = c0; col <= c1; ++col)
            {
                double u0 = 0.0, u1 = 1.0;
                if (dx != 0.0)
                {
                    double ua = (col * cs - range - a.x) / dx, ub = ((col + 1) * cs + range - a.x) / dx;
                    if (ua > ub)
                        std::swap(ua, ub);
                    u0 = std::max(u0, ua);
                    u1 = std::min(u1, ub);
                    if (u0 > u1)
                        continue;
                }
                const double ya = a.y + u0 * dy, yb = a.y + u1 * dy;
                const double ylo = std::min(ya, yb) - range, yhi = std::max(ya, yb) + range;
                // y = (H - row - 1) * cs .. (H - row) * cs  =>  row = H - 1 - floor(y / cs)
                const int rTop = std::max(-1, static_cast<int>(H - 1 - std::floor(yhi / cs)));
                const int rBot = std::min(grid.height(), static_cast<int>(H - 1 - std::floor(ylo / cs)));
                for (int row = rTop; row <= rBot; ++row)
                    if (f(Cell{col, row}))
                        return true;
            }
            return false;
        }

        Point2 cellMax(const Grid &grid, Cell c)
        {
            const Point2 lo = grid.cellMin(c);
            return {lo.x + grid.cellSize(), lo.y + grid.cellSize()};
        }
    }

    bool sweptDiskHitsBlocked(const Grid &grid, Point2 a, Point2 b, double radius)
    {
        return forCellsNearSegment(grid, a, b, radius, [&](Cell c) {
            return grid.isBlocked(c) &&
                   segmentBoxDistance(a, b, grid.cellMin(c), cellMax(grid, c)) < radius - kTouchTolerance;
        });
    }

    double clearanceToBlocked(const Grid &grid, Point2 a, Point2 b, double range)
    {
        double best = range;
        forCellsNearSegment(grid, a, b, range, [&](Cell c) {
            if (grid.isBlocked(c))
                best = std::min(best, segmentBoxDistance(a, b, grid.cellMin(c), cellMax(grid, c)));
            return false;
        });
        return best;
    }
}
