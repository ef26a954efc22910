#include "control/TrackingErrorBound.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::control
{
    namespace
    {
        // Response of e'' - (l1 + l2) e' + l1 l2 e = -u to a unit step of u at t = 0, at time t >= 0.
        double stepResponse(double l1, double l2, double t)
        {
            if (t <= 0.0)
                return 0.0;
            const double p = l1 * l2;  // > 0 for two negative poles
            if (std::abs(l1 - l2) < 1e-12)
                return -(1.0 - std::exp(l1 * t) * (1.0 - l1 * t)) / p;
            // s = integral of h: (e^{l1 t} - 1) / l1 - (e^{l2 t} - 1) / l2, over (l1 - l2)
            return -(((std::exp(l1 * t) - 1.0) / l1 - (std::exp(l2 * t) - 1.0) / l2) / (l1 - l2));
        }
    }

    double trackingErrorBound(const TrackerParams &params, double rampTime, double cruiseTime)
    {
        params.validate();
        if (params.feedForward)
            return 0.0;
        const double a = params.aMax, l1 = params.lambda1, l2 = params.lambda2;
        // x*'' = a [step(0) - step(tr) - step(tr + tc) + step(2 tr + tc)]
        const double t1 = rampTime, t2 = rampTime + cruiseTime, t3 = 2.0 * rampTime + cruiseTime;
        const double slow = std::max(l1, l2);  // the slower pole sets how long the error lasts
        const double horizon = t3 + 12.0 / -slow;
        const int n = 20000;
        double worst = 0.0;
        for (int k = 0; k <= n; ++k)
        {
            const double t = horizon * k / n;
            const double e = a * (stepResponse(l1, l2, t) - stepResponse(l1, l2, t - t1) - stepResponse(l1, l2, t - t2) +
                                  stepResponse(l1, l2, t - t3));
            worst = std::max(worst, std::abs(e));
        }
        return worst;
    }

    double worstCaseTrackingErrorBound(const TrackerParams &params)
    {
        params.validate();
        const double tr = params.vMax / params.aMax;
        double worst = 0.0;
        // Short moves (triangular profiles) and every cruise length up to when the ramps decouple.
        for (int k = 1; k <= 40; ++k)
            worst = std::max(worst, trackingErrorBound(params, tr * k / 40.0, 0.0));
        for (int k = 0; k <= 200; ++k)
            worst = std::max(worst, trackingErrorBound(params, tr, 3.0 * k / 200.0));
        return worst;
    }

    TrackingAwarePlanning trackingAwarePlanning(const TrackerParams &params)
    {
        TrackingAwarePlanning out;
        out.inflate = worstCaseTrackingErrorBound(params) + kTrackingAwareMargin;
        out.acceleration = params.aMax;
        return out;
    }
}
