// aatsipp: plan, verify and execute on a scenario from the command line, using the public API
// only. Each subcommand is in a file of its own (Commands.h); this file parses and dispatches.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/config.h>
#include <ompl/util/Console.h>

#include "Commands.h"
#include "ExitCodes.h"
#include "ompl_aatsipp/io/WriteFile.h"
#include "ompl_aatsipp/Version.h"

int main(int argc, char **argv)
{
    using namespace aatsipp_cli;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"aatsipp: AAt-SIPP planning and flatness-based path following on grid scenarios"};
    app.set_version_flag("--version", std::string("aatsipp ") + ompl_aatsipp::version() + " (OMPL " + std::to_string(OMPL_MAJOR_VERSION) +
                                          "." + std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) + ")");
    app.require_subcommand(1);
    const std::vector<Command> commands = {addPlanCommand(app),     addVerifyCommand(app),      addExecuteCommand(app),
                                           addRunCommand(app),      addGenerateCommand(app),    addPrioritizedCommand(app),
                                           addRenderCommand(app)};
    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::ParseError &e)
    {
        // --help is a ParseError that exits with 0.
        return app.exit(e) == 0 ? kSuccess : kBadInput;
    }
    try
    {
        for (const Command &c : commands)
            if (*c.app)
                return c.run();
    }
    catch (const InvalidPlan &e)
    {
        std::fprintf(stderr, "aatsipp: error: %s\n", e.what());
        return kInvalidPlan;
    }
    catch (const ompl_aatsipp::io::WriteError &e)
    {
        std::fprintf(stderr, "aatsipp: error: %s\n", e.what());
        return kIoError;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "aatsipp: error: %s\n", e.what());
        return kBadInput;
    }
    return kSuccess;
}
