#ifndef OMPL_AATSIPP_FUZZ_FUZZ_ROOM_H
#define OMPL_AATSIPP_FUZZ_FUZZ_ROOM_H

#include "ompl_aatsipp/Scenario.h"

// Shared by the fuzz targets that need a scenario of their own: a 6x4 room with one blocked
// cell and one obstacle walking across it.
namespace ompl_aatsipp::fuzz
{
    inline Scenario room()
    {
        Scenario s;
        s.grid = Grid(6, 4);
        s.grid.setBlocked({2, 1}, true);
        s.robot.radius = 0.4;
        s.robot.start = {0, 3};
        s.robot.goal = {5, 3};
        DynamicObstacle o;
        o.id = "walker";
        o.radius = 0.3;
        o.waypoints = {{0.0, 5.5, 0.5, 0.0}, {4.0, 0.5, 0.5, 0.0}, {6.0, 0.5, 2.5, 0.0}};
        s.obstacles.push_back(o);
        return s;
    }
}

#endif
