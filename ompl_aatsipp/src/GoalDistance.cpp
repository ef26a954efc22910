#include "ompl_aatsipp/detail/GoalDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        // Settling cells between two polls of the stop condition.
        constexpr std::size_t kPollEvery = 1024;
        constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    }

    GoalDistance::GoalDistance(const Grid &grid, double robotRadius) : grid_(grid)
    {
        // A disk wider than half a cell's diagonal cannot pass a blocked cell's corner
        // diagonally (see the header); 1e-9 m below the radius touching is still allowed.
        noCornerCutting_ = robotRadius - 1e-9 > grid_.cellSize() * std::sqrt(2.0) / 4.0 * (1.0 + 1e-9);
        // Step weights (in cells) for a move of slope t = dr / dc <= 1 whose Bresenham steps
        // are paired into knight steps (see the header): for t <= 1/2 the decomposition costs
        // (1 - 2t) orth + t knight, for t >= 1/2 (1 - t) knight + (2t - 1) diag, and both must
        // stay below the move's length sqrt(1 + t^2). Orth and knight are the tangent of
        // sqrt(1 + t^2) at the direction halfway between theirs (beta, half the angle of
        // (2, 1)); diag is the largest for which the line from the knight's point (1/2,
        // knight / 2) stays below the curve on [1/2, 1]: the tangent from that point, whose
        // point of contact is found by bisection (the curve is convex, so it is unique).
        const double beta = std::atan(0.5) / 2.0;
        const double orth = std::cos(beta), knight = 2.0 * std::cos(beta) + std::sin(beta);
        const auto f = [](double t) { return std::sqrt(1.0 + t * t); };
        const auto df = [&](double t) { return t / f(t); };
        // f(t) - f'(t) (t - 1/2) - knight / 2 decreases on [1/2, 1]; its root is the point of contact.
        const auto gap = [&](double t) { return f(t) - df(t) * (t - 0.5) - knight / 2.0; };
        double diag = std::sqrt(2.0);
        if (gap(1.0) < 0.0)
        {
            double lo = 0.5, hi = 1.0;
            for (int i = 0; i < 100; ++i)
            {
                const double mid = 0.5 * (lo + hi);
                (gap(mid) > 0.0 ? lo : hi) = mid;
            }
            diag = knight / 2.0 + df(lo) / 2.0;
        }
        // Slightly shortened steps: rounding must not turn the bound into an overestimate.
        const double shrink = 1.0 - 1e-9;
        orth_ = grid_.cellSize() * orth * shrink;
        diag_ = grid_.cellSize() * diag * shrink;
        knight_ = grid_.cellSize() * knight * shrink;
        // No step is shorter than cos(beta) times its offset, so no path is: the straight line
        // scaled by it is a consistent estimate of the grid distance.
        estimate_ = grid_.cellSize() * orth * shrink * shrink;
        stamp_.assign(grid_.numCells(), 0);
        dist_.assign(grid_.numCells(), kInf);
        state_.assign(grid_.numCells(), 0);
    }

    double GoalDistance::estimate(std::uint32_t a, std::uint32_t b) const
    {
        const auto W = static_cast<std::uint32_t>(grid_.width());
        const double dc = static_cast<double>(a % W) - static_cast<double>(b % W);
        const double dr = static_cast<double>(a / W) - static_cast<double>(b / W);
        return estimate_ * std::sqrt(dc * dc + dr * dr);
    }

    void GoalDistance::reset(Cell start, Cell goal, const std::vector<std::uint32_t> &removed, std::function<bool()> stop)
    {
        if (++query_ == 0)
        {
            std::fill(stamp_.begin(), stamp_.end(), 0);
            query_ = 1;
        }
        open_ = {};
        stop_ = std::move(stop);
        stopped_ = false;
        settled_ = 0;
        start_ = static_cast<std::uint32_t>(grid_.index(start));
        const auto touch = [&](std::uint32_t c, std::uint8_t s, double d) {
            stamp_[c] = query_;
            state_[c] = s;
            dist_[c] = d;
        };
        for (std::uint32_t c : removed)
            touch(c, 3, kInf);
        const auto g = static_cast<std::uint32_t>(grid_.index(goal));
        touch(g, 1, 0.0);
        open_.push({estimate(g, start_), g});
    }

    double GoalDistance::distance(std::uint32_t cell)
    {
        if (stamp_[cell] == query_ && state_[cell] >= 2)
            return dist_[cell];
        if (stopped_)
            return 0.0;
        const int W = grid_.width(), H = grid_.height();
        // Resume the search from the goal until the cell is settled. Its key is the distance
        // plus the scaled straight line to the start, a consistent estimate, so a settled cell's
        // distance is exact.
        while (!open_.empty())
        {
            const double key = open_.top().first;
            const std::uint32_t c = open_.top().second;  // a plain variable: the lambdas below capture it
            open_.pop();
            if (state_[c] == 2 || key > dist_[c] + estimate(c, start_) + 1e-9)
                continue;  // an outdated entry
            state_[c] = 2;
            if (++settled_ % kPollEvery == 0 && stop_ && stop_())
            {
                stopped_ = true;
                return 0.0;
            }
            const int col = static_cast<int>(c % W), row = static_cast<int>(c / W);
            // A usable cell: inside the grid, neither blocked nor removed; kNone otherwise.
            const auto usable = [&](int nc, int nr) -> std::uint32_t {
                if (nc < 0 || nr < 0 || nc >= W || nr >= H)
                    return kNone;
                const auto n = static_cast<std::uint32_t>(nr * W + nc);
                if (stamp_[n] != query_)
                {
                    stamp_[n] = query_;
                    state_[n] = grid_.isBlocked(grid_.cellOf(n)) ? 3 : 0;
                    dist_[n] = kInf;
                }
                return state_[n] == 3 ? kNone : n;
            };
            const auto relax = [&](std::uint32_t n, double w) {
                if (n == kNone || state_[n] >= 2)
                    return;
                const double nd = dist_[c] + w;
                if (nd < dist_[n])
                {
                    dist_[n] = nd;
                    state_[n] = 1;
                    open_.push({nd + estimate(n, start_), n});
                }
            };
            // Not blocked (removed cells bar only the robot's centre, blocked ones its disk).
            const auto open = [&](int nc, int nr) {
                return nc >= 0 && nr >= 0 && nc < W && nr < H && !grid_.isBlocked(Cell{nc, nr});
            };
            // A diagonal step from (col + ac, row + ar) by (sx, sy): with corner cutting barred,
            // both cells beside it must be open.
            const auto diagonalFrom = [&](int ac, int ar, int sx, int sy) {
                return !noCornerCutting_ || (open(col + ac + sx, row + ar) && open(col + ac, row + ar + sy));
            };
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc)
                {
                    if (dc == 0 && dr == 0)
                        continue;
                    if (dc != 0 && dr != 0 && !diagonalFrom(0, 0, dc, dr))
                        continue;
                    relax(usable(col + dc, row + dr), dc != 0 && dr != 0 ? diag_ : orth_);
                }
            // Knight steps, (2, 1) in its eight orientations: a move's Bresenham line makes them
            // as a step along the long axis then a diagonal one, or the other way round; the cell
            // between must be usable and the diagonal step allowed.
            for (int sx : {-1, 1})
                for (int sy : {-1, 1})
                    for (int longRows = 0; longRows < 2; ++longRows)
                    {
                        const int dc = longRows ? sx : 2 * sx, dr = longRows ? 2 * sy : sy;
                        const std::uint32_t n = usable(col + dc, row + dr);
                        if (n == kNone || state_[n] >= 2)
                            continue;
                        const int ac = longRows ? 0 : sx, ar = longRows ? sy : 0;  // one step along the long axis
                        const bool straightFirst = usable(col + ac, row + ar) != kNone && diagonalFrom(ac, ar, sx, sy);
                        const bool diagonalFirst = usable(col + sx, row + sy) != kNone && diagonalFrom(0, 0, sx, sy);
                        if (straightFirst || diagonalFirst)
                            relax(n, knight_);
                    }
            if (c == cell)
                return dist_[c];
        }
        // Not reachable from the goal.
        if (stamp_[cell] != query_)
        {
            stamp_[cell] = query_;
            dist_[cell] = kInf;
        }
        state_[cell] = 2;
        return kInf;
    }
}
