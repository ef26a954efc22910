#ifndef OMPL_AATSIPP_CONTROL_THREEPHASEPROFILE_H
#define OMPL_AATSIPP_CONTROL_THREEPHASEPROFILE_H

#include "control/TrackerParams.h"

namespace ompl_aatsipp::control
{
    /** @brief Which construction a ThreePhaseProfile used. */
    enum class ProfileCase
    {
        AtRest,                        ///< q0 == qf: q*(t) = q0
        Feasible,                      ///< D >= 0: the paper's v formula, limits respected in acceleration
        InfeasibleMinimumAcceleration, ///< D < 0: triangular, peak acceleration 4 |qf - q0| / T^2 > aMax
        InfeasiblePaperVelocity,       ///< D < 0: paper's v = vMax, the cubic deceleration absorbs the rest
    };

    /** @brief The three phases of a ThreePhaseProfile, in time order. */
    enum class ProfilePhase
    {
        Acceleration,  ///< [t0, t0 + t_r]: quadratic
        Cruise,        ///< (t0 + t_r, tf - t_r): linear
        Deceleration,  ///< [tf - t_r, tf]: cubic
    };

    /** @brief Position, velocity and acceleration of a scalar coordinate at one time. */
    struct ProfilePoint
    {
        double position = 0.0;
        double velocity = 0.0;
        double acceleration = 0.0;
    };

    /**
     * @brief The paper's rest-to-rest reference for one coordinate on one segment.
     *
     * Section 3.2 of Yakovlev et al., "Combining Safe Interval Path Planning and Constrained Path
     * Following Control" (ICR 2019): quadratic acceleration from (t0, q0) at rest during the ramp
     * time t_r = v / a, uniform motion at v, and a cubic deceleration on [tf - t_r, tf] fixed by
     * position and velocity continuity at tf - t_r and q(tf) = qf, q'(tf) = 0. With
     * D = T^2 a^2 - 4 |qf - q0| a >= 0 the cruise speed is the paper's
     * v = (T a - sqrt(D)) / 2 (in magnitude, towards qf), and then the cubic is the mirror of the
     * acceleration. D < 0 is handled by the InfeasibleSegmentPolicy (docs/controller.md).
     *
     * The boundary values hold exactly in floating point: the acceleration phase is evaluated from
     * q0 and the deceleration from qf in time-to-go, so q*(t0) == q0, q*(tf) == qf and both
     * velocities are exactly 0.
     */
    class ThreePhaseProfile
    {
    public:
        /**
         * @brief Builds the profile; throws std::invalid_argument unless t0 < tf, all finite,
         * aMax >= 0 and vMax >= 0 (aMax == 0 with q0 != qf is treated as infeasible).
         * @param aMax acceleration limit along this coordinate (the paper's a_max,x), units/s^2
         * @param vMax speed limit along this coordinate (the paper's v_max,x), units/s
         */
        ThreePhaseProfile(double t0, double tf, double q0, double qf, double aMax, double vMax,
                          InfeasibleSegmentPolicy policy = InfeasibleSegmentPolicy::MinimumPeakAcceleration);

        /** @brief The paper's test D = T^2 a^2 - 4 |displacement| a (feasible when >= 0). */
        static double discriminant(double duration, double displacement, double aMax);
        /**
         * @brief The paper's cruise speed (T a - sqrt(D)) / 2 signed like `displacement`; 0 for no
         * displacement, NaN when D < 0. Evaluated as written, for reference and tests.
         */
        static double paperCruiseSpeed(double duration, double displacement, double aMax);

        /** @brief q*, q*', q*'' at t; before t0 and after tf the coordinate rests at q0 resp. qf. */
        ProfilePoint evaluate(double t) const;
        /**
         * @brief The polynomial of `phase` at t in [t0, tf]: one-sided values at a phase change, which
         * an integration step that ends or starts there needs (q*'' jumps).
         */
        ProfilePoint evaluate(double t, ProfilePhase phase) const;
        /** @brief The phase that contains t (a shared endpoint goes to the later phase, tf - t_r to Deceleration). */
        ProfilePhase phaseAt(double t) const;

        double startTime() const { return t0_; }
        double endTime() const { return tf_; }
        double startPosition() const { return q0_; }
        double endPosition() const { return qf_; }
        ProfileCase profileCase() const { return case_; }
        /** @brief D of this profile (see discriminant()). */
        double discriminant() const { return discriminant_; }
        /** @brief Ramp time t_r, s (0 when at rest); never more than half the duration. */
        double rampTime() const { return rampTime_; }
        /** @brief Signed cruise velocity reached at t0 + t_r, units/s. */
        double cruiseVelocity() const { return sign_ * cruiseSpeed_; }
        /** @brief Magnitude of the acceleration during the first phase, units/s^2. */
        double rampAcceleration() const { return rampAcceleration_; }
        /** @brief Largest |q*'| over the segment (the cubic may exceed the cruise speed). */
        double peakSpeed() const { return peakSpeed_; }
        /** @brief Largest |q*''| over the segment. */
        double peakAcceleration() const { return peakAcceleration_; }
        /** @brief t0 + t_r, where q*'' jumps. */
        double accelerationEnd() const { return t0_ + rampTime_; }
        /** @brief tf - t_r, where the cubic deceleration starts. */
        double decelerationStart() const { return tf_ - rampTime_; }

    private:
        double t0_, tf_, q0_, qf_;
        double sign_ = 1.0;
        ProfileCase case_ = ProfileCase::AtRest;
        double discriminant_ = 0.0;
        double rampTime_ = 0.0;
        double cruiseSpeed_ = 0.0;
        double rampAcceleration_ = 0.0;
        double cruiseStartProgress_ = 0.0;  // distance covered by the acceleration phase
        // Deceleration as the remaining distance alpha s^2 + beta s^3, s = (tf - t) / t_r.
        double alpha_ = 0.0;
        double beta_ = 0.0;
        double peakSpeed_ = 0.0;
        double peakAcceleration_ = 0.0;
    };
}

#endif
