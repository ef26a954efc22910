// The robustness study in closed loop: the paper's set (the warehouse, 128 obstacles, random
// tasks, as `aatsipp generate` makes it), every disturbance at every a_max, several seeds per
// task, executed by the online executor; the nominal tracking-aware plan of each task is the
// reference for the arrival time. Writes runs.csv, replans.csv (every planner call) and tables.md (docs/online.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "control/TrackingErrorBound.h"
#include "online/Conditions.h"
#include "online/OnlineExecutor.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MapFile.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::online;

namespace
{
    struct Run
    {
        std::size_t task = 0, seed = 0;
        double aMax = 0.0;
        std::string disturbance;
        bool nominalSolved = false;
        double nominalArrival = 0.0;
        bool arrived = false, success = false, withinLimits = true, allVerified = true;
        double arrival = 0.0;
        std::size_t replans = 0;
        std::vector<double> latencies, cpu;
        std::vector<ReplanRecord> plans;
        std::size_t moving = 0, atRest = 0, unavoidable = 0, staticHits = 0, staticAtStart = 0;
        bool dynamicFree = false;
        double wall = 0.0;
    };

    template <typename F>
    void parallelFor(std::size_t n, unsigned threads, F &&f)
    {
        std::atomic<std::size_t> next{0};
        std::vector<std::thread> pool;
        for (unsigned k = 0; k < std::max(1u, threads); ++k)
            pool.emplace_back([&] {
                for (std::size_t i; (i = next++) < n;)
                    f(i);
            });
        for (std::thread &t : pool)
            t.join();
    }

    std::string fixed(double v, int digits)
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", digits, v);
        return buf;
    }
}

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    CLI::App app{"Closed-loop robustness study: every disturbance at every a_max on the paper's set"};
    std::string map = std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml", outDir = "online-study";
    InstanceSetOptions gen;
    gen.numTasks = 10;
    std::size_t seeds = 3;
    unsigned threads = 2;
    std::vector<double> aMaxes = {5.0, 8.0, 15.0};
    std::vector<std::string> disturbances = {"executed", "delay:1", "speed:0.2", "noise:0.05"};
    double maxDuration = 300.0;
    PredictorOptions predictorDefaults;
    double hysteresis = OnlineOptions{}.replanHysteresis;
    bool incremental = false;
    app.add_option("--map", map, "map: AA-SIPP-m .xml, MovingAI .map or ROS map_server .yaml")->capture_default_str();
    app.add_option("--obstacles", gen.numObstacles, "dynamic obstacles")->capture_default_str();
    app.add_option("--tasks", gen.numTasks, "robot tasks")->capture_default_str();
    app.add_option("--set-seed", gen.seed, "seed of the set (aatsipp generate --seed)")->capture_default_str();
    app.add_option("--seeds", seeds, "disturbance seeds per task")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--a-max", aMaxes, "acceleration limits, m/s^2")->capture_default_str();
    app.add_option("--disturbance", disturbances, "disturbances NAME[:VALUE]")->capture_default_str();
    app.add_option("--threads", threads, "runs at once")->capture_default_str();
    app.add_option("--max-duration", maxDuration, "s of simulated time per run")->capture_default_str();
    app.add_option("--rate-uncertainty", predictorDefaults.rateUncertainty, "PredictorOptions::rateUncertainty")->capture_default_str();
    app.add_option("--horizon", predictorDefaults.horizon, "PredictorOptions::horizon, s")->capture_default_str();
    app.add_option("--hysteresis", hysteresis, "OnlineOptions::replanHysteresis, m")->capture_default_str();
    app.add_flag("--incremental", incremental,
                 "one planner per run, updated with the predictions that changed (default: a new planner per call)");
    app.add_option("--output", outDir, "folder for runs.csv and tables.md")->capture_default_str();
    CLI11_PARSE(app, argc, argv);
    try
    {
        for (const std::string &d : disturbances)
            parseDisturbance(d);
        const auto t0 = std::chrono::steady_clock::now();
        const InstanceSet set = generateInstances(io::readMapFile(map), gen);
        const std::size_t T = set.tasks.size(), A = aMaxes.size(), D = disturbances.size();
        std::vector<std::shared_ptr<const Scenario>> scenarios(T);
        for (std::size_t i = 0; i < T; ++i)
            scenarios[i] = std::make_shared<const Scenario>(set.scenario(i));

        // The nominal tracking-aware plan of each task at each a_max: the known obstacles, no disturbance.
        std::vector<PlanAttempt> nominal(T * A);
        parallelFor(T * A, threads, [&](std::size_t job) {
            const std::size_t i = job / A, a = job % A;
            control::TrackerParams tp;
            tp.aMax = aMaxes[a];
            tp.feedForward = true;
            ReplannerOptions ro;
            ro.acceleration = aMaxes[a];
            ro.trackingMargin = control::worstCaseTrackingErrorBound(tp) + 1e-3;
            ro.timeLimit = 10.0;
            const Prediction exact(0.0, scenarios[i]->obstacles, {}, 0.0, 0.0, 1.0);
            nominal[job] = Replanner(scenarios[i], ro).plan(exact, scenarios[i]->robot.start, scenarios[i]->robot.startHeading, 0.0);
        });

        std::vector<Run> runs(T * A * D * seeds);
        std::atomic<std::size_t> done{0};
        std::mutex printMutex;
        parallelFor(runs.size(), threads, [&](std::size_t job) {
            const std::size_t i = job / (A * D * seeds), a = job / (D * seeds) % A, d = job / seeds % D, s = job % seeds;
            Run &r = runs[job];
            r.task = i;
            r.aMax = aMaxes[a];
            r.disturbance = disturbances[d];
            r.seed = 1000 * s + i + 1;
            const PlanAttempt &nom = nominal[i * A + a];
            r.nominalSolved = nom.plan.has_value();
            r.nominalArrival = nom.plan ? nom.plan->cost() : 0.0;
            if (!nom.plan)
                return;
            const auto begin = std::chrono::steady_clock::now();
            OnlineOptions oo;
            oo.tracker.aMax = aMaxes[a];
            oo.tracker.feedForward = true;
            oo.maxDuration = maxDuration;
            oo.replanHysteresis = hysteresis;
            oo.incrementalUpdate = incremental;
            const Conditions conditions = conditionsFor(parseDisturbance(disturbances[d]), r.seed, oo.tracker);
            World world(scenarios[i], conditions.world);
            const SensorOptions &so = conditions.sensor;
            PredictorOptions po = conditions.predictor;
            po.rateUncertainty = predictorDefaults.rateUncertainty;
            po.horizon = predictorDefaults.horizon;
            Sensor sensor(world, so);
            Predictor predictor(scenarios[i]->obstacles, po);
            const OnlineResult res = OnlineExecutor(scenarios[i], oo).run(world, sensor, predictor);
            r.arrived = res.arrived;
            r.success = res.success;
            r.arrival = res.arrival;
            r.replans = res.replans();
            r.allVerified = res.allVerified();
            r.plans = res.plans;
            r.withinLimits = res.execution.limits.referenceWithinLimits && res.execution.limits.executedWithinLimits;
            for (std::size_t k = 1; k < res.plans.size(); ++k)
            {
                r.latencies.push_back(res.plans[k].latency);
                r.cpu.push_back(res.plans[k].cpuLatency);
            }
            for (const Failure &f : res.failures)
                (f.kind == FailureKind::Moving ? r.moving : f.kind == FailureKind::AtRest ? r.atRest : r.unavoidable) += 1;
            r.staticHits = res.execution.collision->count(control::CollisionKind::Static);
            for (const control::CollisionRecord &c : res.execution.collision->collisions)
                r.staticAtStart += c.kind == control::CollisionKind::Static && c.startTime < 1e-9;
            r.dynamicFree = res.arrived && res.execution.collision->count(control::CollisionKind::Dynamic) == 0;
            r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            const std::size_t n = ++done;
            std::lock_guard<std::mutex> lock(printMutex);
            std::fprintf(stderr, "\r%zu / %zu runs", n, runs.size());
        });
        std::fprintf(stderr, "\n");
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        std::filesystem::create_directories(outDir);
        {
            const std::string tmp = outDir + "/runs.csv.tmp";
            std::ofstream csv(tmp);
            csv << "task,seed,a_max,disturbance,nominal_arrival,arrived,success,arrival,replans,latency_max_ms,within_limits,"
                   "all_verified,moving,at_rest,unavoidable,static,wall_s\n";
            for (const Run &r : runs)
            {
                if (!r.nominalSolved)
                    continue;
                const double lmax = r.latencies.empty() ? 0.0 : *std::max_element(r.latencies.begin(), r.latencies.end());
                csv << r.task << ',' << r.seed << ',' << r.aMax << ',' << r.disturbance << ',' << r.nominalArrival << ',' << r.arrived
                    << ',' << r.success << ',' << r.arrival << ',' << r.replans << ',' << 1e3 * lmax << ',' << r.withinLimits << ','
                    << r.allVerified << ',' << r.moving << ',' << r.atRest << ',' << r.unavoidable << ',' << r.staticHits << ','
                    << r.wall << '\n';
            }
            csv.close();
            if (!csv)
                throw std::runtime_error("cannot write " + tmp);
            std::filesystem::rename(tmp, outDir + "/runs.csv");
        }
        {
            const std::string tmp = outDir + "/replans.csv.tmp";
            std::ofstream csv(tmp);
            csv << "task,seed,a_max,disturbance,time,start_time,reason,conflict_time,latency_ms,cpu_latency_ms,solved,verified,margin,"
                   "note\n";
            for (const Run &r : runs)
                for (const ReplanRecord &p : r.plans)
                    csv << r.task << ',' << r.seed << ',' << r.aMax << ',' << r.disturbance << ',' << p.time << ',' << p.startTime << ','
                        << reasonName(p.reason) << ',' << p.conflictTime << ',' << 1e3 * p.latency << ',' << 1e3 * p.cpuLatency << ','
                        << p.solved << ',' << p.verified << ',' << p.margin << ",\"" << p.verification << "\"\n";
            csv.close();
            if (!csv)
                throw std::runtime_error("cannot write " + tmp);
            std::filesystem::rename(tmp, outDir + "/replans.csv");
        }
        std::ostringstream md;
        md << "| disturbance | a_max | runs | success | static contacts (at the start) | arrival vs nominal | replans / run | CPU latency p50 / p99 / max (ms) | wall p99 (ms) | "
              "limit violations | unverified plans | failures: moving / at rest / unavoidable | not arrived |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (std::size_t d = 0; d < D; ++d)
            for (std::size_t a = 0; a < A; ++a)
            {
                std::size_t n = 0, ok = 0, stat = 0, statStart = 0, viol = 0, unver = 0, mov = 0, rest = 0, unav = 0, lost = 0, replans = 0;
                double sumOnline = 0.0, sumNominal = 0.0;
                std::vector<double> lat, cpu;
                for (const Run &r : runs)
                    if (r.nominalSolved && r.disturbance == disturbances[d] && r.aMax == aMaxes[a])
                    {
                        ++n;
                        ok += r.dynamicFree;
                        stat += r.staticHits > 0;
                        statStart += r.staticAtStart > 0;
                        viol += !r.withinLimits;
                        unver += !r.allVerified;
                        mov += r.moving;
                        rest += r.atRest;
                        unav += r.unavoidable;
                        lost += !r.arrived;
                        replans += r.replans;
                        if (r.arrived)
                        {
                            sumOnline += r.arrival;
                            sumNominal += r.nominalArrival;
                        }
                        lat.insert(lat.end(), r.latencies.begin(), r.latencies.end());
                        cpu.insert(cpu.end(), r.cpu.begin(), r.cpu.end());
                    }
                const LatencyStats ls = latencyStats(lat), cs = latencyStats(cpu);
                md << "| " << disturbances[d] << " | " << aMaxes[a] << " | " << n << " | "
                   << fixed(100.0 * ok / std::max<std::size_t>(n, 1), 1) << " % | " << stat << " (" << statStart << ") | " << (sumOnline >= sumNominal ? "+" : "")
                   << fixed(100.0 * (sumOnline / std::max(sumNominal, 1e-12) - 1.0), 2) << " % | "
                   << fixed(static_cast<double>(replans) / std::max<std::size_t>(n, 1), 2) << " | " << fixed(1e3 * cs.p50, 2) << " / "
                   << fixed(1e3 * cs.p99, 2) << " / " << fixed(1e3 * cs.max, 2) << " | " << fixed(1e3 * ls.p99, 2) << " | " << viol << " | " << unver << " | " << mov
                   << " / " << rest << " / " << unav << " | " << lost << " |\n";
            }
        std::size_t unsolved = 0;
        for (std::size_t k = 0; k < nominal.size(); ++k)
            unsolved += !nominal[k].plan;
 md << "\nsuccess: arrived without a dynamic collision (the paper's measure); static contacts: runs that touched a wall, "
              "(at the start): those whose start was already in one.\n";
        md << "\n" << T << " tasks x " << seeds << " seeds, " << gen.numObstacles << " obstacles (set seed " << gen.seed << "); "
           << unsolved << " of " << nominal.size() << " nominal plans not found (their runs skipped); wall " << fixed(wall, 1)
           << " s on " << threads << " threads.\n";
        {
            const std::string tmp = outDir + "/tables.md.tmp";
            std::ofstream out(tmp);
            out << md.str();
            out.close();
            if (!out)
                throw std::runtime_error("cannot write " + tmp);
            std::filesystem::rename(tmp, outDir + "/tables.md");
        }
        std::printf("%s", md.str().c_str());
        return 0;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_online_study: error: %s\n", e.what());
        return 2;
    }
}
