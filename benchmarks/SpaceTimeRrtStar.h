#ifndef OMPL_AATSIPP_BENCHMARKS_SPACE_TIME_RRT_STAR_H
#define OMPL_AATSIPP_BENCHMARKS_SPACE_TIME_RRT_STAR_H

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>

#include "ompl_aatsipp/Scenario.h"

// OMPL's own space-time planner, ST-RRT* (ompl::geometric::STRRTstar, OMPL 1.6 and later), set up
// on a scenario for the OMPL Benchmark program. Built only against an OMPL that has it
// (OMPL_AATSIPP_HAVE_STRRTSTAR); this header names no type of OMPL 1.6.
namespace ompl_aatsipp::bench
{
    /** @brief The planner's name in the benchmark's logs and tables. */
    inline const char *const kStrrtStarName = "ST-RRT*";

    /**
     * @brief Waypoints of a path of (x, y, t) positions for verifyPlan with instantaneous turns: it
     * starts at the start heading at t = 0, turns in no time to the direction of each move,
     * keeps its heading while waiting, and turns in no time to the goal heading (when one is
     * required) on arrival.
     */
    Plan planWithHeadings(const std::vector<TimedPose> &positions, const RobotSpec &robot);

    /** @brief What the benchmark records for a run: the path as a Plan (nullptr without an exact solution). */
    using SpaceTimeJudge = std::function<void(const Plan *plan, ompl::tools::Benchmark::RunProperties &run)>;

    /**
     * @brief One OMPL Benchmark of ST-RRT* on the scenario, with the request's limits and runs.
     *
     * The space is SpaceTimeStateSpace of R^2 bounded by the grid, with the robot's moveSpeed as
     * vMax and unbounded time (ST-RRT* then grows its time bound in batches). States and motions
     * are checked by the project's FclValidityChecker and TimeAugmentedMotionValidator on a
     * time-augmented copy of each state (heading along the move, turns instantaneous): the same
     * cells, disks and exact closed-form obstacle approach as AAt-SIPP's. The goal is the goal
     * cell's centre, and a start-goal pair is accepted only when the robot can rest there from
     * its arrival on (Goal::isStartGoalPairValid, which ST-RRT* asks before taking a solution).
     * ST-RRT* keeps improving its arrival time until the limit; the run records
     * "time to first solution REAL". `judge` is called after every run.
     *
     * `setupExperiment` names the experiment and adds its parameters, as for the other planners.
     * Returns the experiment data (its planners entry holds ST-RRT*'s runs).
     */
    ompl::tools::Benchmark::CompleteExperiment benchmarkStrrtStar(
        const std::shared_ptr<const Scenario> &scenario, const ompl::tools::Benchmark::Request &request,
        const std::function<void(ompl::tools::Benchmark &)> &setupExperiment, const SpaceTimeJudge &judge);
}

#endif
