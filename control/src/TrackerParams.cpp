#include "control/TrackerParams.h"

#include "Require.h"

namespace ompl_aatsipp::control
{
    void TrackerParams::validate() const
    {
        detail::requireAbove("TrackerParams.aMax", aMax, 0.0);
        detail::requireAbove("TrackerParams.vMax", vMax, 0.0);
        // The error obeys e'' - (l1 + l2) e' + l1 l2 e = 0: only poles in the open left half-plane decay.
        detail::requireBelow("TrackerParams.lambda1", lambda1, 0.0, " (a stable pole)");
        detail::requireBelow("TrackerParams.lambda2", lambda2, 0.0, " (a stable pole)");
        if (infeasiblePolicy != InfeasibleSegmentPolicy::MinimumPeakAcceleration &&
            infeasiblePolicy != InfeasibleSegmentPolicy::PaperMaxVelocity)
            detail::fail("TrackerParams.infeasiblePolicy", "a listed InfeasibleSegmentPolicy",
                         static_cast<double>(infeasiblePolicy));
    }
}
