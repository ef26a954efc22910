#ifndef OMPL_AATSIPP_AATSIPP_H
#define OMPL_AATSIPP_AATSIPP_H

#include <limits>
#include <memory>
#include <map>
#include <optional>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    class SippSearch;
    struct SearchOptions;
}

namespace ompl_aatsipp
{
    /**
     * @brief Constants that tune how AATSIPP searches, not what it plans for: code-level
     * options (AATSIPP::setTuning()), not OMPL parameters, since a user choosing a planner has
     * no reason to turn them. SIPP's plans are equally early for any values; any-angle plans,
     * not strictly optimal, can differ slightly with the order of expansion.
     */
    struct SearchTuning
    {
        /// Heuristic: the larger of the straight-line distance and the grid distance to the goal
        /// around blocked cells (and cells an obstacle covers for ever from the start), a lower
        /// bound on any path's length (detail/GoalDistance.h) computed on demand by a reverse
        /// resumable A*; it steers the search out of dead ends a straight line points into.
        /// false = the straight line alone, as in the paper.
        bool gridHeuristic = true;
        /// Order among states of equal queue key. The key is max(g + h, the time the goal is free
        /// for good), so every state the robot reaches before then ties. For this many expansions
        /// the tied state nearest the goal comes first, which quickly finds a plan arriving as soon
        /// as the goal is free when there is one; then A*'s order (least g + h), which expands each
        /// state once, for searches that must expand the whole tie. 0 = A*'s order from the start.
        unsigned int greedyTieExpansions = 256;
        /// At least this many of those expansions per cell of the shortest way from the start to
        /// the goal (its lower bound): the greedy phase must be long enough to walk to the goal,
        /// which on a 256x256 map is hundreds of cells. 0 = greedyTieExpansions alone.
        double greedyTieExpansionsPerCell = 8.0;
        /// The arrival bound as a fraction (0 to 1) of the plan's duration from the start: once
        /// the search has expanded relativeToleranceAfter states, it ends as soon as it holds a
        /// plan arriving no later than its least queue key plus this fraction of the time from the
        /// start to that key, so the plan takes at most 3 % longer than the best plan of the search
        /// space. The larger of this and AATSIPP's arrival_tolerance applies; both 0 keep SIPP's
        /// plans exactly optimal. Why: in dense traffic the goal often frees only late, every state
        /// the robot reaches before then ties with the best arrival, and proving a plan a few
        /// tenths of a second better means expanding all of them.
        double relativeArrivalTolerance = 0.03;
        /// Expansions before relativeArrivalTolerance applies: a search this short proves its
        /// plan to within arrival_tolerance alone, since proving it costs little; a longer one,
        /// typically a long wait for the goal in dense traffic, may end at the first plan within
        /// the relative bound. The bound on the plan holds either way.
        unsigned int relativeToleranceAfter = 1000;
        /// Once relativeArrivalTolerance applies, the search dives now and then: for a stretch of
        /// expansions (a quarter of those so far, at least 128; the next dive starts three times as
        /// many expansions after this one, so dives take at most a third) it expands, among the
        /// queued states whose key lies within this many seconds of the least key (and within the
        /// arrival bound), the one nearest the goal (a focal search); a dive ends early once 32
        /// expansions bring it no nearer the goal. A plan that arrives within the bound but later
        /// than the least key then turns up without expanding every state below it first. The bound
        /// on the plan is the same; a window narrower than the bound keeps the plans found nearer
        /// the least key (on long queries 3 % is several seconds). 0 = the queue's order
        /// throughout.
        double diveWindow = 1.0;
    };

    /**
     * @brief AAt-SIPP: any-angle Safe Interval Path Planning with rotate-in-place actions.
     *
     * Algorithm 1 of K. Yakovlev, A. Andreychuk, J. Belinskaya, D. Makarov, "Combining Safe
     * Interval Path Planning and Constrained Path Following Control: Preliminary Results",
     * ICR 2019. A search state is (cell, heading, safe interval); successors are the grid's
     * 2^k neighbourhood plus, with any-angle on, the same cells reached straight from the
     * parent when the robot's disk has line of sight (Theta*-style shortcut, lines 8-10).
     * Turning costs |delta heading| / rotation speed, and a state is pruned only when another
     * state of the same cell and interval reaches it earlier *after turning to its heading*
     * (lines 14 and 16). Waits are implicit: a move departs at the earliest safe time.
     *
     * With `any_angle` off the planner is SIPP, with `plan_for_turns` off it is AA-SIPP (turns
     * take no time and are not counted). The environment comes from the SpaceInformation's
     * FclValidityChecker, which owns the Scenario: the robot's radius and speeds are the
     * scenario's, and the inflation is the checker's unless `inflate` is set, so planner and
     * checker plan for the same robot and the same clearance.
     *
     * solve() answers EXACT_SOLUTION with a PathGeometric of (x, y, yaw, t) waypoints, one at
     * every wait/turn/translate boundary. The path's SpaceInformation (getPlanSpaceInformation())
     * shares the planner's state space and judges by the model the path was planned with: its
     * FclValidityChecker holds the planner's inflate, inflate_waits and waived obstacles, its
     * TimeAugmentedMotionValidator lets turns take no time exactly when plan_for_turns is off and
     * times moves and turns with the planner's acceleration. So
     * PathGeometric::check() (OMPL Benchmark's "correct solution") and OMPL's PathSimplifier, which
     * both use the path's SpaceInformation, hold every configuration to its own promise with no
     * user code, whatever the shared SpaceInformation says; INVALID_START / INVALID_GOAL when the start or goal is
     * not a free cell centre (or the start is in collision at its time); TIMEOUT when the
     * termination condition fired; ABORT when the search space is exhausted, i.e. no path
     * exists (searchExhausted() then returns true).
     */
    class AATSIPP : public ompl::base::Planner
    {
    public:
        explicit AATSIPP(const ompl::base::SpaceInformationPtr &si);
        ~AATSIPP() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /**
         * @brief solve() within `seconds` of wall time, the search reading the clock itself (every
         * 32 expansions). ompl::base::Planner::solve(double) gives the same answers under the same
         * limit, but for limits of 1 s or more it runs a thread that evaluates the limit every
         * millisecond and joins it at the end, which costs a fraction of a millisecond per query.
         * Any positive limit holds as given: one beyond kLongestTimeLimit (31 years, past what
         * OMPL's clock arithmetic can add without overflow) or infinity is no limit. Throws
         * ompl::Exception for zero, a negative limit or NaN.
         */
        ompl::base::PlannerStatus solveWithin(double seconds);
        /** @brief Longest time limit solveWithin() sets a clock for, s; a longer one is no limit. */
        static constexpr double kLongestTimeLimit = 1e9;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** @brief Any-angle shortcuts through the parent (off = SIPP). */
        void setAnyAngle(bool on);
        bool getAnyAngle() const { return anyAngle_; }
        /** @brief Count turn durations (off = AA-SIPP: turns are instantaneous). */
        void setPlanForTurns(bool on);
        bool getPlanForTurns() const { return planForTurns_; }
        /** @brief Neighbourhood 2^k, k in 2..5 (4, 8, 16, 32 moves), as AA-SIPP-m's connectedness. */
        void setConnectedness(unsigned int k);
        unsigned int getConnectedness() const { return connectedness_; }
        /**
         * @brief Extra clearance from dynamic obstacles, metres (the paper's delta), >= 0. Until
         * set, the planner keeps the clearance of its FclValidityChecker (0 when the space
         * information has none), so that its plans pass that checker.
         */
        void setInflate(double metres);
        double getInflate() const;
        /**
         * @brief Where the inflation applies: on (default), the paper's delta, at rest in a cell
         * (the cells' safe intervals, and so the waits) and while moving; off, AA-SIPP-m's
         * inflatecollisionintervals, in move checks only, a wait keeping contact as its only limit.
         */
        void setInflateWaits(bool on);
        bool getInflateWaits() const { return inflateWaits_; }
        /**
         * @brief Acceleration-aware timing, m/s^2 (>= 0): every translation follows the trapezoidal
         * profile the tracking library commands at this a_max (and turns its cubic yaw profile),
         * so the plan is the controller's reference; 0 = the paper's instantaneous model.
         */
        void setAcceleration(double a);
        double getAcceleration() const { return acceleration_; }
        /**
         * @brief Waive the inflation for obstacles already within the inflated distance of the
         * start at the start time (until they have left that distance of the start; on their whole
         * way when no plan keeps the inflation after that) or parked within it of the goal (only
         * where they rest after their last waypoint: the plan keeps the inflation from them while
         * they move): no plan can keep that margin, so without the waiver such queries have no
         * solution.
         */
        void setWaiveInflationAtEnds(bool on) { waiveAtEnds_ = on; }
        bool getWaiveInflationAtEnds() const { return waiveAtEnds_; }
        /**
         * @brief The search's code-level options (SearchTuning). Throws ompl::Exception, keeping
         * the old options, when relativeArrivalTolerance is not a fraction between 0 and 1.
         */
        void setTuning(const SearchTuning &tuning);
        const SearchTuning &getTuning() const { return tuning_; }
        /**
         * @brief Seconds (>= 0, default 0.05) by which a plan may arrive later than the earliest
         * arrival the search can still prove possible: the search ends once it holds a plan
         * arriving no later than its least queue key plus this, so the plan arrives at most this
         * much later than the best plan of the search space. Most searches whose goal frees only
         * late end hundreds of expansions sooner; 0 keeps SIPP's plans exactly optimal.
         */
        void setArrivalTolerance(double seconds);
        double getArrivalTolerance() const { return arrivalTolerance_; }
        /** @brief SearchTuning::relativeArrivalTolerance alone (0 to 1, default 0.03); throws ompl::Exception outside. */
        void setRelativeArrivalTolerance(double fraction);
        double getRelativeArrivalTolerance() const { return tuning_.relativeArrivalTolerance; }
        /** @brief Applies a scenario file's suggested settings (any-angle, turns, connectedness, inflate). */
        void applySettings(const PlannerSettings &settings);

        /**
         * @brief Replaces dynamic obstacle i's trajectory (a new prediction of it, say) in the
         * planner's safe-interval data without rebuilding it (SafeIntervalTable::replaceObstacle).
         * The scenario of the SpaceInformation's checker is not changed: the planner keeps the
         * replaced trajectories itself, for its waivers and across a rebuild of its data, until
         * setup() finds another scenario. Call after setup(); throws ompl::Exception before it or
         * for an index out of range.
         */
        void replaceObstacle(std::size_t i, const DynamicObstacle &obstacle);

        /**
         * @brief The SpaceInformation of the last solution path: the planner's state space, an
         * FclValidityChecker with the planner's inflation, inflate_waits, waived obstacles and
         * replaced trajectories, and a TimeAugmentedMotionValidator with instantaneous turns when
         * plan_for_turns is off and the planner's acceleration. Null before the first solution.
         */
        const ompl::base::SpaceInformationPtr &getPlanSpaceInformation() const { return planSi_; }

        /** @brief Counters of the last solve(). */
        unsigned long long getExpansions() const { return expansions_; }
        unsigned long long getGeneratedStates() const { return generated_; }
        /** @brief Successor moves of the last solve() checked against the dynamic obstacles (the rest were never reached). */
        unsigned long long getEvaluatedMoves() const { return evaluatedMoves_; }
        bool searchExhausted() const { return exhausted_; }
        /** @brief Obstacles the last solve() checked without inflation, wholly or at their final rest (see setWaiveInflationAtEnds). */
        const std::vector<std::size_t> &getWaivedObstacles() const { return waived_; }
        /** @brief Arrival time of the last solution, s (+inf without one). */
        double getSolutionCost() const { return solutionCost_; }

    private:

        void ensureTable();
        /** (Re)creates the search when its options or the table changed. */
        void ensureSearch();
        void freeDataStates();
        /** planSi_ for the model of the solve() in progress, rebuilt only when that model changed. */
        void ensurePlanSpaceInformation();

        bool anyAngle_ = true;
        bool planForTurns_ = true;
        unsigned int connectedness_ = 2;
        std::optional<double> inflate_;  // empty: the validity checker's
        bool inflateWaits_ = true;
        double acceleration_ = 0.0;
        bool waiveAtEnds_ = true;
        SearchTuning tuning_;
        double arrivalTolerance_ = 0.05;

        std::shared_ptr<const Scenario> scenario_;
        std::map<std::size_t, DynamicObstacle> replaced_;  // replaceObstacle()'s trajectories, by obstacle
        std::size_t replacements_ = 0;  // replaceObstacle() calls, so planSi_ follows every new trajectory
        /** Obstacle i as the planner sees it: replaced, or the scenario's. */
        const DynamicObstacle &obstacle(std::size_t i) const;
        std::unique_ptr<SafeIntervalTable> table_;
        bool tableStale_ = true;
        double tableInflate_ = 0.0;  // the inflation table_ was built with
        std::unique_ptr<detail::SippSearch> search_;  // reused while its options and table stay
        std::unique_ptr<detail::SearchOptions> searchOptions_;
        const SafeIntervalTable *searchTable_ = nullptr;
        bool searchHasData_ = false;  // search_ holds the last solve()'s states (for getPlannerData)
        std::vector<ompl::base::State *> dataStates_;  // states handed to PlannerData

        unsigned long long expansions_ = 0;
        unsigned long long generated_ = 0;
        unsigned long long evaluatedMoves_ = 0;
        bool exhausted_ = false;
        std::vector<std::size_t> waived_;
        std::vector<std::size_t> waivedAtStart_;  // of waived_, those near the start (waived until they leave its reach)
        std::vector<double> waivedUntil_;         // when each of waivedAtStart_ leaves the start's reach (infinity: never)
        bool waiverStale_ = false;                // an obstacle was replaced: the table's waiver is applied again
        ompl::base::SpaceInformationPtr planSi_;
        struct PlanModel;
        std::unique_ptr<PlanModel> planModel_;  // what planSi_ was built for
        double solutionCost_ = std::numeric_limits<double>::infinity();
    };
}

#endif
