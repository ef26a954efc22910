// The paper's experiment (Tables 1 and 2): plan the warehouse tasks with AAt-SIPP for each
// inflate value, execute every plan with the flatness-based controller for each a_max, and
// tabulate success, RMSE1, RMSE2 and cost beside the paper's numbers; analyse every collision.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/render/ProgressBar.h"

namespace ctl = ompl_aatsipp::control;
using namespace ompl_aatsipp;

namespace
{
    struct PlanResult
    {
        bool solved = false;
        Plan plan;
        double planningTime = 0.0;
        bool verified = false;
    };

    struct Collision
    {
        std::string obstacle;
        double time = 0.0, depth = 0.0;
        double plannedClearance = 0.0;   // m, planned robot vs that obstacle at that time
        double deviationPlan = 0.0;      // m, |executed - planned| at that time
        double deviationReference = 0.0; // m, |executed - reference| at that time
        double alongTrack = 0.0;         // m, (executed - planned) along the planned direction of travel (+ = ahead)
        bool plannedAtRest = false;      // the plan waits or turns at that time
        std::string cause;
    };

    struct Execution
    {
        bool dynamicFree = false, staticFree = false;
        double rmse1 = 0.0, rmse2 = 0.0;
        double minDynamicClearance = 0.0;
        bool referenceWithinLimits = true, executedWithinLimits = true;
        double referenceMaxSpeed = 0.0, referenceMaxAcceleration = 0.0;
        double executedMaxSpeed = 0.0, executedMaxAcceleration = 0.0;
        double maxDeviation2 = 0.0;
        std::vector<Collision> collisions;
    };

    // Why a collision happened, from what the plan and the execution did at that moment.
    std::string classify(const Collision &c)
    {
        if (c.plannedClearance < 0.05)
        {
            if (c.plannedAtRest)
                return "zero-margin plan - robot at rest in the plan";
            return c.alongTrack < 0 ? "zero-margin plan - executed robot lags" : "zero-margin plan - executed robot leads";
        }
        return c.deviationPlan > c.plannedClearance ? "deviation exceeds planned margin" : "other";
    }

    // inflateWaits false: AA-SIPP-m's inflation, in move checks only (AATSIPP's inflate_waits).
    PlanResult planTask(const std::shared_ptr<const Scenario> &scenario, unsigned connectedness, double inflate,
                        double acceleration, double timeLimit, bool inflateWaits = true)
    {
        PlanRequest request;
        request.inflateWaits = inflateWaits;
        request.settings.connectedness = static_cast<int>(connectedness);
        request.settings.inflate = inflate;
        request.acceleration = acceleration;
        request.timeLimit = timeLimit;
        const PlanOutcome o = planScenario(scenario, request);
        PlanResult pr;
        pr.solved = o.plan.has_value();
        pr.planningTime = o.setupSeconds + o.solveSeconds;
        if (pr.solved)
        {
            pr.plan = *o.plan;
            // Physical validity (no contact), with the plan's own timing law.
            pr.verified = verifyPlan(*scenario, pr.plan, verifierOptionsFor(o)).valid;
        }
        return pr;
    }

    // `truth` is what the robot meets (by default the planned-for scenario); `noise` offsets the
    // initial position by a seeded normal sample of that standard deviation per axis, m.
    Execution execute(const std::shared_ptr<const Scenario> &scenario, const PlanResult &pr, const ctl::TrackerParams &tp,
                      const std::shared_ptr<const Scenario> &truth = nullptr, double noise = 0.0, std::uint32_t seed = 0)
    {
        Execution e;
        if (!pr.solved)
            return e;
        // The robot is the task's; the obstacles are the truth's (a shared world, not copied per run).
        const ScenarioWorkspace ws(truth ? truth : scenario, scenario->robot.radius);
        const ctl::PlannedPath path = toPlannedPath(pr.plan);
        ctl::MotionState initial;
        initial.position = {path.front().x, path.front().y, path.front().yaw};
        if (noise > 0.0)
        {
            std::mt19937 rng(seed);
            std::normal_distribution<double> n(0.0, noise);
            initial.position.x() += n(rng);
            initial.position.y() += n(rng);
        }
        const ctl::ExecutionReport r = ctl::Tracker(tp).execute(path, initial, &ws);
        e.rmse1 = r.rmse1;
        e.rmse2 = r.rmse2;
        e.maxDeviation2 = r.maxDeviation2;
        e.referenceWithinLimits = r.limits.referenceWithinLimits;
        e.executedWithinLimits = r.limits.executedWithinLimits;
        e.referenceMaxSpeed = r.limits.referenceMaxSpeed;
        e.referenceMaxAcceleration = r.limits.referenceMaxAcceleration;
        e.executedMaxSpeed = r.limits.executedMaxSpeed;
        e.executedMaxAcceleration = r.limits.executedMaxAcceleration;
        e.minDynamicClearance = r.collision->minDynamicClearance;
        e.dynamicFree = e.staticFree = true;
        for (const ctl::CollisionRecord &c : r.collision->collisions)
        {
            if (c.kind == ctl::CollisionKind::Static)
            {
                e.staticFree = false;
                continue;
            }
            e.dynamicFree = false;
            Collision k;
            k.obstacle = c.obstacleId;
            k.time = c.deepestTime;
            k.depth = c.depth;
            // The plan's section at that time: at rest (a wait or a turn) or moving along a heading.
            const std::vector<TimedPose> &w = pr.plan.waypoints;
            const std::size_t section = pr.plan.sectionAt(c.deepestTime);
            const bool inside = section > 0 && section < w.size();
            k.plannedAtRest = !inside || (w[section].x == w[section - 1].x && w[section].y == w[section - 1].y);
            const double heading = inside ? std::atan2(w[section].y - w[section - 1].y, w[section].x - w[section - 1].x) : 0.0;
            const TimedPose planned = pr.plan.at(c.deepestTime);
            const auto &o = (truth ? truth : scenario)->obstacles[c.obstacleIndex];
            const TimedPose op = o.at(c.deepestTime);
            k.plannedClearance = std::hypot(planned.x - op.x, planned.y - op.y) - scenario->robot.radius - o.radius;
            const double ex = c.robotPosition.x() - planned.x, ey = c.robotPosition.y() - planned.y;
            k.deviationPlan = std::hypot(ex, ey);
            k.alongTrack = k.plannedAtRest ? 0.0 : ex * std::cos(heading) + ey * std::sin(heading);
            auto it = std::lower_bound(r.samples.begin(), r.samples.end(), c.deepestTime,
                                       [](const ctl::TrajectorySample &s, double t) { return s.t < t; });
            if (it == r.samples.end())
                --it;
            k.deviationReference = std::hypot(c.robotPosition.x() - it->reference.position.x(),
                                              c.robotPosition.y() - it->reference.position.y());
            k.cause = classify(k);
            e.collisions.push_back(k);
        }
        return e;
    }

    // f(0) .. f(n - 1) on `threads` threads; `bar` (when given) advances once per call done.
    template <typename F>
    void parallelFor(std::size_t n, unsigned threads, F &&f, render::ProgressBar *bar = nullptr)
    {
        std::atomic<std::size_t> next{0};
        std::mutex barMutex;
        std::vector<std::thread> pool;
        for (unsigned k = 0; k < std::max(1u, threads); ++k)
            pool.emplace_back([&] {
                for (std::size_t i; (i = next++) < n;)
                {
                    f(i);
                    if (bar)
                    {
                        std::lock_guard<std::mutex> lock(barMutex);
                        bar->tick();
                    }
                }
            });
        for (auto &t : pool)
            t.join();
        if (bar)
            bar->finish();
    }

    void writeRun(std::ostream &csv, std::size_t task, double inflate, double aMax, const PlanResult &p, const Execution &e,
                  bool inflateWaits)
    {
        csv << task << ',' << inflate << ',' << aMax << ',' << p.solved << ',' << p.verified << ','
            << (p.solved ? p.plan.cost() : std::nan("")) << ',' << p.planningTime * 1e3 << ',' << e.dynamicFree << ',' << e.staticFree
            << ',' << e.rmse1 << ',' << e.rmse2 << ',' << e.minDynamicClearance << ',' << e.referenceWithinLimits << ','
            << e.referenceMaxSpeed << ',' << e.referenceMaxAcceleration << ',' << inflateWaits << '\n';
    }

    double mean(const std::vector<double> &v)
    {
        double s = 0.0;
        for (double x : v)
            s += x;
        return v.empty() ? std::nan("") : s / v.size();
    }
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
    app.add_option("--map", mapPath, "AA-SIPP-m map file")->capture_default_str();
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
    CLI11_PARSE(app, argc, argv);

    const auto t0 = std::chrono::steady_clock::now();
    const InstanceSet set = generateInstances(io::readAASippMMap(mapPath), gen);
    std::fprintf(stderr, "%zu obstacles planned in %.3f s, %zu tasks\n", set.obstacles.size(), set.obstaclePlanningTime,
                 set.tasks.size());
    std::vector<std::shared_ptr<const Scenario>> scenarios;
    for (std::size_t i = 0; i < set.tasks.size(); ++i)
        scenarios.push_back(std::make_shared<const Scenario>(set.scenario(i)));

    const std::size_t T = scenarios.size(), I = inflates.size(), A = aMaxes.size();
    std::vector<PlanResult> plans(I * T);
    std::vector<Execution> runs(I * T * A);
    const auto barMode = progress ? render::ProgressBar::Mode::Auto : render::ProgressBar::Mode::Never;
    render::ProgressBar bar(I * T, "plans", barMode);
    parallelFor(I * T, threads, [&](std::size_t job) {
        const std::size_t d = job / T, i = job % T;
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
    render::ProgressBar barMovesOnly(I * T, "plans, inflation in moves only", barMode);
    parallelFor(I * T, threads, [&](std::size_t job) {
        const std::size_t d = job / T, i = job % T;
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

    // Tracking-aware pairing: the planner times every action as the controller will command it
    // (acceleration = a_max), and keeps the closed loop's own error bound as inflation.
    struct Aware
    {
        std::string name;
        bool feedForward;
        double inflate;  // m; < 0: the closed loop's error bound + 1 mm (ctl::trackingAwarePlanning)
    };
    const std::vector<Aware> aware = {{"aware, paper's law, inflate = bound", false, -1.0},
                                      {"aware, feed-forward, inflate = bound (1 mm)", true, -1.0},
                                      {"aware, feed-forward, inflate = 0.2 m", true, 0.2}};
    const std::size_t W = aware.size();
    std::vector<PlanResult> awarePlans(W * A * T);
    std::vector<Execution> awareRuns(W * A * T);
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
    render::ProgressBar bar2(W * A * T, "tracking-aware plans", barMode);
    parallelFor(W * A * T, threads, [&](std::size_t job) {
        const std::size_t w = job / (A * T), a = job / T % A, i = job % T;
        ctl::TrackerParams tp = tracker;
        tp.aMax = aMaxes[a];
        tp.feedForward = aware[w].feedForward;
        const ctl::TrackingAwarePlanning &settings = awareSettings[w * A + a];
        awarePlans[job] = planTask(scenarios[i], connectedness, settings.inflate, settings.acceleration, timeLimit);
        awareRuns[job] = execute(scenarios[i], awarePlans[job], tp);
    }, &bar2);
    // Robustness: obstacles executed by the controller (paper's law, same a_max) so they deviate
    // from the trajectories the robot planned against; noise on the robot's initial position.
    struct Condition
    {
        std::string name;
        bool obstaclesExecuted;
        double noise;
    };
    const std::vector<Condition> conditions = {
        {"obstacles executed by the controller", true, 0.0}, {"initial position noise 0.02 m", false, 0.02},
        {"initial position noise 0.05 m", false, 0.05}};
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
    const std::size_t C = conditions.size();
    // Pairings: the paper's best (instantaneous plan, inflate 0.2), then every tracking-aware one with feed-forward.
    std::vector<std::size_t> pairings = {W};  // W stands for the paper's best
    for (std::size_t w = 0; w < W; ++w)
        if (aware[w].feedForward)
            pairings.push_back(w);
    const std::size_t P = pairings.size();
    std::vector<std::size_t> robustOk(P * C * A, 0), robustN(P * C * A, 0), robustEarly(P * C * A, 0);
    std::mutex robustMutex;
    render::ProgressBar bar3(P * C * A * T, "robustness runs", barMode);
    parallelFor(P * C * A * T, threads, [&](std::size_t job) {
        const std::size_t pairing = job / (C * A * T), c = job / (A * T) % C, a = job / T % A, i = job % T;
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

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    std::filesystem::create_directories(outDir);
    std::ofstream runsCsv(outDir + "/runs.csv"), colCsv(outDir + "/collisions.csv"), md(outDir + "/tables.md");
    runsCsv << "task,inflate,a_max,solved,verified,cost,planning_ms,dynamic_free,static_free,rmse1,rmse2,min_dynamic_clearance,"
               "reference_within_limits,reference_max_speed,reference_max_acceleration,inflate_waits\n";
    colCsv << "task,inflate,a_max,obstacle,time,depth,planned_clearance,deviation_plan,deviation_reference,along_track,"
              "planned_at_rest,cause\n";
    std::map<std::string, int> causes;
    for (std::size_t d = 0; d < I; ++d)
        for (std::size_t i = 0; i < T; ++i)
        {
            const PlanResult &p = plans[d * T + i];
            for (std::size_t a = 0; a < A; ++a)
            {
                const Execution &e = runs[(d * T + i) * A + a];
                writeRun(runsCsv, i, inflates[d], aMaxes[a], p, e, true);
                for (const Collision &c : e.collisions)
                {
                    colCsv << i << ',' << inflates[d] << ',' << aMaxes[a] << ',' << c.obstacle << ',' << c.time << ',' << c.depth
                           << ',' << c.plannedClearance << ',' << c.deviationPlan << ',' << c.deviationReference << ','
                           << c.alongTrack << ',' << c.plannedAtRest << ',' << c.cause << '\n';
                    if (inflates[d] == 0.0)
                        ++causes[c.cause];
                }
            }
        }
    for (std::size_t d = 0; d < I; ++d)
        for (std::size_t i = 0; i < T && inflates[d] != 0.0; ++i)
            for (std::size_t a = 0; a < A; ++a)
                writeRun(runsCsv, i, inflates[d], aMaxes[a], movesOnlyPlans[d * T + i], movesOnlyRuns[(d * T + i) * A + a], false);

    const double paperSuccess[3] = {57, 69, 73}, paperRmse1[3] = {0.06980, 0.04705, 0.03077}, paperRmse2[3] = {0.02156, 0.01997, 0.01878};
    const auto paperIdx = [&](double a) { return a == 5.0 ? 0 : a == 8.0 ? 1 : a == 15.0 ? 2 : -1; };
    std::ostringstream out;
    out.precision(4);
    std::size_t solved0 = 0;
    for (std::size_t i = 0; i < T; ++i)
        solved0 += plans[i].solved;
    out << "Instances: seed " << gen.seed << ", " << set.obstacles.size() << " obstacles, " << T << " tasks; " << solved0
        << " tasks solved by the planner without inflation (unsolved tasks are counted as failures of the planner, not of "
           "the execution, and left out of the rates below). Wall time " << wall << " s on " << threads << " threads.\n\n";
    out << "Table 1 (inflate = " << inflates[0] << "): success = no collision with a dynamic obstacle (the paper's measure); "
        << "the column 'incl. static' also requires no contact with blocked cells.\n\n"
        << "| a_max | success | paper | incl. static | RMSE1 | paper | RMSE2 | paper | reference within limits |\n"
        << "|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t a = 0; a < A; ++a)
    {
        std::vector<double> r1, r2;
        std::size_t ok = 0, okStatic = 0, limits = 0, n = 0;
        for (std::size_t i = 0; i < T; ++i)
        {
            if (!plans[i].solved)
                continue;
            const Execution &e = runs[i * A + a];
            ++n;
            ok += e.dynamicFree;
            okStatic += e.dynamicFree && e.staticFree;
            limits += e.referenceWithinLimits;
            r1.push_back(e.rmse1);
            r2.push_back(e.rmse2);
        }
        const int p = paperIdx(aMaxes[a]);
        out << "| " << aMaxes[a] << " | " << 100.0 * ok / n << " % | " << (p >= 0 ? std::to_string(int(paperSuccess[p])) + " %" : "-")
            << " | " << 100.0 * okStatic / n << " % | " << mean(r1) << " | " << (p >= 0 ? std::to_string(paperRmse1[p]) : "-") << " | "
            << mean(r2) << " | " << (p >= 0 ? std::to_string(paperRmse2[p]) : "-") << " | " << limits << "/" << n << " |\n";
    }

    const double paperT2[3][4] = {{72, 82, 86, 84}, {82, 86, 87, 85}, {86, 86, 87, 85}};
    const double paperCost[4] = {100.3, 100.96, 101.45, 103.7};
    // Success rate and cost at each inflate of one set of plans, with the paper's in brackets.
    const auto table2 = [&](const std::vector<PlanResult> &planned, const std::vector<Execution> &executed) {
        out << "| a_max |";
        for (std::size_t d = 0; d < I; ++d)
            out << " inflate " << inflates[d] << " success | cost |";
        out << "\n|---|";
        for (std::size_t d = 0; d < I; ++d)
            out << "---|---|";
        out << "\n";
        for (std::size_t a = 0; a < A; ++a)
        {
            out << "| " << aMaxes[a] << " |";
            for (std::size_t d = 0; d < I; ++d)
            {
                std::size_t ok = 0, n = 0;
                std::vector<double> rel;
                for (std::size_t i = 0; i < T; ++i)
                {
                    const PlanResult &p = planned[d * T + i];
                    if (!p.solved)
                        continue;
                    ++n;
                    ok += executed[(d * T + i) * A + a].dynamicFree;
                    if (plans[i].solved)
                        rel.push_back(100.0 * p.plan.cost() / plans[i].plan.cost());
                }
                const int p = paperIdx(aMaxes[a]);
                const int q = inflates[d] == 0.05 ? 0 : inflates[d] == 0.1 ? 1 : inflates[d] == 0.2 ? 2 : inflates[d] == 0.5 ? 3 : -1;
                out << " " << 100.0 * ok / std::max<std::size_t>(n, 1) << " %";
                if (p >= 0 && q >= 0)
                    out << " (" << paperT2[p][q] << " %)";
                out << " | " << mean(rel) << " %";
                if (q >= 0)
                    out << " (" << paperCost[q] << " %)";
                out << " |";
            }
            out << "\n";
        }
        out << "| planner solved |";
        for (std::size_t d = 0; d < I; ++d)
        {
            std::size_t n = 0;
            for (std::size_t i = 0; i < T; ++i)
                n += planned[d * T + i].solved;
            out << " " << n << " / " << T << " | |";
        }
        out << "\n";
    };
    out << "\nTable 2: success rate and mean planned cost normalised by the uninflated plan's cost (tasks solved at both), "
           "paper's values in brackets.\n\n";
    table2(plans, runs);
    out << "\nTable 2 with AA-SIPP-m's inflation (inflate_waits = 0: the margin in move checks only, the waits keep "
           "contact as their only limit), same measures.\n\n";
    table2(movesOnlyPlans, movesOnlyRuns);
    out << "\nCollision causes without inflation (all a_max together):\n\n| cause | collisions |\n|---|---|\n";
    for (const auto &[cause, n] : causes)
        out << "| " << cause << " | " << n << " |\n";
    // Table 3: tracking-aware planning against the paper's best configuration (instantaneous plan, inflate 0.2).
    std::size_t best = I;
    for (std::size_t d = 0; d < I; ++d)
        if (std::abs(inflates[d] - 0.2) < 1e-12)
            best = d;
    out << "\nTable 3: tracking-aware planning (acceleration = a_max, inflate = the closed loop's error bound), "
           "success over executions of solved plans, and mean arrival time over the tasks solved by both it and the paper's "
           "best configuration (instantaneous plan, inflate 0.2).\n\n"
        << "| configuration | a_max | inflate (m) | planner solved | success | incl. static | mean arrival | paper-best arrival "
           "| max dev. from reference (m) | reference within limits | executed within limits |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t w = 0; w < W; ++w)
        for (std::size_t a = 0; a < A; ++a)
        {
            std::size_t n = 0, ok = 0, okStatic = 0, refOk = 0, exeOk = 0;
            double maxDev = 0.0;
            std::vector<double> ours, theirs;
            for (std::size_t i = 0; i < T; ++i)
            {
                const PlanResult &p = awarePlans[(w * A + a) * T + i];
                const Execution &e = awareRuns[(w * A + a) * T + i];
                if (!p.solved)
                    continue;
                ++n;
                ok += e.dynamicFree;
                okStatic += e.dynamicFree && e.staticFree;
                refOk += e.referenceWithinLimits;
                exeOk += e.executedWithinLimits;
                maxDev = std::max(maxDev, e.maxDeviation2);
                if (best < I && plans[best * T + i].solved)
                {
                    ours.push_back(p.plan.cost());
                    theirs.push_back(plans[best * T + i].plan.cost());
                }
            }
            out << "| " << aware[w].name << " | " << aMaxes[a] << " | " << awareSettings[w * A + a].inflate << " | " << n << " / " << T << " | "
                << 100.0 * ok / std::max<std::size_t>(n, 1) << " % | " << 100.0 * okStatic / std::max<std::size_t>(n, 1) << " % | "
                << mean(ours) << " s | " << mean(theirs) << " s | " << maxDev << " | " << refOk << "/" << n << " | " << exeOk << "/"
                << n << " |\n";
        }
    {
        std::size_t refOk = 0, n = 0;
        for (std::size_t i = 0; i < T; ++i)
            for (std::size_t a = 0; a < A; ++a)
                if (plans[i].solved)
                {
                    ++n;
                    refOk += runs[i * A + a].referenceWithinLimits;
                }
        out << "\nThe paper's pairing (instantaneous plan, inflate " << inflates[0] << "): the reference stays within v_max and a_max in "
            << refOk << " of " << n << " executions.\n";
    }
    out << "\nRobustness: success (no dynamic collision) of solved plans when the world differs from the plan's assumptions.\n\n"
        << "| pairing | condition |";
    for (std::size_t a = 0; a < A; ++a)
        out << " a_max " << aMaxes[a] << " |";
    out << "\n|---|---|";
    for (std::size_t a = 0; a < A; ++a)
        out << "---|";
    out << "\n";
    for (std::size_t pairing = 0; pairing < P; ++pairing)
        for (std::size_t c = 0; c < C; ++c)
        {
            out << "| " << (pairings[pairing] == W ? "paper-best (instantaneous plan, inflate 0.2)" : aware[pairings[pairing]].name)
                << " | " << conditions[c].name
                << " |";
            for (std::size_t a = 0; a < A; ++a)
            {
                const std::size_t k = (pairing * C + c) * A + a;
                out << " " << 100.0 * robustOk[k] / std::max<std::size_t>(robustN[k], 1) << " % (" << robustN[k] << " runs, "
                    << robustN[k] - robustOk[k] << " failed, " << robustEarly[k] << " in the first second) |";
            }
            out << "\n";
        }
    std::size_t verified = 0, solvedAll = 0;
    for (const auto *set : {&plans, &movesOnlyPlans, &awarePlans})
        for (const PlanResult &p : *set)
        {
            solvedAll += p.solved;
            verified += p.verified;
        }
    out << "\nEvery plan checked by the independent verifier: " << verified << " of " << solvedAll << " valid.\n";
    md << out.str();
    std::printf("%s", out.str().c_str());
    return 0;
}
