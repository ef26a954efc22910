#ifndef OMPL_AATSIPP_CONTROL_TRAJECTORYSAMPLE_H
#define OMPL_AATSIPP_CONTROL_TRAJECTORYSAMPLE_H

#include <cstddef>

#include <Eigen/Core>

#include "control/MotionState.h"

namespace ompl_aatsipp::control
{
    /**
     * @brief The executed, reference and planned motion at one time of the report's grid.
     *
     * At a segment boundary the sample belongs to the segment that starts there: its reference is
     * the new segment's (which starts at the actual pose), its executed acceleration the command
     * computed against that reference.
     */
    struct TrajectorySample
    {
        double t = 0.0;            ///< s
        std::size_t segment = 0;   ///< plan segment [waypoint i, waypoint i + 1] being executed; plan.size() - 1 while settling
        MotionState executed;      ///< robot state; acceleration is the command u (the model is x'' = u)
        MotionState reference;     ///< x*(t) of the segment
        Eigen::Vector3d planned = Eigen::Vector3d::Zero();  ///< the plan interpolated linearly at t: (x m, y m, yaw rad)
    };
}

#endif
