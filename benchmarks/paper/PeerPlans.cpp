#include "PeerPlans.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMWriter.h"

extern char **environ;

namespace ompl_aatsipp::paper
{
    namespace
    {
        // Runs `exe file` with its output discarded; the exit status, or throws when it cannot start.
        int run(const std::string &exe, const std::string &file)
        {
            posix_spawn_file_actions_t actions;
            posix_spawn_file_actions_init(&actions);
            posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
            posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
            std::vector<char *> argv = {const_cast<char *>(exe.c_str()), const_cast<char *>(file.c_str()), nullptr};
            pid_t pid = 0;
            const int err = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
            posix_spawn_file_actions_destroy(&actions);
            if (err != 0)
                throw std::runtime_error(exe + ": cannot run: " + std::strerror(err));
            int status = 0;
            while (waitpid(pid, &status, 0) < 0)
                if (errno != EINTR)
                    throw std::runtime_error(exe + ": cannot wait for it: " + std::strerror(errno));
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
    }

    PlanResult planWithAASippM(const std::string &peer, const Scenario &scenario, unsigned connectedness, double inflate,
                               const std::string &xmlPath)
    {
        Scenario task = scenario;
        task.settings.anyAngle = true;
        task.settings.planForTurns = true;
        task.settings.connectedness = static_cast<int>(connectedness);
        task.settings.inflate = inflate;
        io::writeAASippM(xmlPath, task);

        const std::filesystem::path xml(xmlPath);
        const std::string logPath = (xml.parent_path() / (xml.stem().string() + "_log.xml")).string();
        std::filesystem::remove(logPath);
        // AA-SIPP-m exits with 1 after a search and with 0 when it rejects its input: the log is the outcome.
        const int status = run(peer, xmlPath);
        if (status > 1)
            throw std::runtime_error(peer + " " + xmlPath + ": exit status " + std::to_string(status));
        if (!std::filesystem::exists(logPath))
            throw std::runtime_error(peer + " " + xmlPath + ": wrote no log " + logPath);
        // Without a path AA-SIPP-m writes its <summary> and no <agent>.
        const std::vector<io::LoggedPath> log = io::readAASippMLog(logPath, task.grid);
        PlanResult pr;
        if (log.empty())
            return pr;
        pr.planningTime = log.front().runtime.value_or(0.0);
        pr.solved = log.front().pathFound && !log.front().trajectory.waypoints.empty();
        if (pr.solved)
        {
            pr.plan.waypoints = log.front().trajectory.waypoints;
            pr.cost = pr.plan.cost();
            pr.verified = verifyPlan(scenario, pr.plan).valid;
        }
        return pr;
    }
}
