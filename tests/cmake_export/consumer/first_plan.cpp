#include <cstdio>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl_aatsipp/PlannerRegistry.h>
#include <ompl_aatsipp/ScenarioSetup.h>
#include <ompl_aatsipp/io/LoadScenario.h>
int main(int argc, char **argv)
{
    using namespace ompl_aatsipp;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto scenario = std::make_shared<const Scenario>(io::loadScenario(argc > 1 ? argv[1] : "data/warehouse-demo.json"));
    auto si = createSpaceInformation(scenario);  // (x, y, yaw, t) space, FCL checker owning the scenario
    auto pdef = createProblemDefinition(si);     // start cell at t = 0, goal cell at any time
    auto planner = defaultPlannerRegistry().allocate("geometric::AATSIPP", si);  // chosen by name
    planner->params().setParam("inflate", "0.1");  // keep 0.1 m more from moving obstacles than contact
    planner->setProblemDefinition(pdef);
    if (planner->solve(1.0) != ompl::base::PlannerStatus::EXACT_SOLUTION) return 1;
    for (const TimedPose &w : toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()).waypoints)
        std::printf("t %6.2f s   x %6.2f m   y %6.2f m   yaw %6.3f rad\n", w.t, w.x, w.y, w.yaw);
}
