// 02: the three configurations of the paper on one query: AAt-SIPP, AA-SIPP (turns free), SIPP.
#include <cstdio>

#include <ompl/util/Console.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"

using namespace ompl_aatsipp;

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto scenario = std::make_shared<Scenario>();
    scenario->grid = Grid(12, 8);
    for (int col = 2; col < 10; ++col)
        scenario->grid.setBlocked({col, 4}, true);
    scenario->robot.start = {0, 7};
    scenario->robot.goal = {11, 0};
    scenario->robot.startHeading = M_PI;       // facing away from the goal
    scenario->robot.rotationSpeed = M_PI / 2;  // 90 deg/s: turns matter
    scenario->robot.goalHeading = 0.0;

    auto si = createSpaceInformation(scenario);
    for (const auto &[name, anyAngle, turns] :
         {std::tuple{"AAt-SIPP", "1", "1"}, std::tuple{"AA-SIPP", "1", "0"}, std::tuple{"SIPP", "0", "0"}})
    {
        auto pdef = createProblemDefinition(si);
        AATSIPP planner(si);
        planner.params().setParams({{"any_angle", anyAngle}, {"plan_for_turns", turns}, {"connectedness", "3"}});
        planner.setProblemDefinition(pdef);
        planner.solve(1.0);
        // The reported cost counts turns only when the planner plans for them.
        std::printf("%-9s arrival %.3f s, %llu expansions\n", name, planner.getSolutionCost(), planner.getExpansions());
    }
    return 0;
}
