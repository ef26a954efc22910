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
#include "ompl_aatsipp/render/OnlineOverlay.h"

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

    /** Obstacle o starting `delay` seconds late: it waits at its start, then keeps its schedule shifted (as World's delay:S). */
    inline DynamicObstacle delayed(DynamicObstacle o, double delay)
    {
        for (TimedPose &w : o.waypoints)
            w.t += delay;
        TimedPose first = o.waypoints.front();
        first.t = 0.0;
        o.waypoints.insert(o.waypoints.begin(), first);
        return o;
    }

    /** Times of the online overlay's planner calls (s) and the delay each one's prediction assumes (s). */
    constexpr double kCallTimes[] = {0.0, 6.0, 14.0};
    constexpr double kPredictedDelays[] = {0.0, 0.5, 1.0};
    constexpr double kTrueDelay = 1.0;

    /**
     * A closed-loop overlay for the warehouse demo, made by hand: every obstacle really starts 1 s
     * late; the initial plan's prediction is the known schedule, the replan at 6 s predicts a
     * 0.5 s delay (still 0.5 s behind the truth), the one at 14 s the true 1 s.
     */
    inline render::OnlineOverlay delayedOverlay(const Recorded &r)
    {
        render::OnlineOverlay o;
        for (const DynamicObstacle &known : r.scenario->obstacles)
            o.trueObstacles.push_back(delayed(known, kTrueDelay));
        const char *reasons[] = {"initial", "conflict_ahead", "braking_stop"};
        for (std::size_t k = 0; k < 3; ++k)
        {
            render::ReplanMark m;
            m.time = kCallTimes[k];
            const TimedPose p = r.plan.at(m.time);
            m.robot = {p.x, p.y};
            m.reason = reasons[k];
            m.latency = 0.01 * static_cast<double>(k + 1);
            m.solved = true;
            for (const DynamicObstacle &known : r.scenario->obstacles)
                m.predicted.push_back(kPredictedDelays[k] > 0.0 ? delayed(known, kPredictedDelays[k]) : known);
            o.replans.push_back(std::move(m));
        }
        return o;
    }

    inline void writeFile(const std::string &path, const std::string &text) { std::ofstream(path, std::ios::binary) << text; }

    /** Workspace y (up) to the page's scene y (down from the top edge). */
    inline double sceneY(const Scenario &s, double y) { return s.grid.height() * s.grid.cellSize() - y; }
}

#endif
