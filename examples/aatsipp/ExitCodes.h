// The exit codes of every aatsipp subcommand (docs/user-guide.md, "Exit codes"). main() maps
// InvalidPlan to kInvalidPlan, io::WriteError to kIoError and every other error to kBadInput.
#ifndef AATSIPP_CLI_EXIT_CODES_H
#define AATSIPP_CLI_EXIT_CODES_H

#include <stdexcept>
#include <string>

namespace aatsipp_cli
{
    enum ExitCode : int
    {
        kSuccess = 0,      ///< done: a plan found and valid, executed without collision, files written
        kNoPlan = 1,       ///< the planner found no plan (or not for every agent, or the robot did not arrive)
        kBadInput = 2,     ///< a file or an option refused: unreadable, malformed, out of range
        kCollision = 3,    ///< the executed robot collided
        kInvalidPlan = 4,  ///< the verifier rejects the plan: it is not executed, drawn or written
        kIoError = 5,      ///< an output could not be written
    };

    /** A plan that the verifier rejects; main() prints the message and exits with kInvalidPlan. */
    struct InvalidPlan : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };
}

#endif
