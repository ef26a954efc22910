#ifndef OMPL_AATSIPP_ONLINE_ONLINERESULT_H
#define OMPL_AATSIPP_ONLINE_ONLINERESULT_H

#include <string>
#include <vector>

#include "control/ExecutionReport.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::online
{
    /** @brief Why a plan was made. */
    enum class ReplanReason
    {
        Initial,        ///< the first plan, at t = 0
        ConflictAhead,  ///< the plan's predicted clearance fell below the margin after the current action: replanned from its end
        ActionUnsafe,   ///< ... during the current translation or turn, which cannot stop at a cell centre before: replanned from its end
        BrakingStop,    ///< ... : the current translation stops at the next cell centre on its line it can still stop at, replanned from there
        WaitUnsafe,     ///< ... during a wait: replanned at once from the cell
        Retry,          ///< the previous attempt found no plan: the robot waits a sensor period at its cell and tries again
        BrakingOffGrid, ///< ... during a translation with no cell centre to stop at: it brakes to rest on its line, replanned from there through a nearby centre
    };

    /** @brief Its name in reports: initial, conflict_ahead, action_unsafe, braking_stop, wait_unsafe, retry, braking_off_grid. */
    std::string reasonName(ReplanReason reason);

    /** @brief One call of the planner. */
    struct ReplanRecord
    {
        double time = 0.0;       ///< s, when the need was seen (a sensor reading)
        double startTime = 0.0;  ///< s, when the new plan starts (the robot at rest at a cell centre)
        ReplanReason reason = ReplanReason::Initial;
        double conflictTime = 0.0;   ///< s, when the old plan's predicted clearance fell below the margin (0 for Initial, Retry)
        std::string conflictObstacle;  ///< id of the predicted obstacle it fell below the margin for (empty for Initial, Retry)
        double latency = 0.0;        ///< s of wall time: the planner's environment brought up to date and the search
        double cpuLatency = 0.0;     ///< s of CPU time of the same (wall time less waiting for a core on a shared machine)
        double verifyTime = 0.0;     ///< s of wall time verifying the plan against the prediction
        bool solved = false;
        bool verified = false;       ///< verifyPlan() accepted the plan against the prediction it was made for
        std::string verification;    ///< the first violation, or why the plan could not be checked (empty when verified)
        double arrival = 0.0;        ///< s, the new plan's arrival (when solved)
        double margin = 0.0;         ///< m, the inflation the plan keeps from the predicted obstacles
    };

    /** @brief Quantiles of the replanning latency (s); all 0 without replans. */
    struct LatencyStats
    {
        double p50 = 0.0, p99 = 0.0, max = 0.0;
    };

    /** @brief How a collision with the true motion came about. */
    enum class FailureKind
    {
        Moving,       ///< the robot was moving
        AtRest,       ///< at rest at a cell, an obstacle drove into it, and a planner knowing the true motion found an escape
        Unavoidable,  ///< at rest, an obstacle drove into it, and no escape existed from where the robot came to rest
    };

    /** @brief Its name in reports: moving, at_rest, unavoidable. */
    std::string failureName(FailureKind kind);

    /** @brief One dynamic collision with the true motion, classified. */
    struct Failure
    {
        std::string obstacleId;
        double time = 0.0;  ///< s, start of the contact
        double depth = 0.0; ///< m
        FailureKind kind = FailureKind::Moving;
    };

    /** @brief What one closed-loop execution did. */
    struct OnlineResult
    {
        /// the robot's true motion and its collisions with the obstacles' true motion; RMSE1 is
        /// against the committed plan (`executed`), RMSE2 against the controller's reference
        control::ExecutionReport execution;
        Plan executed;       ///< the actions the robot carried out, one waypoint per action boundary
        bool arrived = false;  ///< the robot reached its goal within the time allowed
        double arrival = 0.0;  ///< s, end of the last action (the time allowed when not arrived)
        std::vector<ReplanRecord> plans;  ///< every planner call, the initial one first
        /// predicted[k]: the obstacles' predicted trajectories plans[k] was made for, in the
        /// scenario's order, from the prediction's time on (the planner never looks back)
        std::vector<std::vector<DynamicObstacle>> predicted;
        LatencyStats latency;             ///< wall time, over the replans (every call after the initial plan)
        LatencyStats cpuLatency;          ///< CPU time, over the same
        std::size_t rechecks = 0;         ///< sensor readings after which the plan was checked against a corrected prediction
        std::vector<Failure> failures;    ///< dynamic collisions, classified
        bool success = false;             ///< arrived and no collision (dynamic or static) with the true world

        /** @brief Planner calls after the initial one. */
        std::size_t replans() const { return plans.empty() ? 0 : plans.size() - 1; }
        /** @brief Every plan that was solved was verified. */
        bool allVerified() const;
    };

    /** @brief Quantiles (nearest rank) of a list of latencies. */
    LatencyStats latencyStats(std::vector<double> seconds);
}

#endif
