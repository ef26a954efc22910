// aatsipp run --online: the closed loop (ompl_aatsipp::online) on one query, against a disturbed
// world; the run subcommand calls it when --online is given.
#ifndef AATSIPP_CLI_RUN_ONLINE_H
#define AATSIPP_CLI_RUN_ONLINE_H

#include <cstdint>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "Options.h"
#include "ompl_aatsipp/Scenario.h"

namespace aatsipp_cli
{
    /** The options of the closed loop. */
    struct OnlineRunOptions
    {
        bool online = false;
        std::string disturbance = "none";  ///< NAME[:VALUE], online::parseDisturbance
        long long seed = 1;                ///< the world's draws and the sensor's noise; >= 0
        double sensorRate = 10.0;          ///< Hz

        /** Throws std::invalid_argument when an online option is given without --online, or a value is bad. */
        void check(const CLI::App &cmd) const;
    };

    /** Declares --online, --disturbance, --seed and --sensor-rate on `cmd`. */
    void addOnlineOptions(CLI::App *cmd, OnlineRunOptions &o);

    /**
     * Runs the closed loop: prints the replanning summary and the execution against the true
     * motion; writes plan.json (the actions carried out), execution.csv, execution.json (with
     * its "replanning" object) and animation.html (the true and the predicted obstacles, every
     * planner call marked) to `output` when not empty. Returns kSuccess when the robot arrived
     * without a collision, kNoPlan when it did not arrive, kCollision when it collided. Planning
     * options that the loop sets itself (--acceleration, --inflate) are refused.
     */
    int runOnline(const std::shared_ptr<const ompl_aatsipp::Scenario> &scenario, const OnlineRunOptions &online,
                  const PlanningOptions &planning, const TrackingOptions &tracking, const std::string &output);
}

#endif
