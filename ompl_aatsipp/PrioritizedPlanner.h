#ifndef OMPL_AATSIPP_PRIORITIZED_PLANNER_H
#define OMPL_AATSIPP_PRIORITIZED_PLANNER_H

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief One robot of a prioritized multi-robot query. */
    struct RobotTask
    {
        std::string id;
        RobotSpec robot;  ///< start, goal, headings, radius, speeds
    };

    /** @brief How the robots are ordered and how hard to try (AA-SIPP(m)'s options). */
    struct PrioritizedOptions
    {
        enum class Order
        {
            AsGiven,        ///< fifo
            ShortestFirst,  ///< by straight-line start-goal distance
            Random          ///< shuffled with `seed`
        };
        Order order = Order::AsGiven;
        std::uint32_t seed = 1;
        /** On a failure, move the failed robot to the front and start over (at most maxTries orders in all). */
        bool reorderOnFailure = true;
        unsigned int maxTries = 10;
        double timeLimit = 60.0;         ///< s, wall time for the whole query
        double startSafeInterval = 0.0;  ///< s, start cells of robots not yet planned are reserved during [0, this]
        /** s (>= 0): each robot's plan may arrive this much later than the best its search can prove (AATSIPP's arrival_tolerance). */
        double arrivalTolerance = 0.05;
        PlannerSettings settings;        ///< any-angle, turns, connectedness, inflate
    };

    /** @brief Plans in task order (empty for robots without a plan), and how they were found. */
    struct PrioritizedResult
    {
        std::vector<std::optional<Plan>> plans;
        std::vector<std::size_t> order;  ///< the priority order of the last try
        unsigned int tries = 0;
        std::size_t solved = 0;
        bool timedOut = false;
        double runtime = 0.0;            ///< s
        bool allSolved() const { return solved == plans.size(); }
    };

    /**
     * @brief Prioritized planning with AAt-SIPP: robots are planned one by one, each among the
     * given obstacles and the trajectories of the robots planned before it (parked at their
     * goals forever after), as in AA-SIPP(m).
     */
    PrioritizedResult planPrioritized(const Grid &grid, const std::vector<DynamicObstacle> &obstacles,
                                      const std::vector<RobotTask> &tasks, const PrioritizedOptions &options = {});

    /** @brief A planned robot as a dynamic obstacle for others. */
    DynamicObstacle asObstacle(const std::string &id, double radius, const Plan &plan);
}

#endif
