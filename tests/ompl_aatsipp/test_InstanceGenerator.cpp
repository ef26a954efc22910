#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ScenarioFixtures.h"

using namespace ompl_aatsipp;
using ompl_aatsipp::test::sameWaypoints;

namespace
{
    using Order = PrioritizedOptions::Order;

    InstanceSetOptions setOptions(Order order)
    {
        InstanceSetOptions o;
        o.seed = 3;  // no obstacle drawn again in any of the three orders
        o.numObstacles = 64;
        o.numTasks = 4;
        o.obstacleOrder = order;
        return o;
    }

    bool sameObstacles(const InstanceSet &a, const InstanceSet &b)
    {
        if (a.obstacles.size() != b.obstacles.size())
            return false;
        for (std::size_t k = 0; k < a.obstacles.size(); ++k)
            if (!sameWaypoints(a.obstacles[k].waypoints, b.obstacles[k].waypoints))
                return false;
        return true;
    }
}

TEST(InstanceGenerator, ObstaclesArePlannedInTheOrderAsked)
{
    // The warehouse map with 64 obstacles, all planned in the first batch: each order's set is
    // what prioritized planning in that order makes of the drawn starts and goals (read back
    // from the obstacles, which keep the order of drawing), and the orders give different sets.
    const Grid grid = io::readAASippMMap(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml");
    const Order orders[] = {Order::AsGiven, Order::ShortestFirst, Order::LongestFirst};
    std::vector<InstanceSet> sets;
    for (const Order order : orders)
    {
        const InstanceSetOptions options = setOptions(order);
        const InstanceSet set = generateInstances(grid, options);
        ASSERT_EQ(set.obstacleTries, 1u) << "an obstacle was drawn again: choose a set without failures";
        ASSERT_EQ(set.obstacles.size(), options.numObstacles);
        std::vector<RobotTask> tasks;
        for (const DynamicObstacle &o : set.obstacles)
        {
            RobotTask t;
            t.id = o.id;
            t.robot.radius = options.radius;
            t.robot.moveSpeed = options.moveSpeed;
            t.robot.rotationSpeed = options.rotationSpeed;
            t.robot.start = grid.cellAt({o.waypoints.front().x, o.waypoints.front().y});
            t.robot.goal = grid.cellAt({o.waypoints.back().x, o.waypoints.back().y});
            t.robot.startHeading = 0.0;
            tasks.push_back(t);
        }
        PrioritizedOptions po;
        po.order = order;
        po.reorderOnFailure = false;
        po.arrivalTolerance = options.arrivalTolerance;
        const PrioritizedResult r = planPrioritized(grid, {}, tasks, po);
        ASSERT_TRUE(r.allSolved());
        for (std::size_t k = 0; k < tasks.size(); ++k)
            EXPECT_TRUE(sameWaypoints(r.plans[k]->waypoints, set.obstacles[k].waypoints)) << "obstacle " << k;
        // Pairwise collision-free: each obstacle's motion is a valid plan among all the others.
        for (std::size_t k = 0; k < set.obstacles.size(); ++k)
        {
            Scenario s;
            s.grid = grid;
            s.robot = tasks[k].robot;
            for (std::size_t j = 0; j < set.obstacles.size(); ++j)
                if (j != k)
                    s.obstacles.push_back(set.obstacles[j]);
            const VerificationReport v = verifyPlan(s, *r.plans[k]);
            EXPECT_TRUE(v.valid) << "obstacle " << k << ": " << (v.violations.empty() ? "" : v.violations.front());
        }
        sets.push_back(set);
    }
    EXPECT_FALSE(sameObstacles(sets[0], sets[1])) << "shortest first planned as drawn";
    EXPECT_FALSE(sameObstacles(sets[0], sets[2])) << "longest first planned as drawn";
    EXPECT_FALSE(sameObstacles(sets[1], sets[2]));
}

TEST(InstanceGenerator, RandomOrderIsTheSameForASeed)
{
    const Grid grid = io::readAASippMMap(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml");
    InstanceSetOptions options = setOptions(Order::Random);
    const InstanceSet a = generateInstances(grid, options), b = generateInstances(grid, options);
    EXPECT_TRUE(sameObstacles(a, b));
    EXPECT_FALSE(sameObstacles(a, generateInstances(grid, setOptions(Order::AsGiven))));
}
