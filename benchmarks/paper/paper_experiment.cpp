// The paper's experiment (Tables 1 and 2): plan the warehouse tasks with AAt-SIPP for each
// inflate value, execute every plan with the flatness-based controller for each a_max, and
// tabulate success, RMSE1, RMSE2 and cost beside the paper's numbers; analyse every collision.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "Experiment.h"
#include "PeerPlans.h"
#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MapFile.h"
#include "ompl_aatsipp/io/WriteFile.h"
#include "ompl_aatsipp/render/ProgressBar.h"

namespace ctl = ompl_aatsipp::control;
using namespace ompl_aatsipp;
using namespace ompl_aatsipp::paper;

namespace
{
    int run(const std::string &mapPath, const std::string &outDir, const InstanceSetOptions &gen, const std::vector<double> &aMaxes,
            const std::vector<double> &inflates, unsigned threads, unsigned connectedness, double timeLimit, bool progress,
            const ctl::TrackerParams &tracker, const std::string &shardText, const std::vector<std::string> &mergeDirs,
            const std::string &peer);
}

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"Reproduces the paper's Tables 1 and 2 on generated warehouse instances"};
    std::string mapPath = OMPL_AATSIPP_DATA_DIR "/warehouse-70x46.xml", outDir = "paper-results";
    InstanceSetOptions gen;
    std::vector<double> aMaxes = {5.0, 8.0, 15.0}, inflates = {0.0, 0.05, 0.1, 0.2, 0.5};
    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    unsigned connectedness = 2;
    double timeLimit = 5.0;
    bool progress = true;
    ctl::TrackerParams tracker;  // l1 = -4, l2 = -5, v_max = 1 by default, as in the paper
    app.add_option("--map", mapPath, "map: AA-SIPP-m .xml, MovingAI .map or ROS map_server .yaml")->capture_default_str();
    app.add_option("--seed", gen.seed, "instance seed")->capture_default_str();
    app.add_option("--obstacles", gen.numObstacles, "dynamic obstacles")->capture_default_str();
    app.add_option("--tasks", gen.numTasks, "robot tasks")->capture_default_str();
    app.add_option("--a-max", aMaxes, "acceleration limits, m/s^2")->capture_default_str();
    app.add_option("--inflate", inflates, "inflate values, m (the first should be 0: costs are normalised by it)")
        ->capture_default_str();
    app.add_option("--connectedness", connectedness, "AAt-SIPP neighbourhood 2^k")->capture_default_str();
    app.add_option("--time-limit", timeLimit, "planning time limit per query, s")->capture_default_str();
    app.add_option("--threads", threads, "worker threads")->capture_default_str();
    app.add_option("--output", outDir, "results folder (runs.csv, collisions.csv, tables.md)")->capture_default_str();
    app.add_option("--l1", tracker.lambda1, "pole 1")->capture_default_str();
    app.add_option("--l2", tracker.lambda2, "pole 2")->capture_default_str();
    app.add_flag("--feed-forward", tracker.feedForward, "add the reference acceleration to the control law");
    app.add_flag("!--no-progress", progress, "no progress bar");
    std::string shardText;
    std::vector<std::string> mergeDirs;
    app.add_option("--shard", shardText, "I/N: run only shard I of N (the tasks k with k % N = I); the merge writes the tables");
    app.add_option("--merge", mergeDirs, "shard folders: write into --output what one run writes (give the shards' other options)")
        ->excludes("--shard");
    std::string peer;
    app.add_option("--peer-aasippm", peer,
                   "AA-SIPP-m executable: Table 2 also for its own plans of the same tasks (files in OUTPUT/aa-sipp-m/); "
                   "not with --shard or --merge")
        ->check(CLI::ExistingFile)
        ->excludes("--shard")
        ->excludes("--merge");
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
        return run(mapPath, outDir, gen, aMaxes, inflates, threads, connectedness, timeLimit, progress, tracker, shardText, mergeDirs,
                   peer);
    }
    catch (const io::WriteError &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_paper_experiment: error: %s\n", e.what());
        return 5;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "ompl_aatsipp_paper_experiment: error: %s\n", e.what());
        return 2;
    }
}

namespace
{
int run(const std::string &mapPath, const std::string &outDir, const InstanceSetOptions &gen, const std::vector<double> &aMaxes,
        const std::vector<double> &inflates, unsigned threads, unsigned connectedness, double timeLimit, bool progress,
        const ctl::TrackerParams &tracker, const std::string &shardText, const std::vector<std::string> &mergeDirs,
        const std::string &peer)
{
    const bench::Shard shard = shardText.empty() ? bench::Shard{} : bench::parseShard(shardText);
    std::ostringstream key;
    key << "map=" << mapPath << " seed=" << gen.seed << " obstacles=" << gen.numObstacles << " tasks=" << gen.numTasks
        << " connectedness=" << connectedness << " time-limit=" << bench::exact(timeLimit) << " l1=" << bench::exact(tracker.lambda1)
        << " l2=" << bench::exact(tracker.lambda2) << " feed-forward=" << tracker.feedForward << " a-max=";
    for (double a : aMaxes)
        key << bench::exact(a) << ';';
    key << " inflate=";
    for (double d : inflates)
        key << bench::exact(d) << ';';

    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t I = inflates.size(), A = aMaxes.size();
    // Tracking-aware pairing: the planner times every action as the controller will command it
    // (acceleration = a_max), and keeps the closed loop's own error bound as inflation.
    // inflate < 0: the closed loop's error bound + 1 mm (ctl::trackingAwarePlanning).
    const std::vector<AwarePairing> aware = {{"aware, paper's law, inflate = bound", false, -1.0},
                                      {"aware, feed-forward, inflate = bound (1 mm)", true, -1.0},
                                      {"aware, feed-forward, inflate = 0.2 m", true, 0.2}};
    const std::size_t W = aware.size();
    std::vector<ctl::TrackingAwarePlanning> awareSettings(W * A);
    for (std::size_t w = 0; w < W; ++w)
        for (std::size_t a = 0; a < A; ++a)
        {
            ctl::TrackerParams tp = tracker;
            tp.aMax = aMaxes[a];
            tp.feedForward = aware[w].feedForward;
            awareSettings[w * A + a] = ctl::trackingAwarePlanning(tp);
            if (aware[w].inflate >= 0.0)
                awareSettings[w * A + a].inflate = aware[w].inflate;
        }
    // Robustness: obstacles executed by the controller (paper's law, same a_max) so they deviate
    // from the trajectories the robot planned against; noise on the robot's initial position.
    const std::vector<Condition> conditions = {
        {"obstacles executed by the controller", true, 0.0}, {"initial position noise 0.02 m", false, 0.02},
        {"initial position noise 0.05 m", false, 0.05}};
    const std::size_t C = conditions.size();
    // Pairings: the paper's best (instantaneous plan, inflate 0.2), then every tracking-aware one with feed-forward.
    std::vector<std::size_t> pairings = {W};  // W stands for the paper's best
    for (std::size_t w = 0; w < W; ++w)
        if (aware[w].feedForward)
            pairings.push_back(w);
    const std::size_t P = pairings.size();

    Results results;
    results.seed = gen.seed;
    results.threads = threads;
    results.inflates = inflates;
    results.aMaxes = aMaxes;
    results.tasks = gen.numTasks;
    results.aware = aware;
    results.awareSettings = awareSettings;
    results.conditions = conditions;
    results.pairings = pairings;
    if (!mergeDirs.empty())
    {
        mergeShardRecords(results, bench::readShardRecords(mergeDirs, "ompl_aatsipp_paper_experiment", key.str()));
        writeResults(results, outDir);
        return 0;
    }

    const InstanceSet set = generateInstances(io::readMapFile(mapPath), gen);
    std::fprintf(stderr, "%zu obstacles planned in %.3f s, %zu tasks\n", set.obstacles.size(), set.obstaclePlanningTime,
                 set.tasks.size());
    std::vector<std::shared_ptr<const Scenario>> scenarios;
    for (std::size_t i = 0; i < set.tasks.size(); ++i)
        scenarios.push_back(std::make_shared<const Scenario>(set.scenario(i)));
    const std::size_t T = scenarios.size();
    results.tasks = T;
    // The shard's tasks; every loop below runs over them only (all of them without --shard).
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < T; ++i)
        if (shard.owns(i))
            mine.push_back(i);
    const std::size_t M = mine.size();
    std::vector<PlanResult> plans(I * T);
    std::vector<Execution> runs(I * T * A);
    const auto barMode = progress ? render::ProgressBar::Mode::Auto : render::ProgressBar::Mode::Never;
    render::ProgressBar bar(I * M, "plans", barMode);
    parallelFor(I * M, threads, [&](std::size_t k) {
        const std::size_t d = k / M, i = mine[k % M], job = d * T + i;
        plans[job] = planTask(scenarios[i], connectedness, inflates[d], 0.0, timeLimit);
        for (std::size_t a = 0; a < A; ++a)
        {
            ctl::TrackerParams tp = tracker;
            tp.aMax = aMaxes[a];
            runs[job * A + a] = execute(scenarios[i], plans[job], tp);
        }
    }, &bar);

    // Table 2 again with AA-SIPP-m's inflation (move checks only; the waits keep contact as
    // their only limit); without inflation the two are the same plans.
    std::vector<PlanResult> movesOnlyPlans(I * T);
    std::vector<Execution> movesOnlyRuns(I * T * A);
    render::ProgressBar barMovesOnly(I * M, "plans, inflation in moves only", barMode);
    parallelFor(I * M, threads, [&](std::size_t k) {
        const std::size_t d = k / M, i = mine[k % M], job = d * T + i;
        if (inflates[d] == 0.0)
        {
            movesOnlyPlans[job] = plans[job];
            std::copy_n(runs.begin() + job * A, A, movesOnlyRuns.begin() + job * A);
            return;
        }
        movesOnlyPlans[job] = planTask(scenarios[i], connectedness, inflates[d], 0.0, timeLimit, false);
        for (std::size_t a = 0; a < A; ++a)
        {
            ctl::TrackerParams tp = tracker;
            tp.aMax = aMaxes[a];
            movesOnlyRuns[job * A + a] = execute(scenarios[i], movesOnlyPlans[job], tp);
        }
    }, &barMovesOnly);

    // Table 2 for AA-SIPP-m's own plans of the same tasks, executed by the same controller.
    std::vector<PlanResult> peerPlans;
    std::vector<Execution> peerRuns;
    if (!peer.empty())
    {
        peerPlans.resize(I * T);
        peerRuns.resize(I * T * A);
        std::vector<std::string> errors(I * T);
        for (std::size_t d = 0; d < I; ++d)
            std::filesystem::create_directories(outDir + "/aa-sipp-m/inflate_" + std::to_string(d));
        render::ProgressBar barPeer(I * M, "AA-SIPP-m's plans", barMode);
        parallelFor(I * M, threads, [&](std::size_t k) {
            const std::size_t d = k / M, i = mine[k % M], job = d * T + i;
            char name[32];
            std::snprintf(name, sizeof name, "/task_%03zu.xml", i);
            try
            {
                peerPlans[job] = planWithAASippM(peer, *scenarios[i], connectedness, inflates[d],
                                                 outDir + "/aa-sipp-m/inflate_" + std::to_string(d) + name);
            }
            catch (const std::exception &e)
            {
                errors[job] = e.what();
                return;
            }
            for (std::size_t a = 0; a < A; ++a)
            {
                ctl::TrackerParams tp = tracker;
                tp.aMax = aMaxes[a];
                peerRuns[job * A + a] = execute(scenarios[i], peerPlans[job], tp);
            }
        }, &barPeer);
        for (const std::string &e : errors)
            if (!e.empty())
                throw std::runtime_error(e);
    }

    std::vector<PlanResult> awarePlans(W * A * T);
    std::vector<Execution> awareRuns(W * A * T);
    render::ProgressBar bar2(W * A * M, "tracking-aware plans", barMode);
    parallelFor(W * A * M, threads, [&](std::size_t k) {
        const std::size_t w = k / (A * M), a = k / M % A, i = mine[k % M], job = (w * A + a) * T + i;
        ctl::TrackerParams tp = tracker;
        tp.aMax = aMaxes[a];
        tp.feedForward = aware[w].feedForward;
        const ctl::TrackingAwarePlanning &settings = awareSettings[w * A + a];
        awarePlans[job] = planTask(scenarios[i], connectedness, settings.inflate, settings.acceleration, timeLimit);
        awareRuns[job] = execute(scenarios[i], awarePlans[job], tp);
    }, &bar2);
    std::vector<std::shared_ptr<const Scenario>> executedWorld(A);
    parallelFor(A, threads, [&](std::size_t a) {
        ctl::TrackerParams tp = tracker;
        tp.aMax = aMaxes[a];
        tp.feedForward = false;
        std::vector<DynamicObstacle> moved = set.obstacles;
        ctl::IntegratorParams ip;
        ip.sampleStep = 0.02;
        for (DynamicObstacle &o : moved)
        {
            ctl::PlannedPath path;
            for (const TimedPose &w : o.waypoints)
                path.push_back({w.t, w.x, w.y, w.yaw});
            const ctl::ExecutionReport r = ctl::Tracker(tp, ip).execute(path);
            o.waypoints.clear();
            for (const ctl::TrajectorySample &smp : r.samples)
                o.waypoints.push_back({smp.t, smp.executed.position.x(), smp.executed.position.y(), smp.executed.position.z()});
        }
        auto world = std::make_shared<Scenario>(set.scenario(0));
        world->obstacles = std::move(moved);
        executedWorld[a] = world;
    });
    std::vector<std::size_t> robustOk(P * C * A, 0), robustN(P * C * A, 0), robustEarly(P * C * A, 0);
    std::mutex robustMutex;
    render::ProgressBar bar3(P * C * A * M, "robustness runs", barMode);
    parallelFor(P * C * A * M, threads, [&](std::size_t k) {
        const std::size_t pairing = k / (C * A * M), c = k / (A * M) % C, a = k / M % A, i = mine[k % M];
        const PlanResult *pr = nullptr;
        ctl::TrackerParams tp = tracker;
        tp.aMax = aMaxes[a];
        std::size_t bestIdx = I;
        for (std::size_t d = 0; d < I; ++d)
            if (std::abs(inflates[d] - 0.2) < 1e-12)
                bestIdx = d;
        if (pairings[pairing] == W)
        {
            if (bestIdx < I)
                pr = &plans[bestIdx * T + i];
        }
        else
        {
            pr = &awarePlans[(pairings[pairing] * A + a) * T + i];
            tp.feedForward = true;
        }
        if (pr && pr->solved)
        {
            const std::shared_ptr<const Scenario> truth = conditions[c].obstaclesExecuted ? executedWorld[a] : nullptr;
            const Execution e = execute(scenarios[i], *pr, tp, truth, conditions[c].noise, static_cast<std::uint32_t>(1000 + i));
            std::lock_guard<std::mutex> lock(robustMutex);
            ++robustN[(pairing * C + c) * A + a];
            robustOk[(pairing * C + c) * A + a] += e.dynamicFree;
            bool early = false;
            for (const Collision &k : e.collisions)
                early = early || k.time < 1.0;
            robustEarly[(pairing * C + c) * A + a] += early;
        }
    }, &bar3);

    results.obstacles = set.obstacles.size();
    results.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    results.plans = std::move(plans);
    results.runs = std::move(runs);
    results.movesOnlyPlans = std::move(movesOnlyPlans);
    results.movesOnlyRuns = std::move(movesOnlyRuns);
    results.peerPlans = std::move(peerPlans);
    results.peerRuns = std::move(peerRuns);
    results.awarePlans = std::move(awarePlans);
    results.awareRuns = std::move(awareRuns);
    results.robustOk = std::move(robustOk);
    results.robustN = std::move(robustN);
    results.robustEarly = std::move(robustEarly);
    results.taskList = mine;
    writeResults(results, outDir);
    if (!shardText.empty())
    {
        std::filesystem::remove(std::filesystem::path(outDir) / "tables.md");  // an earlier run's, not this shard's
        bench::writeShardRecords(outDir, "ompl_aatsipp_paper_experiment", shard, key.str(), shardRecords(results));
        std::printf("shard %s: %zu of %zu tasks written to %s (the merge writes tables.md)\n", shard.text().c_str(), M, T,
                    outDir.c_str());
    }
    else
        std::filesystem::remove(std::filesystem::path(outDir) / bench::kShardRecords);  // an earlier shard's
    return 0;
}
}
