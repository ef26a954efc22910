#include "ompl_aatsipp/InstanceGenerator.h"

#include <random>
#include <unordered_set>

namespace ompl_aatsipp
{
    Scenario InstanceSet::scenario(std::size_t i) const
    {
        Scenario s;
        s.name = "task " + std::to_string(i);
        s.grid = grid;
        s.robot = tasks.at(i);
        s.obstacles = obstacles;
        return s;
    }

    InstanceSet generateInstances(const Grid &grid, const InstanceSetOptions &options)
    {
        std::vector<std::size_t> freeCells;
        for (std::size_t i = 0; i < grid.numCells(); ++i)
            if (!grid.isBlocked(grid.cellOf(i)))
                freeCells.push_back(i);
        if (freeCells.size() < 2 * (options.numObstacles + options.numTasks))
            throw ScenarioError("generateInstances: " + std::to_string(freeCells.size()) + " free cells are too few for " +
                                std::to_string(options.numObstacles) + " obstacles and " + std::to_string(options.numTasks) +
                                " tasks");

        std::mt19937 rng(options.seed);
        std::uniform_int_distribution<std::size_t> pick(0, freeCells.size() - 1);
        std::unordered_set<std::size_t> usedStarts, usedGoals;
        const auto draw = [&](std::unordered_set<std::size_t> &used) {
            for (;;)
            {
                const std::size_t c = freeCells[pick(rng)];
                if (used.insert(c).second)
                    return c;
            }
        };
        const auto spec = [&](std::size_t start, std::size_t goal) {
            RobotSpec r;
            r.radius = options.radius;
            r.moveSpeed = options.moveSpeed;
            r.rotationSpeed = options.rotationSpeed;
            r.start = grid.cellOf(start);
            r.goal = grid.cellOf(goal);
            r.startHeading = 0.0;
            return r;
        };

        InstanceSet set;
        set.grid = grid;
        PrioritizedOptions po;
        po.settings = options.obstacleSettings;
        po.reorderOnFailure = false;
        po.order = options.obstacleOrder;
        po.seed = options.seed;
        po.timeLimit = options.timeLimit;
        po.arrivalTolerance = options.arrivalTolerance;
        po.concurrentRobots = options.concurrentRobots;
        po.robotsAhead = options.robotsAhead;
        while (set.obstacles.size() < options.numObstacles)
        {
            // Fresh obstacles are planned among the ones already fixed; failures are dropped and redrawn.
            std::vector<RobotTask> batch;
            while (set.obstacles.size() + batch.size() < options.numObstacles)
            {
                const std::size_t s = draw(usedStarts);
                std::size_t g = draw(usedGoals);
                batch.push_back({std::to_string(set.obstacles.size() + batch.size()), spec(s, g)});
            }
            const PrioritizedResult r = planPrioritized(grid, set.obstacles, batch, po);
            ++set.obstacleTries;
            set.obstaclePlanningTime += r.runtime;
            set.obstaclesSearchedAgain += r.replanned;
            if (r.timedOut)
                throw ScenarioError("generateInstances: planning the obstacles exceeded the time limit of " +
                                    std::to_string(options.timeLimit) + " s");
            for (std::size_t k = 0; k < batch.size(); ++k)
                if (r.plans[k])
                    set.obstacles.push_back(asObstacle(std::to_string(set.obstacles.size()), batch[k].robot.radius, *r.plans[k]));
            if (options.progress)
                options.progress(set.obstacles.size(), options.numObstacles);
        }

        // Robot tasks avoid the obstacles' start and goal cells; tasks are separate queries, so they may share cells.
        std::unordered_set<std::size_t> obstacleCells;
        for (const DynamicObstacle &o : set.obstacles)
        {
            obstacleCells.insert(grid.index(grid.cellAt({o.waypoints.front().x, o.waypoints.front().y})));
            obstacleCells.insert(grid.index(grid.cellAt({o.waypoints.back().x, o.waypoints.back().y})));
        }
        while (set.tasks.size() < options.numTasks)
        {
            const std::size_t s = freeCells[pick(rng)], g = freeCells[pick(rng)];
            if (s == g || obstacleCells.count(s) || obstacleCells.count(g))
                continue;
            set.tasks.push_back(spec(s, g));
        }
        return set;
    }
}
