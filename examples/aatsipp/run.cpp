// aatsipp run: plan, verify and execute one query; write the plan and the execution report.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "Commands.h"
#include "Options.h"
#include "Steps.h"
#include "control/TrackingErrorBound.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        struct RunCommand
        {
            InputOptions input;
            PlanningOptions planning;
            TrackingOptions tracking;
            std::string output;
            bool trackingAware = false;

            int run() const
            {
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                std::printf("scenario:    %s, %dx%d grid, %zu dynamic obstacles\n", scenario->name.c_str(), scenario->grid.width(),
                            scenario->grid.height(), scenario->obstacles.size());
                PlanRequest request = planning.request();
                if (trackingAware)
                {
                    const control::TrackingAwarePlanning aware = control::trackingAwarePlanning(tracking.tracker);
                    request.acceleration = aware.acceleration;
                    request.settings.inflate = aware.inflate;
                }
                const PlanOutcome o = planStep(scenario, request);
                if (!o.plan)
                    return 1;
                verifyStep(*scenario, *o.plan, verifierOptionsFor(o));
                const control::ExecutionReport r = executeStep(scenario, *o.plan, tracking.trackerParams(), tracking.integrator);
                if (!output.empty())
                {
                    std::filesystem::create_directories(output);
                    writePlan(output + "/plan.json", o);
                    writeReport(r, output + "/execution.csv", output + "/execution.json");
                }
                return 0;
            }
        };
    }

    Command addRunCommand(CLI::App &app)
    {
        auto c = std::make_shared<RunCommand>();
        CLI::App *cmd = app.add_subcommand("run", "plan, verify and execute; write everything to a folder");
        addInput(cmd, c->input);
        addPlanning(cmd, c->planning);
        addTracking(cmd, c->tracking);
        cmd->add_option("--output", c->output, "folder for plan.json, execution.csv, execution.json");
        cmd->add_flag("--tracking-aware", c->trackingAware,
                      "plan with acceleration = a_max and inflate = the closed loop's error bound (+1 mm): the plan is the reference");
        return {cmd, [c] { return c->run(); }};
    }
}
