#ifndef OMPL_AATSIPP_CONTROL_INTEGRATORPARAMS_H
#define OMPL_AATSIPP_CONTROL_INTEGRATORPARAMS_H

#include <cstddef>

namespace ompl_aatsipp::control
{
    /** @brief How the closed loop is integrated (Boost.Odeint). */
    enum class IntegrationMethod
    {
        RungeKutta4,    ///< fixed-step classic RK4 (runge_kutta4), steps of at most IntegratorParams::step
        DormandPrince5, ///< adaptive runge_kutta_dopri5 with error control (absTolerance, relTolerance)
    };

    /** @brief Integration and sampling of one execution. */
    struct IntegratorParams
    {
        IntegrationMethod method = IntegrationMethod::RungeKutta4;
        /// s, largest RK4 step (each piece between samples and reference breakpoints is split into equal
        /// steps no longer than this, so a step beyond sampleStep acts as sampleStep); the first
        /// trial step of DormandPrince5; finite, > 0.
        /// The default changes RMSE by < 1e-6 m when halved (docs/controller.md).
        double step = 0.005;
        double absTolerance = 1e-10;  ///< absolute error tolerance of DormandPrince5 (m, m/s, rad); finite, > 0
        double relTolerance = 1e-10;  ///< relative error tolerance of DormandPrince5; finite, >= 0
        /// s, spacing of the report's time grid: each segment is split into equal intervals no longer
        /// than this, so segment boundaries are grid points; finite, > 0
        double sampleStep = 0.01;
        /// most samples the report's grid is given beyond one per segment boundary: a plan longer
        /// than maxSamples * sampleStep is sampled more coarsely (ExecutionReport::sampleStep says
        /// how), so memory does not grow with its duration; >= 1
        std::size_t maxSamples = 100000;
        /// most RK4 steps one execution integrates; a plan that needs more at this step is
        /// refused before any work, so time does not grow with its duration without bound; >= 1
        double maxSteps = 2e7;
        /// s, how long the controller keeps holding the last waypoint after the plan's last time
        /// (0 = the report ends with the plan, as the paper measures); finite, >= 0
        double settleTime = 0.0;

        /** @brief Throws std::invalid_argument naming the first field that is out of range and its limit. */
        void validate() const;
    };
}

#endif
