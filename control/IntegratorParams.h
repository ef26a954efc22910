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
        /// most samples the report's grid is given beyond a few per segment: a plan longer than
        /// maxSamples * sampleStep is sampled more coarsely (ExecutionReport::sampleStep says how):
        /// at sampleStep, or what half the budget allows, over the first and last 30 / min(|l1|, |l2|)
        /// + vMax / aMax s of each segment, where the robot settles, and coarser in between, where
        /// it has settled; memory does not grow with the plan's duration; >= 1
        std::size_t maxSamples = 100000;
        /// most RK4 steps one execution integrates; an execution that needs more stops with
        /// std::invalid_argument. Where the robot has settled at a reference that rests or cruises
        /// it is advanced in closed form, without steps, so a long wait costs a few seconds of
        /// steps, not its duration; >= 1
        double maxSteps = 2e7;
        /// where the spatial reference rests or cruises and the part of the tracking error it does
        /// not force is within 1e-9 (m, m/s, rad, rad/s), advance the closed loop to the end of
        /// the piece in its exact closed form instead of stepping (docs/controller.md); false
        /// steps everywhere, for comparison
        bool fastForward = true;
        /// s, how long the controller keeps holding the last waypoint after the plan's last time
        /// (0 = the report ends with the plan, as the paper measures); finite, >= 0
        double settleTime = 0.0;

        /** @brief Throws std::invalid_argument naming the first field that is out of range and its limit. */
        void validate() const;
    };
}

#endif
