// aatsipp plan: one query planned, verified and written as a plan file.
#include <memory>
#include <string>

#include "Commands.h"
#include "ExitCodes.h"
#include "Options.h"
#include "Steps.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        struct PlanCommand
        {
            InputOptions input;
            PlanningOptions planning;
            std::string output;

            int run() const
            {
                requireDistinctFiles(input.files(), {{"-o", output}});
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                const PlanOutcome o = planStep(scenario, planning.request());
                if (!o.plan)
                    return kNoPlan;
                requireValidPlan(*scenario, *o.plan, verifierOptionsFor(o), "the planned plan");
                if (!output.empty())
                    writePlan(output, o);
                return kSuccess;
            }
        };
    }

    Command addPlanCommand(CLI::App &app)
    {
        auto c = std::make_shared<PlanCommand>();
        CLI::App *cmd = app.add_subcommand("plan", "plan one query and write the plan as JSON");
        addInput(cmd, c->input);
        addPlanning(cmd, c->planning);
        cmd->add_option("-o,--output", c->output, "plan file to write (.json)");
        return {cmd, [c] { return c->run(); }};
    }
}
