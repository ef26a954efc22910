#ifndef OMPL_AATSIPP_CONTROL_COLLISIONCHECK_H
#define OMPL_AATSIPP_CONTROL_COLLISIONCHECK_H

#include <vector>

#include "control/CollisionReport.h"
#include "control/TrajectorySample.h"
#include "control/Workspace.h"

namespace ompl_aatsipp::control
{
    /** @brief Resolution of the continuous collision check. */
    struct CollisionCheckParams
    {
        /// m, penetrations shallower than this are not contacts (a robot sliding along a wall at
        /// exactly its radius is not colliding through rounding); every penetration deeper than
        /// twice this is found, also between samples. Contact times are resolved to about
        /// depthTolerance / (robot speed + obstacle speed). Finite, > 0
        double depthTolerance = 1e-4;
        /// m, clearances below this are tracked at every sample (the minimum clearance is exact to
        /// the check's resolution); an obstacle is skipped while the speed bound keeps it farther
        /// than this. Finite, >= 0
        double clearanceRange = 1.0;

        /** @brief Throws std::invalid_argument naming the first field that is out of range and its limit. */
        void validate() const;
    };

    /**
     * @brief Checks the executed motion of `samples` against `workspace` in continuous time.
     *
     * Between two samples the robot moves along the cubic Hermite curve of their positions and
     * velocities (the integrator's dense output, C^1); its speed is bounded by the Bezier control
     * points of that curve's derivative, obstacles by Workspace::maxObstacleSpeed. An interval is
     * cleared when the clearances at its ends cannot both shrink to contact within it at the sum
     * of the speeds, otherwise it is bisected until contact is found or excluded to
     * depthTolerance. Each episode's deepest point and each kind's minimum clearance are then
     * refined by golden-section search. Throws std::invalid_argument for bad parameters or
     * non-finite Workspace values.
     */
    CollisionReport checkCollisions(const std::vector<TrajectorySample> &samples, const Workspace &workspace,
                                    const CollisionCheckParams &params = CollisionCheckParams());
}

#endif
