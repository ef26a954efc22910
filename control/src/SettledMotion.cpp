#include "SettledMotion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_aatsipp::control::detail
{
    SettledMotion::SettledMotion(const TrackerParams &params, double ta, const MotionState &referenceA, double tb,
                                 const MotionState &referenceB, const Eigen::Vector3d &position,
                                 const Eigen::Vector3d &velocity)
      : lambda1_(std::max(params.lambda1, params.lambda2))
      , lambda2_(std::min(params.lambda1, params.lambda2))
      , ta_(ta)
    {
        const double gainVelocity = params.lambda1 + params.lambda2;
        const double gainPosition = params.lambda1 * params.lambda2;
        const double forced = params.feedForward ? 0.0 : 1.0;
        const double length = tb - ta;
        for (int q = 0; q < 3; ++q)
        {
            const double alpha = referenceA.acceleration[q];
            const double beta = length > 0.0 ? (referenceB.acceleration[q] - alpha) / length : 0.0;
            slope_[q] = -forced * beta / gainPosition;
            offset_[q] = (gainVelocity * slope_[q] - forced * alpha) / gainPosition;
            homogeneous0_[q] = position[q] - referenceA.position[q] - offset_[q];
            homogeneous1_[q] = velocity[q] - referenceA.velocity[q] - slope_[q];
            scale_[q] = std::abs(referenceA.position[q]);
        }
    }

    bool SettledMotion::settled(double tolerance) const
    {
        for (int q = 0; q < 3; ++q)
        {
            // RK4 stalls at a few hundred rounding units of a far position (its increments round away);
            // the feedback turns that into velocity error at the gains' rate.
            const double rounding = 1024.0 * std::numeric_limits<double>::epsilon() * scale_[q];
            const double position = std::max(tolerance, rounding);
            const double velocity = std::max(tolerance, rounding * (lambda1_ * lambda2_ - lambda1_ - lambda2_));
            if (!(std::abs(homogeneous0_[q]) <= position) || !(std::abs(homogeneous1_[q]) <= velocity))
                return false;
        }
        return true;
    }

    void SettledMotion::at(double t, const MotionState &reference, Eigen::Vector3d &position,
                           Eigen::Vector3d &velocity) const
    {
        const double s = std::max(0.0, t - ta_);
        const double e1 = std::exp(lambda1_ * s);
        const double e2 = std::exp(lambda2_ * s);
        // d = (e^{l1 s} - e^{l2 s}) / (l1 - l2), s e^{l s} for a double pole; expm1 keeps close
        // poles free of cancellation, and past (l1 - l2) s = 1 the difference is well conditioned.
        const double gap = (lambda1_ - lambda2_) * s;
        const double d = gap > 1.0 ? (e1 - e2) / (lambda1_ - lambda2_) : s * e2 * (gap > 0.0 ? std::expm1(gap) / gap : 1.0);
        const double phi11 = e2 - lambda2_ * d;
        const double phi12 = d;
        const double phi21 = -lambda1_ * lambda2_ * d;
        const double phi22 = e1 + lambda2_ * d;
        for (int q = 0; q < 3; ++q)
        {
            const double h0 = phi11 * homogeneous0_[q] + phi12 * homogeneous1_[q];
            const double h1 = phi21 * homogeneous0_[q] + phi22 * homogeneous1_[q];
            position[q] = reference.position[q] + offset_[q] + slope_[q] * s + h0;
            velocity[q] = reference.velocity[q] + slope_[q] + h1;
        }
    }
}
