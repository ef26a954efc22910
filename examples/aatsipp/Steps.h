// The steps the subcommands chain (plan, verify, execute), each printing the lines a user
// reads, and the files they write.
#ifndef AATSIPP_CLI_STEPS_H
#define AATSIPP_CLI_STEPS_H

#include <memory>
#include <string>

#include "control/ExecutionReport.h"
#include "control/IntegratorParams.h"
#include "control/TrackerParams.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/io/PlanMetadata.h"

namespace aatsipp_cli
{
    /** Plans the scenario's query; prints status, settings, cost and counters. */
    ompl_aatsipp::PlanOutcome planStep(const std::shared_ptr<const ompl_aatsipp::Scenario> &scenario,
                                       const ompl_aatsipp::PlanRequest &request);

    /** Verifies a plan; prints the verdict, the tightest clearances and every violation. Returns whether it is valid. */
    bool verifyStep(const ompl_aatsipp::Scenario &scenario, const ompl_aatsipp::Plan &plan,
                    const ompl_aatsipp::VerifierOptions &options);

    /** Executes a plan with the controller among the scenario's obstacles; prints the report. */
    ompl_aatsipp::control::ExecutionReport executeStep(const std::shared_ptr<const ompl_aatsipp::Scenario> &scenario,
                                                       const ompl_aatsipp::Plan &plan,
                                                       const ompl_aatsipp::control::TrackerParams &tracker,
                                                       const ompl_aatsipp::control::IntegratorParams &integrator);

    /** What a plan file records of the outcome. */
    ompl_aatsipp::io::PlanMetadata planMetadata(const ompl_aatsipp::PlanOutcome &outcome);

    /** Writes `text` to `path` through a temporary file renamed over it; prints "wrote PATH". Throws when it cannot. */
    void writeText(const std::string &path, const std::string &text);
    /** The plan file (writeText()). */
    void writePlan(const std::string &path, const ompl_aatsipp::PlanOutcome &outcome);
    /** The execution report as CSV and as JSON, each skipped when its path is empty (writeText()). */
    void writeReport(const ompl_aatsipp::control::ExecutionReport &report, const std::string &csv, const std::string &json);
}

#endif
