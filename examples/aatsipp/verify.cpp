// aatsipp verify: a plan file checked against a scenario in continuous time.
#include <memory>
#include <string>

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
        struct VerifyCommand
        {
            InputOptions input;
            std::string plan;
            VerifierOptions verifier;

            int run() const
            {
                const Scenario scenario = loadInput(input);
                return verifyStep(scenario, io::readPlanJson(plan).plan, verifier) ? kSuccess : kInvalidPlan;
            }
        };
    }

    Command addVerifyCommand(CLI::App &app)
    {
        auto c = std::make_shared<VerifyCommand>();
        CLI::App *cmd = app.add_subcommand("verify", "check a plan against a scenario in continuous time");
        addInput(cmd, c->input);
        cmd->add_option("--plan", c->plan, "plan file (.json)")->required();
        cmd->add_option("--inflate", c->verifier.inflate, "clearance to demand beyond contact, m");
        addPlanTiming(cmd, c->verifier);
        return {cmd, [c] { return c->run(); }};
    }
}
