#ifndef OMPL_AATSIPP_AATSIPP_H
#define OMPL_AATSIPP_AATSIPP_H

#include <limits>
#include <memory>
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
     * FclValidityChecker, which owns the Scenario.
     *
     * solve() answers EXACT_SOLUTION with a PathGeometric of (x, y, yaw, t) waypoints, one at
     * every wait/turn/translate boundary; INVALID_START / INVALID_GOAL when the start or goal is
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
         * @brief solve() within `solveTime` seconds, the search reading the clock itself (every 32
         * expansions). ompl::base::Planner::solve(double), which calls through an
         * ompl::base::PlannerPtr or SimpleSetup reach, starts a thread for limits of 1 s or more
         * that evaluates the limit every millisecond and is joined at the end, so a short query
         * also waits for the thread's creation and its next wake-up. Same answers, same limit.
         */
        ompl::base::PlannerStatus solve(double solveTime);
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
        /** @brief Extra clearance from dynamic obstacles, metres (the paper's delta), >= 0. */
        void setInflate(double metres);
        double getInflate() const { return inflate_; }
        /**
         * @brief Acceleration-aware timing, m/s^2 (>= 0): every translation follows the trapezoidal
         * profile the tracking library commands at this a_max (and turns its cubic yaw profile),
         * so the plan is the controller's reference; 0 = the paper's instantaneous model.
         */
        void setAcceleration(double a);
        double getAcceleration() const { return acceleration_; }
        /**
         * @brief Waive the inflation for obstacles already within the inflated distance of the
         * start at the start time or parked within it of the goal: no plan can keep that margin,
         * so without the waiver such queries have no solution.
         */
        void setWaiveInflationAtEnds(bool on) { waiveAtEnds_ = on; }
        bool getWaiveInflationAtEnds() const { return waiveAtEnds_; }
        /**
         * @brief Heuristic: on (default), the larger of the straight-line distance and the grid
         * distance to the goal around blocked cells (a lower bound, computed on demand); off,
         * the straight line alone, as in the paper. Plans are equally early either way for SIPP;
         * with any-angle shortcuts, which are not optimal, the order of expansion can pick a
         * slightly different plan.
         */
        void setGridHeuristic(bool on) { gridHeuristic_ = on; }
        bool getGridHeuristic() const { return gridHeuristic_; }
        /**
         * @brief Order among states of equal queue key (they tie below the goal's last free
         * time): for this many expansions (default 256) the state nearest the goal first, which
         * quickly finds a plan arriving as soon as the goal is free when there is one, then
         * A*'s order, which expands each state once. 0 = A*'s order from the start. Any value
         * keeps SIPP's plans equally early; any-angle plans, not strictly optimal, can differ.
         */
        void setGreedyTieExpansions(unsigned int n) { greedyTieExpansions_ = n; }
        unsigned int getGreedyTieExpansions() const { return greedyTieExpansions_; }
        /**
         * @brief Seconds (>= 0, default 0.05) by which a plan may arrive later than the earliest
         * arrival the search can still prove possible: the search ends once it holds a plan
         * arriving no later than its least queue key plus this, so the plan arrives at most this
         * much later than the best plan of the search space. Most searches whose goal frees only
         * late end hundreds of expansions sooner; 0 keeps SIPP's plans exactly optimal.
         */
        void setArrivalTolerance(double seconds);
        double getArrivalTolerance() const { return arrivalTolerance_; }
        /** @brief Translation speed override, m/s (> 0); 0 means the scenario's. */
        void setMoveSpeed(double v);
        double getMoveSpeed() const;
        /** @brief Rotation speed override, rad/s (> 0); 0 means the scenario's. */
        void setRotationSpeed(double w);
        double getRotationSpeed() const;
        /** @brief Robot radius override, m (> 0); 0 means the scenario's. */
        void setRobotRadius(double r);
        double getRobotRadius() const;

        /** @brief Applies a scenario file's suggested settings (any-angle, turns, connectedness, inflate). */
        void applySettings(const PlannerSettings &settings);

        /** @brief Counters of the last solve(). */
        unsigned long long getExpansions() const { return expansions_; }
        unsigned long long getGeneratedStates() const { return generated_; }
        /** @brief Successor moves of the last solve() checked against the dynamic obstacles (the rest were never reached). */
        unsigned long long getEvaluatedMoves() const { return evaluatedMoves_; }
        bool searchExhausted() const { return exhausted_; }
        /** @brief Obstacles the last solve() checked without inflation (see setWaiveInflationAtEnds). */
        const std::vector<std::size_t> &getWaivedObstacles() const { return waived_; }
        /** @brief Arrival time of the last solution, s (+inf without one). */
        double getSolutionCost() const { return solutionCost_; }

    private:

        void ensureTable();
        /** (Re)creates the search when its options or the table changed. */
        void ensureSearch();
        void freeDataStates();

        bool anyAngle_ = true;
        bool planForTurns_ = true;
        unsigned int connectedness_ = 2;
        double inflate_ = 0.0;
        double acceleration_ = 0.0;
        bool waiveAtEnds_ = true;
        bool gridHeuristic_ = true;
        unsigned int greedyTieExpansions_ = 256;
        double arrivalTolerance_ = 0.05;
        double moveSpeed_ = 0.0;
        double rotationSpeed_ = 0.0;
        double robotRadius_ = 0.0;

        std::shared_ptr<const Scenario> scenario_;
        std::unique_ptr<SafeIntervalTable> table_;
        bool tableStale_ = true;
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
        double solutionCost_ = std::numeric_limits<double>::infinity();
    };
}

#endif
