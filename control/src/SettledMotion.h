#ifndef OMPL_AATSIPP_CONTROL_SRC_SETTLEDMOTION_H
#define OMPL_AATSIPP_CONTROL_SRC_SETTLEDMOTION_H

#include "control/MotionState.h"
#include "control/TrackerParams.h"

namespace ompl_aatsipp::control::detail
{
    /**
     * @brief The closed loop's exact solution on a stretch where every coordinate's reference
     * acceleration is linear in time, which is what lets an execution cross a long wait in O(1).
     *
     * Per coordinate the error e = x - x* obeys e'' - (l1 + l2) e' + l1 l2 e = -k x*'' (k = 0 with
     * feed-forward, else 1). With x*'' = alpha + beta s (s = t - ta) the forced part is the line
     * A + B s, and what is left, the homogeneous part, is y(s) = Phi(s) y(0) with the transition
     * matrix of the poles l1, l2 (a double pole included), which only decays.
     */
    class SettledMotion
    {
    public:
        /**
         * @param reference the reference at ta and at tb (one phase: no jump of x*'' in between)
         * @param position, velocity the robot's state at ta
         */
        SettledMotion(const TrackerParams &params, double ta, const MotionState &referenceA, double tb,
                      const MotionState &referenceB, const Eigen::Vector3d &position, const Eigen::Vector3d &velocity);

        /**
         * @brief True when every component of the homogeneous part at ta is within `tolerance`
         * (m, m/s, rad, rad/s), or within 1024 rounding units of the reference's position (times
         * l1 l2 - l1 - l2 for a velocity): far from the origin a position carries no more digits.
         */
        bool settled(double tolerance) const;

        /**
         * @brief Position and velocity at t in [ta, tb], given the reference there.
         */
        void at(double t, const MotionState &reference, Eigen::Vector3d &position, Eigen::Vector3d &velocity) const;

    private:
        double lambda1_, lambda2_;  // lambda1_ >= lambda2_
        double ta_;
        Eigen::Vector3d offset_;       // A per coordinate
        Eigen::Vector3d slope_;        // B per coordinate
        Eigen::Vector3d homogeneous0_;   // e - A at ta
        Eigen::Vector3d homogeneous1_;   // e' - B at ta
        Eigen::Vector3d scale_;          // |x*| at ta
    };
}

#endif
