#ifndef OMPL_AATSIPP_CONTROL_EXECUTIONREPORT_H
#define OMPL_AATSIPP_CONTROL_EXECUTIONREPORT_H

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "control/CollisionReport.h"
#include "control/ThreePhaseProfile.h"
#include "control/TrajectorySample.h"

namespace ompl_aatsipp::control
{
    /** @brief How one plan segment's reference was built. */
    struct SegmentSummary
    {
        std::size_t index = 0;  ///< waypoint index of the segment's start
        double t0 = 0.0;        ///< s
        double tf = 0.0;        ///< s
        Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< actual (x, y, yaw) at t0: where the reference starts
        Eigen::Vector3d goal = Eigen::Vector3d::Zero();   ///< planned (x, y, yaw) at tf
        double distance = 0.0;      ///< m, L = |(dx, dy)|
        double direction = 0.0;     ///< rad, theta = atan2(dy, dx)
        double discriminant = 0.0;  ///< m^2/s^4, T^2 a^2 - 4 L a (D_x, D_y are this times cos^2, sin^2 theta)
        ProfileCase profileCase = ProfileCase::AtRest;
        double rampTime = 0.0;      ///< s, t_r
        double cruiseSpeed = 0.0;   ///< m/s, |(v_x, v_y)|
        double peakSpeed = 0.0;         ///< m/s, largest reference speed in the segment
        double peakAcceleration = 0.0;  ///< m/s^2, largest reference acceleration in the segment
    };

    /** @brief Largest spatial speed and acceleration used, against the limits (which the paper's construction can exceed). */
    struct LimitUsage
    {
        double vMax = 0.0;  ///< m/s, TrackerParams::vMax
        double aMax = 0.0;  ///< m/s^2, TrackerParams::aMax
        double referenceMaxSpeed = 0.0;          ///< m/s, exact over the reference
        double referenceMaxAcceleration = 0.0;   ///< m/s^2, exact over the reference
        std::size_t referenceMaxSpeedSegment = 0;         ///< index into ExecutionReport::segments
        std::size_t referenceMaxAccelerationSegment = 0;  ///< index into ExecutionReport::segments
        double executedMaxSpeed = 0.0;         ///< m/s, over the integrator's steps
        double executedMaxAcceleration = 0.0;  ///< m/s^2, |u| over the integrator's steps (both sides of each segment boundary)
        double executedMaxSpeedTime = 0.0;         ///< s
        double executedMaxAccelerationTime = 0.0;  ///< s
        std::size_t infeasibleSegments = 0;  ///< segments with D < 0: no reference within aMax meets the boundary conditions
        bool referenceWithinLimits = true;  ///< both reference maxima <= the limits (relative slack 1e-9)
        bool executedWithinLimits = true;   ///< both executed maxima <= the limits (relative slack 1e-6: integration noise in the feedback)
    };

    /** @brief Everything one execution produced: the three motions on one time grid and how well the plan was followed. */
    struct ExecutionReport
    {
        std::vector<TrajectorySample> samples;  ///< the time grid, increasing; segment boundaries are on it
        double sampleStep = 0.0;     ///< s, longest spacing of the grid: IntegratorParams::sampleStep, or more when capped
        bool samplesCapped = false;  ///< the plan was too long for IntegratorParams::maxSamples at the asked sampleStep
        /// integrator steps taken: RK4 steps, or the accepted steps of DormandPrince5
        std::size_t integratorSteps = 0;
        /// s, how much of the plan was crossed in closed form, where the robot had settled (Tracker)
        double fastForwardedTime = 0.0;
        std::vector<SegmentSummary> segments;   ///< executed segments (zero-duration ones are skipped), then the settle hold if any
        double rmse1 = 0.0;  ///< m, RMSE of executed vs planned position over the samples
        double rmse2 = 0.0;  ///< m, RMSE of executed vs reference position over the samples
        double maxDeviation1 = 0.0;      ///< m, largest |executed - planned| position
        double maxDeviation1Time = 0.0;  ///< s
        double maxDeviation2 = 0.0;      ///< m, largest |executed - reference| position
        double maxDeviation2Time = 0.0;  ///< s
        double maxYawDeviation1 = 0.0;   ///< rad, largest |executed - planned| yaw
        double maxYawDeviation2 = 0.0;   ///< rad, largest |executed - reference| yaw
        LimitUsage limits;
        std::optional<CollisionReport> collision;  ///< set when a Workspace was given
        bool success = false;  ///< a Workspace was given and no collision was found
    };

    /**
     * @brief Sets rmse1, rmse2, the largest position deviations (with their times) and the largest
     * yaw deviations of `report` from its samples. Without samples all of them are 0.
     */
    void summarizeDeviations(ExecutionReport &report);
}

#endif
