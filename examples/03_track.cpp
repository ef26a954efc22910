// 03: plan on the authors' example instance, then execute with the flatness-based controller.
#include <cstdio>

#include <ompl/util/Console.h>

#include <ompl/geometric/PathGeometric.h>

#include "control/Tracker.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/LoadScenario.h"

using namespace ompl_aatsipp;

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // Agent 0 of AA-SIPP-m's all-in-one example: the warehouse map with three dynamic obstacles.
    const std::string file = argc > 1 ? argv[1] : OMPL_AATSIPP_DATA_DIR "/aa-sipp-m/all_in_one_example.xml";
    auto scenario = std::make_shared<const Scenario>(io::loadScenario(file));

    auto si = createSpaceInformation(scenario);
    auto pdef = createProblemDefinition(si);
    AATSIPP planner(si);
    planner.applySettings(scenario->settings);
    planner.setInflate(0.1);  // keep 10 cm more from obstacles than contact
    planner.setProblemDefinition(pdef);
    if (planner.solve(5.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
        return 1;

    // The controller follows the plan under a_max = 5 m/s^2 with the paper's poles -4, -5.
    control::TrackerParams params;
    params.aMax = 5.0;
    const control::Tracker tracker(params);
    const ScenarioWorkspace workspace(scenario);
    const auto report = tracker.execute(toPlannedPath(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()), &workspace);

    std::printf("planned arrival %.3f s, RMSE1 %.4f m, RMSE2 %.4f m, %s\n", planner.getSolutionCost(), report.rmse1,
                report.rmse2, report.success ? "collision-free" : "collided");
    return 0;
}
