// Plans by name and executes, against the installed headers and libraries only.
#include <cstdio>
#include <string>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <control/Tracker.h>
#include <ompl_aatsipp/ControlAdapter.h>
#include <ompl_aatsipp/PlannerRegistry.h>
#include <ompl_aatsipp/ScenarioSetup.h>
#include <ompl_aatsipp/Version.h>
#include <ompl_aatsipp/plugin/PlannerPlugin.h>

using namespace ompl_aatsipp;

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto scenario = std::make_shared<Scenario>();
    scenario->grid = Grid(8, 5);
    for (int row = 0; row < 4; ++row)
        scenario->grid.setBlocked({4, row}, true);
    scenario->robot.radius = 0.3;
    scenario->robot.start = {1, 1};
    scenario->robot.goal = {6, 1};
    DynamicObstacle walker;
    walker.id = "walker";
    walker.radius = 0.3;
    walker.waypoints = {{0.0, 6.5, 0.5, 0.0}, {6.0, 1.5, 0.5, 0.0}};
    scenario->obstacles.push_back(walker);

    auto si = createSpaceInformation(scenario);
    auto pdef = createProblemDefinition(si);
    const ConfiguredPlanner configured =
        defaultPlannerRegistry().allocate(PlannerConfig{"consumer", kAATSIPPName, {{"inflate", "0.2"}}, 0}, si);
    if (!configured.report.ok())
        return 10;
    configured.planner->setProblemDefinition(pdef);
    if (configured.planner->solve(5.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return 11;
    const Plan plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());

    control::TrackerParams params;
    params.aMax = 8.0;
    const ScenarioWorkspace workspace(scenario);
    const control::ExecutionReport report = control::Tracker(params).execute(toPlannedPath(plan), &workspace);
    std::printf("planned arrival %.3f s, %zu waypoints; RMSE1 %.4f m, RMSE2 %.4f m, %zu collisions\n", plan.cost(),
                plan.waypoints.size(), report.rmse1, report.rmse2, report.collision ? report.collision->collisions.size() : 0);
    if (report.samples.empty() || !report.collision)
        return 12;

    // The installed plugin, found through the package's imported target.
    const plugin::LoadedPlannerPlugin loaded(PLANNER_PLUGIN);
    std::printf("plugin %s with %zu planners\n", loaded->description().c_str(), loaded->plannerNames().size());
    if (loaded->plannerNames().size() != 3)
        return 13;

    // The installed header and the installed library name the same version.
    std::printf("ompl_aatsipp %s, compiled against %s\n", ompl_aatsipp::version(), OMPL_AATSIPP_VERSION_STRING);
    return std::string(ompl_aatsipp::version()) == OMPL_AATSIPP_VERSION_STRING ? 0 : 14;
}
