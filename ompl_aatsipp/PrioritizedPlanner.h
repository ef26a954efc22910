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

    /** @brief The largest PrioritizedOptions::concurrentRobots (each robot searched at once has a thread and a table). */
    constexpr unsigned int kMaxConcurrentRobots = 64;

    /** @brief How the robots are ordered and how hard to try (AA-SIPP(m)'s options). */
    struct PrioritizedOptions
    {
        enum class Order
        {
            AsGiven,        ///< fifo
            ShortestFirst,  ///< by straight-line start-goal distance, shortest first (ties as given)
            LongestFirst,   ///< by straight-line start-goal distance, longest first (ties as given)
            Random          ///< shuffled with `seed`
        };
        /** How the next order is made after a failure, when reorderOnFailure (AA-SIPP-m's rescheduling). */
        enum class Reorder
        {
            FailedFirst,  ///< the failed robot moves to the front ("rules")
            Shuffle       ///< a fresh random order, from the generator seeded with `seed` ("random")
        };
        Order order = Order::AsGiven;
        std::uint32_t seed = 1;
        /** On a failure, make a new order (see reorder) and start over (at most maxTries orders in all). */
        bool reorderOnFailure = true;
        Reorder reorder = Reorder::FailedFirst;
        unsigned int maxTries = 10;
        double timeLimit = 60.0;         ///< s, wall time for the whole query
        double startSafeInterval = 0.0;  ///< s, start cells of robots not yet planned are reserved during [0, this]
        /** s (>= 0): each robot's plan may arrive this much later than the best its search can prove (AATSIPP's arrival_tolerance). */
        double arrivalTolerance = 0.05;
        /**
         * Robots searched at once, each on a thread of its own (at least 1, at most
         * kMaxConcurrentRobots), taking the ranks in order; a robot searched again by the
         * deciding thread counts among them. See robotsAhead for what each search
         * is given; with robotsAhead = 0 the robot of rank r is searched among the robots of
         * ranks up to r - concurrentRobots, and 1 searches strictly one by one, as AA-SIPP(m) does.
         */
        unsigned int concurrentRobots = 1;
        /**
         * The robot of rank r is searched among the robots of ranks up to r - robotsAhead
         * (0: concurrentRobots), while the ones in between are still being searched or decided;
         * its plan is kept if it avoids them too, and searched again among all earlier robots if
         * not. Either way each plan avoids every earlier robot, as one by one, and a kept plan is
         * the one the search returns among fewer obstacles (within the tolerance of the earliest
         * it can prove there). The plans depend on this number alone, never on concurrentRobots
         * or the machine's cores: more robots ahead keep more threads busy past a long search,
         * at the cost of more searches made again.
         */
        unsigned int robotsAhead = 0;
        PlannerSettings settings;        ///< any-angle, turns, connectedness, inflate
    };

    /** @brief Plans in task order (empty for robots without a plan), and how they were found. */
    struct PrioritizedResult
    {
        std::vector<std::optional<Plan>> plans;
        std::vector<std::size_t> order;  ///< the priority order of the last try
        unsigned int tries = 0;
        std::size_t solved = 0;
        /// robots searched again, over all tries, because their plan met a robot decided after its search began (robots ahead > 1)
        std::size_t replanned = 0;
        bool timedOut = false;
        double runtime = 0.0;            ///< s
        bool allSolved() const { return solved == plans.size(); }
        /** @brief Sum of the arrival times of the robots with a plan, s (0 with none). */
        double sumOfCosts() const;
        /** @brief Latest arrival time of the robots with a plan, s (0 with none). */
        double makespan() const;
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
