// The robustness study in closed loop: the paper's set (the warehouse, 128 obstacles, random
// tasks, as `aatsipp generate` makes it), every disturbance at every a_max, several seeds per
// task, executed by the online executor; the nominal tracking-aware plan of each task is the
// reference for the arrival time. Writes runs.csv, replans.csv (every planner call) and tables.md (docs/online.md).
#include <algorithm>
#include <cstdlib>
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

#include "Shard.h"
#include "control/TrackingErrorBound.h"
#include "online/Conditions.h"
#include "online/OnlineExecutor.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MapFile.h"
#include "ompl_aatsipp/io/WriteFile.h"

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
        // The same plan made knowing the obstacles' true motion in advance: what the disturbance
        // itself costs, before any online method
        bool oracleSolved = false;
        double oracleArrival = 0.0;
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

    /** a / b - 1 as a signed percentage, "-" without runs. */
    std::string percent(double a, double b)
    {
        if (!(b > 0.0))
            return "-";
        const double p = 100.0 * (a / b - 1.0);
        return (p >= 0.0 ? "+" : "") + fixed(p, 2) + " %";
    }

    std::string joined(const std::vector<double> &values)
    {
        std::string out;
        for (double v : values)
            out += (out.empty() ? "" : ",") + bench::exact(v);
        return out.empty() ? "-" : out;
    }

    std::vector<double> split(const bench::ShardRecord &r, std::size_t field)
    {
        std::vector<double> out;
        const std::string &text = r.fields[field];
        if (text == "-")
            return out;
        for (std::size_t begin = 0, comma;; begin = comma + 1)
        {
            comma = text.find(',', begin);
            bench::ShardRecord one{{text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)}, r.where, r.dir};
            out.push_back(bench::toDouble(one, 0));
            if (comma == std::string::npos)
                return out;
        }
    }

    // A run at full precision (the merge computes the tables from these very numbers), then its planner calls.
    std::string runRecords(std::size_t job, const Run &r)
    {
        std::string out = "run\t" + std::to_string(job);
        for (std::size_t v : {std::size_t(r.nominalSolved), std::size_t(r.arrived), std::size_t(r.success), std::size_t(r.withinLimits),
                              std::size_t(r.allVerified), std::size_t(r.dynamicFree), r.replans, r.moving, r.atRest, r.unavoidable,
                              r.staticHits, r.staticAtStart})
            out += '\t' + std::to_string(v);
        for (double v : {r.nominalArrival, r.arrival, r.wall})
            out += '\t' + bench::exact(v);
        out += '\t' + joined(r.latencies) + '\t' + joined(r.cpu) + '\t' + std::to_string(std::size_t(r.oracleSolved)) + '\t' +
               bench::exact(r.oracleArrival) + '\n';
        for (const ReplanRecord &p : r.plans)
        {
            out += "replan\t" + std::to_string(job) + '\t' + std::to_string(static_cast<int>(p.reason)) + '\t' + std::to_string(p.solved) +
                   '\t' + std::to_string(p.verified);
            for (double v : {p.time, p.startTime, p.conflictTime, p.latency, p.cpuLatency, p.margin})
                out += '\t' + bench::exact(v);
            out += '\t' + bench::escapeField(p.verification) + '\n';
        }
        return out;
    }

    // Fills runs (task, seed, a_max and disturbance already set) from the shards' records; returns the runs they hold.
    std::size_t mergeRuns(std::vector<Run> &runs, const std::vector<bench::ShardRecord> &records, double &wall, unsigned &threads)
    {
        std::vector<char> seen(runs.size(), 0);
        std::size_t count = 0;
        for (const bench::ShardRecord &rec : records)
        {
            const std::string &kind = rec.fields[0];
            if (kind == "meta")
            {
                bench::requireFields(rec, 3);
                wall += bench::toDouble(rec, 1);
                threads += static_cast<unsigned>(bench::toSize(rec, 2));
                continue;
            }
            if (kind != "run" && kind != "replan")
                throw std::invalid_argument(rec.where + ": unknown record '" + kind + "'");
            const std::size_t job = bench::toSize(rec, 1);
            if (job >= runs.size())
                throw std::invalid_argument(rec.where + ": run " + std::to_string(job) + " is outside the grid of these options");
            Run &r = runs[job];
            if (kind == "run")
            {
                bench::requireFields(rec, 21);
                if (seen[job]++)
                    throw std::invalid_argument(rec.where + ": run " + std::to_string(job) + " is in two shards");
                ++count;
                bool *flags[] = {&r.nominalSolved, &r.arrived, &r.success, &r.withinLimits, &r.allVerified, &r.dynamicFree};
                for (std::size_t k = 0; k < 6; ++k)
                    *flags[k] = bench::toSize(rec, 2 + k) != 0;
                std::size_t *counts[] = {&r.replans, &r.moving, &r.atRest, &r.unavoidable, &r.staticHits, &r.staticAtStart};
                for (std::size_t k = 0; k < 6; ++k)
                    *counts[k] = bench::toSize(rec, 8 + k);
                r.nominalArrival = bench::toDouble(rec, 14);
                r.arrival = bench::toDouble(rec, 15);
                r.wall = bench::toDouble(rec, 16);
                r.latencies = split(rec, 17);
                r.cpu = split(rec, 18);
                r.oracleSolved = bench::toSize(rec, 19) != 0;
                r.oracleArrival = bench::toDouble(rec, 20);
                continue;
            }
            bench::requireFields(rec, 12);
            if (!seen[job])
                throw std::invalid_argument(rec.where + ": a planner call before its run");
            ReplanRecord p;
            const std::size_t reason = bench::toSize(rec, 2);
            if (reason > static_cast<std::size_t>(ReplanReason::BrakingOffGrid))
                throw std::invalid_argument(rec.where + ": unknown replan reason " + std::to_string(reason));
            p.reason = static_cast<ReplanReason>(reason);
            p.solved = bench::toSize(rec, 3) != 0;
            p.verified = bench::toSize(rec, 4) != 0;
            double *values[] = {&p.time, &p.startTime, &p.conflictTime, &p.latency, &p.cpuLatency, &p.margin};
            for (std::size_t k = 0; k < 6; ++k)
                *values[k] = bench::toDouble(rec, 5 + k);
            p.verification = bench::unescapeField(rec.fields[11]);
            r.plans.push_back(p);
        }
        return count;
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
    SearchTuning tuning = ReplannerOptions::onlineTuning();
    bool offGridEarliest = false;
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
    app.add_option("--hold-time", predictorDefaults.holdTime, "PredictorOptions::holdTime, s")->capture_default_str();
    app.add_option("--relative-tolerance-after", tuning.relativeToleranceAfter,
                   "SearchTuning::relativeToleranceAfter of the robot's planner, expansions")->capture_default_str();
    app.add_option("--dive-window", tuning.diveWindow, "SearchTuning::diveWindow of the robot's planner, s (inf = the whole arrival bound, 0 = no dives)")
        ->check(CLI::Validator(
            [](std::string &text) -> std::string {
                char *end = nullptr;
                const double v = std::strtod(text.c_str(), &end);
                return !text.empty() && end == text.c_str() + text.size() && v >= 0.0
                           ? ""
                           : text + " is not a number of seconds >= 0 (inf for the whole arrival bound)";
            },
            "SECONDS >= 0"))
        ->capture_default_str();
    app.add_option("--relative-arrival-tolerance", tuning.relativeArrivalTolerance,
                   "SearchTuning::relativeArrivalTolerance of the robot's planner, 0 to 1")->capture_default_str();
    app.add_flag("--off-grid-earliest", offGridEarliest,
                 "an off-grid stop searches every candidate centre that may arrive earlier (default: the first verified)");
    bool noOffGrid = false;
    app.add_flag("--no-off-grid-stop", noOffGrid, "OnlineOptions::brakeOffGrid off: carry a translation with no cell centre to stop at to its end");
    app.add_flag("--incremental", incremental,
                 "one planner per run, updated with the predictions that changed (default: a new planner per call)");
    app.add_option("--output", outDir, "folder for runs.csv and tables.md")->capture_default_str();
    std::string shardText;
    std::vector<std::string> mergeDirs;
    app.add_option("--shard", shardText,
                   "I/N: run only shard I of N (the runs k of the task x a_max x disturbance x seed grid with k % N = I); the merge "
                   "writes the tables");
    app.add_option("--merge", mergeDirs, "shard folders: write into --output what one run writes (give the shards' other options)")
        ->excludes("--shard");
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try
    {
        for (const std::string &d : disturbances)
            parseDisturbance(d);
        const bench::Shard shard = shardText.empty() ? bench::Shard{} : bench::parseShard(shardText);
        std::ostringstream key;
        key << "map=" << map << " obstacles=" << gen.numObstacles << " tasks=" << gen.numTasks << " set-seed=" << gen.seed
            << " seeds=" << seeds << " max-duration=" << bench::exact(maxDuration) << " rate-uncertainty="
            << bench::exact(predictorDefaults.rateUncertainty) << " horizon=" << bench::exact(predictorDefaults.horizon)
            << " hysteresis=" << bench::exact(hysteresis) << " hold-time=" << bench::exact(predictorDefaults.holdTime)
            << " relative-tolerance-after=" << tuning.relativeToleranceAfter
            << " dive-window=" << bench::exact(tuning.diveWindow) << " relative-arrival-tolerance="
            << bench::exact(tuning.relativeArrivalTolerance) << " off-grid-stop=" << !noOffGrid << " off-grid-earliest=" << offGridEarliest << " incremental=" << incremental << " a-max=";
        for (double a : aMaxes)
            key << bench::exact(a) << ';';
        key << " disturbance=";
        for (const std::string &d : disturbances)
            key << d << ';';
        const auto t0 = std::chrono::steady_clock::now();
        const std::size_t A = aMaxes.size(), D = disturbances.size();
        std::size_t T = gen.numTasks;
        std::vector<Run> runs(T * A * D * seeds);
        for (std::size_t job = 0; job < runs.size(); ++job)
        {
            const std::size_t i = job / (A * D * seeds), a = job / (D * seeds) % A, d = job / seeds % D, s = job % seeds;
            runs[job].task = i;
            runs[job].aMax = aMaxes[a];
            runs[job].disturbance = disturbances[d];
            runs[job].seed = 1000 * s + i + 1;
        }
        std::vector<std::size_t> mine;  // the runs of this shard (all of them without --shard)
        double wall = 0.0;
        if (!mergeDirs.empty())
        {
            threads = 0;
            mergeRuns(runs, bench::readShardRecords(mergeDirs, "ompl_aatsipp_online_study", key.str()), wall, threads);
            for (std::size_t job = 0; job < runs.size(); ++job)
                mine.push_back(job);
        }
        else
        {
            const InstanceSet set = generateInstances(io::readMapFile(map), gen);
            if (set.tasks.size() != T)
                throw std::runtime_error(std::to_string(set.tasks.size()) + " tasks generated, not " + std::to_string(T));
            std::vector<std::shared_ptr<const Scenario>> scenarios(T);
            for (std::size_t i = 0; i < T; ++i)
                scenarios[i] = std::make_shared<const Scenario>(set.scenario(i));
            for (std::size_t job = 0; job < runs.size(); ++job)
                if (shard.owns(job))
                    mine.push_back(job);

            // The nominal tracking-aware plan of each task at each a_max: the known obstacles, no disturbance
            // (those of the shard's runs only).
            std::vector<char> needed(T * A, 0);
            for (std::size_t job : mine)
                needed[job / (D * seeds)] = 1;
            const auto nominalOptions = [](double aMax) {
                control::TrackerParams tp;
                tp.aMax = aMax;
                tp.feedForward = true;
                ReplannerOptions ro;
                ro.acceleration = aMax;
                ro.trackingMargin = control::worstCaseTrackingErrorBound(tp) + 1e-3;
                ro.timeLimit = 10.0;
                return ro;
            };
            // The plan of a task against obstacles whose motion is known exactly.
            const auto planAgainst = [&](std::size_t i, double aMax, const std::vector<DynamicObstacle> &obstacles) {
                const Prediction exact(0.0, obstacles, {}, 0.0, 0.0, 1.0);
                return Replanner(scenarios[i], nominalOptions(aMax))
                    .plan(exact, scenarios[i]->robot.start, scenarios[i]->robot.startHeading, 0.0);
            };
            std::vector<PlanAttempt> nominal(T * A);
            parallelFor(T * A, threads, [&](std::size_t job) {
                if (needed[job])
                    nominal[job] = planAgainst(job / A, aMaxes[job % A], scenarios[job / A]->obstacles);
            });

            std::atomic<std::size_t> done{0};
            std::mutex printMutex;
            parallelFor(mine.size(), threads, [&](std::size_t k) {
                const std::size_t job = mine[k];
                const std::size_t i = job / (A * D * seeds), a = job / (D * seeds) % A, d = job / seeds % D;
                Run &r = runs[job];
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
                oo.searchTuning = tuning;
                oo.brakeOffGrid = !noOffGrid;
                oo.offGridEarliest = offGridEarliest;
                const Conditions conditions = conditionsFor(parseDisturbance(disturbances[d]), r.seed, oo.tracker);
                World world(scenarios[i], conditions.world);
                const PlanAttempt oracle = planAgainst(i, aMaxes[a], world.truth()->obstacles);
                r.oracleSolved = oracle.plan.has_value() && oracle.verified;
                r.oracleArrival = r.oracleSolved ? oracle.plan->cost() : 0.0;
                const SensorOptions &so = conditions.sensor;
                PredictorOptions po = conditions.predictor;
                po.rateUncertainty = predictorDefaults.rateUncertainty;
                po.horizon = predictorDefaults.horizon;
                po.holdTime = predictorDefaults.holdTime;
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
                std::fprintf(stderr, "\r%zu / %zu runs", n, mine.size());
            });
            std::fprintf(stderr, "\n");
            wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }

        std::filesystem::create_directories(outDir);
        {
            std::ostringstream csv;
            csv << "task,seed,a_max,disturbance,nominal_arrival,arrived,success,arrival,replans,latency_max_ms,within_limits,"
                   "all_verified,moving,at_rest,unavoidable,static,wall_s,oracle_arrival\n";
            for (std::size_t job : mine)
            {
                const Run &r = runs[job];
                if (!r.nominalSolved)
                    continue;
                const double lmax = r.latencies.empty() ? 0.0 : *std::max_element(r.latencies.begin(), r.latencies.end());
                csv << r.task << ',' << r.seed << ',' << r.aMax << ',' << r.disturbance << ',' << r.nominalArrival << ',' << r.arrived
                    << ',' << r.success << ',' << r.arrival << ',' << r.replans << ',' << 1e3 * lmax << ',' << r.withinLimits << ','
                    << r.allVerified << ',' << r.moving << ',' << r.atRest << ',' << r.unavoidable << ',' << r.staticHits << ','
                    << r.wall << ',';
                if (r.oracleSolved)
                    csv << r.oracleArrival;
                csv << '\n';
            }
            io::writeFileAtomically(outDir + "/runs.csv", csv.str());
        }
        {
            std::ostringstream csv;
            csv << "task,seed,a_max,disturbance,time,start_time,reason,conflict_time,latency_ms,cpu_latency_ms,solved,verified,margin,"
                   "note\n";
            for (std::size_t job : mine)
                for (const ReplanRecord &p : runs[job].plans)
                {
                    const Run &r = runs[job];
                    csv << r.task << ',' << r.seed << ',' << r.aMax << ',' << r.disturbance << ',' << p.time << ',' << p.startTime << ','
                        << reasonName(p.reason) << ',' << p.conflictTime << ',' << 1e3 * p.latency << ',' << 1e3 * p.cpuLatency << ','
                        << p.solved << ',' << p.verified << ',' << p.margin << ",\"" << p.verification << "\"\n";
                }
            io::writeFileAtomically(outDir + "/replans.csv", csv.str());
        }
        if (!shardText.empty())
        {
            std::string records = "meta\t" + bench::exact(wall) + '\t' + std::to_string(threads) + '\n';
            for (std::size_t job : mine)
                records += runRecords(job, runs[job]);
            std::filesystem::remove(std::filesystem::path(outDir) / "tables.md");  // an earlier run's, not this shard's
            bench::writeShardRecords(outDir, "ompl_aatsipp_online_study", shard, key.str(), records);
            std::printf("shard %s: %zu of %zu runs written to %s (the merge writes tables.md)\n", shard.text().c_str(), mine.size(),
                        runs.size(), outDir.c_str());
            return 0;
        }
        std::ostringstream md;
        md << "| disturbance | a_max | runs | success | static contacts (at the start) | arrival vs nominal | oracle vs nominal | arrival vs oracle | replans / run | CPU latency p50 / p99 / max (ms) | wall p99 (ms) | "
              "limit violations | unverified plans | failures: moving / at rest / unavoidable | not arrived |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (std::size_t d = 0; d < D; ++d)
            for (std::size_t a = 0; a < A; ++a)
            {
                std::size_t n = 0, ok = 0, stat = 0, statStart = 0, viol = 0, unver = 0, mov = 0, rest = 0, unav = 0, lost = 0, replans = 0;
                double sumOnline = 0.0, sumNominal = 0.0, sumOracle = 0.0, sumOracleNominal = 0.0, sumOnlineOracle = 0.0;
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
                        if (r.arrived && r.oracleSolved)
                        {
                            sumOracle += r.oracleArrival;
                            sumOracleNominal += r.nominalArrival;
                            sumOnlineOracle += r.arrival;
                        }
                        lat.insert(lat.end(), r.latencies.begin(), r.latencies.end());
                        cpu.insert(cpu.end(), r.cpu.begin(), r.cpu.end());
                    }
                const LatencyStats ls = latencyStats(lat), cs = latencyStats(cpu);
                md << "| " << disturbances[d] << " | " << aMaxes[a] << " | " << n << " | "
                   << fixed(100.0 * ok / std::max<std::size_t>(n, 1), 1) << " % | " << stat << " (" << statStart << ") | "
                   << percent(sumOnline, sumNominal) << " | " << percent(sumOracle, sumOracleNominal) << " | "
                   << percent(sumOnlineOracle, sumOracle) << " | "
                   << fixed(static_cast<double>(replans) / std::max<std::size_t>(n, 1), 2) << " | " << fixed(1e3 * cs.p50, 2) << " / "
                   << fixed(1e3 * cs.p99, 2) << " / " << fixed(1e3 * cs.max, 2) << " | " << fixed(1e3 * ls.p99, 2) << " | " << viol << " | " << unver << " | " << mov
                   << " / " << rest << " / " << unav << " | " << lost << " |\n";
            }
        // Every run of a task and a_max has the same nominal plan (the first run of each says whether there was one).
        std::size_t unsolved = 0, withNominal = 0, withOracle = 0;
        for (const Run &r : runs)
        {
            withNominal += r.nominalSolved;
            withOracle += r.nominalSolved && r.oracleSolved;
        }
        for (std::size_t k = 0; k < T * A && D * seeds > 0; ++k)
            unsolved += !runs[k * D * seeds].nominalSolved;
 md << "\nsuccess: arrived without a dynamic collision (the paper's measure); static contacts: runs that touched a wall, "
              "(at the start): those whose start was already in one.\n"
              "oracle: the nominal plan's method (tracking-aware, the same margins) given the obstacles' true motion in advance, what the "
              "disturbance itself costs; arrival vs oracle over the runs that arrived and have one ("
           << withOracle << " of " << withNominal << " runs: without one, no plan keeps the tracking margin from the true motion).\n";
        md << "\n" << T << " tasks x " << seeds << " seeds, " << gen.numObstacles << " obstacles (set seed " << gen.seed << "); "
           << unsolved << " of " << T * A << " nominal plans not found (their runs skipped); wall " << fixed(wall, 1)
           << " s on " << threads << " threads.\n";
        io::writeFileAtomically(outDir + "/tables.md", md.str());
        std::filesystem::remove(std::filesystem::path(outDir) / bench::kShardRecords);  // an earlier shard's
        std::printf("%s", md.str().c_str());
        return 0;
    }
    catch (const io::WriteError &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_online_study: error: %s\n", e.what());
        return 5;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_online_study: error: %s\n", e.what());
        return 2;
    }
}
