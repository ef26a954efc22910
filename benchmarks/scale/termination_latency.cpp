// How promptly AATSIPP::solve() honours a termination condition on a big instance: a 1024 x 1024
// map with 2,000 obstacles (the instance of tests/ompl_aatsipp/test_Termination.cpp), a 50 ms
// condition, and where the time goes (docs/hardening.md).
#include <cstdio>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "Measure.h"
#include "SyntheticScenario.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/ScenarioSetup.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

int main(int argc, char **argv)
{
    CLI::App app{"AATSIPP termination latency on a 1024 x 1024 map with 2,000 obstacles"};
    int runs = 20;
    double limit = 0.05;
    scale::SyntheticOptions o;
    app.add_option("--runs", runs, "solves per mode")->check(CLI::PositiveNumber);
    app.add_option("--limit", limit, "termination condition, s")->check(CLI::PositiveNumber);
    app.add_option("--width", o.width, "map width, cells")->check(CLI::PositiveNumber);
    app.add_option("--height", o.height, "map height, cells")->check(CLI::PositiveNumber);
    app.add_option("--obstacles", o.numObstacles, "dynamic obstacles");
    app.add_option("--seed", o.seed, "instance seed");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    double t = scale::now();
    auto scenario = std::make_shared<Scenario>(scale::syntheticScenario(o));
    std::printf("instance: %s, generated in %.1f ms\n", scenario->name.c_str(), (scale::now() - t) * 1e3);

    t = scale::now();
    scenario->validate();
    std::printf("Scenario::validate: %.1f ms\n", (scale::now() - t) * 1e3);
    t = scale::now();
    const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
    const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
    std::printf("createSpaceInformation + createProblemDefinition (validate, the blocked cells' boxes): %.1f ms\n", (scale::now() - t) * 1e3);

    // The planner builds its safe-interval table in setup(); measured alone here.
    std::vector<double> table;
    for (int r = 0; r < 5; ++r)
    {
        t = scale::now();
        SafeIntervalTable tab(*scenario, scenario->robot.radius, scenario->robot.moveSpeed, 0.0);
        table.push_back(scale::now() - t);
        if (r == 0)
            std::printf("safe-interval table: %zu sections\n", tab.numSections());
    }
    std::printf("SafeIntervalTable construction: median %.1f ms, min %.1f, max %.1f (5 builds)\n",
                scale::quantile(table, 0.5) * 1e3, scale::quantile(table, 0.0) * 1e3, scale::quantile(table, 1.0) * 1e3);

    const auto report = [&](const char *mode, const std::vector<double> &lat, const std::vector<double> &exp) {
        std::printf("%s: %d solves, TIMEOUT every time: latency median %.1f ms, p95 %.1f, min %.1f, max %.1f; "
                    "expansions median %.0f\n",
                    mode, runs, scale::quantile(lat, 0.5) * 1e3, scale::quantile(lat, 0.95) * 1e3, scale::quantile(lat, 0.0) * 1e3,
                    scale::quantile(lat, 1.0) * 1e3, scale::quantile(exp, 0.5));
    };

    const double heap0 = scale::heapInUseMiB();
    double heapHeld = 0.0;
    bool allTimeout = true;
    std::vector<double> fresh, freshExp, setup;
    for (int r = 0; r < runs; ++r)
    {
        auto planner = std::make_shared<AATSIPP>(si);
        planner->setProblemDefinition(pdef);
        t = scale::now();
        planner->setup();
        setup.push_back(scale::now() - t);
        t = scale::now();
        const ob::PlannerStatus s = planner->solve(ob::timedPlannerTerminationCondition(limit));
        fresh.push_back(scale::now() - t);
        freshExp.push_back(static_cast<double>(planner->getExpansions()));
        allTimeout = allTimeout && s == ob::PlannerStatus::TIMEOUT;
        heapHeld = std::max(heapHeld, scale::heapInUseMiB() - heap0);
    }
    std::printf("AATSIPP::setup() (builds the table): median %.1f ms, max %.1f\n", scale::quantile(setup, 0.5) * 1e3,
                scale::quantile(setup, 1.0) * 1e3);
    report("fresh planner, setup() called first", fresh, freshExp);

    // Without an explicit setup(), solve() runs it (OMPL's checkValidity) inside the condition's time.
    std::vector<double> implicit, implicitExp;
    for (int r = 0; r < std::min(runs, 5); ++r)
    {
        auto planner = std::make_shared<AATSIPP>(si);
        planner->setProblemDefinition(pdef);
        t = scale::now();
        planner->solve(ob::timedPlannerTerminationCondition(limit));
        implicit.push_back(scale::now() - t);
        implicitExp.push_back(static_cast<double>(planner->getExpansions()));
    }
    std::printf("fresh planner, no setup() before solve(): %zu solves: latency median %.1f ms, max %.1f; expansions median %.0f\n",
                implicit.size(), scale::quantile(implicit, 0.5) * 1e3, scale::quantile(implicit, 1.0) * 1e3,
                scale::quantile(implicitExp, 0.5));

    auto planner = std::make_shared<AATSIPP>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    planner->solve(ob::timedPlannerTerminationCondition(limit));  // builds the table
    std::vector<double> reused, reusedExp;
    for (int r = 0; r < runs; ++r)
    {
        planner->clear();  // gives the start back to the planner; keeps the table
        t = scale::now();
        const ob::PlannerStatus s = planner->solve(ob::timedPlannerTerminationCondition(limit));
        reused.push_back(scale::now() - t);
        reusedExp.push_back(static_cast<double>(planner->getExpansions()));
        allTimeout = allTimeout && s == ob::PlannerStatus::TIMEOUT;
        heapHeld = std::max(heapHeld, scale::heapInUseMiB() - heap0);
    }
    report("reused planner (clear() between solves, table kept)", reused, reusedExp);
    std::printf("heap held by one planner after solve: at most %.1f MiB; heap after all runs %.1f MiB above the start; "
                "peak RSS %.1f MiB\n",
                heapHeld, scale::heapInUseMiB() - heap0, scale::peakRssMiB());
    std::printf("target, setup() first: TIMEOUT within %.0f ms in every run: %s (p95 %s)\n", (limit + 0.01) * 1e3,
                allTimeout && scale::quantile(fresh, 1.0) < limit + 0.01 ? "met" : "NOT met",
                scale::quantile(fresh, 0.95) < limit + 0.01 ? "met" : "NOT met");
    return allTimeout ? 0 : 1;
}
