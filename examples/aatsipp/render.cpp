// aatsipp render: an animated HTML page and SVG figures of a plan and its execution.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Commands.h"
#include "ExitCodes.h"
#include "Options.h"
#include "Steps.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/render/Animation.h"
#include "ompl_aatsipp/render/Figures.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        struct RenderCommand
        {
            InputOptions input;
            PlanningOptions planning;
            TrackingOptions tracking;
            std::string plan;
            bool noExecute = false;
            render::TrackingFigureOptions trackingFigure;
            std::string output;

            int run() const
            {
                std::vector<NamedFile> inputs = input.files();
                inputs.push_back({"--plan", plan});
                const std::vector<std::string> names = {"animation.html", "path.svg", "tracking.svg"};
                std::vector<NamedFile> outputs;
                for (const std::string &name : names)
                    outputs.push_back({"--output", output + "/" + name});
                requireDistinctFiles(inputs, outputs);
                tracking.validate();
                removeEarlierOutputs(output, names);
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                std::optional<Plan> p;
                if (!plan.empty())
                {
                    p = io::readPlanJson(plan).plan;
                    VerifierOptions timing;
                    timing.acceleration = planning.acceleration.value_or(0.0);
                    timing.instantaneousTurns = planning.planForTurns == false;
                    requireValidPlan(*scenario, *p, timing, plan);
                }
                else
                {
                    const PlanOutcome o = planStep(scenario, planning.request());
                    p = o.plan;
                    if (p)
                        requireValidPlan(*scenario, *p, verifierOptionsFor(o), "the planned plan");
                }
                std::optional<control::ExecutionReport> r;
                if (p && !noExecute)
                    r = executeStep(scenario, *p, tracking.trackerParams(), tracking.integrator);
                std::filesystem::create_directories(output);
                const Plan *planned = p ? &*p : nullptr;
                const control::ExecutionReport *executed = r ? &*r : nullptr;
                writeText(output + "/animation.html", render::animationHtml(*scenario, planned, executed));
                writeText(output + "/path.svg", render::pathFigureSvg(*scenario, planned, executed));
                if (r)
                    writeText(output + "/tracking.svg", render::trackingFigureSvg(*r, trackingFigure));
                return !p ? kNoPlan : r && !r->success ? kCollision : kSuccess;
            }
        };
    }

    Command addRenderCommand(CLI::App &app)
    {
        auto c = std::make_shared<RenderCommand>();
        CLI::App *cmd = app.add_subcommand(
            "render", "pictures: an animated HTML page (grid, obstacles, planned and executed robot, collisions) and SVG figures");
        addInput(cmd, c->input);
        addPlanning(cmd, c->planning);
        addTracking(cmd, c->tracking);
        cmd->add_option("--plan", c->plan,
                        "plan file (.json) to draw, refused unless it passes verify (its timing: --acceleration, --plan-for-turns 0 "
                        "for instantaneous turns); default: plan the scenario");
        cmd->add_flag("--no-execute", c->noExecute, "draw the plan only, without executing it");
        cmd->add_option("--from", c->trackingFigure.from, "tracking figure: start of the time window, s");
        cmd->add_option("--to", c->trackingFigure.to, "tracking figure: end of the time window, s");
        cmd->add_option("--output", c->output, "folder for animation.html, path.svg and tracking.svg")->required();
        return {cmd, [c] { return c->run(); }};
    }
}
