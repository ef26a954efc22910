#ifndef OMPL_AATSIPP_CONTROL_COLLISIONREPORT_H
#define OMPL_AATSIPP_CONTROL_COLLISIONREPORT_H

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ompl_aatsipp::control
{
    /** @brief What the robot touched. */
    enum class CollisionKind
    {
        Dynamic,  ///< a moving obstacle disk: centre distance < robot radius + obstacle radius
        Static,   ///< static geometry: Workspace::staticDistance < robot radius
    };

    /** @brief One contiguous contact episode with one obstacle (or with the static geometry). */
    struct CollisionRecord
    {
        CollisionKind kind = CollisionKind::Dynamic;
        std::size_t obstacleIndex = 0;  ///< Workspace obstacle index (0 for Static)
        std::string obstacleId;         ///< Workspace::obstacleId, "static" for Static
        double startTime = 0.0;         ///< s, first checked time in contact
        double endTime = 0.0;           ///< s, last checked time in contact
        double deepestTime = 0.0;       ///< s, time of the deepest penetration found
        double depth = 0.0;             ///< m, largest penetration: (r + R) - centre distance, or r - static distance
        Eigen::Vector2d robotPosition = Eigen::Vector2d::Zero();     ///< m, robot centre at deepestTime
        Eigen::Vector2d obstaclePosition = Eigen::Vector2d::Zero();  ///< m, obstacle centre at deepestTime (robot's for Static)
    };

    /** @brief Collision check of an executed motion in continuous time. */
    struct CollisionReport
    {
        std::vector<CollisionRecord> collisions;  ///< in order of start time
        /// m, smallest centre distance minus (r + R) over all obstacles (negative = penetration);
        /// +infinity without obstacles. Resolved when below CollisionCheckParams::clearanceRange.
        double minDynamicClearance = std::numeric_limits<double>::infinity();
        double minDynamicClearanceTime = 0.0;  ///< s
        std::string closestObstacleId;         ///< obstacle of minDynamicClearance
        /// m, smallest static distance minus r; the Workspace may cap the distance it reports
        double minStaticClearance = std::numeric_limits<double>::infinity();
        double minStaticClearanceTime = 0.0;  ///< s
        /** @brief True when no contact was found. */
        bool collisionFree() const { return collisions.empty(); }
        /** @brief Number of episodes of one kind (the paper's success counts dynamic ones only). */
        std::size_t count(CollisionKind kind) const
        {
            std::size_t n = 0;
            for (const CollisionRecord &c : collisions)
                n += c.kind == kind ? 1 : 0;
            return n;
        }
    };
}

#endif
