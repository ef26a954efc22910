#include "CoveredCells.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::detail
{
    void permanentlyCoveredCells(const ObstacleIndex &index, std::vector<std::pair<std::uint32_t, double>> &covered)
    {
        const Grid &grid = index.grid();
        covered.clear();
        // Only the obstacles' last rests (and reservations without end) stay for ever: a list
        // of them, not a pass over every section.
        for (const std::uint32_t id : index.restingForever())
        {
            const ObstacleSection &s = index.section(id);
            // The box is convex: it lies inside the open disk when its farthest corner does. A cell
            // k cells away (in columns or rows) from the one holding the centre has its farthest
            // corner at least k cells away, so only k < R / cell size can be covered.
            const double r2 = (s.Rplain - 1e-9) * (s.Rplain - 1e-9);
            const Cell own = grid.cellAt(s.a);
            const int reach = static_cast<int>(std::ceil(s.Rplain / grid.cellSize())) - 1;
            for (int dr = -reach; dr <= reach; ++dr)
                for (int dc = -reach; dc <= reach; ++dc)
                {
                    const Cell c{own.col + dc, own.row + dr};
                    if (!grid.contains(c))
                        continue;
                    const Point2 lo = grid.cellMin(c), hi = cellMax(grid, c);
                    const double dx = std::max(std::abs(lo.x - s.a.x), std::abs(hi.x - s.a.x));
                    const double dy = std::max(std::abs(lo.y - s.a.y), std::abs(hi.y - s.a.y));
                    if (dx * dx + dy * dy < r2)
                        covered.emplace_back(static_cast<std::uint32_t>(grid.index(c)), s.t0);
                }
        }
        // One entry per cell, with the earliest time.
        std::sort(covered.begin(), covered.end());
        covered.erase(
            std::unique(covered.begin(), covered.end(), [](const auto &x, const auto &y) { return x.first == y.first; }),
            covered.end());
    }
}
