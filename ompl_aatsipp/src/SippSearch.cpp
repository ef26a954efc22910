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
        constexpr std::size_t kMaxCachedSights = std::size_t{1} << 22;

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
      : grid_(grid), table_(table), options_(options), timing_(options.timing()), moves_(neighbourhood(options.connectedness)),
        goalDistance_(grid, options.radius)
    {
        moveClear_.assign(grid_.numCells() * moves_.size(), -1);
        nearSight_.assign(grid_.numCells(), 0);
        cellHeads_.assign(grid_.numCells(), -1);
    }

    double SippSearch::moveHeading(Cell from, Cell to, Point2 a, Point2 b)
    {
        constexpr int n = 2 * kHeadingReach + 1;
        // atan2 of the offset in cells (rows grow downwards), made once for all searches.
        static const std::vector<double> headings = [] {
            std::vector<double> h(static_cast<std::size_t>(n * n));
            for (int dc = -kHeadingReach; dc <= kHeadingReach; ++dc)
                for (int dr = -kHeadingReach; dr <= kHeadingReach; ++dr)
                    h[static_cast<std::size_t>((dc + kHeadingReach) * n + dr + kHeadingReach)] = std::atan2(-dr, dc);
            return h;
        }();
        const int dc = to.col - from.col, dr = to.row - from.row;
        if (std::abs(dc) > kHeadingReach || std::abs(dr) > kHeadingReach)
            return std::atan2(b.y - a.y, b.x - a.x);
        return headings[static_cast<std::size_t>((dc + kHeadingReach) * n + dr + kHeadingReach)];
    }

    double SippSearch::turnTime(double from, double to) const
    {
        return options_.planForTurns ? timing_.turnDuration(angularDistance(from, to)) : 0.0;
    }

    double SippSearch::heuristic(std::uint32_t cell)
    {
        // Rest-to-rest durations are subadditive and increasing, so the duration of one move as
        // long as a lower bound on the path's length is a lower bound on the time.
        double d = norm(sub(grid_.center(grid_.cellOf(cell)), goalPoint_));
        if (options_.gridHeuristic)
            d = std::max(d, goalDistance_.distance(cell));
        return std::isfinite(d) ? timing_.moveDuration(d) : d;
    }

    void SippSearch::push(double g, double h, int id)
    {
        const bool atGoal = id >= 0 ? nodes_[id].cell == goalCell_ : candidates_[-id - 1].cell == goalCell_;
        const double f = std::max(g + h, goalFree_);
        if (atGoal)
            pushItem({f, -kInf, h, id});
        else if (greedy_)
            pushItem({f, h, g + h, id});
        else
            pushItem({f, g + h, h, id});
        if (focal_)
            pushFocal({h, f, id});
    }

    void SippSearch::pushItem(const QueueItem &item)
    {
        open_.push_back(item);
        std::push_heap(open_.begin(), open_.end(), std::less<QueueItem>());
    }

    bool SippSearch::stale(int id) const
    {
        // Terminal nodes are never open: the incumbent stands for them.
        return id >= 0 ? !nodes_[static_cast<std::size_t>(id)].open : candidates_[static_cast<std::size_t>(-id - 1)].from < 0;
    }

    void SippSearch::pushFocal(const FocalItem &item)
    {
        if (item.f <= focalBound_)
        {
            focalQueue_.push_back(item);
            std::push_heap(focalQueue_.begin(), focalQueue_.end(), NearerGoal());
        }
    }

    void SippSearch::useFocalOrder(double bound)
    {
        // The open entries within the window at the dive's start, in one pass; later ones join
        // as they are queued. Entries the window reaches only as the least key rises are left to
        // the queue's order: the dive is a look ahead, the bound does not rest on it.
        focal_ = true;
        focalBound_ = bound;
        focalQueue_.clear();
        for (const QueueItem &item : open_)
            if (item.f <= bound && !stale(item.id))  // the heuristic: the order (greedy, at the goal) or the second key (A*)
                focalQueue_.push_back({greedy_ && item.order != -kInf ? item.order : item.second, item.f, item.id});
        std::make_heap(focalQueue_.begin(), focalQueue_.end(), NearerGoal());
    }

    void SippSearch::endFocalOrder()
    {
        focal_ = false;
        focalQueue_.clear();
    }

    void SippSearch::useAStarOrder()
    {
        greedy_ = false;
        for (QueueItem &item : open_)
            if (item.order != -kInf)
                std::swap(item.order, item.second);
        std::make_heap(open_.begin(), open_.end(), std::less<QueueItem>());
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
        // Most shortcuts span a few cells (the parent next to the state, the target next to it):
        // those answers sit in an array by the lower cell index and the offset to the higher
        // (a later row, or the same row and a later column), the rest in the map.
        // Computed once per pair, in the order of the first query.
        const auto clear = [&] {
            return !sweptDiskHitsBlocked(grid_, grid_.center(grid_.cellOf(a)), grid_.center(grid_.cellOf(b)), options_.radius);
        };
        const Cell lo = grid_.cellOf(std::min(a, b)), hi = grid_.cellOf(std::max(a, b));
        const int dc = hi.col - lo.col, dr = hi.row - lo.row;
        if (std::abs(dc) <= kSightReach && dr <= kSightReach && (dr > 0 || dc > 0))
        {
            const int offset = dr == 0 ? dc - 1 : kSightReach + (dr - 1) * (2 * kSightReach + 1) + dc + kSightReach;
            std::uint64_t &word = nearSight_[std::min(a, b)];
            const unsigned shift = 2u * static_cast<unsigned>(offset);
            std::uint64_t known = (word >> shift) & 3u;  // 0 unknown, 1 blocked, 2 clear
            if (known == 0)
            {
                known = clear() ? 2 : 1;
                word |= known << shift;
            }
            return known == 2;
        }
        const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 | std::max(a, b);
        bool inserted;
        std::uint8_t &known = sightCache_.findOrInsert(key, 0, inserted);
        if (inserted)
            known = clear() ? 1 : 0;
        return known != 0;
    }

    SearchResult SippSearch::run(const SearchQuery &q, const std::function<bool()> &stop)
    {
        SearchResult result;
        nodes_.clear();
        candidates_.clear();
        // Line-of-sight answers stay valid across queries (the map does not change); bounded.
        if (sightCache_.size() > kMaxCachedSights)
            sightCache_.clear();
        for (std::uint32_t c : touchedCells_)
            cellHeads_[c] = -1;
        touchedCells_.clear();
        stateHeads_.clear();
        open_.clear();
        endFocalOrder();
        nextDive_ = options_.relativeToleranceAfter;
        incumbent_ = -1;
        greedy_ = options_.greedyTieExpansions > 0;
        generated_ = 0;
        evaluated_ = 0;

        const auto fail = [&](SearchOutcome o, std::string msg) {
            result.outcome = o;
            result.message = std::move(msg);
            result.generated = generated_;
            result.evaluatedMoves = evaluated_;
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
        nodes_.push_back({startCell, startInterval, q.startTime, q.startHeading, q.startTime, -1, -1, true, false, false,
                          q.startTime});
        stateHeadSlot(startCell, startInterval) = 0;
        if (options_.gridHeuristic)
        {
            std::vector<std::uint32_t> covered;  // by a resting obstacle from the start on, for ever
            for (const auto &[cell, since] : table_.permanentlyCoveredCells())
                if (since <= q.startTime)
                    covered.push_back(cell);
            goalDistance_.reset(q.start, q.goal, covered, stop);
        }
        // The plan must end at rest in the goal's last safe interval, so no arrival is earlier
        // than its start: with the heuristic, f = max(g + h, goalFree_), both lower bounds.
        goalFree_ = goalIntervals.back().begin;
        const double h0 = heuristic(startCell);
        if (!std::isfinite(h0))
            return fail(SearchOutcome::NoPath, "no path: blocked cells (or obstacles resting for ever) separate the start cell " +
                                                   cellText(q.start) + " from the goal cell " + cellText(q.goal));
        {
            // The greedy phase must at least walk to the goal: on a long query it gets a few
            // expansions for every cell of the shortest way.
            double cells = norm(sub(sp, goalPoint_));
            if (options_.gridHeuristic)
                cells = std::max(cells, goalDistance_.distance(startCell));
            cells /= grid_.cellSize();
            const double perCell = options_.greedyTieExpansionsPerCell * cells;  // a count; NaN or negative = none
            greedyBudget_ = std::max<std::uint64_t>(options_.greedyTieExpansions,
                                                    perCell > 0.0 ? static_cast<std::uint64_t>(std::min(perCell, 1e18)) : 0);
        }
        push(q.startTime, h0, 0);
        if (startCell == goalCell_ && !std::isfinite(si->end))
        {
            const double cost = q.startTime + (goalHeading_ ? turnTime(q.startHeading, *goalHeading_) : 0.0);
            nodes_.push_back({startCell, startInterval, q.startTime, q.startHeading, q.startTime, -1, -1, false, false, true,
                              cost});
            pushItem({cost, -kInf, 0.0, 1});
            incumbent_ = 1;
        }

        std::uint64_t expansions = 0;
        const auto solved = [&](int id) {
            result.outcome = SearchOutcome::Solved;
            result.plan = extract(id);
            result.expansions = expansions;
            result.generated = generated_;
            result.evaluatedMoves = evaluated_;
            return result;
        };
        while (!open_.empty())
        {
            if ((expansions & 31) == 0 && stop && stop())
            {
                result.expansions = expansions;
                return fail(SearchOutcome::Timeout, "termination condition reached after " + std::to_string(expansions) +
                                                        " expansions");
            }
            if (greedy_ && expansions >= greedyBudget_)
                useAStarOrder();
            const double relative = expansions >= options_.relativeToleranceAfter ? options_.relativeArrivalTolerance : 0.0;
            // Every plan not found yet arrives no earlier than the least key: a plan already
            // found within the tolerance of it is returned now.
            const auto tolerance = [&](double least) { return std::max(options_.arrivalTolerance, relative * (least - q.startTime)); };
            const auto incumbentWithin = [&](double least) {
                return incumbent_ >= 0 && nodes_[incumbent_].cost <= least + tolerance(least) + kTimeEps;
            };
            int id;
            if (!focal_ && options_.diveWindow > 0.0 && relative > 0.0 && expansions >= nextDive_)
            {
                // A focal dive: for a stretch of expansions, the open state nearest the goal
                // among those whose key lies within the dive's window above the least, so that a
                // plan within the bound turns up without expanding every state below it first.
                // Between dives the queue's order raises the least key, which moves the next
                // dive's window up. The next dive starts three dive lengths after this one's start,
                // so the dives take at most a third of the expansions.
                diveLeft_ = std::max<std::uint64_t>(kMinDive, expansions / 4);
                nextDive_ = expansions + 3 * diveLeft_;
                diveLeast_ = kInf;
                diveStall_ = 0;
                focal_ = true;  // the focal queue is made once the least key is known, below
                focalBound_ = kInf;
            }
            if (focal_)
            {
                // The least key of the open entries bounds every plan not found yet.
                while (!open_.empty() && stale(open_.front().id))
                {
                    std::pop_heap(open_.begin(), open_.end(), std::less<QueueItem>());
                    open_.pop_back();
                }
                if (open_.empty())
                    break;
                const double least = open_.front().f;
                if (incumbentWithin(least))
                    return solved(incumbent_);
                const double bound = least + std::min(options_.diveWindow, tolerance(least));
                if (focalBound_ == kInf)
                    useFocalOrder(bound);
                else
                    focalBound_ = std::max(focalBound_, bound);
                while (!focalQueue_.empty() && stale(focalQueue_.front().id))
                {
                    std::pop_heap(focalQueue_.begin(), focalQueue_.end(), NearerGoal());
                    focalQueue_.pop_back();
                }
                // The least open entry lies within the bound, so the focal queue holds it at least.
                id = focalQueue_.empty() ? open_.front().id : focalQueue_.front().id;
                if (id >= 0)
                {
                    const double h = focalQueue_.empty() ? 0.0 : focalQueue_.front().h;
                    if (h < diveLeast_)
                    {
                        diveLeast_ = h;
                        diveStall_ = 0;
                    }
                    // A dive that comes no nearer the goal for a while is among the states that
                    // wait for the goal to free: the queue's order goes on from there.
                    if (--diveLeft_ == 0 || ++diveStall_ > kDiveStall)
                        endFocalOrder();
                }
            }
            else
            {
                std::pop_heap(open_.begin(), open_.end(), std::less<QueueItem>());
                const QueueItem top = open_.back();
                open_.pop_back();
                id = top.id;
                if (incumbentWithin(top.f))
                    id = incumbent_;
                else if (id < 0 && stale(id))
                    continue;  // evaluated in a dive
            }
            if (id < 0)
            {
                evaluate(candidates_[static_cast<std::size_t>(-id - 1)]);
                continue;
            }
            Node &n = nodes_[id];
            if (n.terminal)
                return solved(id);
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
                generate(id, to);
                if (options_.anyAngle && parent >= 0)
                {
                    const std::uint32_t pc = nodes_[parent].cell;
                    const auto toIdx = static_cast<std::uint32_t>(grid_.index(to));
                    if (pc != toIdx && lineOfSight(pc, toIdx))
                        generate(parent, to);
                }
            }
            if (options_.anyAngle)
                shootAtGoal(id, p);
        }
        // A dive drops the entries of terminal nodes from the queue (the incumbent stands for them):
        // with nothing else left the incumbent is the best plan.
        if (incumbent_ >= 0)
            return solved(incumbent_);
        result.expansions = expansions;
        return fail(SearchOutcome::NoPath, "no path: the search space was exhausted after " + std::to_string(expansions) +
                                               " expansions");
    }

    void SippSearch::shootAtGoal(int id, Cell from)
    {
        // A shortcut reaches a cell only through a state at its neighbour. When every neighbour of
        // the goal is taken for good (obstacles parked beside it) while a straight move into it
        // from a little farther stays clear, no state leads there: the goal is reached from
        // within kGoalShotReach cells directly, as a move of the any-angle search.
        const Cell g = grid_.cellOf(goalCell_);
        const int dc = g.col - from.col, dr = g.row - from.row;
        if (std::max(std::abs(dc), std::abs(dr)) > kGoalShotReach || (dc == 0 && dr == 0))
            return;
        for (const auto &m : moves_)
            if (m.first == dc && m.second == dr)
                return;  // a neighbour move, generated already
        if (lineOfSight(nodes_[id].cell, goalCell_))
            generate(id, g);
        // And from the parent, as the shortcuts to the neighbours are made.
        const int parent = nodes_[id].parent;
        if (parent >= 0 && nodes_[parent].cell != goalCell_ && lineOfSight(nodes_[parent].cell, goalCell_))
            generate(parent, g);
    }

    void SippSearch::generate(int fromId, Cell to)
    {
        const Node &from = nodes_[fromId];
        const Cell fc = grid_.cellOf(from.cell);
        const Point2 a = grid_.center(fc), b = grid_.center(to);
        const double D = timing_.moveDuration(norm(sub(b, a)));
        const double heading = moveHeading(fc, to, a, b);
        const double earliest = from.g + turnTime(from.heading, heading);
        // Times within kTimeEps of an interval's end still meet it: the rounding of a touch.
        const double latest = table_.cellIntervals(fc)[from.interval].end;
        if (earliest > latest + kTimeEps)
            return;
        const std::vector<Interval> &target = table_.cellIntervals(to);
        const auto toIdx = static_cast<std::uint32_t>(grid_.index(to));
        double h = -1.0;  // the target's heuristic, computed once, for the first interval that needs it
        for (std::uint32_t j = 0; j < target.size(); ++j)
        {
            const Interval &J = target[j];
            if (J.end + kTimeEps < earliest + D)
                continue;
            if (J.begin > latest + D)
                break;
            const double lo = std::max(earliest, J.begin - D), hi = std::min(latest, J.end - D);
            if (lo > hi + kTimeEps || !(lo + D <= kMaxTime))
                continue;
            if (dominated(toIdx, j, heading, lo + D))
                continue;  // even without waiting it would arrive no earlier than a known state
            // Queued with its arrival if no obstacle were in the way; the move is checked when it
            // comes to the top (evaluate), so successors the search never reaches cost nothing.
            if (h < 0.0)
                h = heuristic(toIdx);
            if (!std::isfinite(h))
                return;  // the goal cannot be reached from there any more
            const int id = -static_cast<int>(candidates_.size()) - 1;
            candidates_.push_back({fromId, toIdx, j, lo});
            push(lo + D, h, id);
        }
    }

    void SippSearch::evaluate(Candidate &candidate)
    {
        const Candidate c = candidate;
        candidate.from = -1;
        // The same values generate() computed, from the same inputs.
        const Node &from = nodes_[c.from];
        const Cell fc = grid_.cellOf(from.cell), tc = grid_.cellOf(c.cell);
        const Point2 a = grid_.center(fc), b = grid_.center(tc);
        const double D = timing_.moveDuration(norm(sub(b, a)));
        const double heading = moveHeading(fc, tc, a, b);
        // Another state may have reached the target since the candidate was queued.
        if (dominated(c.cell, c.interval, heading, c.lo + D))
            return;
        ++evaluated_;
        const Interval &J = table_.cellIntervals(tc)[c.interval];
        const double hi = std::max(c.lo, std::min(table_.cellIntervals(fc)[from.interval].end, J.end - D));
        const double depart = table_.earliestSafeDeparture(fc, tc, c.lo, hi);
        if (!(depart + D <= kMaxTime))
            return;
        addSuccessor(c.cell, c.interval, heading, depart + D, depart, c.from, !std::isfinite(J.end));
    }

    void SippSearch::addSuccessor(std::uint32_t cell, std::uint32_t interval, double heading, double g, double depart,
                                  int parent, bool lastInterval)
    {
        ++generated_;
        if (cell == goalCell_ && lastInterval)
        {
            const double cost = g + (goalHeading_ ? turnTime(heading, *goalHeading_) : 0.0);
            const int id = static_cast<int>(nodes_.size());
            nodes_.push_back({cell, interval, g, heading, depart, parent, -1, false, false, true, cost});
            pushItem({cost, -kInf, 0.0, id});
            if (incumbent_ < 0 || cost < nodes_[incumbent_].cost)
                incumbent_ = id;
            return;
        }
        if (dominated(cell, interval, heading, g))
            return;
        const double h = heuristic(cell);
        if (!std::isfinite(h))
            return;  // the goal cannot be reached from there any more
        // Open states of the same (cell, interval) that this one dominates are dropped.
        int &head = stateHeadSlot(cell, interval);
        for (int id = head; id >= 0; id = nodes_[id].nextInState)
        {
            Node &o = nodes_[id];
            if (!o.removed && o.open && o.g > g + turnTime(heading, o.heading) + kTimeEps)
            {
                o.open = false;
                o.removed = true;
            }
        }
        const int id = static_cast<int>(nodes_.size());
        nodes_.push_back({cell, interval, g, heading, depart, parent, head, true, false, false, g});
        head = id;
        push(g, h, id);
    }

    int &SippSearch::stateHeadSlot(std::uint32_t cell, std::uint32_t interval)
    {
        if (cellHeads_[cell] < 0)
        {
            cellHeads_[cell] = static_cast<int>(stateHeads_.size());
            stateHeads_.resize(stateHeads_.size() + table_.cellIntervals(grid_.cellOf(cell)).size(), -1);
            touchedCells_.push_back(cell);
        }
        return stateHeads_[static_cast<std::size_t>(cellHeads_[cell]) + interval];
    }

    bool SippSearch::dominated(std::uint32_t cell, std::uint32_t interval, double heading, double g) const
    {
        // Lines 13-18 of Algorithm 1: a state is dominated by one that can turn to its heading and still be earlier.
        for (int id = stateHead(cell, interval); id >= 0; id = nodes_[id].nextInState)
        {
            const Node &o = nodes_[id];
            // turnTime >= 0, so a state reached later than g cannot dominate: tested first, without the turn
            if (!o.removed && g >= o.g - kTimeEps && g >= o.g + turnTime(o.heading, heading) - kTimeEps)
                return true;
        }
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
