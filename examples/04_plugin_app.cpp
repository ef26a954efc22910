// 04: an OMPL application that knows nothing of this project but the plugin interface: it loads
// the planner plugin from a path, picks a planner configuration by name from a MoveIt-style
// planner_configs file, plans, and runs OMPL Benchmark over every configuration in the file.
//
//   example_04_plugin_app PLUGIN.so CONFIGS.yaml CONFIG_NAME PROBLEM [--benchmark LOG] [--runs N] [--time S]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "ompl_aatsipp/plugin/PlannerPlugin.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace plugin = ompl_aatsipp::plugin;

namespace
{
    // The MoveIt recipe: allocate by type, name the planner after its configuration, set the rest
    // as OMPL parameters. Keys the planner does not declare are reported, not silently dropped.
    ob::PlannerPtr configure(const plugin::PlannerPlugin &p, const plugin::NamedPlannerConfig &cfg, const ob::SpaceInformationPtr &si)
    {
        ob::PlannerPtr planner = p.allocatePlanner(cfg.type, si);
        planner->setName(cfg.name);
        std::map<std::string, std::string> known;
        for (const auto &[key, value] : cfg.params)
        {
            if (planner->params().hasParam(key))
                known[key] = value;
            else
                std::fprintf(stderr, "warning: %s: unknown parameter '%s' ignored\n", cfg.name.c_str(), key.c_str());
        }
        if (!planner->params().setParams(known))
            throw std::runtime_error(cfg.name + ": a parameter value was refused");
        return planner;
    }

    const plugin::NamedPlannerConfig &find(const std::vector<plugin::NamedPlannerConfig> &configs, const std::string &name)
    {
        for (const auto &c : configs)
            if (c.name == name)
                return c;
        throw std::runtime_error("no planner configuration '" + name + "' in the file");
    }
}

int main(int argc, char **argv)
{
    if (argc < 5)
    {
        std::fprintf(stderr, "usage: %s PLUGIN CONFIGS CONFIG_NAME PROBLEM [--benchmark LOG] [--runs N] [--time S]\n", argv[0]);
        return 2;
    }
    std::string benchmarkLog;
    unsigned int runs = 5;
    double timeLimit = 5.0;
    for (int i = 5; i + 1 < argc; i += 2)
    {
        if (!std::strcmp(argv[i], "--benchmark"))
            benchmarkLog = argv[i + 1];
        else if (!std::strcmp(argv[i], "--runs"))
            runs = static_cast<unsigned int>(std::stoul(argv[i + 1]));
        else if (!std::strcmp(argv[i], "--time"))
            timeLimit = std::stod(argv[i + 1]);
        else
        {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if ((argc - 5) % 2 != 0)
    {
        std::fprintf(stderr, "option %s needs a value\n", argv[argc - 1]);
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    try
    {
        // 1. Load the plugin; it refuses to load when built against another OMPL minor version.
        //    It must outlive everything it allocates, so it is declared first.
        const plugin::LoadedPlannerPlugin plugins(argv[1]);
        std::printf("plugin:   %s\nplanners:", plugins->description().c_str());
        for (const std::string &name : plugins->plannerNames())
            std::printf(" %s", name.c_str());
        std::printf("\n");

        // 2. The problem: a SimpleSetup with space information, start and goal, from the plugin.
        og::SimpleSetupPtr setup = plugins->loadProblem(argv[4]);

        // 3. Select the planner by name from the configuration file and solve.
        const std::vector<plugin::NamedPlannerConfig> configs = plugins->readPlannerConfigs(argv[2]);
        const plugin::NamedPlannerConfig &chosen = find(configs, argv[3]);
        setup->setPlanner(configure(*plugins, chosen, setup->getSpaceInformation()));
        const ob::PlannerStatus status = setup->solve(timeLimit);
        std::printf("config:   %s (type %s)\nstatus:   %s\n", chosen.name.c_str(), chosen.type.c_str(), status.asString().c_str());
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return 1;

        // The path in the space's own coordinates, read through the generic StateSpace interface.
        const og::PathGeometric &path = setup->getSolutionPath();
        const ob::StateSpacePtr &space = setup->getStateSpace();
        std::vector<double> reals;
        space->copyToReals(reals, path.getState(path.getStateCount() - 1));
        std::printf("path:     %zu states, dimension %u, last state", path.getStateCount(), space->getDimension());
        for (double v : reals)
            std::printf(" %.3f", v);
        std::printf("\n");

        // 4. OMPL Benchmark over every configuration in the file, each allocated by name.
        if (!benchmarkLog.empty())
        {
            ompl::tools::Benchmark benchmark(*setup, "plugin app: " + std::string(argv[4]));
            for (const plugin::NamedPlannerConfig &cfg : configs)
                benchmark.addPlanner(configure(*plugins, cfg, setup->getSpaceInformation()));
            // OMPL's progress bar on a terminal only; no simplification, so the log holds the planner's waypoints.
            const ompl::tools::Benchmark::Request request(timeLimit, 4096.0, runs, 0.05, isatty(STDOUT_FILENO) == 1, false, false);
            benchmark.benchmark(request);
            if (!benchmark.saveResultsToFile(benchmarkLog.c_str()))
                throw std::runtime_error("cannot write " + benchmarkLog);
            std::printf("benchmark: %zu configurations x %u runs written to %s\n", configs.size(), runs, benchmarkLog.c_str());
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
    return 0;
}
