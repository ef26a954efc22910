#ifndef OMPL_AATSIPP_DETAIL_SIPP_SEARCH_H
#define OMPL_AATSIPP_DETAIL_SIPP_SEARCH_H

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/detail/FlatKeyMap.h"
#include "ompl_aatsipp/detail/GoalDistance.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    /** Search settings, already validated by the caller. */
    struct SearchOptions
    {
        bool anyAngle = true;
        bool planForTurns = true;
        unsigned int connectedness = 2;
        double moveSpeed = 1.0;      // m/s
        double rotationSpeed = M_PI; // rad/s
        double radius = 0.5;         // m
        double acceleration = 0.0;   // m/s^2; 0 = instantaneous (uniform motion), see MotionTiming
        // Heuristic: the larger of the straight-line distance and the grid distance (GoalDistance,
        // with knight steps, and round blocked corners for a robot this wide).
        bool gridHeuristic = true;
        // Expansions during which states of equal queue key are taken nearest the goal first
        // (greedy toward the goal) before A*'s order (earliest g + h first); 0 = A*'s order only.
        unsigned int greedyTieExpansions = 256;
        // At least this many greedy expansions per cell of the shortest way to the goal (its
        // lower bound at the start), so that the phase can reach the goal on a long query.
        double greedyTieExpansionsPerCell = 0.0;
        // Seconds by which the returned plan may arrive later than the earliest arrival the
        // search can still prove possible: it ends once a plan arrives no later than the lowest
        // queue key plus this (an additive bound on the plan's excess over the optimum); 0 = exact.
        double arrivalTolerance = 0.05;
        // The same bound as a fraction of the duration from the start to the least queue key;
        // the larger of the two applies (both 0 = exact). A bound that grows with the plan
        // lets a long query in dense traffic stop at the first plan close to the optimum
        // instead of proving every state that ties with it.
        double relativeArrivalTolerance = 0.0;
        // Expansions before the relative tolerance applies (before, only the additive one).
        unsigned int relativeToleranceAfter = 0;
        // Once the relative tolerance applies, dive now and then: for a stretch of expansions,
        // take among the queued states whose key lies within this many seconds of the least key
        // (and within the arrival bound) the one nearest the goal (a focal search), rather than
        // the least key, so that a plan within the bound turns up without expanding every state
        // below it first (SearchTuning::diveWindow gives the stretches). The bound on the plan
        // is the same; 0 = the queue's order throughout.
        double diveWindow = 1.0;

        MotionTiming timing() const { return {moveSpeed, rotationSpeed, acceleration}; }
        bool operator==(const SearchOptions &o) const
        {
            return anyAngle == o.anyAngle && planForTurns == o.planForTurns && connectedness == o.connectedness &&
                   moveSpeed == o.moveSpeed && rotationSpeed == o.rotationSpeed && radius == o.radius &&
                   acceleration == o.acceleration && gridHeuristic == o.gridHeuristic &&
                   greedyTieExpansions == o.greedyTieExpansions &&
                   greedyTieExpansionsPerCell == o.greedyTieExpansionsPerCell && arrivalTolerance == o.arrivalTolerance &&
                   relativeArrivalTolerance == o.relativeArrivalTolerance &&
                   relativeToleranceAfter == o.relativeToleranceAfter && diveWindow == o.diveWindow;
        }
    };

    struct SearchQuery
    {
        Cell start;
        double startTime = 0.0;
        double startHeading = 0.0;
        Cell goal;
        std::optional<double> goalHeading;
    };

    enum class SearchOutcome
    {
        Solved,
        InvalidStart,
        InvalidGoal,
        NoPath,
        Timeout
    };

    struct SearchResult
    {
        SearchOutcome outcome = SearchOutcome::NoPath;
        std::string message;
        Plan plan;
        std::uint64_t expansions = 0;
        std::uint64_t generated = 0;
        std::uint64_t evaluatedMoves = 0;  // successor moves checked against the dynamic obstacles
    };

    /** The 2^k neighbourhood of AA-SIPP-m's connectedness k in 2..5, as (dcol, drow) pairs. */
    std::vector<std::pair<int, int>> neighbourhood(unsigned int k);

    /**
     * The OMPL-free core of AAt-SIPP (Algorithm 1): A* over (cell, safe interval, heading)
     * states with implicit waits, parent shortcuts and rotation-aware dominance.
     */
    class SippSearch
    {
    public:
        SippSearch(const Grid &grid, SafeIntervalTable &table, const SearchOptions &options);

        /** Runs one query; `stop` is polled every few expansions. */
        SearchResult run(const SearchQuery &query, const std::function<bool()> &stop);

        /** A search node, for PlannerData: pose at arrival and the index of its parent (-1 at the root). */
        struct Visited
        {
            TimedPose pose;
            int parent;
        };
        std::vector<Visited> visited() const;

    private:
        struct Node
        {
            std::uint32_t cell;
            std::uint32_t interval;
            double g;        // arrival time
            double heading;  // rad, heading on arrival
            double depart;   // departure time from the parent's cell
            int parent;
            int nextInState;  // the previous node of the same cell and safe interval, -1 at the end
            bool open;
            bool removed;    // dominated by a later node of its state: it no longer dominates others
            bool terminal;   // reached the goal in its last safe interval (cost includes the final turn)
            double cost;     // g of a terminal node plus the final turn
        };
        /**
         * A successor whose move has not been checked against the dynamic obstacles yet (lazy
         * evaluation): queued with the arrival it would have without them, a lower bound, and
         * checked only when it reaches the top of the queue.
         */
        struct Candidate
        {
            int from;  // the node it leaves; -1 once evaluated (a dive queues it twice)
            std::uint32_t cell, interval;
            double lo;  // earliest departure; the rest (heading, duration, latest departure) is
                        // recomputed from the cells when the candidate is evaluated: 24 bytes each
        };
        /**
         * Queue order: f, the lower bound on the arrival, max(g + h, goalFree_); among equal f
         * (all states below the goal's last free time tie there), states at the goal first, so a
         * plan that arrives as soon as the goal is free ends the search. Among the other ties
         * the order is free (every order expands the states of lower f first, and a state
         * reached earlier later is not dominated, so it is expanded again): for the first
         * `greedyTieExpansions` expansions the state nearest the goal (least h) comes first,
         * which finds a plan arriving as the goal frees in a few hundred expansions when there
         * is one; then A*'s order (least g + h), which expands each state once at its earliest
         * arrival, for the searches that must expand the whole tie.
         */
        struct QueueItem
        {
            double f;
            double order;   // -inf for states at the goal; else h (greedy) or g + h (A*)
            double second;  // the other of h and g + h
            int id;         // >= 0: node; < 0: candidate -id - 1
            bool operator<(const QueueItem &o) const
            {
                if (f != o.f)
                    return f > o.f;
                if (order != o.order)
                    return order > o.order;
                return second > o.second;
            }
        };

        /** An entry of a focal dive's queue: the key f and the heuristic h of a queued state. */
        struct FocalItem
        {
            double h;
            double f;
            int id;
        };
        struct NearerGoal
        {
            bool operator()(const FocalItem &a, const FocalItem &b) const { return a.h != b.h ? a.h > b.h : a.f > b.f; }
        };
        /** True when the entry no longer stands for an open state or an unevaluated candidate. */
        bool stale(int id) const;
        /** Starts a dive's queue: the open entries whose key is at most `bound`. */
        void useFocalOrder(double bound);
        /** Ends a dive: back to the order of open_ (its entries evaluated in the dive are skipped). */
        void endFocalOrder();
        /** Queues an entry in the dive when its key lies within the dive's bound. */
        void pushFocal(const FocalItem &item);

        double turnTime(double from, double to) const;
        /** Lower bound on the duration of the way from the cell to the goal. */
        double heuristic(std::uint32_t cell);
        /** Queues a state reached at time g with heuristic duration h (finite). */
        void push(double g, double h, int id);
        void pushItem(const QueueItem &item);
        /** Ends the greedy phase: re-orders the queue by g + h. */
        void useAStarOrder();
        bool moveClear(std::uint32_t cell, std::size_t move);
        bool lineOfSight(std::uint32_t a, std::uint32_t b);
        void generate(int fromId, Cell to);
        /** The any-angle move from node `id` at cell `from` straight into the goal, when within kGoalShotReach and in sight. */
        void shootAtGoal(int id, Cell from);
        void evaluate(Candidate &candidate);
        void addSuccessor(std::uint32_t cell, std::uint32_t interval, double heading, double g, double depart, int parent,
                          bool lastInterval);
        bool dominated(std::uint32_t cell, std::uint32_t interval, double heading, double g) const;
        Plan extract(int terminalId) const;

        const Grid &grid_;
        SafeIntervalTable &table_;
        SearchOptions options_;
        MotionTiming timing_;
        std::vector<std::pair<int, int>> moves_;
        /**
         * The heading of the move between the centres a and b of two cells, atan2 of their
         * offset: from a table made once for offsets up to kHeadingReach cells each way (the
         * neighbours and most shortcuts), the same value when the cell size is a power of two
         * (centre offsets exact), within rounding otherwise.
         */
        static double moveHeading(Cell from, Cell to, Point2 a, Point2 b);
        static constexpr int kHeadingReach = 15;
        std::vector<std::int8_t> moveClear_;                 // per cell and move: -1 unknown, 0 blocked, 1 clear
        static constexpr int kGoalShotReach = 2;  // cells each way from which the goal is tried directly (shootAtGoal)
        static constexpr int kSightReach = 3;  // shortcuts spanning at most this many cells each way: nearSight_
        static constexpr std::size_t kSightOffsets = kSightReach * (2 * kSightReach + 2);  // offsets to a higher cell index
        static_assert(2 * kSightOffsets <= 64, "two bits an offset in one word a cell");
        std::vector<std::uint64_t> nearSight_;  // per lower cell, two bits per offset to the higher: 0 unknown, 1 blocked, 2 clear
        FlatKeyMap<std::uint8_t> sightCache_;  // longer parent shortcuts: 1 when clear
        GoalDistance goalDistance_;
        Point2 goalPoint_;
        std::uint32_t goalCell_ = 0;
        double goalFree_ = 0.0;  // start of the goal's last safe interval: no plan arrives earlier
        std::optional<double> goalHeading_;
        std::vector<Node> nodes_;
        std::vector<Candidate> candidates_;
        std::vector<QueueItem> open_;  // a binary heap (std::push_heap), re-ordered once by useAStarOrder
        bool focal_ = false;           // in a focal dive (useFocalOrder)
        std::uint64_t diveLeft_ = 0;   // expansions left in the dive
        double diveLeast_ = 0.0;       // the least heuristic the dive has expanded
        unsigned int diveStall_ = 0;   // expansions of the dive since it last came nearer the goal
        std::uint64_t nextDive_ = 0;   // expansions before the next dive starts
        static constexpr std::uint64_t kMinDive = 128;
        static constexpr unsigned int kDiveStall = 32;  // expansions a dive may take without coming nearer the goal
        double focalBound_ = 0.0;      // the dive's bound on the keys of focalQueue_ (inf until it is made)
        std::vector<FocalItem> focalQueue_;  // the dive's entries, a heap nearest the goal first
        int incumbent_ = -1;           // the terminal node of least cost generated so far, -1 if none
        bool greedy_ = true;
        std::uint64_t greedyBudget_ = 0;  // expansions of the greedy phase in this query
        /** The latest node of the cell's safe interval, -1 if none (earlier ones via nextInState). */
        int stateHead(std::uint32_t cell, std::uint32_t interval) const
        {
            return cellHeads_[cell] < 0 ? -1 : stateHeads_[static_cast<std::size_t>(cellHeads_[cell]) + interval];
        }
        /** The same, made for a cell that has none yet: a slot for each of its safe intervals. */
        int &stateHeadSlot(std::uint32_t cell, std::uint32_t interval);
        std::vector<int> cellHeads_;              // per cell: its first slot in stateHeads_, -1 if none
        std::vector<int> stateHeads_;             // per safe interval of a cell with nodes: its latest node
        std::vector<std::uint32_t> touchedCells_; // cells with slots, reset at the next run
        std::uint64_t generated_ = 0;
        std::uint64_t evaluated_ = 0;
    };
}

#endif
