#include "ompl_aatsipp/detail/SippSearch.h"

#include <algorithm>
#include <cmath>

#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kTimeEps = 1e-9;
        // Plans end before 1e9 s (about 31 years): beyond it a double no longer resolves the
        // microseconds of a turn, so later departures are treated as unreachable.
        constexpr double kMaxTime = 1e9;

        std::string cellText(Cell c) { return "(col " + std::to_string(c.col) + ", row " + std::to_string(c.row) + ")"; }
    }

    std::vector<std::pair<int, int>> neighbourhood(unsigned int k)
    {
        // Generators of the 2^k neighbourhood: each is mirrored into its four sign variants.
        static const std::pair<int, int> generators[] = {{1, 1}, {1, 2}, {2, 1}, {1, 3}, {3, 1}, {2, 3}, {3, 2}};
        const std::size_t count = k >= 5 ? 7 : k >= 4 ? 3 : k >= 3 ? 1 : 0;
        std::vector<std::pair<int, int>> moves = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        for (std::size_t g = 0; g < count; ++g)
            for (int sa : {1, -1})
                for (int sb : {1, -1})
                    moves.emplace_back(sa * generators[g].first, sb * generators[g].second);
        return moves;
    }

    SippSearch::SippSearch(const Grid &grid, SafeIntervalTable &table, const SearchOptions &options)
      : grid_(grid), table_(table), options_(options), timing_(options.timing()), moves_(neighbourhood(options.connectedness))
    {
        moveClear_.assign(grid_.numCells() * moves_.size(), -1);
    }

    double SippSearch::turnTime(double from, double to) const
    {
        return options_.planForTurns ? timing_.turnDuration(angularDistance(from, to)) : 0.0;
    }

    double SippSearch::heuristic(std::uint32_t cell) const
    {
        // Rest-to-rest durations are subadditive, so the straight line's is a lower bound.
        return timing_.moveDuration(norm(sub(grid_.center(grid_.cellOf(cell)), goalPoint_)));
    }

    bool SippSearch::moveClear(std::uint32_t cell, std::size_t move)
    {
        std::int8_t &known = moveClear_[cell * moves_.size() + move];
        if (known < 0)
        {
            const Cell a = grid_.cellOf(cell);
            const Cell b{a.col + moves_[move].first, a.row + moves_[move].second};
            known = grid_.contains(b) && !grid_.isBlocked(b) &&
                    !sweptDiskHitsBlocked(grid_, grid_.center(a), grid_.center(b), options_.radius);
        }
        return known != 0;
    }

    bool SippSearch::lineOfSight(std::uint32_t a, std::uint32_t b)
    {
        const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
        auto it = sightCache_.find(key);
        if (it != sightCache_.end())
            return it->second;
        const bool clear = !sweptDiskHitsBlocked(grid_, grid_.center(grid_.cellOf(a)), grid_.center(grid_.cellOf(b)),
                                                 options_.radius);
        sightCache_.emplace(key, clear);
        return clear;
    }

    SearchResult SippSearch::run(const SearchQuery &q, const std::function<bool()> &stop)
    {
        SearchResult result;
        nodes_.clear();
        states_.clear();
        open_ = {};
        generated_ = 0;

        const auto fail = [&](SearchOutcome o, std::string msg) {
            result.outcome = o;
            result.message = std::move(msg);
            result.generated = generated_;
            return result;
        };

        if (!grid_.contains(q.start) || grid_.isBlocked(q.start))
            return fail(SearchOutcome::InvalidStart, "start cell " + cellText(q.start) + " is outside the grid or blocked");
        if (!grid_.contains(q.goal) || grid_.isBlocked(q.goal))
            return fail(SearchOutcome::InvalidGoal, "goal cell " + cellText(q.goal) + " is outside the grid or blocked");
        const Point2 sp = grid_.center(q.start);
        if (sweptDiskHitsBlocked(grid_, sp, sp, options_.radius))
            return fail(SearchOutcome::InvalidStart, "robot of radius " + std::to_string(options_.radius) +
                                                         " m does not fit at the start cell " + cellText(q.start));
        goalPoint_ = grid_.center(q.goal);
        if (sweptDiskHitsBlocked(grid_, goalPoint_, goalPoint_, options_.radius))
            return fail(SearchOutcome::InvalidGoal, "robot of radius " + std::to_string(options_.radius) +
                                                        " m does not fit at the goal cell " + cellText(q.goal));
        goalCell_ = static_cast<std::uint32_t>(grid_.index(q.goal));
        goalHeading_ = q.goalHeading;

        const std::vector<Interval> &goalIntervals = table_.cellIntervals(q.goal);
        if (goalIntervals.empty() || std::isfinite(goalIntervals.back().end))
            return fail(SearchOutcome::NoPath, "goal cell " + cellText(q.goal) + " is occupied by a dynamic obstacle forever");

        const std::uint32_t startCell = static_cast<std::uint32_t>(grid_.index(q.start));
        const std::vector<Interval> &startIntervals = table_.cellIntervals(q.start);
        auto si = std::find_if(startIntervals.begin(), startIntervals.end(), [&](const Interval &i) {
            return i.begin <= q.startTime + kTimeEps && q.startTime <= i.end;
        });
        if (si == startIntervals.end())
            return fail(SearchOutcome::InvalidStart, "start cell " + cellText(q.start) + " is in collision with a dynamic obstacle at t = " +
                                                         std::to_string(q.startTime) + " s");
        const auto startInterval = static_cast<std::uint32_t>(si - startIntervals.begin());
        nodes_.push_back({startCell, startInterval, q.startTime, q.startHeading, q.startTime, -1, true, false, q.startTime});
        states_[static_cast<std::uint64_t>(startCell) << 32 | startInterval].push_back(0);
        open_.push({q.startTime + heuristic(startCell), q.startTime, 0});
        if (startCell == goalCell_ && !std::isfinite(si->end))
        {
            const double cost = q.startTime + (goalHeading_ ? turnTime(q.startHeading, *goalHeading_) : 0.0);
            nodes_.push_back({startCell, startInterval, q.startTime, q.startHeading, q.startTime, -1, false, true, cost});
            open_.push({cost, cost, 1});
        }

        std::uint64_t expansions = 0;
        while (!open_.empty())
        {
            if ((expansions & 31) == 0 && stop && stop())
            {
                result.expansions = expansions;
                return fail(SearchOutcome::Timeout, "termination condition reached after " + std::to_string(expansions) +
                                                        " expansions");
            }
            const QueueItem top = open_.top();
            open_.pop();
            Node &n = nodes_[top.id];
            if (n.terminal)
            {
                result.outcome = SearchOutcome::Solved;
                result.plan = extract(top.id);
                result.expansions = expansions;
                result.generated = generated_;
                return result;
            }
            if (!n.open)
                continue;
            n.open = false;
            ++expansions;

            const Node cur = n;  // nodes_ may grow below
            const Cell p = grid_.cellOf(cur.cell);
            const int parent = cur.parent;
            for (std::size_t m = 0; m < moves_.size(); ++m)
            {
                if (!moveClear(cur.cell, m))
                    continue;
                const Cell to{p.col + moves_[m].first, p.row + moves_[m].second};
                generate(top.id, to);
                if (options_.anyAngle && parent >= 0)
                {
                    const std::uint32_t pc = nodes_[parent].cell;
                    const auto toIdx = static_cast<std::uint32_t>(grid_.index(to));
                    if (pc != toIdx && lineOfSight(pc, toIdx))
                        generate(parent, to);
                }
            }
        }
        result.expansions = expansions;
        return fail(SearchOutcome::NoPath, "no path: the search space was exhausted after " + std::to_string(expansions) +
                                               " expansions");
    }

    void SippSearch::generate(int fromId, Cell to)
    {
        const Node from = nodes_[fromId];
        const Cell fc = grid_.cellOf(from.cell);
        const Point2 a = grid_.center(fc), b = grid_.center(to);
        const double D = timing_.moveDuration(norm(sub(b, a)));
        const double heading = std::atan2(b.y - a.y, b.x - a.x);
        const double earliest = from.g + turnTime(from.heading, heading);
        const double latest = table_.cellIntervals(fc)[from.interval].end;
        if (earliest > latest)
            return;
        const std::vector<Interval> &target = table_.cellIntervals(to);
        const auto toIdx = static_cast<std::uint32_t>(grid_.index(to));
        // The move's obstacles are examined once, over the window of departures every target
        // interval allows, and only for a successor that could survive dominance.
        double windowEnd = -kInf;
        for (const Interval &J : target)
            if (J.begin <= latest + D)
                windowEnd = std::max(windowEnd, std::min(latest, J.end - D));
        const std::vector<Interval> *unsafe = nullptr;
        for (std::uint32_t j = 0; j < target.size(); ++j)
        {
            const Interval &J = target[j];
            if (J.end < earliest + D)
                continue;
            if (J.begin > latest + D)
                break;
            const double lo = std::max(earliest, J.begin - D), hi = std::min(latest, J.end - D);
            if (lo > hi)
                continue;
            if (dominated(toIdx, j, heading, lo + D))
                continue;  // even without waiting it would arrive no earlier than a known state
            if (!unsafe)
                unsafe = &table_.edgeUnsafeDeparturesWithin(fc, to, lo, windowEnd);
            const double depart = SafeIntervalTable::earliestSafeDeparture(*unsafe, lo, hi);
            if (!(depart + D <= kMaxTime))
                continue;
            addSuccessor(toIdx, j, heading, depart + D, depart, fromId, !std::isfinite(J.end));
        }
    }

    void SippSearch::addSuccessor(std::uint32_t cell, std::uint32_t interval, double heading, double g, double depart,
                                  int parent, bool lastInterval)
    {
        ++generated_;
        if (cell == goalCell_ && lastInterval)
        {
            const double cost = g + (goalHeading_ ? turnTime(heading, *goalHeading_) : 0.0);
            nodes_.push_back({cell, interval, g, heading, depart, parent, false, true, cost});
            open_.push({cost, cost, static_cast<int>(nodes_.size() - 1)});
            return;
        }
        if (dominated(cell, interval, heading, g))
            return;
        std::vector<int> &same = states_[static_cast<std::uint64_t>(cell) << 32 | interval];
        same.erase(std::remove_if(same.begin(), same.end(),
                                  [&](int id) {
                                      Node &o = nodes_[id];
                                      if (o.open && o.g > g + turnTime(heading, o.heading) + kTimeEps)
                                      {
                                          o.open = false;
                                          return true;
                                      }
                                      return false;
                                  }),
                   same.end());
        const int id = static_cast<int>(nodes_.size());
        nodes_.push_back({cell, interval, g, heading, depart, parent, true, false, g});
        same.push_back(id);
        open_.push({g + heuristic(cell), g, id});
    }

    bool SippSearch::dominated(std::uint32_t cell, std::uint32_t interval, double heading, double g) const
    {
        const auto it = states_.find(static_cast<std::uint64_t>(cell) << 32 | interval);
        if (it == states_.end())
            return false;
        // Lines 13-18 of Algorithm 1: a state is dominated by one that can turn to its heading and still be earlier.
        for (int id : it->second)
            if (g >= nodes_[id].g + turnTime(nodes_[id].heading, heading) - kTimeEps)
                return true;
        return false;
    }

    Plan SippSearch::extract(int terminalId) const
    {
        std::vector<int> chain;
        for (int id = terminalId; id >= 0; id = nodes_[id].parent)
            chain.push_back(id);
        std::reverse(chain.begin(), chain.end());

        Plan plan;
        auto push = [&](std::uint32_t cell, double yaw, double t) {
            const Point2 p = grid_.center(grid_.cellOf(cell));
            plan.waypoints.push_back({t, p.x, p.y, wrapAngle(yaw)});
        };
        const Node &root = nodes_[chain.front()];
        push(root.cell, root.heading, root.g);
        for (std::size_t i = 1; i < chain.size(); ++i)
        {
            const Node &prev = nodes_[chain[i - 1]], &n = nodes_[chain[i]];
            double t = prev.g;
            if (angularDistance(prev.heading, n.heading) > 1e-12)
            {
                t += turnTime(prev.heading, n.heading);
                push(prev.cell, n.heading, t);
            }
            if (n.depart > t + 1e-12)
                push(prev.cell, n.heading, n.depart);
            push(n.cell, n.heading, n.g);
        }
        const Node &last = nodes_[chain.back()];
        if (goalHeading_ && angularDistance(last.heading, *goalHeading_) > 1e-12)
            push(last.cell, *goalHeading_, last.cost);
        return plan;
    }

    std::vector<SippSearch::Visited> SippSearch::visited() const
    {
        std::vector<Visited> out;
        out.reserve(nodes_.size());
        for (const Node &n : nodes_)
        {
            const Point2 p = grid_.center(grid_.cellOf(n.cell));
            out.push_back({{n.g, p.x, p.y, wrapAngle(n.heading)}, n.parent});
        }
        return out;
    }
}
