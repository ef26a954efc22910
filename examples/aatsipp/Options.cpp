#include "Options.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "ompl_aatsipp/io/LoadScenario.h"

namespace ctl = ompl_aatsipp::control;
namespace io = ompl_aatsipp::io;

namespace aatsipp_cli
{
    void addInstanceFiles(CLI::App *cmd, InputOptions &in, const std::string &scenarioHelp)
    {
        cmd->add_option("scenario", in.scenario, scenarioHelp);
        cmd->add_option("--map", in.split.map, "AA-SIPP-m map file, or a ROS map_server .yaml (split instance)");
        cmd->add_option("--task", in.split.task, "AA-SIPP-m task file (split instance)");
        cmd->add_option("--config", in.split.config, "AA-SIPP-m config file (split instance)");
        cmd->add_option("--obstacles", in.split.obstacles, "AA-SIPP-m dynamic obstacles file (split instance)");
    }

    void addInput(CLI::App *cmd, InputOptions &in)
    {
        addInstanceFiles(cmd, in, "scenario file: .json, or AA-SIPP-m all-in-one .xml or log");
        cmd->add_option("--agent", in.agent, "which agent of an AA-SIPP-m task plans (default 0)");
        cmd->add_flag("--replay-log", in.replayLog, "add the logged paths of agents 0..agent-1 as dynamic obstacles");
    }

    void checkOneSource(const InputOptions &in)
    {
        if (in.isSplit())
        {
            if (!in.scenario.empty())
                throw std::invalid_argument("give either a scenario file or --map/--task, not both");
            if (in.split.map.empty() || in.split.task.empty())
                throw std::invalid_argument("a split AA-SIPP-m instance needs both --map and --task");
        }
        else if (in.scenario.empty())
            throw std::invalid_argument("no scenario given (a file, or --map and --task)");
    }

    ompl_aatsipp::Scenario loadInput(const InputOptions &in)
    {
        checkOneSource(in);
        if (in.isSplit())
        {
            ompl_aatsipp::Scenario s = io::scenarioForAgent(io::readAASippM(in.split), in.agent, in.replayLog);
            io::requireUniqueObstacleIds(s, in.split.obstacles.empty() ? in.split.task : in.split.obstacles);
            s.validate();
            return s;
        }
        io::LoadOptions lo;
        lo.agentIndex = in.agent;
        lo.replayEarlierLoggedAgents = in.replayLog;
        return io::loadScenario(in.scenario, lo);
    }

    ompl_aatsipp::PlanRequest PlanningOptions::request() const
    {
        ompl_aatsipp::PlanRequest r;
        r.settings.anyAngle = anyAngle;
        r.settings.planForTurns = planForTurns;
        if (connectedness)
            r.settings.connectedness = static_cast<int>(*connectedness);
        r.settings.inflate = inflate;
        r.acceleration = acceleration;
        r.arrivalTolerance = arrivalTolerance;
        r.relativeArrivalTolerance = relativeArrivalTolerance;
        r.diveWindow = diveWindow;
        r.inflateWaits = inflateWaits;
        r.timeLimit = timeLimit;
        return r;
    }

    namespace
    {
        // Seconds as strtod reads them (inf included), above 0 or, with `zero`, at least 0.
        CLI::Validator seconds(bool zero, const char *refusal, const char *description)
        {
            return CLI::Validator(
                [zero, refusal](std::string &text) -> std::string {
                    char *end = nullptr;
                    const double v = std::strtod(text.c_str(), &end);
                    if (text.empty() || end != text.c_str() + text.size() || !(zero ? v >= 0.0 : v > 0.0))
                        return text + refusal;
                    return "";
                },
                description);
        }
    }

    void addPlanning(CLI::App *cmd, PlanningOptions &p)
    {
        cmd->add_option("--any-angle", p.anyAngle, "any-angle shortcuts (0 = SIPP); default: the scenario's");
        cmd->add_option("--plan-for-turns", p.planForTurns, "count turn durations (0 = AA-SIPP); default: the scenario's");
        cmd->add_option("--connectedness", p.connectedness, "2^k neighbourhood, k in 2..5; default: the scenario's");
        cmd->add_option("--inflate", p.inflate, "extra clearance from dynamic obstacles, m; default: the scenario's");
        cmd->add_option("--inflate-waits", p.inflateWaits,
                        "1: the clearance holds at rest and in moves (the paper's delta, default); 0: in moves only (AA-SIPP-m's)");
        cmd->add_option("--acceleration", p.acceleration,
                        "acceleration-aware timing, m/s^2: every action timed as the controller commands it (0 = instantaneous)");
        cmd->add_option("--arrival-tolerance", p.arrivalTolerance,
                        "s: the plan may arrive this much later than the best the search can prove; default 0.05");
        cmd->add_option("--relative-arrival-tolerance", p.relativeArrivalTolerance,
                        "fraction of the plan's duration by which it may take longer than the best the search can prove; default "
                        "0.03 (the larger bound applies; both 0 = exact)");
        cmd->add_option("--dive-window", p.diveWindow,
                        "s above the search's least key within which its focal dives look for a plan (inf = the whole arrival "
                        "bound, 0 = no dives); default 1, with --online inf")
            ->check(seconds(true, " is not a number of seconds >= 0 (inf for the whole arrival bound)", "SECONDS >= 0"));
        cmd->add_option("--time-limit", p.timeLimit, "planning time limit, s (inf for none)")
            ->capture_default_str()
            ->check(timeLimitSeconds());
    }

    CLI::Validator timeLimitSeconds() { return seconds(false, " is not a positive number of seconds (inf for no limit)", "SECONDS > 0"); }

    void addPlanTiming(CLI::App *cmd, ompl_aatsipp::VerifierOptions &v)
    {
        cmd->add_flag("--instantaneous-turns", v.instantaneousTurns, "accept turns that take no time (AA-SIPP plans)");
        cmd->add_option("--acceleration", v.acceleration, "the plan's acceleration-aware timing, m/s^2 (0 = uniform)");
    }

    ctl::TrackerParams TrackingOptions::trackerParams() const
    {
        ctl::TrackerParams p = tracker;
        if (paperVx)
            p.infeasiblePolicy = ctl::InfeasibleSegmentPolicy::PaperMaxVelocity;
        return p;
    }

    void TrackingOptions::validate() const
    {
        trackerParams().validate();
        integrator.validate();
        if (integrator.method == ctl::IntegrationMethod::RungeKutta4 && integrator.step > integrator.sampleStep)
        {
            std::ostringstream message;
            message << "--step " << integrator.step << " is longer than --sample-step " << integrator.sampleStep
                    << ": each RK4 step ends by the next sample; give --step <= --sample-step";
            throw std::invalid_argument(message.str());
        }
    }

    void addTracking(CLI::App *cmd, TrackingOptions &t)
    {
        cmd->add_option("--a-max", t.tracker.aMax, "acceleration limit, m/s^2")->capture_default_str();
        cmd->add_option("--v-max", t.tracker.vMax, "speed limit, m/s")->capture_default_str();
        cmd->add_option("--l1", t.tracker.lambda1, "first pole of the error dynamics, 1/s")->capture_default_str();
        cmd->add_option("--l2", t.tracker.lambda2, "second pole of the error dynamics, 1/s")->capture_default_str();
        cmd->add_flag("--feed-forward", t.tracker.feedForward, "add the reference acceleration to the paper's law");
        cmd->add_flag("--paper-vx", t.paperVx, "on infeasible segments use the paper's v_x = v_max (exceeds the limits)");
        cmd->add_option("--step", t.integrator.step, "RK4 step, s")->capture_default_str();
        cmd->add_flag("--adaptive", "integrate with adaptive Dormand-Prince instead of RK4")
            ->each([&t](const std::string &) { t.integrator.method = ctl::IntegrationMethod::DormandPrince5; });
        cmd->add_option("--sample-step", t.integrator.sampleStep, "report time grid, s")->capture_default_str();
        cmd->add_option("--max-samples", t.integrator.maxSamples,
                        "most samples of the report: a longer plan is sampled more coarsely, and the report says so")
            ->capture_default_str();
    }
}
