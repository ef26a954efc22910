#ifndef OMPL_AATSIPP_TESTS_RENDER_FIXTURES_H
#define OMPL_AATSIPP_TESTS_RENDER_FIXTURES_H

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "control/Tracker.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/LoadScenario.h"

namespace ompl_aatsipp::test
{
    /** A scenario, its AAt-SIPP plan and the execution of that plan (a_max = 5 m/s^2), as `aatsipp render` makes them. */
    struct Recorded
    {
        std::shared_ptr<const Scenario> scenario;
        Plan plan;
        control::ExecutionReport execution;
    };

    inline Recorded record(const std::string &file)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        Recorded r;
        r.scenario = std::make_shared<const Scenario>(io::loadScenario(file));
        auto si = createSpaceInformation(r.scenario);
        auto pdef = createProblemDefinition(si);
        AATSIPP planner(si);
        planner.applySettings(r.scenario->settings);
        planner.setProblemDefinition(pdef);
        if (planner.solve(10.0) != ompl::base::PlannerStatus::EXACT_SOLUTION)
            throw std::runtime_error("no plan for " + file);
        r.plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        const ScenarioWorkspace workspace(r.scenario);
        r.execution = control::Tracker().execute(toPlannedPath(r.plan), &workspace);
        return r;
    }

    /** The bundled warehouse demo: 128 obstacles, and the execution collides (twice) at a_max = 5. */
    inline const Recorded &warehouseDemo()
    {
        static const Recorded r = record(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-demo.json");
        return r;
    }

    inline void writeFile(const std::string &path, const std::string &text) { std::ofstream(path, std::ios::binary) << text; }

    /** Workspace y (up) to the page's scene y (down from the top edge). */
    inline double sceneY(const Scenario &s, double y) { return s.grid.height() * s.grid.cellSize() - y; }
}

#endif
