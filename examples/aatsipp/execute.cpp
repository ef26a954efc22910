// aatsipp execute: a plan file followed by the flatness-based controller among the scenario's obstacles.
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "ExitCodes.h"
#include "Options.h"
#include "Steps.h"
#include "ompl_aatsipp/io/PlanJson.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        struct ExecuteCommand
        {
            InputOptions input;
            std::string plan;
            VerifierOptions timing;
            TrackingOptions tracking;
            std::string csv, json;

            int run() const
            {
                std::vector<NamedFile> inputs = input.files();
                inputs.push_back({"--plan", plan});
                requireDistinctFiles(inputs, {{"--csv", csv}, {"--json", json}});
                tracking.validate();
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                const Plan p = io::readPlanJson(plan).plan;
                requireValidPlan(*scenario, p, timing, plan);
                const control::ExecutionReport r = executeStep(scenario, p, tracking.trackerParams(), tracking.integrator);
                writeReport(r, csv, json);
                return r.success ? kSuccess : kCollision;
            }
        };
    }

    Command addExecuteCommand(CLI::App &app)
    {
        auto c = std::make_shared<ExecuteCommand>();
        CLI::App *cmd = app.add_subcommand("execute", "execute a plan with the flatness-based controller");
        addInput(cmd, c->input);
        cmd->add_option("--plan", c->plan, "plan file (.json); refused unless it passes verify with the same timing")->required();
        addPlanTiming(cmd, c->timing);
        addTracking(cmd, c->tracking);
        cmd->add_option("--csv", c->csv, "executed/reference/planned trajectory as CSV");
        cmd->add_option("--json", c->json, "execution report as JSON");
        return {cmd, [c] { return c->run(); }};
    }
}
