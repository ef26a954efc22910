#ifndef OMPL_AATSIPP_TESTS_REGISTRY_FIXTURES_H
#define OMPL_AATSIPP_TESTS_REGISTRY_FIXTURES_H

#include <memory>
#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::test
{
    /** 10x6 grid, a wall with a gap at row 3, one obstacle walking through the gap (examples/01_plan.cpp's world). */
    inline std::shared_ptr<const Scenario> gapScenario()
    {
        auto s = std::make_shared<Scenario>();
        s->name = "gap";
        s->grid = Grid(10, 6);
        for (int row = 0; row < 6; ++row)
            if (row != 3)
                s->grid.setBlocked({5, row}, true);
        s->robot.start = {1, 3};
        s->robot.goal = {8, 3};
        DynamicObstacle walker;
        walker.id = "walker";
        walker.radius = 0.5;
        walker.waypoints = {{0.0, 8.5, 2.5, 3.14159265358979323846}, {7.0, 1.5, 2.5, 3.14159265358979323846}};
        s->obstacles.push_back(walker);
        return s;
    }

    inline std::string examplesPath(const std::string &relative) { return std::string(OMPL_AATSIPP_EXAMPLES_DIR) + "/" + relative; }
}

#endif
