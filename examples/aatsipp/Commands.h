// The subcommands of aatsipp, one file each: every add*Command() declares its subcommand's
// options on `app` and returns what runs it once the command line is parsed.
#ifndef AATSIPP_CLI_COMMANDS_H
#define AATSIPP_CLI_COMMANDS_H

#include <functional>

#include <CLI/CLI.hpp>

namespace aatsipp_cli
{
    /** A subcommand and its action, which returns the process's exit code. */
    struct Command
    {
        CLI::App *app = nullptr;
        std::function<int()> run;
    };

    Command addPlanCommand(CLI::App &app);         // plan.cpp
    Command addVerifyCommand(CLI::App &app);       // verify.cpp
    Command addExecuteCommand(CLI::App &app);      // execute.cpp
    Command addRunCommand(CLI::App &app);          // run.cpp
    Command addGenerateCommand(CLI::App &app);     // generate.cpp
    Command addPrioritizedCommand(CLI::App &app);  // prioritized.cpp
    Command addRenderCommand(CLI::App &app);       // render.cpp
}

#endif
