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
    }

    GoalDistance::GoalDistance(const Grid &grid) : grid_(grid)
    {
        // Slightly shortened steps: rounding must not turn the bound into an overestimate.
        const double shrink = 1.0 - 1e-9;
        orth_ = grid_.cellSize() * std::cos(M_PI / 8.0) * shrink;
        diag_ = grid_.cellSize() * (std::cos(M_PI / 8.0) + std::sin(M_PI / 8.0)) * shrink;
        stamp_.assign(grid_.numCells(), 0);
        dist_.assign(grid_.numCells(), kInf);
        state_.assign(grid_.numCells(), 0);
    }

    double GoalDistance::octile(std::uint32_t a, std::uint32_t b) const
    {
        const auto W = static_cast<std::uint32_t>(grid_.width());
        const int dc = std::abs(static_cast<int>(a % W) - static_cast<int>(b % W));
        const int dr = std::abs(static_cast<int>(a / W) - static_cast<int>(b / W));
        return orth_ * std::abs(dc - dr) + diag_ * std::min(dc, dr);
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
        open_.push({octile(g, start_), g});
    }

    double GoalDistance::distance(std::uint32_t cell)
    {
        if (stamp_[cell] == query_ && state_[cell] >= 2)
            return dist_[cell];
        if (stopped_)
            return 0.0;
        const int W = grid_.width(), H = grid_.height();
        // Resume the search from the goal until the cell is settled. Its key is the distance
        // plus the octile distance to the start, a consistent estimate, so a settled cell's
        // distance is exact.
        while (!open_.empty())
        {
            const auto [key, c] = open_.top();
            open_.pop();
            if (state_[c] == 2 || key > dist_[c] + octile(c, start_) + 1e-9)
                continue;  // an outdated entry
            state_[c] = 2;
            if (++settled_ % kPollEvery == 0 && stop_ && stop_())
            {
                stopped_ = true;
                return 0.0;
            }
            const int col = static_cast<int>(c % W), row = static_cast<int>(c / W);
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc)
                {
                    const int nc = col + dc, nr = row + dr;
                    if ((dc == 0 && dr == 0) || nc < 0 || nr < 0 || nc >= W || nr >= H)
                        continue;
                    const auto n = static_cast<std::uint32_t>(nr * W + nc);
                    if (stamp_[n] != query_)
                    {
                        stamp_[n] = query_;
                        state_[n] = grid_.isBlocked(grid_.cellOf(n)) ? 3 : 0;
                        dist_[n] = kInf;
                    }
                    if (state_[n] >= 2)
                        continue;
                    const double nd = dist_[c] + (dc != 0 && dr != 0 ? diag_ : orth_);
                    if (nd < dist_[n])
                    {
                        dist_[n] = nd;
                        state_[n] = 1;
                        open_.push({nd + octile(n, start_), n});
                    }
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
