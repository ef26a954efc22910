#ifndef OMPL_AATSIPP_MOTION_TIMING_H
#define OMPL_AATSIPP_MOTION_TIMING_H

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp
{
    /**
     * @brief How long the robot's actions take, and where it is during a translation.
     *
     * With acceleration = 0 (the paper's planning model) the robot accelerates instantly: a
     * translation of L metres takes L / v and a turn of dtheta takes dtheta / w. With
     * acceleration = a > 0 every action starts and ends at rest the way the tracking library
     * commands it: a translation follows the trapezoidal profile (ramp v / a, cruise at v, ramp
     * down; triangular when L < v^2 / a), which is exactly the reference of the paper's
     * section 3.2 for that duration; a turn follows the cubic yaw profile, whose peak rate
     * 1.5 dtheta / T equals w when T = 1.5 dtheta / w.
     */
    struct MotionTiming
    {
        double moveSpeed = 1.0;                         ///< m/s, v (cruise speed)
        double rotationSpeed = 3.14159265358979323846;  ///< rad/s, w (peak turn rate)
        double acceleration = 0.0;                      ///< m/s^2, a; 0 = instantaneous (uniform motion)

        bool uniform() const { return acceleration <= 0.0; }

        /** @brief Ramp time and distance of a translation of L metres (zero for uniform motion). */
        struct Phases
        {
            double rampTime = 0.0;      ///< s, each of the two ramps
            double rampDistance = 0.0;  ///< m, covered by each ramp
            double cruiseTime = 0.0;    ///< s
            double peakSpeed = 0.0;     ///< m/s
        };

        Phases phases(double L) const
        {
            Phases p;
            if (uniform())
            {
                p.cruiseTime = L / moveSpeed;
                p.peakSpeed = moveSpeed;
                return p;
            }
            const double full = moveSpeed * moveSpeed / acceleration;  // distance of both full ramps
            if (L >= full)
            {
                p.rampTime = moveSpeed / acceleration;
                p.rampDistance = 0.5 * full;
                p.cruiseTime = (L - full) / moveSpeed;
                p.peakSpeed = moveSpeed;
            }
            else
            {
                p.rampTime = std::sqrt(L / acceleration);
                p.rampDistance = 0.5 * L;
                p.peakSpeed = acceleration * p.rampTime;
            }
            return p;
        }

        /** @brief Duration of a translation of L metres from rest to rest. */
        double moveDuration(double L) const
        {
            const Phases p = phases(L);
            return 2.0 * p.rampTime + p.cruiseTime;
        }

        /** @brief Duration of a turn in place by `angle` radians (>= 0). */
        double turnDuration(double angle) const { return (uniform() ? 1.0 : 1.5) * angle / rotationSpeed; }

        /** @brief Distance covered after `t` seconds of a translation of L metres. */
        double distanceAt(double L, double t) const
        {
            const Phases p = phases(L);
            const double D = 2.0 * p.rampTime + p.cruiseTime;
            t = std::clamp(t, 0.0, D);
            if (uniform())
                return moveSpeed * t;
            if (t <= p.rampTime)
                return 0.5 * acceleration * t * t;
            if (t <= p.rampTime + p.cruiseTime)
                return p.rampDistance + p.peakSpeed * (t - p.rampTime);
            const double r = D - t;
            return L - 0.5 * acceleration * r * r;
        }
    };
}

#endif
