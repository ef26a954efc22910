// ompl_aatsipp_query_table: per-query planning time, expansions and peak heap of AAt-SIPP, AA-SIPP
// and SIPP on the warehouse instances, each also on the static grid alone (same map and query, no
// dynamic obstacles). Prints Markdown tables (docs/benchmarks.md).
#include <malloc.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "BenchmarkSupport.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/LoadScenario.h"

// Heap accounting: every operator new/delete of the process goes through these counters, so the
// peak of bytes in use during a query is measured exactly (usable sizes, allocator overhead excluded).
namespace
{
    std::atomic<long long> g_heapInUse{0};
    std::atomic<long long> g_heapPeak{0};

    void *countedAlloc(std::size_t size)
    {
        void *p = std::malloc(size == 0 ? 1 : size);
        if (p == nullptr)
            throw std::bad_alloc();
        const long long now = g_heapInUse.fetch_add(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed) +
                              static_cast<long long>(malloc_usable_size(p));
        long long peak = g_heapPeak.load(std::memory_order_relaxed);
        while (now > peak && !g_heapPeak.compare_exchange_weak(peak, now, std::memory_order_relaxed))
        {
        }
        return p;
    }

    void countedFree(void *p) noexcept
    {
        if (p == nullptr)
            return;
        g_heapInUse.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
        std::free(p);
    }
}

void *operator new(std::size_t size) { return countedAlloc(size); }
void *operator new[](std::size_t size) { return countedAlloc(size); }
void operator delete(void *p) noexcept { countedFree(p); }
void operator delete[](void *p) noexcept { countedFree(p); }
void operator delete(void *p, std::size_t) noexcept { countedFree(p); }
void operator delete[](void *p, std::size_t) noexcept { countedFree(p); }

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_aatsipp;

namespace
{
    struct Options
    {
        std::string map = bench::defaultMapPath();
        std::uint32_t seed = 1;
        std::size_t obstacles = 128;
        std::size_t tasks = 100;
        unsigned int repeat = 5;  // timed repetitions per query; the median is kept
        double timeLimit = 10.0;  // s per query
        std::vector<std::string> configs = {"AATSIPP", "AA-SIPP", "SIPP"};
        std::string environment = "both";  // dynamic, static or both
        std::string csv;
        std::string instances;  // folder of task_NNN.json scenarios; empty: generate
        bool onePlanner = false;  // also: one SpaceInformation and one planner per configuration for all tasks
        std::vector<std::string> params;  // NAME=VALUE planner parameters for every configuration
        bool omplSolve = false;  // solve through ompl::base::Planner::solve(double), as an ob::PlannerPtr would
    };

    /**
     * AATSIPP::solveWithin(), whose search reads the clock itself; with --ompl-solve
     * ompl::base::Planner::solve(double), which for limits of 1 s or more evaluates the limit on a
     * thread of its own.
     */
    ob::PlannerStatus solveQuery(AATSIPP &planner, const Options &opt)
    {
        return opt.omplSolve ? planner.solve(opt.timeLimit) : planner.solveWithin(opt.timeLimit);
    }

    /** The configuration `name` with the --param settings added. */
    bench::SippConfig configFor(const std::string &name, const Options &opt)
    {
        bench::SippConfig cfg = bench::sippConfig(name);
        for (const std::string &p : opt.params)
        {
            const auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("--param " + p + ": expected NAME=VALUE, e.g. arrival_tolerance=0");
            cfg.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
        }
        return cfg;
    }

    struct QueryResult
    {
        bool solved = false;
        bool verified = false;
        double seconds = 0.0;      // thread CPU time, median over the repetitions
        double wallSeconds = 0.0;  // wall time, median over the repetitions
        double cost = 0.0;
        unsigned long long expansions = 0, generated = 0;
        long long peakHeap = 0;  // bytes above what was in use before the query
        std::vector<std::size_t> waived;  // obstacles the planner kept no inflated margin from
    };

    // Where a query's CPU time goes: the table alone (built by setup()), the first solve, and the
    // same query solved again by the same planner. The planner caches the cells' safe intervals
    // but examines each move's obstacles afresh within its departure window, so the second solve
    // differs from the first only by the cell intervals it no longer computes.
    struct Breakdown
    {
        double table = 0.0, cold = 0.0, warm = 0.0;  // s, thread CPU, medians over the repetitions
    };

    struct Run
    {
        bench::SippConfig cfg;  // with the --param settings
        std::string environment;
        std::vector<QueryResult> queries;
        std::vector<Breakdown> breakdowns;
    };

    double threadCpuSeconds()
    {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }

    // One query as a user runs it: allocate the planner on the SpaceInformation, set it up, solve.
    // The safe-interval table is built inside solve(), so its cost is included.
    [[gnu::noinline]] ob::PlannerStatus measuredQuery(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
                                                      const bench::SippConfig &cfg, const Options &opt, QueryResult &out,
                                                      std::unique_ptr<Plan> &plan)
    {
        auto planner = bench::makePlanner(si, cfg);
        planner->setProblemDefinition(pdef);
        planner->setup();
        const ob::PlannerStatus status = solveQuery(*planner, opt);
        out.expansions = planner->getExpansions();
        out.generated = planner->getGeneratedStates();
        out.waived = planner->getWaivedObstacles();
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
            plan = std::make_unique<Plan>(toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>()));
        return status;
    }

    QueryResult runQuery(const std::shared_ptr<const Scenario> &scenario, const ob::SpaceInformationPtr &si,
                         const bench::SippConfig &cfg, const Options &opt)
    {
        QueryResult r;
        std::vector<double> times, wallTimes;
        for (unsigned int k = 0; k < std::max(1u, opt.repeat); ++k)
        {
            const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
            std::unique_ptr<Plan> plan;
            const long long before = g_heapInUse.load();
            g_heapPeak.store(before);
            const auto t0 = std::chrono::steady_clock::now();
            const double c0 = threadCpuSeconds();
            const ob::PlannerStatus status = measuredQuery(si, pdef, cfg, opt, r, plan);
            times.push_back(threadCpuSeconds() - c0);
            wallTimes.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            r.peakHeap = g_heapPeak.load() - before;
            r.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
            if (plan && k == 0)
            {
                r.cost = plan->cost();
                r.verified = bench::verifyAsPromised(*scenario, *plan, cfg.inflate, cfg.planForTurns, r.waived).valid;
            }
        }
        r.seconds = bench::quantile(times, 0.5);
        r.wallSeconds = bench::quantile(wallTimes, 0.5);
        return r;
    }

    Breakdown breakdown(const Scenario &scenario, const ob::SpaceInformationPtr &si, const bench::SippConfig &cfg,
                        const Options &opt)
    {
        std::vector<double> table, cold, warm;
        for (unsigned int k = 0; k < std::max(1u, opt.repeat); ++k)
        {
            double c0 = threadCpuSeconds();
            {
                const SafeIntervalTable t(scenario, scenario.robot.radius, scenario.robot.moveSpeed, cfg.inflate);
                table.push_back(threadCpuSeconds() - c0);
            }
            const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
            auto planner = bench::makePlanner(si, cfg);
            planner->setProblemDefinition(pdef);
            planner->setup();
            c0 = threadCpuSeconds();
            solveQuery(*planner, opt);
            cold.push_back(threadCpuSeconds() - c0);
            planner->clear();  // drops the search, keeps the table and its caches
            pdef->clearSolutionPaths();
            c0 = threadCpuSeconds();
            solveQuery(*planner, opt);
            warm.push_back(threadCpuSeconds() - c0);
        }
        return {bench::quantile(table, 0.5), bench::quantile(cold, 0.5), bench::quantile(warm, 0.5)};
    }

    template <class F>
    std::vector<double> column(const std::vector<QueryResult> &q, F f)
    {
        std::vector<double> v;
        for (const QueryResult &r : q)
            v.push_back(f(r));
        return v;
    }

    double maxRssMiB()
    {
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        return static_cast<double>(u.ru_maxrss) / 1024.0;
    }
}

namespace
{
    /** The task as the environment poses it: "static" drops the dynamic obstacles (same map and query). */
    Scenario inEnvironment(const Scenario &task, const std::string &environment)
    {
        Scenario s = task;
        if (environment == "static")
            s.obstacles.clear();
        return s;
    }

    /** The dynamic / static comparison of one configuration's times, task by task. */
    struct Ratios
    {
        double ofMedians;
        std::vector<double> perQuery;
    };
    Ratios ratiosOf(const std::vector<double> &dynamic, const std::vector<double> &stat)
    {
        Ratios r{bench::quantile(dynamic, 0.5) / bench::quantile(stat, 0.5), {}};
        for (std::size_t q = 0; q < dynamic.size(); ++q)
            r.perQuery.push_back(dynamic[q] / stat[q]);
        return r;
    }

    /** Same map and same obstacles (the robots may differ): one SpaceInformation serves both. */
    bool sameWorld(const Scenario &a, const Scenario &b)
    {
        if (a.grid.width() != b.grid.width() || a.grid.height() != b.grid.height() || a.grid.cellSize() != b.grid.cellSize() ||
            a.obstacles.size() != b.obstacles.size())
            return false;
        for (std::size_t i = 0; i < a.grid.numCells(); ++i)
            if (a.grid.isBlocked(a.grid.cellOf(i)) != b.grid.isBlocked(b.grid.cellOf(i)))
                return false;
        for (std::size_t k = 0; k < a.obstacles.size(); ++k)
        {
            const DynamicObstacle &p = a.obstacles[k], &q = b.obstacles[k];
            if (p.radius != q.radius || p.waypoints.size() != q.waypoints.size())
                return false;
            for (std::size_t w = 0; w < p.waypoints.size(); ++w)
                if (p.waypoints[w].t != q.waypoints[w].t || p.waypoints[w].x != q.waypoints[w].x ||
                    p.waypoints[w].y != q.waypoints[w].y)
                    return false;
        }
        return true;
    }

    /**
     * One SpaceInformation (the first task's map and obstacles, or the map alone for the static
     * environment) and one planner answer every task in turn, as an application with fixed
     * obstacles would: setup() once, then per task clear(), a new problem definition and solve().
     * Each query's CPU time is its solve(); the first also includes setup(). With both
     * environments, the ratios of the two planners' times follow.
     */
    void onePlannerTable(const std::vector<Scenario> &scenarios, const std::vector<std::string> &configs,
                         const std::vector<std::string> &environments, const Options &opt)
    {
        for (std::size_t task = 1; task < scenarios.size(); ++task)
            if (!sameWorld(scenarios.front(), scenarios[task]))
            {
                std::printf("\nOne planner for all tasks: not run, task %zu has another map or other obstacles than task 0\n", task);
                return;
            }
        std::printf("\nOne planner per configuration and environment for all %zu tasks (same SpaceInformation, clear() between "
                    "queries; CPU time of each solve(), the first query also with setup(); each task's median over %u pass(es) of "
                    "all tasks, each pass with a fresh planner):\n\n",
                    scenarios.size(), std::max(1u, opt.repeat));
        std::printf("| configuration | environment | solved | verified | CPU median ms | CPU p90 ms | CPU max ms | first query ms | "
                    "expansions median |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        struct Times
        {
            std::string config, environment;
            std::vector<double> ms;
        };
        std::vector<Times> all;
        for (const std::string &name : configs)
            for (const std::string &env : environments)
            {
                std::vector<Scenario> queries;
                for (const Scenario &task : scenarios)
                    queries.push_back(inEnvironment(task, env));
                const auto shared = std::make_shared<const Scenario>(queries.front());
                const bench::SippConfig cfg = configFor(name, opt);
                // Each repetition is a pass over all tasks with a fresh SpaceInformation and
                // planner (a query asked twice of one planner would find its own caches); every
                // task keeps the median of its passes' times.
                std::vector<std::vector<double>> passes(scenarios.size());
                std::vector<double> expansions;
                std::vector<double> firsts;
                std::size_t solved = 0, verified = 0;
                for (unsigned int rep = 0; rep < std::max(1u, opt.repeat); ++rep)
                {
                    const ob::SpaceInformationPtr si = createSpaceInformation(shared);
                    auto planner = bench::makePlanner(si, cfg);
                    for (std::size_t task = 0; task < scenarios.size(); ++task)
                    {
                        const Scenario &query = queries[task];
                        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si, query.robot);
                        planner->clear();
                        planner->setProblemDefinition(pdef);
                        const double c0 = threadCpuSeconds();
                        if (task == 0)
                            planner->setup();
                        const ob::PlannerStatus status = solveQuery(*planner, opt);
                        const double seconds = threadCpuSeconds() - c0;
                        if (task == 0)
                            firsts.push_back(seconds * 1e3);
                        passes[task].push_back(seconds * 1e3);
                        if (rep > 0)
                            continue;  // the plans and counts of a pass are those of every pass
                        expansions.push_back(static_cast<double>(planner->getExpansions()));
                        if (status == ob::PlannerStatus::EXACT_SOLUTION)
                        {
                            ++solved;
                            const Plan plan = toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>());
                            verified += bench::verifyAsPromised(query, plan, cfg.inflate, cfg.planForTurns,
                                                                planner->getWaivedObstacles())
                                            .valid;
                        }
                    }
                }
                std::vector<double> ms;
                for (const std::vector<double> &t : passes)
                    ms.push_back(bench::quantile(t, 0.5));
                const double first = bench::quantile(firsts, 0.5) / 1e3;
                std::printf("| %s | %s | %zu/%zu | %zu | %.3f | %.3f | %.3f | %.3f | %.0f |\n", cfg.name.c_str(), env.c_str(),
                            solved, scenarios.size(), verified, bench::quantile(ms, 0.5), bench::quantile(ms, 0.9),
                            bench::quantile(ms, 1.0), first * 1e3, bench::quantile(expansions, 0.5));
                all.push_back({cfg.name, env, std::move(ms)});
            }
        if (environments.size() != 2)
            return;
        // Both environments served by one planner each: what is left of the ratio when every
        // cache lives as long as the obstacles do.
        std::printf("\n| configuration | one planner: ratio of median CPU times (dynamic / static) | per-query ratio median | "
                    "per-query ratio p90 | CPU of all queries ms, dynamic / static |\n|---|---|---|---|---|\n");
        for (std::size_t i = 0; i + 1 < all.size(); i += 2)
        {
            const Times &dyn = all[i], &stat = all[i + 1];
            const Ratios r = ratiosOf(dyn.ms, stat.ms);
            const auto sum = [](const std::vector<double> &v) { return std::accumulate(v.begin(), v.end(), 0.0); };
            std::printf("| %s | %.2f | %.2f | %.2f | %.1f / %.1f |\n", dyn.config.c_str(), r.ofMedians,
                        bench::quantile(r.perQuery, 0.5), bench::quantile(r.perQuery, 0.9), sum(dyn.ms), sum(stat.ms));
        }
    }
}

int main(int argc, char **argv)
{
    Options opt;
    CLI::App app{"Per-query planning time, expansions and peak heap of the SIPP family on the warehouse instances"};
    app.add_option("--map", opt.map, "map: AA-SIPP-m .xml, MovingAI .map or ROS map_server .yaml")->capture_default_str();
    app.add_option("--seed", opt.seed, "instance seed")->capture_default_str();
    app.add_option("--obstacles", opt.obstacles, "number of dynamic obstacles")->capture_default_str();
    app.add_option("--tasks", opt.tasks, "number of tasks")->capture_default_str();
    app.add_option("--repeat", opt.repeat, "timed repetitions per query (median kept)")->capture_default_str();
    app.add_option("--time-limit", opt.timeLimit, "time limit per query, s")->capture_default_str();
    app.add_option("--configs", opt.configs, "configurations, comma-separated")->delimiter(',')->capture_default_str();
    app.add_option("--environment", opt.environment, "dynamic, static or both")
        ->check(CLI::IsMember({"dynamic", "static", "both"}))
        ->capture_default_str();
    app.add_option("--csv", opt.csv, "also write every query's numbers to this CSV file");
    app.add_option("--instances", opt.instances,
                   "read the tasks from this folder's task_NNN.json scenarios (as `aatsipp generate` writes them) "
                   "instead of generating them; --map, --seed, --obstacles and --tasks are then ignored")
        ->check(CLI::ExistingDirectory);
    app.add_flag("--one-planner", opt.onePlanner,
                 "also run every configuration as one planner on one SpaceInformation serving all tasks in turn "
                 "(clear() between queries), in each environment asked for: its safe-interval table, cached move windows and line-of-sight answers carry over");
    app.add_flag("--ompl-solve", opt.omplSolve,
                 "solve through ompl::base::Planner::solve(double), as calls through an ob::PlannerPtr or SimpleSetup do "
                 "(for limits of 1 s or more OMPL evaluates the limit on a thread of its own), instead of AATSIPP::solveWithin()");
    app.add_option("--param", opt.params,
                   "NAME=VALUE: a planner parameter set by name on every configuration (repeatable), e.g. arrival_tolerance=0");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    try
    {
        const auto g0 = std::chrono::steady_clock::now();
        const double rssStart = maxRssMiB();
        std::vector<Scenario> scenarios;
        if (opt.instances.empty())
        {
            const InstanceSet set = bench::warehouseInstances(opt.map, opt.seed, opt.obstacles, opt.tasks);
            for (std::size_t task = 0; task < set.tasks.size(); ++task)
                scenarios.push_back(set.scenario(task));
        }
        else
        {
            std::vector<std::filesystem::path> files;
            for (const auto &e : std::filesystem::directory_iterator(opt.instances))
                if (e.path().extension() == ".json" && e.path().filename().string().rfind("task_", 0) == 0)
                    files.push_back(e.path());
            std::sort(files.begin(), files.end());
            if (files.empty())
                throw std::runtime_error("--instances " + opt.instances + ": no task_NNN.json scenario in the folder");
            for (const auto &f : files)
                scenarios.push_back(io::loadScenario(f.string()));
        }
        const double genSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
        const double rssAfterGeneration = maxRssMiB();

        std::vector<std::string> environments;
        if (opt.environment != "static")
            environments.push_back("dynamic");
        if (opt.environment != "dynamic")
            environments.push_back("static");

        std::vector<Run> runs;
        std::vector<double> setupSeconds;
        for (const std::string &config : opt.configs)
            for (const std::string &env : environments)
                runs.push_back({configFor(config, opt), env, {}, {}});
        for (std::size_t task = 0; task < scenarios.size(); ++task)
            for (const std::string &env : environments)
            {
                auto scenario = std::make_shared<const Scenario>(inEnvironment(scenarios[task], env));
                const auto t0 = std::chrono::steady_clock::now();
                const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
                if (env == "dynamic")
                    setupSeconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                for (Run &run : runs)
                    if (run.environment == env)
                    {
                        run.queries.push_back(runQuery(scenario, si, run.cfg, opt));
                        run.breakdowns.push_back(breakdown(*scenario, si, run.cfg, opt));
                    }
            }

        if (opt.instances.empty())
            std::printf("instances: seed %u, %zu obstacles, %zu tasks, generated in %.2f s; ", opt.seed,
                        scenarios.front().obstacles.size(), scenarios.size(), genSeconds);
        else
            std::printf("instances: %zu tasks read from %s in %.2f s; ", scenarios.size(), opt.instances.c_str(), genSeconds);
        std::printf("createSpaceInformation median %.3f ms\n", 1e3 * bench::quantile(setupSeconds, 0.5));
        std::printf("repetitions per query: %u (median kept); peak RSS: %.1f MiB at start, %.1f MiB after generation, %.1f MiB at the end\n\n",
                    opt.repeat, rssStart, rssAfterGeneration, maxRssMiB());

        std::printf("| configuration | environment | solved | verified | CPU median ms | CPU p90 ms | CPU max ms | wall median ms | "
                    "expansions median | expansions p90 | expansions max | peak heap median KiB | peak heap p90 KiB | peak heap max KiB |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const Run &run : runs)
        {
            const auto ms = column(run.queries, [](const QueryResult &r) { return 1e3 * r.seconds; });
            const auto wall = column(run.queries, [](const QueryResult &r) { return 1e3 * r.wallSeconds; });
            const auto ex = column(run.queries, [](const QueryResult &r) { return static_cast<double>(r.expansions); });
            const auto kib = column(run.queries, [](const QueryResult &r) { return r.peakHeap / 1024.0; });
            const auto solved = std::count_if(run.queries.begin(), run.queries.end(), [](const QueryResult &r) { return r.solved; });
            const auto verified = std::count_if(run.queries.begin(), run.queries.end(), [](const QueryResult &r) { return r.verified; });
            std::printf("| %s | %s | %ld/%zu | %ld | %.3f | %.3f | %.3f | %.3f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |\n",
                        run.cfg.name.c_str(), run.environment.c_str(), static_cast<long>(solved), run.queries.size(),
                        static_cast<long>(verified), bench::quantile(ms, 0.5), bench::quantile(ms, 0.9), bench::quantile(ms, 1.0),
                        bench::quantile(wall, 0.5), bench::quantile(ex, 0.5),
                        bench::quantile(ex, 0.9), bench::quantile(ex, 1.0), bench::quantile(kib, 0.5), bench::quantile(kib, 0.9),
                        bench::quantile(kib, 1.0));
        }

        std::printf("\n| configuration | environment | table construction median ms | first solve median ms | second solve median ms "
                    "|\n|---|---|---|---|---|\n");
        for (const Run &run : runs)
        {
            const auto median = [&](double Breakdown::*m) {
                std::vector<double> v;
                for (const Breakdown &b : run.breakdowns)
                    v.push_back(b.*m);
                return bench::quantile(v, 0.5);
            };
            std::printf("| %s | %s | %.3f | %.3f | %.3f |\n", run.cfg.name.c_str(), run.environment.c_str(),
                        1e3 * median(&Breakdown::table), 1e3 * median(&Breakdown::cold), 1e3 * median(&Breakdown::warm));
        }

        if (environments.size() == 2)
        {
            // A query's ratio is the product of how many more states the dynamic search expands
            // (the problem's doing as much as the planner's) and what each expansion costs.
            std::printf("\n| configuration | ratio of median CPU times (dynamic / static) | per-query ratio median | per-query ratio p90 | "
                        "per-query ratio max | dynamic cost / static cost (median) | expansions ratio median | "
                        "time per expansion ratio median |\n|---|---|---|---|---|---|---|---|\n");
            for (std::size_t i = 0; i + 1 < runs.size(); i += 2)
            {
                const Run &dyn = runs[i], &stat = runs[i + 1];
                std::vector<double> dynMs, statMs, costRatio, expansionRatio, perExpansionRatio;
                for (std::size_t q = 0; q < dyn.queries.size(); ++q)
                {
                    const QueryResult &d = dyn.queries[q], &s = stat.queries[q];
                    dynMs.push_back(d.seconds);
                    statMs.push_back(s.seconds);
                    if (d.solved && s.solved)
                        costRatio.push_back(d.cost / s.cost);
                    if (d.expansions > 0 && s.expansions > 0)
                    {
                        const double e = static_cast<double>(d.expansions) / static_cast<double>(s.expansions);
                        expansionRatio.push_back(e);
                        perExpansionRatio.push_back(d.seconds / s.seconds / e);
                    }
                }
                const Ratios r = ratiosOf(dynMs, statMs);
                std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.4f | %.2f | %.2f |\n", dyn.cfg.name.c_str(), r.ofMedians,
                            bench::quantile(r.perQuery, 0.5), bench::quantile(r.perQuery, 0.9), bench::quantile(r.perQuery, 1.0),
                            bench::quantile(costRatio, 0.5),
                            bench::quantile(expansionRatio, 0.5), bench::quantile(perExpansionRatio, 0.5));
            }
        }

        if (opt.onePlanner)
            onePlannerTable(scenarios, opt.configs, environments, opt);

        if (!opt.csv.empty())
        {
            std::ofstream out(opt.csv);
            if (!out)
                throw std::runtime_error("cannot write " + opt.csv);
            out << "config,environment,task,solved,verified,cpu_seconds,wall_seconds,cost,expansions,generated,peak_heap_bytes\n";
            for (const Run &run : runs)
                for (std::size_t q = 0; q < run.queries.size(); ++q)
                {
                    const QueryResult &r = run.queries[q];
                    out << run.cfg.name << ',' << run.environment << ',' << q << ',' << r.solved << ',' << r.verified << ','
                        << r.seconds << ',' << r.wallSeconds << ',' << r.cost << ',' << r.expansions << ',' << r.generated << ',' << r.peakHeap << '\n';
                }
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_query_table: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
