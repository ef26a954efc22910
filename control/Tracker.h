#ifndef OMPL_AATSIPP_CONTROL_TRACKER_H
#define OMPL_AATSIPP_CONTROL_TRACKER_H

#include <Eigen/Core>

#include "control/CollisionCheck.h"
#include "control/ExecutionReport.h"
#include "control/IntegratorParams.h"
#include "control/MotionState.h"
#include "control/TrackerParams.h"
#include "control/Waypoint.h"
#include "control/Workspace.h"

namespace ompl_aatsipp::control
{
    /**
     * @brief Executes a planned trajectory with the flatness-based path-following controller and
     * reports how well it was followed.
     *
     * Section 3.2 of K. Yakovlev, A. Andreychuk, J. Belinskaya, D. Makarov, "Combining Safe
     * Interval Path Planning and Constrained Path Following Control: Preliminary Results",
     * ICR 2019. The robot is the second-order Brunovsky form x'' = u, x = (x, y, yaw). Each plan
     * segment [t_i, t_i+1] is a point-to-point problem from the robot's actual state at t_i to the
     * planned pose at t_i+1: a SegmentReference x*(t) is built, and the state feedback
     * u = (l1 + l2)(x' - x*') - l1 l2 (x - x*) (per coordinate; plus x*'' when
     * TrackerParams::feedForward) is integrated with Boost.Odeint up to t_i+1, where the next
     * segment starts from the state reached. The error e = x - x* then obeys
     * e'' - (l1 + l2) e' + l1 l2 e = -x*'' (0 with feed-forward): poles l1, l2.
     */
    class Tracker
    {
    public:
        /** @brief Throws std::invalid_argument (naming the field and limit) if any parameter is out of range. */
        explicit Tracker(const TrackerParams &tracker = TrackerParams(),
                         const IntegratorParams &integrator = IntegratorParams(),
                         const CollisionCheckParams &collision = CollisionCheckParams());

        /** @brief Validates, then stores; a bad value throws and leaves the Tracker unchanged. */
        void setTrackerParams(const TrackerParams &params);
        const TrackerParams &trackerParams() const { return tracker_; }
        /** @brief Validates, then stores; a bad value throws and leaves the Tracker unchanged. */
        void setIntegratorParams(const IntegratorParams &params);
        const IntegratorParams &integratorParams() const { return integrator_; }
        /** @brief Validates, then stores; a bad value throws and leaves the Tracker unchanged. */
        void setCollisionCheckParams(const CollisionCheckParams &params);
        const CollisionCheckParams &collisionCheckParams() const { return collision_; }

        /**
         * @brief Executes `plan` from its first waypoint at rest; checks collisions when
         * `workspace` is given. Throws std::invalid_argument for an empty plan, non-finite values
         * or decreasing times (naming the waypoint index).
         */
        ExecutionReport execute(const PlannedPath &plan, const Workspace *workspace = nullptr) const;
        /**
         * @brief Executes `plan` from `initial` (position and velocity; acceleration ignored) at
         * the first waypoint's time.
         */
        ExecutionReport execute(const PlannedPath &plan, const MotionState &initial,
                                const Workspace *workspace = nullptr) const;

        /**
         * @brief The control law: u = (l1 + l2)(v - v*) - l1 l2 (q - q*) per coordinate, plus the
         * reference acceleration when params.feedForward.
         */
        static Eigen::Vector3d control(const TrackerParams &params, const Eigen::Vector3d &position,
                                       const Eigen::Vector3d &velocity, const MotionState &reference);

        /** @brief Throws std::invalid_argument unless `plan` is non-empty, finite and non-decreasing in time. */
        static void validatePlan(const PlannedPath &plan);

    private:
        TrackerParams tracker_;
        IntegratorParams integrator_;
        CollisionCheckParams collision_;
    };
}

#endif
