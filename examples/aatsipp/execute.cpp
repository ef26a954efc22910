// aatsipp execute: a plan file followed by the flatness-based controller among the scenario's obstacles.
#include <memory>
#include <string>

#include "Commands.h"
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
            TrackingOptions tracking;
            std::string csv, json;

            int run() const
            {
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                const control::ExecutionReport r =
                    executeStep(scenario, io::readPlanJson(plan).plan, tracking.trackerParams(), tracking.integrator);
                writeReport(r, csv, json);
                return r.success ? 0 : 3;
            }
        };
    }

    Command addExecuteCommand(CLI::App &app)
    {
        auto c = std::make_shared<ExecuteCommand>();
        CLI::App *cmd = app.add_subcommand("execute", "execute a plan with the flatness-based controller");
        addInput(cmd, c->input);
        cmd->add_option("--plan", c->plan, "plan file (.json)")->required();
        addTracking(cmd, c->tracking);
        cmd->add_option("--csv", c->csv, "executed/reference/planned trajectory as CSV");
        cmd->add_option("--json", c->json, "execution report as JSON");
        return {cmd, [c] { return c->run(); }};
    }
}
