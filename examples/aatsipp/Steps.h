// The steps the subcommands chain (plan, verify, execute), each printing the lines a user
// reads, and the files they write.
#ifndef AATSIPP_CLI_STEPS_H
#define AATSIPP_CLI_STEPS_H

#include <memory>
#include <string>
#include <vector>

#include "Options.h"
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

    /**
     * verifyStep(), then throws InvalidPlan with the verifier's first violation when the plan is
     * rejected: what execute, render and run do before they execute, draw or write a plan.
     */
    void requireValidPlan(const ompl_aatsipp::Scenario &scenario, const ompl_aatsipp::Plan &plan,
                          const ompl_aatsipp::VerifierOptions &options, const std::string &source);

    /**
     * Executes a plan with the controller among the scenario's obstacles; prints the report. The
     * plan is expected to have passed requireValidPlan(): the workspace takes space outside the
     * grid for free, and only the verifier holds the plan to the scenario's start and limits.
     */
    ompl_aatsipp::control::ExecutionReport executeStep(const std::shared_ptr<const ompl_aatsipp::Scenario> &scenario,
                                                       const ompl_aatsipp::Plan &plan,
                                                       const ompl_aatsipp::control::TrackerParams &tracker,
                                                       const ompl_aatsipp::control::IntegratorParams &integrator);

    /** What a plan file records of the outcome. */
    ompl_aatsipp::io::PlanMetadata planMetadata(const ompl_aatsipp::PlanOutcome &outcome);

    /** io::writeFileAtomically(), then prints "wrote PATH"; io::WriteError naming the file when it cannot. */
    void writeText(const std::string &path, const std::string &text);
    /**
     * Throws std::invalid_argument when an output is also an input, or two outputs are one file
     * (compared after resolving links and "..", so a/../b and b are one); devices such as
     * /dev/null may be named more than once.
     */
    void requireDistinctFiles(const std::vector<NamedFile> &inputs, const std::vector<NamedFile> &outputs);

    /**
     * Removes from `folder` the files an earlier run of the same subcommand wrote there: those
     * named `names`, and those whose name matches `pattern` (an ECMAScript regex, empty for none),
     * so that the folder never mixes two runs. Other files are left alone.
     */
    void removeEarlierOutputs(const std::string &folder, const std::vector<std::string> &names, const std::string &pattern = "");

    /** The plan file (writeText()). */
    void writePlan(const std::string &path, const ompl_aatsipp::PlanOutcome &outcome);
    /** The execution report as CSV and as JSON, each skipped when its path is empty (writeText()). */
    void writeReport(const ompl_aatsipp::control::ExecutionReport &report, const std::string &csv, const std::string &json);
}

#endif
