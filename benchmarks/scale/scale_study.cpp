// Planning time and memory as the number of obstacles and the map size grow (docs/scale.md).
// Sweep "obstacles": 128 .. 4,096 obstacles on a 256 x 256 map; sweep "map": 70 x 46 .. 1024 x 1024
// with 128 obstacles. Each point is solved for several seeds; one CSV row per query.
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "Measure.h"
#include "SyntheticScenario.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/detail/OmplCompat.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

namespace
{
    struct Point
    {
        std::string sweep;
        int width, height;
        std::size_t obstacles;
    };

    struct Row
    {
        std::string status;
        unsigned long long expansions;
        double cost, setupMs, tableMs, solveMs, heapMiB;
    };

    Row measure(const scale::SyntheticOptions &o, double timeLimit)
    {
        auto scenario = std::make_shared<Scenario>(scale::syntheticScenario(o));
        double t = scale::now();
        const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        Row r{};
        r.setupMs = (scale::now() - t) * 1e3;
        const double heap0 = scale::heapInUseMiB();
        auto planner = std::make_shared<AATSIPP>(si);
        planner->setProblemDefinition(pdef);
        t = scale::now();
        planner->setup();  // builds the safe-interval table
        r.tableMs = (scale::now() - t) * 1e3;
        t = scale::now();
        const ob::PlannerStatus status = planner->solveWithin(timeLimit);
        r.solveMs = (scale::now() - t) * 1e3;
        r.heapMiB = scale::heapInUseMiB() - heap0;  // table, search nodes and queue, still held by the planner
        r.status = ompl_aatsipp::detail::plannerStatusName(status);
        r.expansions = planner->getExpansions();
        r.cost = planner->getSolutionCost();
        return r;
    }
}

int main(int argc, char **argv)
{
    CLI::App app{"AATSIPP scale study: planning time and memory against obstacles and map size"};
    std::string output = "scale-results.csv";
    int seeds = 3;
    double timeLimit = 120.0;
    bool quick = false;
    app.add_option("-o,--output", output, "CSV file, one row per query");
    app.add_option("--seeds", seeds, "instances per point")->check(CLI::PositiveNumber);
    app.add_option("--time-limit", timeLimit, "per query, s")->check(CLI::PositiveNumber);
    app.add_flag("--quick", quick, "only the small points (a smoke run)");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    std::vector<Point> points;
    for (std::size_t n : {128, 256, 512, 1024, 2048, 4096})
        if (!quick || n <= 256)
            points.push_back({"obstacles", 256, 256, n});
    for (auto [w, h] : std::vector<std::pair<int, int>>{{70, 46}, {128, 128}, {256, 256}, {512, 512}, {1024, 1024}})
        if (!quick || w <= 128)
            points.push_back({"map", w, h, 128});

    std::ofstream csv(output);
    csv << "sweep,width,height,obstacles,seed,status,expansions,cost_s,setup_ms,table_ms,solve_ms,planner_heap_mib\n";
    std::printf("%-9s %9s %9s %6s %10s %10s %10s %11s %s\n", "sweep", "map", "obstacles", "solved", "table ms", "solve ms",
                "heap MiB", "expansions", "(medians over seeds)");
    for (const Point &p : points)
    {
        std::vector<double> table, solve, heap, exp;
        int solved = 0;
        for (int seed = 1; seed <= seeds; ++seed)
        {
            scale::SyntheticOptions o;
            o.width = p.width;
            o.height = p.height;
            o.numObstacles = p.obstacles;
            o.seed = static_cast<std::uint32_t>(seed);
            const Row r = measure(o, timeLimit);
            csv << p.sweep << ',' << p.width << ',' << p.height << ',' << p.obstacles << ',' << seed << ',' << r.status << ','
                << r.expansions << ',' << r.cost << ',' << r.setupMs << ',' << r.tableMs << ',' << r.solveMs << ',' << r.heapMiB
                << '\n';
            csv.flush();
            table.push_back(r.tableMs);
            solve.push_back(r.solveMs);
            heap.push_back(r.heapMiB);
            exp.push_back(static_cast<double>(r.expansions));
            solved += r.status == "EXACT_SOLUTION";
        }
        std::printf("%-9s %4dx%-4d %9zu %3d/%-2d %10.1f %10.1f %10.1f %11.0f\n", p.sweep.c_str(), p.width, p.height, p.obstacles,
                    solved, seeds, scale::quantile(table, 0.5), scale::quantile(solve, 0.5), scale::quantile(heap, 0.5),
                    scale::quantile(exp, 0.5));
        std::fflush(stdout);
    }
    std::printf("peak RSS %.1f MiB; rows in %s\n", scale::peakRssMiB(), output.c_str());
    return 0;
}
