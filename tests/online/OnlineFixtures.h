#ifndef OMPL_AATSIPP_TESTS_ONLINE_FIXTURES_H
#define OMPL_AATSIPP_TESTS_ONLINE_FIXTURES_H

#include <memory>
#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

// Small scenarios built in code for the online executor's tests.
namespace ompl_aatsipp::test
{
    /** An obstacle moving in a straight line at `speed` from `from` for `duration` seconds, then resting. */
    inline DynamicObstacle straightObstacle(const std::string &id, Point2 from, Point2 direction, double speed, double duration,
                                            double radius = 0.5)
    {
        DynamicObstacle o;
        o.id = id;
        o.radius = radius;
        o.waypoints.push_back({0.0, from.x, from.y, 0.0});
        o.waypoints.push_back({duration, from.x + direction.x * speed * duration, from.y + direction.y * speed * duration, 0.0});
        return o;
    }

    /**
     * A 9 x 5 free room: the robot crosses the middle row from left to right while an obstacle
     * crosses its path from the top row to the bottom one along the middle column, early enough
     * for the robot to go straight through behind it when it keeps its schedule.
     */
    inline Scenario crossingRoom()
    {
        Scenario s;
        s.name = "crossing room";
        s.grid = Grid(9, 5, 1.0);
        s.robot.radius = 0.4;
        s.robot.moveSpeed = 1.0;
        s.robot.rotationSpeed = 3.14159265358979323846;
        s.robot.start = {0, 2};
        s.robot.goal = {8, 2};
        DynamicObstacle o;
        o.id = "crosser";
        o.radius = 0.4;
        // Waits 0.5 s at the top, then goes down at 1 m/s and rests at the bottom.
        o.waypoints = {{0.0, 4.5, 4.5, -1.5707963267948966}, {0.5, 4.5, 4.5, -1.5707963267948966},
                       {4.5, 4.5, 0.5, -1.5707963267948966}};
        s.obstacles.push_back(o);
        return s;
    }
}

#endif
