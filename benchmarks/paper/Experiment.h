// The paper's experiment: one task planned and executed, with every collision analysed; the
// results of all runs; a parallel loop with a progress bar.
#ifndef OMPL_AATSIPP_BENCHMARKS_PAPER_EXPERIMENT_H
#define OMPL_AATSIPP_BENCHMARKS_PAPER_EXPERIMENT_H

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "Shard.h"
#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/render/ProgressBar.h"

namespace ompl_aatsipp::paper
{
    namespace ctl = ompl_aatsipp::control;

    struct PlanResult
    {
        bool solved = false;
        Plan plan;
        double cost = 0.0;  // s, plan.cost() when solved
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

    /** @brief Why a collision happened, from what the plan and the execution did at that moment. */
    std::string classify(const Collision &c);

    /** @brief Plans one task with AAt-SIPP (inflateWaits false: AA-SIPP-m's inflation, in move checks only) and verifies the plan. */
    PlanResult planTask(const std::shared_ptr<const Scenario> &scenario, unsigned connectedness, double inflate,
                        double acceleration, double timeLimit, bool inflateWaits = true);

    /**
     * @brief Executes a plan with the tracker and analyses every collision. `truth` is what the
     * robot meets (by default the planned-for scenario); `noise` offsets the initial position by
     * a seeded normal sample of that standard deviation per axis, m.
     */
    Execution execute(const std::shared_ptr<const Scenario> &scenario, const PlanResult &pr, const ctl::TrackerParams &tp,
                      const std::shared_ptr<const Scenario> &truth = nullptr, double noise = 0.0, std::uint32_t seed = 0);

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

    /** @brief A tracking-aware pairing of planner and controller. */
    struct AwarePairing
    {
        std::string name;
        bool feedForward;
        double inflate;  // m; < 0: the closed loop's error bound + 1 mm (ctl::trackingAwarePlanning)
    };

    /** @brief A way the world differs from the plan's assumptions. */
    struct Condition
    {
        std::string name;
        bool obstaclesExecuted;
        double noise;
    };

    /**
     * @brief Everything the runs produced, indexed as main() fills it: plans[d * T + i] (inflate d,
     * task i), runs[(d * T + i) * A + a] (a_max a), awarePlans and awareRuns[(w * A + a) * T + i],
     * robust*[(pairing * C + c) * A + a].
     */
    struct Results
    {
        std::uint32_t seed = 0;
        std::size_t obstacles = 0;
        double wall = 0.0;  // s
        unsigned threads = 1;
        std::vector<double> inflates, aMaxes;
        std::size_t tasks = 0;
        std::vector<PlanResult> plans, movesOnlyPlans, awarePlans;
        std::vector<Execution> runs, movesOnlyRuns, awareRuns;
        std::vector<PlanResult> peerPlans;  // AA-SIPP-m's plans, indexed as plans; empty without --peer-aasippm
        std::vector<Execution> peerRuns;    // indexed as runs
        std::vector<AwarePairing> aware;
        std::vector<ctl::TrackingAwarePlanning> awareSettings;
        std::vector<Condition> conditions;
        std::vector<std::size_t> pairings;  // aware.size() stands for the paper's best
        std::vector<std::size_t> robustOk, robustN, robustEarly;
        /// the tasks these results hold (all of them unless a shard's); robust* count over these
        std::vector<std::size_t> taskList;
    };

    /**
     * @brief Writes runs.csv and collisions.csv (the rows of results.taskList) to outDir; when
     * the results hold every task, tables.md too, and prints the tables. Atomic per file.
     */
    void writeResults(const Results &results, const std::string &outDir);

    /** @brief What a merge needs of a shard's results: every plan and execution of its tasks, full precision. */
    std::string shardRecords(const Results &results);
    /**
     * @brief Fills `results` (its grid — inflates, aMaxes, tasks, aware, conditions, pairings —
     * set as for a run) from the records of every shard; throws std::invalid_argument naming the
     * record unless each task comes from exactly one shard.
     */
    void mergeShardRecords(Results &results, const std::vector<bench::ShardRecord> &records);
}

#endif
