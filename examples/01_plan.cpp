// 01: plan with AAt-SIPP through plain OMPL calls on a scenario built in code.
#include <cstdio>

#include <ompl/util/Console.h>

#include <ompl/geometric/PathGeometric.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"

using namespace ompl_aatsipp;

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // A 10x6 grid of 1 m cells with a wall that has a gap, and one obstacle walking through the gap.
    auto scenario = std::make_shared<Scenario>();
    scenario->grid = Grid(10, 6);
    for (int row = 0; row < 6; ++row)
        if (row != 3)
            scenario->grid.setBlocked({5, row}, true);
    scenario->robot.start = {1, 3};
    scenario->robot.goal = {8, 3};
    DynamicObstacle walker;
    walker.id = "walker";
    walker.radius = 0.5;
    walker.waypoints = {{0.0, 8.5, 2.5, M_PI}, {7.0, 1.5, 2.5, M_PI}};
    scenario->obstacles.push_back(walker);

    // SpaceInformation: time-augmented (x, y, yaw, t) space + FCL validity checker owning the scenario.
    auto si = createSpaceInformation(scenario);
    auto pdef = createProblemDefinition(si);

    // The planner is allocated from a plain SpaceInformationPtr and finds the environment through it.
    auto planner = std::make_shared<AATSIPP>(si);
    planner->params().setParam("any_angle", "1");
    planner->setProblemDefinition(pdef);
    planner->setup();

    if (planner->solve(1.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return 1;
    // One waypoint at every wait / turn / translate boundary: (x, y, yaw, t).
    for (const TimedPose &w : toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()).waypoints)
        std::printf("t = %6.3f s  (%.2f, %.2f) m  yaw %.3f rad\n", w.t, w.x, w.y, w.yaw);
    return 0;
}
