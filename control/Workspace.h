#ifndef OMPL_AATSIPP_CONTROL_WORKSPACE_H
#define OMPL_AATSIPP_CONTROL_WORKSPACE_H

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_aatsipp::control
{
    /** @brief A dynamic obstacle's disk at one time. */
    struct ObstacleDisk
    {
        double x = 0.0;       ///< m
        double y = 0.0;       ///< m
        double radius = 0.0;  ///< m
    };

    /** @brief A stretch of time over which an obstacle's centre moves along a straight line at constant speed (or rests). */
    struct ObstacleSection
    {
        double t0 = 0.0;      ///< s
        double t1 = 0.0;      ///< s, >= t0
        double x0 = 0.0;      ///< m, centre at t0
        double y0 = 0.0;      ///< m
        double x1 = 0.0;      ///< m, centre at t1
        double y1 = 0.0;      ///< m
        double radius = 0.0;  ///< m
    };

    /**
     * @brief What the executed motion is checked against: static geometry and moving disks.
     *
     * The control library owns no map model: the planner side implements this interface on top
     * of its scenario (see ompl_aatsipp/ControlAdapter.h), tests implement it directly.
     */
    class Workspace
    {
    public:
        virtual ~Workspace() = default;

        /** @brief Radius of the executing robot, m. */
        virtual double robotRadius() const = 0;
        /** @brief Distance from the point (x, y) to the nearest static obstacle, m (0 inside one); may be capped at `range`. */
        virtual double staticDistance(double x, double y, double range) const = 0;

        virtual std::size_t numObstacles() const = 0;
        virtual std::string obstacleId(std::size_t i) const = 0;
        /** @brief Obstacle i's disk at time t, s. */
        virtual ObstacleDisk obstacleAt(std::size_t i, double t) const = 0;
        /** @brief An upper bound on every obstacle's speed, m/s (used to bound motion between samples). */
        virtual double maxObstacleSpeed() const = 0;
        /**
         * @brief Obstacle i's motion over [t0, t1] as linear sections in time order, the first
         * starting at t0, each starting where the one before ends, the last ending at t1; the
         * same motion as obstacleAt(). Returns false when the workspace cannot describe it so
         * (the default): the check then bounds the obstacle's motion by maxObstacleSpeed().
         * With sections, a stretch where the robot moves on a straight line is checked against
         * each section in closed form, whatever its length.
         */
        virtual bool obstacleSections(std::size_t i, double t0, double t1, std::vector<ObstacleSection> &sections) const
        {
            (void)i;
            (void)t0;
            (void)t1;
            (void)sections;
            return false;
        }
    };
}

#endif
