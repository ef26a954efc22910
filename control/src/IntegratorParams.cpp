#include "control/IntegratorParams.h"

#include "Require.h"

namespace ompl_aatsipp::control
{
    void IntegratorParams::validate() const
    {
        if (method != IntegrationMethod::RungeKutta4 && method != IntegrationMethod::DormandPrince5)
            detail::fail("IntegratorParams.method", "a listed IntegrationMethod", static_cast<double>(method));
        detail::requireAbove("IntegratorParams.step", step, 0.0);
        detail::requireAbove("IntegratorParams.absTolerance", absTolerance, 0.0);
        detail::requireAtLeast("IntegratorParams.relTolerance", relTolerance, 0.0);
        detail::requireAbove("IntegratorParams.sampleStep", sampleStep, 0.0);
        if (maxSamples < 1)
            detail::fail("IntegratorParams.maxSamples", ">= 1", static_cast<double>(maxSamples));
        detail::requireAtLeast("IntegratorParams.maxSteps", maxSteps, 1.0);
        detail::requireAtLeast("IntegratorParams.settleTime", settleTime, 0.0);
    }
}
