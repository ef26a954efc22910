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
}

#endif
