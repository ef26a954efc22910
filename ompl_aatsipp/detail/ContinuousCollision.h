#ifndef OMPL_AATSIPP_DETAIL_CONTINUOUS_COLLISION_H
#define OMPL_AATSIPP_DETAIL_CONTINUOUS_COLLISION_H

#include <optional>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    /** A point moving at constant velocity from p0 at t0 to p1 at t1 (t1 >= t0; at rest when t1 == t0). */
    struct LinearMotion
    {
        double t0 = 0.0;
        Point2 p0;
        double t1 = 0.0;
        Point2 p1;

        /** Position at time t, clamped to the motion's ends. */
        Point2 at(double t) const;
    };

    /** Smallest centre distance between two moving points and the first time it occurs. */
    struct Approach
    {
        double distance = 0.0;  ///< m
        double time = 0.0;      ///< s
    };

    /**
     * Exact closest approach between the robot's linear motion and the obstacle's piecewise-linear
     * trajectory over the closed span [robot.t0, robot.t1]. The span is split at the obstacle's
     * waypoint times; on each piece both points move linearly, so the minimum of the centre
     * distance is that of a quadratic, taken in closed form. Before its first waypoint and after
     * its last the obstacle rests there.
     */
    Approach closestApproach(const LinearMotion &robot, const DynamicObstacle &obstacle);

    /**
     * Earliest time in [robot.t0, robot.t1] at which the centre distance drops below `threshold`
     * (strictly), or nullopt if it never does. Exact: the first root of the quadratic |d(t)|^2 = threshold^2.
     * When the distance is already below at robot.t0, returns robot.t0.
     */
    std::optional<double> firstTimeWithin(const LinearMotion &robot, const DynamicObstacle &obstacle, double threshold);

    /** An axis-aligned box, the closed set [lo, hi]. */
    struct Box
    {
        Point2 lo, hi;
    };

    /**
     * The smallest axis-aligned box that holds every position of the obstacle during the closed
     * span [t0, t1] (t0 <= t1): its positions at the span's ends and at the waypoints within it.
     */
    Box positionBox(const DynamicObstacle &obstacle, double t0, double t1);
}

#endif
