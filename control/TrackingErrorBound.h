#ifndef OMPL_AATSIPP_CONTROL_TRACKING_ERROR_BOUND_H
#define OMPL_AATSIPP_CONTROL_TRACKING_ERROR_BOUND_H

#include "control/TrackerParams.h"

namespace ompl_aatsipp::control
{
    /**
     * @brief Largest position error |x - x*| the closed loop can build up while following one
     * rest-to-rest trapezoidal reference (ramp rampTime at +aMax, cruise cruiseTime, ramp
     * rampTime at -aMax) from zero error, and while the error dies out afterwards.
     *
     * The error obeys e'' - (l1 + l2) e' + l1 l2 e = -x*'' (the paper's law, no feed-forward), so
     * e = -(h * x*'') with the impulse response h(t) = (e^{l1 t} - e^{l2 t}) / (l1 - l2) (t e^{l t}
     * for a double pole). The maximum over time of |e| is computed on a fine grid of the
     * closed-form solution. With feed-forward the error equation is homogeneous: the bound is 0.
     */
    double trackingErrorBound(const TrackerParams &params, double rampTime, double cruiseTime);

    /** @brief The bound's maximum over every cruise time (every translation length) at v = params.vMax. */
    double worstCaseTrackingErrorBound(const TrackerParams &params);

    /** @brief What the planner needs to make its plan the closed loop's own reference. */
    struct TrackingAwarePlanning
    {
        double acceleration = 0.0;  ///< m/s^2, the planner's acceleration-aware timing: the controller's a_max
        double inflate = 0.0;       ///< m, clearance from dynamic obstacles: the closed loop's error bound plus a margin
    };

    /// m, added to the error bound for the integrator's step and rounding.
    inline constexpr double kTrackingAwareMargin = 1e-3;

    /**
     * @brief Tracking-aware planning for a controller: acceleration = params.aMax, so that every
     * action is timed as the controller commands it, and inflate = worstCaseTrackingErrorBound()
     * + kTrackingAwareMargin, so that the executed robot stays within the planned clearance (the
     * bound is 0 with feed-forward, leaving the margin alone). Validates params.
     */
    TrackingAwarePlanning trackingAwarePlanning(const TrackerParams &params);
}

#endif
