#ifndef OMPL_AATSIPP_CONTROL_MOTIONSTATE_H
#define OMPL_AATSIPP_CONTROL_MOTIONSTATE_H

#include <Eigen/Core>

namespace ompl_aatsipp::control
{
    /**
     * @brief State of the flat outputs (x, y, yaw) and their first two derivatives at one time.
     *
     * Components are ordered (x m, y m, yaw rad); velocity in m/s, rad/s; acceleration in m/s^2,
     * rad/s^2. Yaw is unwrapped (continuous), not reduced to [-pi, pi).
     */
    struct MotionState
    {
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
        Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
    };
}

#endif
