#include "ompl_aatsipp/detail/Geometry.h"

#include <cmath>
#include <limits>

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr double kTouchTolerance = 1e-9;
    }

    bool sweptDiskHitsBlocked(const Grid &grid, Point2 a, Point2 b, double radius)
    {
        return forEachCellNear(grid, a, b, radius, [&](Cell c) {
            return grid.isBlocked(c) &&
                   segmentBoxDistance(a, b, grid.cellMin(c), cellMax(grid, c)) < radius - kTouchTolerance;
        });
    }

    double clearanceToBlocked(const Grid &grid, Point2 a, Point2 b, double range)
    {
        double best = range;
        forEachCellNear(grid, a, b, range, [&](Cell c) {
            if (grid.isBlocked(c))
                best = std::min(best, segmentBoxDistance(a, b, grid.cellMin(c), cellMax(grid, c)));
            return false;
        });
        return best;
    }
}
