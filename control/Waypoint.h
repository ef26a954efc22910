#ifndef OMPL_AATSIPP_CONTROL_WAYPOINT_H
#define OMPL_AATSIPP_CONTROL_WAYPOINT_H

#include <vector>

namespace ompl_aatsipp::control
{
    /** @brief A planned pose at a time; consecutive waypoints bound one segment that ends at rest. */
    struct Waypoint
    {
        double t = 0.0;    ///< s
        double x = 0.0;    ///< m
        double y = 0.0;    ///< m
        double yaw = 0.0;  ///< rad
    };

    /** @brief The planned trajectory tr_0: waypoints with non-decreasing times, piecewise linear between them. */
    using PlannedPath = std::vector<Waypoint>;
}

#endif
