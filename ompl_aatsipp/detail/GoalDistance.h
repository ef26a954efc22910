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
     * the search's heuristic: the distance to the goal on a grid of the cells that are not
     * blocked (nor covered for ever, from the query's start, by a resting obstacle), with
     * orthogonal, diagonal and knight steps ((2, 1) in its eight orientations).
     *
     * Why it is a lower bound: a straight move between two cell centres passes through every cell
     * of its Bresenham line (at each column the line lies inside the cell the digital line picks),
     * and none of those can be blocked (the robot's disk would overlap it) or covered (the robot's
     * centre would be inside the obstacle). For a move of dc >= dr cells that cell path has
     * dc - dr orthogonal and dr diagonal steps. When dr <= dc / 2 no two diagonal steps are
     * adjacent, and each pairs with an orthogonal neighbour into a knight step (dr knights and
     * dc - 2 dr orthogonal steps); when dr >= dc / 2 the orthogonal steps pair with diagonal ones
     * (dc - dr knights, 2 dr - dc diagonals). The step weights keep either decomposition no longer
     * than the move: orthogonal cos(beta) and knight 2 cos(beta) + sin(beta) are the tangent of
     * the length sqrt(1 + t^2) (t = dr / dc) at beta, half the angle of (2, 1); the diagonal
     * weight is the largest for which the second decomposition stays below it too (about 0.996
     * sqrt 2). No direction is shortened by more than 1 - cos(beta) = 2.7 %.
     *
     * A robot wider than a quarter of a cell's diagonal (radius > cell * sqrt(2) / 4) cannot cut
     * a blocked cell's corner: where the Bresenham line steps diagonally it crosses the row
     * boundary less than half a cell from the corner between the two cells beside the step, so
     * both lie within sqrt(2) / 4 cell of the line and must be free. Then a diagonal step needs
     * both cells beside it open, and a knight step the cells its decomposition passes.
     * Summed over a path's moves, the grid distance bounds the path's length, and being a
     * distance it is consistent.
     *
     * Distances are computed on demand (Reverse Resumable A*: a search from the goal towards the
     * start, resumed until the cell asked for is settled), so a query pays for the part of the map
     * its search looks at, not for the whole grid.
     */
    class GoalDistance
    {
    public:
        /** @param robotRadius m, the disk's: above a quarter of a cell's diagonal, no move cuts a blocked cell's corner. */
        explicit GoalDistance(const Grid &grid, double robotRadius = 0.0);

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
        /** A consistent lower bound on the grid distance between two cells (the scaled straight line). */
        double estimate(std::uint32_t a, std::uint32_t b) const;

        const Grid &grid_;
        double orth_ = 0.0, diag_ = 0.0, knight_ = 0.0, estimate_ = 0.0;
        bool noCornerCutting_ = false;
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
