#ifndef OMPL_AATSIPP_CONTROL_SEGMENTREFERENCE_H
#define OMPL_AATSIPP_CONTROL_SEGMENTREFERENCE_H

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "control/MotionState.h"
#include "control/ThreePhaseProfile.h"
#include "control/TrackerParams.h"

namespace ompl_aatsipp::control
{
    /**
     * @brief The reference x*(t) = (x*, y*, yaw*) of one plan segment, from the robot's actual pose
     * at t0 to the planned pose at tf, both at rest.
     *
     * Section 3.2 of Yakovlev et al. (ICR 2019). Spatially, the paper builds one ThreePhaseProfile
     * per axis with a_max,x = a_max |cos theta|, a_max,y = a_max |sin theta|. With theta the
     * direction of (dx, dy) = goal - start, both axes get D = cos^2 theta (T^2 a_max^2 - 4 L a_max)
     * resp. sin^2 theta (...), the same ramp time t_r = v_x / a_max,x = v_y / a_max,y and speeds
     * scaled by |cos theta|, |sin theta| (L = |(dx, dy)|): the two profiles are one time law along
     * the straight line. It is computed once, along the line, at a_max and v_max, so no axis ever
     * divides by a_max,x ~ 0 (axis-aligned or near-axis-aligned moves, drift-only segments), and
     * the reference never leaves the line. yaw* is the cubic with zero end rates.
     *
     * Boundary conditions hold exactly: evaluate(t0) is the start pose and evaluate(tf) the goal
     * pose, both with zero velocity.
     */
    class SegmentReference
    {
    public:
        /**
         * @brief Builds the reference; throws std::invalid_argument unless t0 < tf and poses finite.
         * @param start actual (x m, y m, yaw rad) at t0
         * @param goal planned (x, y, yaw) at tf; yaw taken as given (no wrapping)
         * @param params aMax, vMax and infeasiblePolicy are used
         */
        SegmentReference(double t0, double tf, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                         const TrackerParams &params);

        /** @brief x*, x*', x*'' at t (at rest outside [t0, tf]). */
        MotionState evaluate(double t) const;
        /** @brief As evaluate(t), with the spatial part taken from `phase`'s polynomial (one-sided at a phase change). */
        MotionState evaluate(double t, ProfilePhase phase) const;

        double startTime() const { return spatial_.startTime(); }
        double endTime() const { return spatial_.endTime(); }
        const Eigen::Vector3d &start() const { return start_; }
        const Eigen::Vector3d &goal() const { return goal_; }
        /** @brief L = |(dx, dy)|, m. */
        double distance() const { return spatial_.endPosition(); }
        /** @brief theta = atan2(dy, dx), rad; 0 when L == 0. */
        double direction() const;
        /** @brief The time law along the line: coordinate 0 -> L, limits a_max and v_max. */
        const ThreePhaseProfile &spatialProfile() const { return spatial_; }
        /** @brief Largest |(x*', y*')| over the segment, m/s. */
        double peakSpeed() const { return spatial_.peakSpeed(); }
        /** @brief Largest |(x*'', y*'')| over the segment, m/s^2. */
        double peakAcceleration() const { return spatial_.peakAcceleration(); }

        /** @brief Times strictly inside (t0, tf) where x*'' jumps (phase changes); `count` of them are valid. */
        struct Breakpoints
        {
            std::array<double, 2> times{};
            std::size_t count = 0;
        };
        Breakpoints breakpoints() const;

    private:
        MotionState evaluate(double t, const ProfilePoint &spatial) const;

        Eigen::Vector3d start_;
        Eigen::Vector3d goal_;
        Eigen::Vector2d unit_ = Eigen::Vector2d::Zero();  // (cos theta, sin theta)
        ThreePhaseProfile spatial_;
    };
}

#endif
