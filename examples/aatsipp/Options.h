// Options the subcommands share, each declared and checked in one place.
#ifndef AATSIPP_CLI_OPTIONS_H
#define AATSIPP_CLI_OPTIONS_H

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "control/IntegratorParams.h"
#include "control/TrackerParams.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/io/AASippM.h"

namespace aatsipp_cli
{
    /** A file named on the command line: the option that names it and its path (empty: not given). */
    struct NamedFile
    {
        std::string option;
        std::string path;
    };

    /** The query's files: a scenario file, or the files of a split AA-SIPP-m instance. */
    struct InputOptions
    {
        std::string scenario;  // .json or AA-SIPP-m .xml
        ompl_aatsipp::io::AASippMFiles split;
        std::size_t agent = 0;
        bool replayLog = false;

        bool isSplit() const { return !split.map.empty() || !split.task.empty(); }
        /** Every file given, by option. */
        std::vector<NamedFile> files() const
        {
            return {{"scenario", scenario}, {"--map", split.map}, {"--task", split.task}, {"--config", split.config},
                    {"--obstacles", split.obstacles}};
        }
    };

    /** The positional file (described by `scenarioHelp`) and the split instance's --map, --task, --config, --obstacles. */
    void addInstanceFiles(CLI::App *cmd, InputOptions &in, const std::string &scenarioHelp);
    /** addInstanceFiles() for a scenario, with --agent and --replay-log. */
    void addInput(CLI::App *cmd, InputOptions &in);
    /** Throws std::invalid_argument unless exactly one of a file and a complete split instance is given. */
    void checkOneSource(const InputOptions &in);
    /** The one query the files describe, validated. */
    ompl_aatsipp::Scenario loadInput(const InputOptions &in);

    /** The planner's settings over the scenario's: an empty option keeps the scenario's (or the planner's default). */
    struct PlanningOptions
    {
        std::optional<bool> anyAngle, planForTurns;
        std::optional<unsigned int> connectedness;
        std::optional<double> inflate;
        std::optional<double> acceleration;
        std::optional<double> arrivalTolerance;
        std::optional<double> relativeArrivalTolerance;
        std::optional<double> diveWindow;
        std::optional<bool> inflateWaits;
        double timeLimit = 10.0;

        ompl_aatsipp::PlanRequest request() const;
    };

    void addPlanning(CLI::App *cmd, PlanningOptions &p);

    /**
     * The check of every --time-limit: a positive number of seconds, inf for none; zero, a
     * negative number and NaN are refused with one message.
     */
    CLI::Validator timeLimitSeconds();

    /** --instantaneous-turns and --acceleration: the timing a plan file was planned with, for the verifier. */
    void addPlanTiming(CLI::App *cmd, ompl_aatsipp::VerifierOptions &v);

    /** The controller, its integrator, and the paper's v_x on infeasible segments. */
    struct TrackingOptions
    {
        ompl_aatsipp::control::TrackerParams tracker;
        ompl_aatsipp::control::IntegratorParams integrator;
        bool paperVx = false;

        /** The tracker's parameters with --paper-vx applied. */
        ompl_aatsipp::control::TrackerParams trackerParams() const;
        /**
         * Throws std::invalid_argument for a value out of range (as the Tracker would), and for a
         * --step longer than --sample-step (the Tracker would cut it to the sample spacing), before any work.
         */
        void validate() const;
    };

    void addTracking(CLI::App *cmd, TrackingOptions &t);
}

#endif
