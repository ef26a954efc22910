#ifndef OMPL_AATSIPP_DETAIL_GOAL_DISTANCE_H
#define OMPL_AATSIPP_DETAIL_GOAL_DISTANCE_H

#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    /**
     * Lower bounds on the length of any collision-free path from a cell centre to the goal, for
     * the search's heuristic: the distance to the goal on the 8-connected grid of the cells that
     * are not blocked (nor covered for ever, from the query's start, by a resting obstacle).
     *
     * Why it is a lower bound: a straight move between two cell centres passes through every cell
     * of its Bresenham line (at each column the line lies inside the cell the digital line picks),
     * and none of those can be blocked (the robot's disk would overlap it) or covered (the robot's
     * centre would be inside the obstacle). That cell path has (dc - dr) orthogonal and dr
     * diagonal steps for a move of dc >= dr cells; with step weights cos(pi/8) and
     * cos(pi/8) + sin(pi/8) (the tangent of sqrt(1 + x^2) at x = tan(pi/8)) it is never longer
     * than the move. Summed over a path's moves, the grid distance bounds the path's length, and
     * being a distance it is consistent.
     *
     * Distances are computed on demand (Reverse Resumable A*: a search from the goal towards the
     * start, resumed until the cell asked for is settled), so a query pays for the part of the map
     * its search looks at, not for the whole grid.
     */
    class GoalDistance
    {
    public:
        explicit GoalDistance(const Grid &grid);

        /**
         * Starts a query from `start` to `goal`; `removed` lists cells treated as walls. `stop`
         * is polled while settling cells: once it says stop, distance() answers 0 (still a bound).
         */
        void reset(Cell start, Cell goal, const std::vector<std::uint32_t> &removed, std::function<bool()> stop);

        /** Lower bound (m) on the length of a path from the cell's centre to the goal's; +inf if none exists. */
        double distance(std::uint32_t cell);

        /** Cells settled in this query. */
        std::size_t settled() const { return settled_; }

    private:
        double octile(std::uint32_t a, std::uint32_t b) const;

        const Grid &grid_;
        double orth_ = 0.0, diag_ = 0.0;
        std::uint32_t start_ = 0;
        std::vector<std::uint32_t> stamp_;  // cell data valid when stamp == query_
        std::uint32_t query_ = 0;
        std::vector<double> dist_;
        std::vector<std::uint8_t> state_;   // 0 unseen, 1 open, 2 settled, 3 removed
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> open_;
        std::function<bool()> stop_;
        bool stopped_ = false;
        std::size_t settled_ = 0;
    };
}

#endif
