// ompl_aatsipp_benchmark: OMPL Benchmark runs of AAt-SIPP, AA-SIPP, SIPP and stock OMPL planners
// on the paper's warehouse instances, one Benchmark (one .log) per task. Read the logs with
// ompl_benchmark_statistics and Planner Arena (docs/ompl-benchmark.md).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/config.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "BenchmarkSupport.h"
#include "Shard.h"
#include "SpaceTimeRrtStar.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/io/WriteFile.h"
#include "ompl_aatsipp/detail/OmplCompat.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;
using namespace ompl_aatsipp;

namespace
{
    struct Options
    {
        std::string map = bench::defaultMapPath();
        std::uint32_t seed = 1;
        std::size_t obstacles = 128;
        std::size_t tasks = 100;
        std::size_t firstTask = 0;
        unsigned int runs = 1;
        double timeLimit = 1.0;    // s per run
        double memoryLimit = 4096; // MB per run
        double timeHorizon = 300;  // s, time bounds of the space, sampled by the stock planners
        double relaxedGoalRadius = 0.5;  // m
        std::string output = "benchmark-results";
        std::vector<std::string> planners = {"AATSIPP", "AA-SIPP", "SIPP", "AATSIPP inflate 0.2", "RRTConnect", "RRT",
                                             "RRT relaxed"};
        bool progress = false;
        bool simplify = false;        // let Benchmark simplify solutions (to show why it is off)
        bool showViolations = false;  // print the verifier's first violation for every solved path it rejects
        std::string shard;                // "I/N": only the tasks of that shard (docs/cluster.md)
        std::vector<std::string> merge;   // shard folders to gather into `output`
    };

    // The options that define the logs; shards to merge must agree on them.
    std::string gridKey(const Options &o)
    {
        std::ostringstream k;
        k << "map=" << o.map << " seed=" << o.seed << " obstacles=" << o.obstacles << " tasks=" << o.tasks << " first-task=" << o.firstTask
          << " runs=" << o.runs << " time-limit=" << bench::exact(o.timeLimit) << " memory-limit=" << bench::exact(o.memoryLimit)
          << " time-horizon=" << bench::exact(o.timeHorizon) << " relaxed-goal-radius=" << bench::exact(o.relaxedGoalRadius)
          << " simplify=" << o.simplify << " planners=";
        for (const std::string &p : o.planners)
            k << p << ';';
        return k.str();
    }

    // Stock planners are run against the project's checker and validator untouched, except "RRT
    // relaxed": translations may turn (the validator's combined motion) and the goal is any state
    // within relaxedGoalRadius of the goal centre, so that a sampling planner can reach it at all.
    struct StockConfig
    {
        bool combinedMotion = false;
        bool relaxedGoal = false;
    };

    const char *const kStockPlanners[] = {"RRTConnect", "RRT", "RRT relaxed"};

    bool isSippConfig(const std::string &name)
    {
        return std::any_of(bench::sippConfigs().begin(), bench::sippConfigs().end(),
                           [&](const bench::SippConfig &c) { return c.name == name; });
    }

    const std::string kStrrtStar = bench::kStrrtStarName;

    ob::PlannerPtr makeStockPlanner(const ob::SpaceInformationPtr &si, const std::string &name, StockConfig &cfg)
    {
        ob::PlannerPtr p;
        if (name == "RRTConnect")
            p = std::make_shared<og::RRTConnect>(si);
        else
            p = std::make_shared<og::RRT>(si);
        cfg.combinedMotion = cfg.relaxedGoal = name == "RRT relaxed";
        p->setName(name);
        return p;
    }

    std::string taskLogName(std::size_t task)
    {
        char buf[32];
        std::snprintf(buf, sizeof buf, "task_%03zu.log", task);
        return buf;
    }

    // Debian's OMPL 1.5.2 defines OMPL_VERSION as "", so the log's first line reads "OMPL version "
    // and Planner Arena finds no version; put the numeric one there.
    std::string withVersion(const ot::Benchmark &b)
    {
        std::ostringstream ss;
        b.saveResultsToStream(ss);
        std::string log = ss.str();
        const std::string empty = "OMPL version \n";
        if (log.compare(0, empty.size(), empty) == 0)
            log.replace(0, empty.size(), "OMPL version " + ompl_aatsipp::detail::omplVersionString() + "\n");
        return log;
    }

    struct Tally
    {
        unsigned int runs = 0, solved = 0, correct = 0, verified = 0, allInflated = 0;
        double time = 0.0;
    };

    /**
     * The same independent check for every planner's run: verifyPlan on its path (`plan`, null
     * without a solution; `exact` = it reaches the goal), against what the AAt-SIPP family
     * promises for theirs (`sipp`) and with `vopt` for the others. Records "verified",
     * "arrival time" and the verifier's figures in `run` and counts the run in `t`.
     */
    void judgeRun(const Options &opt, const Scenario &scenario, std::size_t task, const std::string &name, const Plan *plan,
                  bool exact, const AATSIPP *sipp, const VerifierOptions &vopt, ot::Benchmark::RunProperties &run, Tally &t)
    {
        ++t.runs;
        t.time += std::stod(run["time REAL"]);
        bool verified = false;
        if (plan)
        {
            const VerificationReport rep = sipp ? bench::verifyAgainstPlanner(scenario, *plan, *sipp) : verifyPlan(scenario, *plan, vopt);
            if (sipp)
            {
                // The paper's delta on every obstacle, waiver or not.
                const bool strict = bench::verifyAsPromised(scenario, *plan, sipp->getInflate(), sipp->getPlanForTurns()).valid;
                run["verified all inflated BOOLEAN"] = strict && exact ? "1" : "0";
                t.allInflated += strict && exact;
            }
            verified = rep.valid && exact;
            if (opt.showViolations && exact && !rep.valid)
                std::printf("task %zu, %s: not verified (%zu violations): %s\n", task, name.c_str(), rep.violations.size(),
                            rep.violations.empty() ? "" : rep.violations.front().c_str());
            run["arrival time REAL"] = std::to_string(plan->cost());
            run["verifier violations INTEGER"] = std::to_string(rep.violations.size());
            run["min dynamic clearance REAL"] = std::to_string(rep.minDynamicClearance);
            run["min static clearance REAL"] = std::to_string(rep.minStaticClearance);
            t.solved += exact;
            t.correct += run["correct solution BOOLEAN"] == "1";
        }
        run["verified BOOLEAN"] = verified ? "1" : "0";
        if (sipp != nullptr && run.count("verified all inflated BOOLEAN") == 0)
            run["verified all inflated BOOLEAN"] = "0";
        t.verified += verified;
    }

    /** Benchmark whose results can take the planners of another run on the same task (another state space). */
    class MergedBenchmark : public ot::Benchmark
    {
    public:
        using ot::Benchmark::Benchmark;
        bool hasPlanners() const { return !planners_.empty(); }
        /** Appends e's planners; takes all of e when this one ran no planner. */
        void merge(const CompleteExperiment &e)
        {
            if (exp_.planners.empty())
            {
                exp_ = e;
                return;
            }
            exp_.planners.insert(exp_.planners.end(), e.planners.begin(), e.planners.end());
            exp_.totalDuration += e.totalDuration;
        }
    };

    // ST-RRT* is built only against an OMPL that has it (SpaceTimeRrtStar.cpp, CMake's check).
#ifdef OMPL_AATSIPP_HAVE_STRRTSTAR
    constexpr bool kHaveStrrtStar = true;
    /** ST-RRT*'s runs on the task, judged as the others' (positions, turns taking no time). */
    ot::Benchmark::CompleteExperiment benchmarkStrrtStar(const Options &opt, const std::shared_ptr<const Scenario> &scenario,
                                                         std::size_t task, const ot::Benchmark::Request &req,
                                                         const std::function<void(ot::Benchmark &)> &setupExperiment, Tally &t)
    {
        VerifierOptions vopt;
        vopt.instantaneousTurns = true;
        return bench::benchmarkStrrtStar(scenario, req, setupExperiment,
                                         [&](const Plan *plan, ot::Benchmark::RunProperties &run) {
                                             judgeRun(opt, *scenario, task, kStrrtStar, plan, plan != nullptr, nullptr, vopt, run, t);
                                         });
    }
#else
    constexpr bool kHaveStrrtStar = false;
    /** ST-RRT*'s runs on the task, judged as the others' (positions, turns taking no time). */
    ot::Benchmark::CompleteExperiment benchmarkStrrtStar(const Options &opt, const std::shared_ptr<const Scenario> &scenario,
                                                         std::size_t task, const ot::Benchmark::Request &req,
                                                         const std::function<void(ot::Benchmark &)> &setupExperiment, Tally &t)
    {
        (void)opt, (void)scenario, (void)task, (void)req, (void)setupExperiment, (void)t;
        throw std::logic_error("ST-RRT* is not built");
    }
#endif

    void requireKnownPlanner(const std::string &name)
    {
        if (name == kStrrtStar && !kHaveStrrtStar)
            throw std::invalid_argument("planner '" + name + "' is not built: OMPL " + ompl_aatsipp::detail::omplVersionString() +
                                        " has no STRRTstar (OMPL 1.6 and later have it)");
        if (name == kStrrtStar || isSippConfig(name) || std::find(std::begin(kStockPlanners), std::end(kStockPlanners), name) != std::end(kStockPlanners))
            return;
        std::string known;
        for (const bench::SippConfig &c : bench::sippConfigs())
            known += c.name + ", ";
        for (const char *n : kStockPlanners)
            known += std::string(n) + (n == kStockPlanners[std::size(kStockPlanners) - 1] ? "" : ", ");
        if (kHaveStrrtStar)
            known += ", " + kStrrtStar;
        throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
    }

    void runTask(const Options &opt, const InstanceSet &set, std::size_t task, std::map<std::string, Tally> &tally)
    {
        auto scenario = std::make_shared<const Scenario>(set.scenario(task));
        // Contact-only checker (inflate 0) for the stock planners; every AAt-SIPP-family path is
        // judged by its own planner's model (AATSIPP::getPlanSpaceInformation()).
        const og::SimpleSetupPtr setup = createSimpleSetup(scenario);
        og::SimpleSetup &ss = *setup;
        const ob::SpaceInformationPtr si = ss.getSpaceInformation();
        si->getStateSpace()->as<TimeAugmentedStateSpace>()->setTimeBounds(0.0, opt.timeHorizon);
        si->setup();
        auto *validator = dynamic_cast<TimeAugmentedMotionValidator *>(si->getMotionValidator().get());
        auto *goal = ss.getProblemDefinition()->getGoal()->as<ob::GoalRegion>();
        const double goalThreshold = goal->getThreshold();

        // One word: ompl_benchmark_statistics keeps only the last word of the experiment line.
        const std::string experiment = "warehouse_seed" + std::to_string(opt.seed) + "_" + std::to_string(set.obstacles.size()) +
                                       "obstacles_" + taskLogName(task).substr(0, 8);
        const auto setupExperiment = [&](ot::Benchmark &bm) {
            bm.setExperimentName(experiment);
            bm.addExperimentParameter("seed", "INTEGER", std::to_string(opt.seed));
            bm.addExperimentParameter("obstacles", "INTEGER", std::to_string(set.obstacles.size()));
            bm.addExperimentParameter("task", "INTEGER", std::to_string(task));
            const RobotSpec &r = scenario->robot;
            bm.addExperimentParameter("start_col", "INTEGER", std::to_string(r.start.col));
            bm.addExperimentParameter("start_row", "INTEGER", std::to_string(r.start.row));
            bm.addExperimentParameter("goal_col", "INTEGER", std::to_string(r.goal.col));
            bm.addExperimentParameter("goal_row", "INTEGER", std::to_string(r.goal.row));
            const Point2 s = scenario->startPoint(), g = scenario->goalPoint();
            bm.addExperimentParameter("straight_line_distance", "REAL", std::to_string(std::hypot(g.x - s.x, g.y - s.y)));
        };
        MergedBenchmark b(ss);
        setupExperiment(b);

        std::map<const ob::Planner *, StockConfig> stock;
        for (const std::string &name : opt.planners)
        {
            if (isSippConfig(name))
                b.addPlanner(bench::makePlanner(si, bench::sippConfig(name)));
            else if (name == kStrrtStar)
                continue;  // its own space and Benchmark, below
            else
            {
                StockConfig cfg;
                ob::PlannerPtr p = makeStockPlanner(si, name, cfg);
                stock[p.get()] = cfg;
                b.addPlanner(p);
            }
        }

        // The stock configurations' relaxations, during their own runs only.
        b.setPreRunEvent([&](const ob::PlannerPtr &planner) {
            const auto *sipp = dynamic_cast<const AATSIPP *>(planner.get());
            const StockConfig cfg = sipp ? StockConfig{} : stock.at(planner.get());
            validator->setAllowCombinedMotion(cfg.combinedMotion);
            goal->setThreshold(cfg.relaxedGoal ? opt.relaxedGoalRadius : goalThreshold);
        });
        b.setPostRunEvent([&](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run) {
            const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
            const auto *sipp = dynamic_cast<const AATSIPP *>(planner.get());
            std::optional<Plan> plan;
            if (pdef->hasSolution())
                plan = toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>());
            if (pdef->hasExactSolution())
                run["time to first solution REAL"] = run["time REAL"];
            judgeRun(opt, *scenario, task, planner->getName(), plan ? &*plan : nullptr, pdef->hasExactSolution(), sipp,
                     VerifierOptions{}, run, tally[planner->getName()]);
        });

        // No simplification by default: OMPL's simplifier joins states by the space's interpolation,
        // which cuts across waits and turns in time; the planner's waypoints are the plan.
        ot::Benchmark::Request req(opt.timeLimit, opt.memoryLimit, opt.runs, 0.05, opt.progress, false, opt.simplify);
        if (b.hasPlanners())
            b.benchmark(req);
        if (std::find(opt.planners.begin(), opt.planners.end(), kStrrtStar) != opt.planners.end())
            b.merge(benchmarkStrrtStar(opt, scenario, task, req, setupExperiment, tally[kStrrtStar]));
        io::writeFileAtomically((std::filesystem::path(opt.output) / taskLogName(task)).string(), withVersion(b));
    }

    void printTally(const Options &opt, std::map<std::string, Tally> &tally)
    {
        std::printf("%-22s %6s %7s %8s %9s %13s %12s\n", "planner", "runs", "solved", "correct", "verified", "all inflated",
                    "mean time s");
        for (const std::string &name : opt.planners)
        {
            const Tally &t = tally[name];
            std::printf("%-22s %6u %7u %8u %9u %13s %12.4f\n", name.c_str(), t.runs, t.solved, t.correct, t.verified,
                        isSippConfig(name) ? std::to_string(t.allInflated).c_str() : "-", t.runs ? t.time / t.runs : 0.0);
        }
    }

    // The shards' logs into opt.output, each task from the one shard that ran it.
    int mergeShards(const Options &opt)
    {
        const std::vector<bench::ShardRecord> records = bench::readShardRecords(opt.merge, "ompl_aatsipp_benchmark", gridKey(opt));
        std::map<std::size_t, std::string> logs;  // task -> shard folder
        std::map<std::string, Tally> tally;
        for (const bench::ShardRecord &r : records)
        {
            if (r.fields[0] == "log")
            {
                bench::requireFields(r, 2);
                const std::size_t task = bench::toSize(r, 1);
                if (!logs.emplace(task, r.dir).second)
                    throw std::invalid_argument(r.where + ": task " + std::to_string(task) + " is in two shards");
            }
            else if (r.fields[0] == "tally")
            {
                bench::requireFields(r, 8);
                Tally &t = tally[bench::unescapeField(r.fields[1])];
                t.runs += bench::toSize(r, 2);
                t.solved += bench::toSize(r, 3);
                t.correct += bench::toSize(r, 4);
                t.verified += bench::toSize(r, 5);
                t.allInflated += bench::toSize(r, 6);
                t.time += bench::toDouble(r, 7);
            }
            else
                throw std::invalid_argument(r.where + ": unknown record '" + r.fields[0] + "'");
        }
        for (std::size_t task = opt.firstTask; task < opt.firstTask + opt.tasks; ++task)
            if (!logs.count(task))
                throw std::invalid_argument("--merge: no shard has task " + std::to_string(task));
        std::filesystem::create_directories(opt.output);
        for (const auto &[task, dir] : logs)
        {
            const std::string from = (std::filesystem::path(dir) / taskLogName(task)).string();
            std::ifstream in(from, std::ios::binary);
            std::ostringstream text;
            if (!in || !(text << in.rdbuf()))
                throw std::invalid_argument(from + ": cannot read the shard's log");
            io::writeFileAtomically((std::filesystem::path(opt.output) / taskLogName(task)).string(), text.str());
        }
        printTally(opt, tally);
        std::printf("wrote %zu logs from %zu shards to %s\n", logs.size(), opt.merge.size(), opt.output.c_str());
        return 0;
    }
}

int main(int argc, char **argv)
{
    Options opt;
    if (kHaveStrrtStar)
        opt.planners.push_back(kStrrtStar);
    CLI::App app{"OMPL Benchmark of AAt-SIPP, AA-SIPP, SIPP and stock OMPL planners on the warehouse instances"};
    app.add_option("--map", opt.map, "map: AA-SIPP-m .xml, MovingAI .map or ROS map_server .yaml")->capture_default_str();
    app.add_option("--seed", opt.seed, "instance seed")->capture_default_str();
    app.add_option("--obstacles", opt.obstacles, "number of dynamic obstacles")->capture_default_str();
    app.add_option("--tasks", opt.tasks, "number of tasks generated and benchmarked")->capture_default_str();
    app.add_option("--first-task", opt.firstTask, "skip the tasks before this index")->capture_default_str();
    app.add_option("--runs", opt.runs, "runs per planner and task")->capture_default_str();
    app.add_option("--time-limit", opt.timeLimit, "time limit per run, s")->capture_default_str();
    app.add_option("--memory-limit", opt.memoryLimit, "memory limit per run, MB")->capture_default_str();
    app.add_option("--time-horizon", opt.timeHorizon, "time bounds [0, this] of the state space, s")->capture_default_str();
    app.add_option("--relaxed-goal-radius", opt.relaxedGoalRadius, "goal tolerance of 'RRT relaxed', m")->capture_default_str();
    app.add_option("--planners", opt.planners, "planners to run, comma-separated")->delimiter(',')->capture_default_str();
    app.add_option("-o,--output", opt.output, "folder for the .log files")->capture_default_str();
    app.add_flag("--progress", opt.progress, "show OMPL Benchmark's progress bar");
    app.add_flag("--simplify", opt.simplify,
                 "let OMPL Benchmark simplify each solution (off by default; 'verified' then checks the simplified path)");
    app.add_flag("--show-violations", opt.showViolations, "print why the verifier rejects a solved path");
    app.add_option("--shard", opt.shard, "I/N: run only shard I of N (the tasks k with k % N = I, counted from --first-task)");
    app.add_option("--merge", opt.merge, "shard folders: gather their logs into --output (give the shards' other options)")
        ->excludes("--shard");
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        return app.exit(e) == 0 ? 0 : 2;
    }

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        for (const std::string &name : opt.planners)
            requireKnownPlanner(name);
        const bench::Shard shard = opt.shard.empty() ? bench::Shard{} : bench::parseShard(opt.shard);
        if (!opt.merge.empty())
            return mergeShards(opt);
        std::filesystem::create_directories(opt.output);

        const auto t0 = std::chrono::steady_clock::now();
        const InstanceSet set = bench::warehouseInstances(opt.map, opt.seed, opt.obstacles, opt.firstTask + opt.tasks);
        std::printf("instances: seed %u, %zu obstacles (%zu planning calls, %.2f s), %zu tasks, generated in %.2f s\n", opt.seed,
                    set.obstacles.size(), set.obstacleTries, set.obstaclePlanningTime, set.tasks.size(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

        std::map<std::string, Tally> tally;
        std::string records;
        std::size_t written = 0;
        for (std::size_t task = opt.firstTask; task < set.tasks.size(); ++task)
            if (shard.owns(task - opt.firstTask))
            {
                runTask(opt, set, task, tally);
                records += "log\t" + std::to_string(task) + "\n";
                ++written;
            }
        printTally(opt, tally);
        if (!opt.shard.empty())
        {
            for (const std::string &name : opt.planners)
            {
                const Tally &t = tally[name];
                records += "tally\t" + bench::escapeField(name) + "\t" + std::to_string(t.runs) + "\t" + std::to_string(t.solved) + "\t" +
                           std::to_string(t.correct) + "\t" + std::to_string(t.verified) + "\t" + std::to_string(t.allInflated) +
                           "\t" + bench::exact(t.time) + "\n";
            }
            bench::writeShardRecords(opt.output, "ompl_aatsipp_benchmark", shard, gridKey(opt), records);
        }
        else
            std::filesystem::remove(std::filesystem::path(opt.output) / bench::kShardRecords);  // an earlier shard's
        std::printf("wrote %zu logs to %s%s\n", written, opt.output.c_str(),
                    opt.shard.empty() ? "" : (" (shard " + shard.text() + ")").c_str());
    }
    catch (const io::WriteError &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_benchmark: error: %s\n", e.what());
        return 5;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_benchmark: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
