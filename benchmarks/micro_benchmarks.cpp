// ompl_aatsipp_micro_benchmarks: Google Benchmark timings of the pieces of a query on the paper's
// warehouse set-up (seed 1, 128 obstacles, 100 tasks): safe intervals of a cell and of an edge,
// the search's earliest-departure question about a move, one whole OMPL solve, obstacle
// generation (128 obstacles, and the 512 of the scaling target), and one execution of a ~100 s
// plan by the tracker.
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "BenchmarkSupport.h"
#include "control/Tracker.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/AASippM.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_aatsipp;

namespace
{
    constexpr std::uint32_t kSeed = 1;
    constexpr std::size_t kObstacles = 128;
    constexpr std::size_t kTasks = 100;

    const InstanceSet &warehouse()
    {
        static const InstanceSet set = [] {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            return bench::warehouseInstances(bench::defaultMapPath(), kSeed, kObstacles, kTasks);
        }();
        return set;
    }

    // Task 0's scenario: the 128 obstacles are shared by all tasks, so any task's table is the same.
    const Scenario &scenario0()
    {
        static const Scenario s = warehouse().scenario(0);
        return s;
    }

    std::unique_ptr<SafeIntervalTable> freshTable()
    {
        const Scenario &s = scenario0();
        return std::make_unique<SafeIntervalTable>(s, s.robot.radius, s.robot.moveSpeed, 0.0);
    }

    std::vector<Cell> freeCells()
    {
        std::vector<Cell> cells;
        const Grid &g = scenario0().grid;
        for (std::size_t i = 0; i < g.numCells(); ++i)
            if (!g.isBlocked(g.cellOf(i)))
                cells.push_back(g.cellOf(i));
        return cells;
    }

    void BM_SafeIntervalTableConstruction(benchmark::State &state)
    {
        scenario0();  // generate the instances before timing
        for (auto _ : state)
            benchmark::DoNotOptimize(freshTable());
        state.counters["sections"] = static_cast<double>(freshTable()->numSections());
    }
    BENCHMARK(BM_SafeIntervalTableConstruction)->Unit(benchmark::kMicrosecond);

    // Asks ask(table, i) for i = 0, 1, ... of n questions, one per iteration, on a fresh table
    // that is replaced (untimed) once all n have been asked, so no answer comes from the cache.
    template <class F>
    void askEachOnce(benchmark::State &state, std::size_t n, F &&ask)
    {
        auto table = freshTable();
        std::size_t next = 0;
        for (auto _ : state)
        {
            if (next == n)
            {
                state.PauseTiming();
                table = freshTable();
                next = 0;
                state.ResumeTiming();
            }
            ask(*table, next++);
        }
    }

    // The moves from every free cell to the free cell at offset (dcol, drow) of the benchmark's
    // arguments: (1, 0) and (1, 1) are grid moves, (3, 1) a typical any-angle shortcut.
    std::vector<std::pair<Cell, Cell>> movesAt(const benchmark::State &state)
    {
        const int dc = static_cast<int>(state.range(0)), dr = static_cast<int>(state.range(1));
        const Grid &g = scenario0().grid;
        std::vector<std::pair<Cell, Cell>> moves;
        for (const Cell c : freeCells())
        {
            const Cell to{c.col + dc, c.row + dr};
            if (!g.isBlocked(to))
                moves.push_back({c, to});
        }
        return moves;
    }

    // Each iteration computes one cell's intervals for the first time (the cells in turn).
    void BM_CellSafeIntervals(benchmark::State &state)
    {
        const std::vector<Cell> cells = freeCells();
        std::size_t intervals = 0;
        askEachOnce(state, cells.size(), [&](SafeIntervalTable &t, std::size_t i) { intervals += t.cellIntervals(cells[i]).size(); });
        state.counters["intervals per cell"] = benchmark::Counter(static_cast<double>(intervals), benchmark::Counter::kAvgIterations);
    }
    BENCHMARK(BM_CellSafeIntervals);

    // Unsafe departure windows over the whole timeline of moves never asked about before.
    void BM_EdgeSafeIntervals(benchmark::State &state)
    {
        const std::vector<std::pair<Cell, Cell>> moves = movesAt(state);
        std::size_t windows = 0;
        askEachOnce(state, moves.size(), [&](SafeIntervalTable &t, std::size_t i) {
            windows += t.edgeUnsafeDepartures(moves[i].first, moves[i].second).size();
        });
        state.counters["windows per edge"] = benchmark::Counter(static_cast<double>(windows), benchmark::Counter::kAvgIterations);
    }
    BENCHMARK(BM_EdgeSafeIntervals)->Args({1, 0})->Args({1, 1})->Args({3, 1});

    // The search's own question about a move: the earliest safe departure at or after lo (no
    // later bound), each move asked once per table at a time drawn in [0, 60] s with a fixed
    // seed. Counters: the share of answers that are lo itself (departsClear's case) and of
    // moves never safe again.
    void BM_EarliestDeparture(benchmark::State &state)
    {
        const std::vector<std::pair<Cell, Cell>> moves = movesAt(state);
        std::mt19937 rng(kSeed);
        std::uniform_real_distribution<double> when(0.0, 60.0);
        std::vector<double> los(moves.size());
        for (double &lo : los)
            lo = when(rng);
        std::size_t atOnce = 0, never = 0;
        askEachOnce(state, moves.size(), [&](SafeIntervalTable &t, std::size_t i) {
            const double d = t.earliestSafeDeparture(moves[i].first, moves[i].second, los[i], std::numeric_limits<double>::infinity());
            atOnce += d == los[i];
            never += !std::isfinite(d);
        });
        state.counters["at lo"] = benchmark::Counter(static_cast<double>(atOnce), benchmark::Counter::kAvgIterations);
        state.counters["never"] = benchmark::Counter(static_cast<double>(never), benchmark::Counter::kAvgIterations);
    }
    BENCHMARK(BM_EarliestDeparture)->Args({1, 0})->Args({1, 1})->Args({3, 1});

    struct TaskSetup
    {
        std::shared_ptr<const Scenario> scenario;
        ob::SpaceInformationPtr si;
    };

    const std::vector<TaskSetup> &taskSetups(bool withObstacles)
    {
        static std::vector<TaskSetup> setups[2];
        std::vector<TaskSetup> &v = setups[withObstacles];
        if (v.empty())
            for (std::size_t i = 0; i < warehouse().tasks.size(); ++i)
            {
                Scenario s = warehouse().scenario(i);
                if (!withObstacles)
                    s.obstacles.clear();
                auto scenario = std::make_shared<const Scenario>(std::move(s));
                v.push_back({scenario, createSpaceInformation(scenario)});
            }
        return v;
    }

    // One query as a user runs it on a ready SpaceInformation: planner allocation, setup and solve
    // (the safe-interval table is built inside solve()). One iteration per task, all 100 tasks in
    // turn: the time per iteration is the *mean* query time over the set.
    void BM_Query(benchmark::State &state, const char *config, bool withObstacles)
    {
        const std::vector<TaskSetup> &setups = taskSetups(withObstacles);
        const bench::SippConfig &cfg = bench::sippConfig(config);
        std::size_t next = 0, solved = 0;
        unsigned long long expansions = 0;
        for (auto _ : state)
        {
            const TaskSetup &t = setups[next++ % setups.size()];
            state.PauseTiming();
            const ob::ProblemDefinitionPtr pdef = createProblemDefinition(t.si);
            state.ResumeTiming();
            auto planner = bench::makePlanner(t.si, cfg);
            planner->setProblemDefinition(pdef);
            planner->setup();
            solved += planner->solveWithin(10.0) == ob::PlannerStatus::EXACT_SOLUTION;
            expansions += planner->getExpansions();
        }
        state.counters["solved"] = benchmark::Counter(static_cast<double>(solved), benchmark::Counter::kAvgIterations);
        state.counters["expansions"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kAvgIterations);
    }
    BENCHMARK_CAPTURE(BM_Query, AATSIPP, "AATSIPP", true)->Iterations(kTasks)->Unit(benchmark::kMillisecond);
    BENCHMARK_CAPTURE(BM_Query, AA_SIPP, "AA-SIPP", true)->Iterations(kTasks)->Unit(benchmark::kMillisecond);
    BENCHMARK_CAPTURE(BM_Query, SIPP, "SIPP", true)->Iterations(kTasks)->Unit(benchmark::kMillisecond);
    BENCHMARK_CAPTURE(BM_Query, AATSIPP_static_grid, "AATSIPP", false)->Iterations(kTasks)->Unit(benchmark::kMillisecond);

    // The whole experiment set-up: 128 obstacles planned one by one with AAt-SIPP (the arguments:
    // PrioritizedOptions::concurrentRobots, robots searched at once on threads, and robotsAhead,
    // 0 for as many as the threads), then 100 tasks. Wall time, since the searches run on other
    // threads too.
    InstanceSet timeGeneration(benchmark::State &state, std::size_t obstacles, PrioritizedOptions::Order order,
                               std::int64_t threads, std::int64_t ahead)
    {
        const Grid grid = io::readAASippMMap(bench::defaultMapPath());
        InstanceSetOptions options;
        options.seed = kSeed;
        options.numObstacles = obstacles;
        options.numTasks = kTasks;
        options.obstacleOrder = order;
        options.concurrentRobots = static_cast<unsigned int>(threads);
        options.robotsAhead = static_cast<unsigned int>(ahead);
        InstanceSet set;
        for (auto _ : state)
            benchmark::DoNotOptimize(set = generateInstances(grid, options));
        return set;
    }

    void BM_GenerateInstances128(benchmark::State &state)
    {
        timeGeneration(state, kObstacles, PrioritizedOptions::Order::AsGiven, state.range(0), state.range(1));
    }
    BENCHMARK(BM_GenerateInstances128)
        ->Args({1, 0})
        ->Args({2, 0})
        ->Args({2, 5})
        ->Iterations(3)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);

    // The scaling target: 512 obstacles planned on the warehouse map, and the 100 tasks. The
    // arguments: the order of planning (0 as drawn, the paper's set-up; 1 shortest first, AA-SIPP(m)'s
    // shortest_first), robots searched at once on threads, robots ahead (0: as many as the threads).
    // Counters: prioritized calls (robots that cannot be planned are drawn again) and robots
    // searched again. Wall time, one iteration each: a few seconds apiece.
    void BM_GenerateInstances512(benchmark::State &state)
    {
        const InstanceSet set =
            timeGeneration(state, 512, state.range(0) == 0 ? PrioritizedOptions::Order::AsGiven : PrioritizedOptions::Order::ShortestFirst,
                           state.range(1), state.range(2));
        state.counters["calls"] = static_cast<double>(set.obstacleTries);
        state.counters["searched_again"] = static_cast<double>(set.obstaclesSearchedAgain);
    }
    BENCHMARK(BM_GenerateInstances512)
        ->ArgNames({"shortest_first", "threads", "ahead"})
        ->Args({0, 1, 0})
        ->Args({0, 2, 5})
        ->Args({1, 1, 0})
        ->Args({1, 2, 5})
        ->Iterations(1)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);

    // The AAt-SIPP plan of the task whose arrival time is closest to 100 s, held at its goal
    // (a wait, as a plan ends) until t = 100 s when it arrives earlier: a plan of at least 100 s.
    const std::pair<std::shared_ptr<const Scenario>, Plan> &plan100s()
    {
        static const std::pair<std::shared_ptr<const Scenario>, Plan> best = [] {
            std::pair<std::shared_ptr<const Scenario>, Plan> b;
            for (const TaskSetup &t : taskSetups(true))
            {
                const ob::ProblemDefinitionPtr pdef = createProblemDefinition(t.si);
                auto planner = bench::makePlanner(t.si, bench::sippConfig("AATSIPP"));
                planner->setProblemDefinition(pdef);
                planner->setup();
                if (planner->solveWithin(10.0) != ob::PlannerStatus::EXACT_SOLUTION)
                    continue;
                const Plan p = toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>());
                if (b.second.waypoints.empty() || std::abs(p.cost() - 100.0) < std::abs(b.second.cost() - 100.0))
                    b = {t.scenario, p};
            }
            if (!b.second.waypoints.empty() && b.second.cost() < 100.0)
            {
                TimedPose held = b.second.waypoints.back();
                held.t = 100.0;
                b.second.waypoints.push_back(held);
            }
            return b;
        }();
        return best;
    }

    // Flatness-based tracking with the paper's a_max = 5, l1 = -4, l2 = -5 (RK4 at the default step);
    // range(0) = 1 also checks collisions against the scenario along the executed trajectory.
    void BM_TrackerExecute(benchmark::State &state)
    {
        const auto &[scenario, plan] = plan100s();
        const control::Tracker tracker;
        const ScenarioWorkspace workspace(scenario);
        const control::PlannedPath path = toPlannedPath(plan);
        const bool check = state.range(0) != 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(tracker.execute(path, check ? &workspace : nullptr));
        state.counters["plan seconds"] = plan.cost();
        state.counters["waypoints"] = static_cast<double>(plan.waypoints.size());
    }
    BENCHMARK(BM_TrackerExecute)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
}

BENCHMARK_MAIN();
