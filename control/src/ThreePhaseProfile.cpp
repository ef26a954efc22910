#include "control/ThreePhaseProfile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Require.h"

namespace ompl_aatsipp::control
{
    ThreePhaseProfile::ThreePhaseProfile(double t0, double tf, double q0, double qf, double aMax, double vMax,
                                         InfeasibleSegmentPolicy policy)
      : t0_(t0), tf_(tf), q0_(q0), qf_(qf)
    {
        detail::requireFinite("ThreePhaseProfile t0", t0);
        detail::requireAbove("ThreePhaseProfile tf", tf, t0);
        detail::requireFinite("ThreePhaseProfile q0", q0);
        detail::requireFinite("ThreePhaseProfile qf", qf);
        detail::requireAtLeast("ThreePhaseProfile aMax", aMax, 0.0);
        detail::requireAtLeast("ThreePhaseProfile vMax", vMax, 0.0);

        const double duration = tf - t0;
        const double displacement = qf - q0;
        const double distance = std::abs(displacement);
        sign_ = displacement < 0.0 ? -1.0 : 1.0;
        discriminant_ = discriminant(duration, distance, aMax);
        if (distance == 0.0)
            return;

        if (aMax > 0.0 && discriminant_ >= 0.0)
        {
            case_ = ProfileCase::Feasible;
            // t_r = v / a with v = (T a - sqrt(D)) / 2, written without the cancellation of
            // T a - sqrt(D) (which loses every digit when |dq| << T^2 a, e.g. a drift of 1e-12 m).
            // Rounding may put 2 t_r a hair above T; the cubic absorbs the clamp.
            rampTime_ = std::min(2.0 * distance / (duration * aMax + std::sqrt(discriminant_)), 0.5 * duration);
            rampAcceleration_ = aMax;
            if (!(rampTime_ > 0.0))
            {
                // |dq| so small against T^2 a (below ~1e-300 of it) that t_r underflowed: the
                // triangular profile, then well within aMax, keeps the arithmetic finite.
                rampTime_ = 0.5 * duration;
                rampAcceleration_ = 4.0 * distance / (duration * duration);
            }
        }
        else if (policy == InfeasibleSegmentPolicy::PaperMaxVelocity && aMax > 0.0 && vMax > 0.0 &&
                 2.0 * (vMax / aMax) <= duration)
        {
            case_ = ProfileCase::InfeasiblePaperVelocity;
            rampTime_ = vMax / aMax;
            rampAcceleration_ = aMax;
        }
        else
        {
            // No rest-to-rest motion covers the distance within T at aMax; the triangular one needs
            // the least peak acceleration. It is also the D -> 0 limit of the feasible case, so the
            // reference does not jump when D crosses 0.
            case_ = ProfileCase::InfeasibleMinimumAcceleration;
            rampTime_ = 0.5 * duration;
            rampAcceleration_ = 4.0 * distance / (duration * duration);
        }
        // Cruise speed from the ramp, so velocity is continuous at t0 + t_r whatever rounding did.
        cruiseSpeed_ = rampAcceleration_ * rampTime_;
        cruiseStartProgress_ = 0.5 * rampAcceleration_ * rampTime_ * rampTime_;

        // Cubic deceleration (paper's conditions): at u = t_r it continues the cruise (remaining
        // distance R, speed v), at u = 0 it is at qf with zero speed. Kept in normalised time
        // sigma = u / t_r, r = alpha sigma^2 + beta sigma^3 (alpha, beta in distance units), so that
        // no power of a tiny t_r is ever formed.
        const double tau = rampTime_;
        if (case_ == ProfileCase::InfeasiblePaperVelocity)
        {
            const double remaining = distance - (cruiseStartProgress_ + cruiseSpeed_ * (duration - 2.0 * tau));
            alpha_ = 3.0 * remaining - cruiseSpeed_ * tau;
            beta_ = cruiseSpeed_ * tau - 2.0 * remaining;
        }
        else
        {
            // Here the ramps and cruise cover the distance exactly (R = v t_r / 2), and the cubic is
            // the mirror of the acceleration (beta = 0). Taking that in closed form rather than from
            // R = distance - (...) avoids the cancellation that, for |dq| << v T, would turn rounding
            // into a spurious cubic term with an acceleration of order eps a^2 T^2 / |dq|.
            alpha_ = 0.5 * cruiseSpeed_ * tau;
            beta_ = 0.0;
        }

        // Speed in the cubic is (2 alpha sigma + 3 beta sigma^2) / t_r: largest at an end or at its vertex.
        peakSpeed_ = cruiseSpeed_;
        if (beta_ != 0.0)
        {
            const double vertex = -alpha_ / (3.0 * beta_);
            if (vertex > 0.0 && vertex < 1.0)
                peakSpeed_ = std::max(peakSpeed_, std::abs(vertex * (2.0 * alpha_ + 3.0 * beta_ * vertex) / tau));
        }
        // Acceleration in the cubic is linear in sigma: largest at an end.
        peakAcceleration_ = std::max({rampAcceleration_, std::abs(2.0 * alpha_ / tau / tau),
                                      std::abs((2.0 * alpha_ + 6.0 * beta_) / tau / tau)});
    }

    double ThreePhaseProfile::discriminant(double duration, double displacement, double aMax)
    {
        return duration * duration * aMax * aMax - 4.0 * std::abs(displacement) * aMax;
    }

    double ThreePhaseProfile::paperCruiseSpeed(double duration, double displacement, double aMax)
    {
        if (displacement == 0.0)
            return 0.0;
        const double d = discriminant(duration, displacement, aMax);
        if (d < 0.0)
            return std::numeric_limits<double>::quiet_NaN();
        // The paper's second branch, (T a + sqrt(D)) / 2 with D = T^2 a^2 + 4 |dx| a for x_f < x_0,
        // would exceed T a and point away from x_f; the mirror of the first branch is what reaches x_f.
        const double speed = 0.5 * (duration * aMax - std::sqrt(d));
        return displacement > 0.0 ? speed : -speed;
    }

    ProfilePhase ThreePhaseProfile::phaseAt(double t) const
    {
        if (t >= decelerationStart())
            return ProfilePhase::Deceleration;
        if (t - t0_ < rampTime_)
            return ProfilePhase::Acceleration;
        return ProfilePhase::Cruise;
    }

    ProfilePoint ThreePhaseProfile::evaluate(double t) const
    {
        if (case_ == ProfileCase::AtRest || t < t0_)
            return {q0_, 0.0, 0.0};
        if (t > tf_)
            return {qf_, 0.0, 0.0};
        return evaluate(t, phaseAt(t));
    }

    ProfilePoint ThreePhaseProfile::evaluate(double t, ProfilePhase phase) const
    {
        if (case_ == ProfileCase::AtRest)
            return {q0_, 0.0, 0.0};
        switch (phase)
        {
            case ProfilePhase::Deceleration:
            {
                // From qf in time-to-go: exactly qf and 0 at tf.
                const double sigma = (tf_ - t) / rampTime_;
                const double remaining = sigma * sigma * (alpha_ + beta_ * sigma);
                const double speed = sigma * (2.0 * alpha_ + 3.0 * beta_ * sigma) / rampTime_;
                return {qf_ - sign_ * remaining, sign_ * speed,
                        -sign_ * ((2.0 * alpha_ + 6.0 * beta_ * sigma) / rampTime_ / rampTime_)};
            }
            case ProfilePhase::Acceleration:
            {
                const double s = t - t0_;
                return {q0_ + sign_ * (0.5 * rampAcceleration_ * s * s), sign_ * rampAcceleration_ * s,
                        sign_ * rampAcceleration_};
            }
            case ProfilePhase::Cruise:
                break;
        }
        const double s = t - t0_;
        return {q0_ + sign_ * (cruiseStartProgress_ + cruiseSpeed_ * (s - rampTime_)), sign_ * cruiseSpeed_, 0.0};
    }
}
