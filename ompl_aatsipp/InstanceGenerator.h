#ifndef OMPL_AATSIPP_INSTANCE_GENERATOR_H
#define OMPL_AATSIPP_INSTANCE_GENERATOR_H

#include <cstdint>
#include <functional>
#include <vector>

#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief How to build a set of queries in the manner of the paper's experiment. */
    struct InstanceSetOptions
    {
        std::uint32_t seed = 1;
        std::size_t numObstacles = 128;
        std::size_t numTasks = 100;
        double radius = 0.5;                            ///< m, robot and obstacles
        double moveSpeed = 1.0;                         ///< m/s
        double rotationSpeed = 3.14159265358979323846;  ///< rad/s (180 deg/s)
        /** Settings the obstacles are planned with (they move like the robot: turns in place). */
        PlannerSettings obstacleSettings;
        double timeLimit = 60.0;  ///< s, for planning the obstacles
        double arrivalTolerance = 0.05;  ///< s, PrioritizedOptions::arrivalTolerance for the obstacles
        /// PrioritizedOptions::order for the obstacles, within each batch drawn (Random: shuffled
        /// with `seed`); the obstacles depend on it. As drawn by default, the paper's set-up
        PrioritizedOptions::Order obstacleOrder = PrioritizedOptions::Order::AsGiven;
        /// PrioritizedOptions::concurrentRobots for the obstacles: robots searched at once, each on
        /// a thread (the obstacles depend on it, not on the machine)
        unsigned int concurrentRobots = 1;
        /// PrioritizedOptions::robotsAhead for the obstacles (0: concurrentRobots); the obstacles
        /// depend on it, not on concurrentRobots
        unsigned int robotsAhead = 0;
        /** Called with the number of obstacles fixed so far and the number wanted, after each batch. */
        std::function<void(std::size_t done, std::size_t total)> progress;
    };

    /** @brief Dynamic obstacles shared by all tasks, and the robot tasks. */
    struct InstanceSet
    {
        Grid grid;
        std::vector<DynamicObstacle> obstacles;  ///< pairwise collision-free, parked at their goals forever after
        std::vector<RobotSpec> tasks;            ///< start heading 0, any goal heading
        std::size_t obstacleTries = 0;           ///< prioritized planning calls spent on the obstacles
        double obstaclePlanningTime = 0.0;       ///< s
        std::size_t obstaclesSearchedAgain = 0;  ///< PrioritizedResult::replanned over those calls

        /** @brief The query of task i: the grid, the obstacles and that robot. */
        Scenario scenario(std::size_t i) const;
    };

    /**
     * @brief The paper's experiment set-up on a grid: `numObstacles` obstacles from random
     * distinct free start and goal cells, planned one by one with AAt-SIPP (prioritized, each
     * avoiding the ones before, in the order `obstacleOrder` gives each batch; an obstacle that
     * cannot be planned is replaced by a new random one, planned in the next batch), and
     * `numTasks` robot tasks with random free start and goal cells that are neither an
     * obstacle's start nor its goal. Deterministic for a seed. Throws ScenarioError when the grid
     * has too few free cells.
     */
    InstanceSet generateInstances(const Grid &grid, const InstanceSetOptions &options = {});
}

#endif
