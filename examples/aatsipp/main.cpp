// aatsipp: plan, verify and execute on a scenario from the command line, using the public API only.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "control/ReportWriter.h"
#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/AASippMWriter.h"
#include "ompl_aatsipp/io/MovingAi.h"
#include "ompl_aatsipp/io/ScenarioJson.h"
#include "ompl_aatsipp/render/ProgressBar.h"
#include "ompl_aatsipp/io/LoadScenario.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/render/Animation.h"
#include "ompl_aatsipp/render/Figures.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ctl = ompl_aatsipp::control;
using namespace ompl_aatsipp;

namespace
{
    struct InputOptions
    {
        std::string scenario;  // .json or AA-SIPP-m .xml
        io::AASippMFiles split;
        std::size_t agent = 0;
        bool replayLog = false;
    };

    struct PlanOptions
    {
        std::optional<bool> anyAngle, planForTurns;
        std::optional<unsigned int> connectedness;
        std::optional<double> inflate;
        std::optional<double> acceleration;
        std::optional<double> arrivalTolerance;
        bool trackingAware = false;
        double timeLimit = 10.0;
    };

    struct TrackOptions
    {
        ctl::TrackerParams tracker;
        ctl::IntegratorParams integrator;
        bool paperVx = false;
    };

    void addInput(CLI::App *cmd, InputOptions &in)
    {
        cmd->add_option("scenario", in.scenario, "scenario file: .json, or AA-SIPP-m all-in-one .xml or log");
        cmd->add_option("--map", in.split.map, "AA-SIPP-m map file (split instance)");
        cmd->add_option("--task", in.split.task, "AA-SIPP-m task file (split instance)");
        cmd->add_option("--config", in.split.config, "AA-SIPP-m config file (split instance)");
        cmd->add_option("--obstacles", in.split.obstacles, "AA-SIPP-m dynamic obstacles file (split instance)");
        cmd->add_option("--agent", in.agent, "which agent of an AA-SIPP-m task plans (default 0)");
        cmd->add_flag("--replay-log", in.replayLog, "add the logged paths of agents 0..agent-1 as dynamic obstacles");
    }

    void addPlanning(CLI::App *cmd, PlanOptions &p)
    {
        cmd->add_option("--any-angle", p.anyAngle, "any-angle shortcuts (0 = SIPP); default: the scenario's");
        cmd->add_option("--plan-for-turns", p.planForTurns, "count turn durations (0 = AA-SIPP); default: the scenario's");
        cmd->add_option("--connectedness", p.connectedness, "2^k neighbourhood, k in 2..5; default: the scenario's");
        cmd->add_option("--inflate", p.inflate, "extra clearance from dynamic obstacles, m; default: the scenario's");
        cmd->add_option("--acceleration", p.acceleration,
                        "acceleration-aware timing, m/s^2: every action timed as the controller commands it (0 = instantaneous)");
        cmd->add_option("--arrival-tolerance", p.arrivalTolerance,
                        "s: the plan may arrive this much later than the best the search can prove (0 = exact); default 0.05");
        cmd->add_option("--time-limit", p.timeLimit, "planning time limit, s")->capture_default_str();
    }

    void addTracking(CLI::App *cmd, TrackOptions &t)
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
    }

    Scenario loadInput(const InputOptions &in)
    {
        if (!in.split.map.empty() || !in.split.task.empty())
        {
            if (!in.scenario.empty())
                throw std::invalid_argument("give either a scenario file or --map/--task, not both");
            if (in.split.map.empty() || in.split.task.empty())
                throw std::invalid_argument("a split AA-SIPP-m instance needs both --map and --task");
            Scenario s = io::scenarioForAgent(io::readAASippM(in.split), in.agent, in.replayLog);
            s.validate();
            return s;
        }
        if (in.scenario.empty())
            throw std::invalid_argument("no scenario given (a file, or --map and --task)");
        io::LoadOptions lo;
        lo.agentIndex = in.agent;
        lo.replayEarlierLoggedAgents = in.replayLog;
        return io::loadScenario(in.scenario, lo);
    }

    struct PlanOutcome
    {
        ob::PlannerStatus status;
        std::optional<Plan> plan;
        unsigned long long expansions = 0, generated = 0;
        double seconds = 0.0;
        double inflate = 0.0;
        double acceleration = 0.0;
    };

    PlanOutcome plan(const std::shared_ptr<const Scenario> &scenario, const PlanOptions &p)
    {
        auto si = createSpaceInformation(scenario);
        auto pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        planner->applySettings(scenario->settings);
        if (p.anyAngle)
            planner->setAnyAngle(*p.anyAngle);
        if (p.planForTurns)
            planner->setPlanForTurns(*p.planForTurns);
        if (p.connectedness)
            planner->setConnectedness(*p.connectedness);
        if (p.inflate)
            planner->setInflate(*p.inflate);
        if (p.acceleration)
            planner->setAcceleration(*p.acceleration);
        if (p.arrivalTolerance)
            planner->setArrivalTolerance(*p.arrivalTolerance);
        planner->setProblemDefinition(pdef);
        planner->setup();

        PlanOutcome out;
        const auto begin = std::chrono::steady_clock::now();
        out.status = planner->solve(p.timeLimit);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        out.expansions = planner->getExpansions();
        out.generated = planner->getGeneratedStates();
        out.inflate = planner->getInflate();
        out.acceleration = planner->getAcceleration();
        if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
            out.plan = toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>());
        std::printf("status:      %s\n", out.status.asString().c_str());
        std::printf("planner:     AATSIPP any_angle=%d plan_for_turns=%d connectedness=%u inflate=%g acceleration=%g\n",
                    planner->getAnyAngle(), planner->getPlanForTurns(), planner->getConnectedness(), planner->getInflate(),
                    planner->getAcceleration());
        if (out.plan)
            std::printf("cost:        %.6f s (arrival time), %zu waypoints\n", out.plan->cost(), out.plan->waypoints.size());
        else if (planner->searchExhausted())
            std::printf("no path exists for this query\n");
        std::printf("expansions:  %llu\ngenerated:   %llu\ntime:        %.3f ms\n", out.expansions, out.generated, out.seconds * 1e3);
        return out;
    }

    bool verify(const Scenario &scenario, const Plan &p, double inflate, bool instantTurns, double acceleration = 0.0)
    {
        VerifierOptions vo;
        vo.inflate = inflate;
        vo.instantaneousTurns = instantTurns;
        vo.acceleration = acceleration;
        const VerificationReport v = verifyPlan(scenario, p, vo);
        std::printf("verified:    %s (static clearance %.4f m, dynamic clearance %.4f m at t = %.3f s%s%s)\n",
                    v.valid ? "valid" : "INVALID", v.minStaticClearance, v.minDynamicClearance, v.minDynamicClearanceTime,
                    v.minDynamicClearanceObstacle.empty() ? "" : ", obstacle ", v.minDynamicClearanceObstacle.c_str());
        for (const std::string &msg : v.violations)
            std::printf("  violation: %s\n", msg.c_str());
        return v.valid;
    }

    ctl::ExecutionReport execute(const std::shared_ptr<const Scenario> &scenario, const Plan &p, TrackOptions t)
    {
        if (t.paperVx)
            t.tracker.infeasiblePolicy = ctl::InfeasibleSegmentPolicy::PaperMaxVelocity;
        const ctl::Tracker tracker(t.tracker, t.integrator);
        const ScenarioWorkspace workspace(scenario);
        const auto begin = std::chrono::steady_clock::now();
        ctl::ExecutionReport r = tracker.execute(toPlannedPath(p), &workspace);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
        std::printf("execution:   a_max=%g m/s^2 v_max=%g m/s l1=%g l2=%g feed_forward=%d (%.2f ms)\n", t.tracker.aMax,
                    t.tracker.vMax, t.tracker.lambda1, t.tracker.lambda2, t.tracker.feedForward, ms);
        std::printf("RMSE1:       %.5f m (executed vs planned), max %.4f m at t = %.2f s\n", r.rmse1, r.maxDeviation1,
                    r.maxDeviation1Time);
        std::printf("RMSE2:       %.5f m (executed vs reference), max %.4f m at t = %.2f s\n", r.rmse2, r.maxDeviation2,
                    r.maxDeviation2Time);
        std::printf("limits:      reference |v| %.3f, |a| %.3f; executed |v| %.3f, |a| %.3f (limits %g, %g)%s\n",
                    r.limits.referenceMaxSpeed, r.limits.referenceMaxAcceleration, r.limits.executedMaxSpeed,
                    r.limits.executedMaxAcceleration, r.limits.vMax, r.limits.aMax,
                    r.limits.referenceWithinLimits && r.limits.executedWithinLimits ? "" : "  EXCEEDED");
        if (r.collision)
        {
            std::printf("collisions:  %zu (min dynamic clearance %.4f m, min static clearance %.4f m)\n",
                        r.collision->collisions.size(), r.collision->minDynamicClearance, r.collision->minStaticClearance);
            for (const ctl::CollisionRecord &c : r.collision->collisions)
                std::printf("  %s '%s' t = %.3f .. %.3f s, depth %.4f m at t = %.3f s\n",
                            c.kind == ctl::CollisionKind::Dynamic ? "obstacle" : "static", c.obstacleId.c_str(), c.startTime,
                            c.endTime, c.depth, c.deepestTime);
        }
        std::printf("success:     %s\n", r.success ? "yes (collision-free)" : "no");
        return r;
    }

    void writeReport(const ctl::ExecutionReport &r, const std::string &csv, const std::string &json)
    {
        if (!csv.empty())
        {
            std::ofstream out(csv);
            if (!out)
                throw std::runtime_error("cannot write " + csv);
            ctl::writeCsv(r, out);
            std::printf("wrote %s\n", csv.c_str());
        }
        if (!json.empty())
        {
            std::ofstream out(json);
            if (!out)
                throw std::runtime_error("cannot write " + json);
            ctl::writeJson(r, out);
            std::printf("wrote %s\n", json.c_str());
        }
    }

    void writeText(const std::string &path, const std::string &text)
    {
        std::ofstream out(path, std::ios::binary);
        if (!out || !(out << text))
            throw std::runtime_error("cannot write " + path);
        std::printf("wrote %s\n", path.c_str());
    }

    /** The prioritized command's overrides of what the AA-SIPP-m instance says. */
    struct PrioritizedCli
    {
        std::optional<std::string> order, rescheduling;
        std::optional<double> timeLimit, startSafeInterval, inflate, arrivalTolerance;
        std::optional<bool> anyAngle, planForTurns;
        std::optional<unsigned int> connectedness;
        std::uint32_t seed = 1;
        unsigned int maxTries = 10, concurrentRobots = 1, robotsAhead = 0;
        std::string log, outDir;
    };

    /** Plans every agent of an AA-SIPP-m instance in priority order; 0 when all have a plan. */
    int planAgents(const InputOptions &in, const PrioritizedCli &c)
    {
        const bool split = !in.split.map.empty() || !in.split.task.empty();
        if (split == !in.scenario.empty())
            throw std::invalid_argument("give an AA-SIPP-m all-in-one file or --map and --task, exactly one of them");
        if (split && (in.split.map.empty() || in.split.task.empty()))
            throw std::invalid_argument("a split AA-SIPP-m instance needs both --map and --task");
        if (!split && std::filesystem::path(in.scenario).extension() != ".xml")
            throw std::invalid_argument("prioritized planning reads AA-SIPP-m instances (.xml), got " + in.scenario);
        const io::AASippMInstance inst = split ? io::readAASippM(in.split) : io::readAASippM(in.scenario);
        if (c.timeLimit && (std::isnan(*c.timeLimit) || *c.timeLimit == 0.0))
            throw std::invalid_argument("--time-limit " + std::to_string(*c.timeLimit) +
                                        ": give a positive number of seconds, or a negative one for none");
        if (c.startSafeInterval && !(*c.startSafeInterval >= 0.0 && std::isfinite(*c.startSafeInterval)))
            throw std::invalid_argument("--start-safe-interval " + std::to_string(*c.startSafeInterval) +
                                        ": give a finite number of seconds >= 0");
        io::AASippMInstance tuned = inst;
        if (c.order)
            tuned.searchOptions.prioritization = *c.order;
        if (c.rescheduling)
            tuned.searchOptions.rescheduling = *c.rescheduling;
        if (c.startSafeInterval)
            tuned.searchOptions.startSafeInterval = *c.startSafeInterval;
        if (c.timeLimit)
            tuned.searchOptions.timeLimit = *c.timeLimit;
        PrioritizedOptions opt = io::prioritizedOptions(tuned);
        if (c.anyAngle)
            opt.settings.anyAngle = *c.anyAngle;
        if (c.planForTurns)
            opt.settings.planForTurns = *c.planForTurns;
        if (c.connectedness)
            opt.settings.connectedness = static_cast<int>(*c.connectedness);
        if (c.inflate)
            opt.settings.inflate = *c.inflate;
        if (c.arrivalTolerance)
            opt.arrivalTolerance = *c.arrivalTolerance;
        opt.seed = c.seed;
        opt.maxTries = c.maxTries;
        opt.concurrentRobots = c.concurrentRobots;
        opt.robotsAhead = c.robotsAhead;
        const std::vector<RobotTask> tasks = io::robotTasks(inst);
        // Each agent's query as a scenario checks its start, goal and size before anything is planned.
        const std::string source = split ? in.split.task : in.scenario;
        std::vector<Scenario> queries;
        for (std::size_t i = 0; i < tasks.size(); ++i)
        {
            queries.push_back(io::scenarioForAgent(inst, i, false));
            queries.back().settings = opt.settings;
            try
            {
                queries.back().validate();
            }
            catch (const ScenarioError &e)
            {
                throw ScenarioError(source + ": agent " + tasks[i].id + ": " + e.what());
            }
        }

        const PrioritizedResult r = planPrioritized(inst.grid, inst.obstacles, tasks, opt);
        double sum = 0.0, makespan = 0.0;
        for (std::size_t i = 0; i < tasks.size(); ++i)
        {
            if (r.plans[i])
            {
                sum += r.plans[i]->cost();
                makespan = std::max(makespan, r.plans[i]->cost());
                std::printf("agent %s: arrival %.6f s, %zu waypoints\n", tasks[i].id.c_str(), r.plans[i]->cost(),
                            r.plans[i]->waypoints.size());
            }
            else
                std::printf("agent %s: no plan\n", tasks[i].id.c_str());
        }
        std::string order;
        for (const std::size_t i : r.order)
            order += (order.empty() ? "" : " ") + tasks[i].id;
        std::printf("priority order: %s\n", order.c_str());
        std::printf("%zu of %zu agents planned in %.3f s (%u %s, %zu searched again%s); sum of arrivals %.6f s, makespan %.6f s\n",
                    r.solved, tasks.size(), r.runtime, r.tries, r.tries == 1 ? "order" : "orders", r.replanned,
                    r.timedOut ? ", time limit reached" : "", sum, makespan);

        if (!c.outDir.empty())
        {
            // Agent i's query among the instance's obstacles and every other agent's trajectory,
            // with its plan beside it: `aatsipp verify agent_NNN.json --plan agent_NNN.plan.json`
            // checks it against all of them.
            std::filesystem::create_directories(c.outDir);
            for (std::size_t i = 0; i < tasks.size(); ++i)
            {
                char name[32];
                std::snprintf(name, sizeof name, "agent_%03zu", i);
                Scenario &s = queries[i];
                for (std::size_t k = 0; k < tasks.size(); ++k)
                    if (k != i && r.plans[k])
                        s.obstacles.push_back(asObstacle("agent " + tasks[k].id, tasks[k].robot.radius, *r.plans[k]));
                io::writeScenarioJson(c.outDir + "/" + name + ".json", s);
                if (r.plans[i])
                {
                    io::PlanMetadata m;
                    m.planner = "AATSIPP (prioritized)";
                    m.cost = r.plans[i]->cost();
                    io::writePlanJson(c.outDir + "/" + name + ".plan.json", *r.plans[i], m);
                }
            }
            std::printf("wrote %zu agent scenarios (agent_NNN.json) and %zu plans (agent_NNN.plan.json) to %s\n", tasks.size(),
                        r.solved, c.outDir.c_str());
        }
        if (!c.log.empty())
        {
            std::vector<Plan> plans;  // an empty plan: no path found
            for (const std::optional<Plan> &p : r.plans)
                plans.push_back(p ? *p : Plan{});
            io::writeAASippMLog(c.log, inst.grid, inst.agents, plans);
            std::printf("wrote %s\n", c.log.c_str());
        }
        return r.allSolved() ? 0 : 1;
    }

    io::PlanMetadata metadata(const PlanOutcome &o)
    {
        io::PlanMetadata m;
        m.status = o.status.asString();
        m.planner = "AATSIPP";
        if (o.plan)
            m.cost = o.plan->cost();
        m.expansions = o.expansions;
        m.planningTime = o.seconds;
        return m;
    }
}

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    CLI::App app{"aatsipp: AAt-SIPP planning and flatness-based path following on grid scenarios"};
    app.require_subcommand(1);

    InputOptions in;
    PlanOptions po;
    TrackOptions to;
    std::string planOut, planIn, csvOut, jsonOut, outDir;

    CLI::App *planCmd = app.add_subcommand("plan", "plan one query and write the plan as JSON");
    addInput(planCmd, in);
    addPlanning(planCmd, po);
    planCmd->add_option("-o,--output", planOut, "plan file to write (.json)");

    CLI::App *verifyCmd = app.add_subcommand("verify", "check a plan against a scenario in continuous time");
    addInput(verifyCmd, in);
    verifyCmd->add_option("--plan", planIn, "plan file (.json)")->required();
    double verifyInflate = 0.0;
    bool instantTurns = false;
    verifyCmd->add_option("--inflate", verifyInflate, "clearance to demand beyond contact, m");
    verifyCmd->add_flag("--instantaneous-turns", instantTurns, "accept turns that take no time (AA-SIPP plans)");
    double verifyAcceleration = 0.0;
    verifyCmd->add_option("--acceleration", verifyAcceleration, "the plan's acceleration-aware timing, m/s^2 (0 = uniform)");

    CLI::App *execCmd = app.add_subcommand("execute", "execute a plan with the flatness-based controller");
    addInput(execCmd, in);
    execCmd->add_option("--plan", planIn, "plan file (.json)")->required();
    addTracking(execCmd, to);
    execCmd->add_option("--csv", csvOut, "executed/reference/planned trajectory as CSV");
    execCmd->add_option("--json", jsonOut, "execution report as JSON");

    CLI::App *runCmd = app.add_subcommand("run", "plan, verify and execute; write everything to a folder");
    addInput(runCmd, in);
    addPlanning(runCmd, po);
    addTracking(runCmd, to);
    runCmd->add_option("--output", outDir, "folder for plan.json, execution.csv, execution.json");
    runCmd->add_flag("--tracking-aware", po.trackingAware,
                     "plan with acceleration = a_max and inflate = the closed loop's error bound (+1 mm): the plan is the reference");

    CLI::App *genCmd = app.add_subcommand("generate", "the paper's experiment set-up: obstacles planned by prioritized AAt-SIPP, random tasks");
    std::string genMap, genDir;
    InstanceSetOptions gen;
    std::string genOrder = "fifo";
    bool genXml = false;
    genCmd->add_option("--map", genMap, "grid: AA-SIPP-m map .xml or MovingAI .map")->required();
    genCmd->add_option("--seed", gen.seed, "random seed")->capture_default_str();
    genCmd->add_option("--obstacles", gen.numObstacles, "number of dynamic obstacles")->capture_default_str();
    genCmd->add_option("--tasks", gen.numTasks, "number of robot tasks")->capture_default_str();
    genCmd->add_option("--arrival-tolerance", gen.arrivalTolerance,
                       "s: each obstacle's plan may arrive this much later than the best its search can prove (0 = exact)")
        ->capture_default_str();
    genCmd->add_option("--concurrent-robots", gen.concurrentRobots, "obstacles searched at once, each on a thread")
        ->capture_default_str()
        ->check(CLI::Range(1u, kMaxConcurrentRobots));
    genCmd->add_option("--robots-ahead", gen.robotsAhead,
                       "obstacle r is searched among those of ranks up to r - this, its plan kept if the ones between avoid it "
                       "(0: --concurrent-robots; the obstacles depend on this number, not on the threads or the machine)")
        ->capture_default_str();
    const std::vector<std::string> prioritizations = io::prioritizationNames();
    genCmd->add_option("--order", genOrder,
                       "order the obstacles are planned in, AA-SIPP-m's <prioritization> (random: shuffled with --seed); "
                       "the obstacles depend on it")
        ->capture_default_str()
        ->check(CLI::IsMember(prioritizations));
    genCmd->add_option("--time-limit", gen.timeLimit, "s, wall time for planning the obstacles")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    genCmd->add_option("--output", genDir, "folder for task_NNN.json scenarios")->required();
    genCmd->add_flag("--xml", genXml, "also write each task as an AA-SIPP-m all-in-one task_NNN.xml");

    CLI::App *prioCmd = app.add_subcommand(
        "prioritized", "plan every agent of an AA-SIPP-m instance in priority order, as AA-SIPP-m does; write its log");
    PrioritizedCli prio;
    prioCmd->add_option("scenario", in.scenario, "AA-SIPP-m all-in-one .xml (or --map and --task)");
    prioCmd->add_option("--map", in.split.map, "AA-SIPP-m map file (split instance)");
    prioCmd->add_option("--task", in.split.task, "AA-SIPP-m task file (split instance)");
    prioCmd->add_option("--config", in.split.config, "AA-SIPP-m config file (split instance)");
    prioCmd->add_option("--obstacles", in.split.obstacles, "AA-SIPP-m dynamic obstacles file (split instance)");
    prioCmd->add_option("--order", prio.order, "priority order; default: the instance's <prioritization>")
        ->check(CLI::IsMember(prioritizations));
    prioCmd->add_option("--rescheduling", prio.rescheduling,
                        "after a failure: no, rules (the failed agent first), random (a new random order); default: the instance's")
        ->check(CLI::IsMember(io::reschedulingNames()));
    prioCmd->add_option("--seed", prio.seed, "seed of the random orders")->capture_default_str();
    prioCmd->add_option("--max-tries", prio.maxTries, "orders tried at most")->capture_default_str()->check(CLI::PositiveNumber);
    prioCmd->add_option("--time-limit", prio.timeLimit, "s for the whole query, negative for none; default: the instance's <timelimit>");
    prioCmd->add_option("--start-safe-interval", prio.startSafeInterval,
                        "s: start cells of agents not yet planned are reserved during [0, this]; default: the instance's");
    prioCmd->add_option("--any-angle", prio.anyAngle, "any-angle shortcuts (0 = SIPP); default: the instance's");
    prioCmd->add_option("--plan-for-turns", prio.planForTurns, "count turn durations (0 = AA-SIPP); default: the instance's");
    prioCmd->add_option("--connectedness", prio.connectedness, "2^k neighbourhood, k in 2..5; default: the instance's");
    prioCmd->add_option("--inflate", prio.inflate, "extra clearance from dynamic obstacles and agents, m; default: the instance's");
    prioCmd->add_option("--arrival-tolerance", prio.arrivalTolerance,
                        "s: each plan may arrive this much later than the best its search can prove (0 = exact); default 0.05");
    prioCmd->add_option("--concurrent-robots", prio.concurrentRobots, "agents searched at once, each on a thread")
        ->capture_default_str()
        ->check(CLI::Range(1u, kMaxConcurrentRobots));
    prioCmd->add_option("--robots-ahead", prio.robotsAhead,
                        "agent r is searched among those of ranks up to r - this (0: --concurrent-robots), see generate")
        ->capture_default_str();
    prioCmd->add_option("--log", prio.log, "AA-SIPP-m log to write (<log> with a <path> per agent)");
    prioCmd->add_option("--output", prio.outDir,
                        "folder for agent_NNN.json (the agent's query among the obstacles and the other agents) and agent_NNN.plan.json");

    CLI::App *renderCmd = app.add_subcommand(
        "render", "pictures: an animated HTML page (grid, obstacles, planned and executed robot, collisions) and SVG figures");
    std::string renderDir;
    bool renderNoExecute = false;
    render::TrackingFigureOptions trackingFigure;
    addInput(renderCmd, in);
    addPlanning(renderCmd, po);
    addTracking(renderCmd, to);
    renderCmd->add_option("--plan", planIn, "plan file (.json) to draw; default: plan the scenario");
    renderCmd->add_flag("--no-execute", renderNoExecute, "draw the plan only, without executing it");
    renderCmd->add_option("--from", trackingFigure.from, "tracking figure: start of the time window, s");
    renderCmd->add_option("--to", trackingFigure.to, "tracking figure: end of the time window, s");
    renderCmd->add_option("--output", renderDir, "folder for animation.html, path.svg and tracking.svg")->required();

    CLI11_PARSE(app, argc, argv);

    try
    {
        if (*planCmd)
        {
            auto scenario = std::make_shared<const Scenario>(loadInput(in));
            const PlanOutcome o = plan(scenario, po);
            if (!o.plan)
                return 1;
            verify(*scenario, *o.plan, 0.0, po.planForTurns.value_or(scenario->settings.planForTurns) == false, o.acceleration);
            if (!planOut.empty())
            {
                io::writePlanJson(planOut, *o.plan, metadata(o));
                std::printf("wrote %s\n", planOut.c_str());
            }
            return 0;
        }
        if (*verifyCmd)
        {
            const Scenario scenario = loadInput(in);
            return verify(scenario, io::readPlanJson(planIn).plan, verifyInflate, instantTurns, verifyAcceleration) ? 0 : 1;
        }
        if (*execCmd)
        {
            auto scenario = std::make_shared<const Scenario>(loadInput(in));
            const ctl::ExecutionReport r = execute(scenario, io::readPlanJson(planIn).plan, to);
            writeReport(r, csvOut, jsonOut);
            return r.success ? 0 : 3;
        }
        if (*prioCmd)
            return planAgents(in, prio);
        if (*genCmd)
        {
            const std::string ext = std::filesystem::path(genMap).extension().string();
            const Grid grid = ext == ".map" ? io::readMovingAiMap(genMap) : io::readAASippMMap(genMap);
            gen.obstacleOrder = io::prioritizationOrder(genOrder);
            render::ProgressBar bar(gen.numObstacles, "obstacles planned");
            gen.progress = [&bar](std::size_t done, std::size_t) { bar.set(done); };
            const InstanceSet set = generateInstances(grid, gen);
            bar.finish();
            std::filesystem::create_directories(genDir);
            // Every task file holds the same obstacles: rendered once for all of them.
            const io::SharedObstaclesJson obstacles(set.obstacles);
            const std::optional<io::SharedObstaclesXml> obstaclesXml =
                genXml ? std::make_optional<io::SharedObstaclesXml>(set.grid, set.obstacles) : std::nullopt;
            for (std::size_t i = 0; i < set.tasks.size(); ++i)
            {
                char name[32];
                std::snprintf(name, sizeof name, "task_%03zu", i);
                Scenario s;
                s.name = name;
                s.grid = set.grid;
                s.robot = set.tasks[i];
                obstacles.write(genDir + "/" + name + ".json", s);
                if (obstaclesXml)
                    obstaclesXml->write(genDir + "/" + name + ".xml", s);
            }
            std::printf("%zu obstacles planned in %.3f s (%zu prioritized calls, %zu searched again), %zu tasks written to %s\n",
                        set.obstacles.size(), set.obstaclePlanningTime, set.obstacleTries, set.obstaclesSearchedAgain,
                        set.tasks.size(), genDir.c_str());
            return 0;
        }
        if (*renderCmd)
        {
            auto scenario = std::make_shared<const Scenario>(loadInput(in));
            std::optional<Plan> p;
            if (!planIn.empty())
                p = io::readPlanJson(planIn).plan;
            else
                p = plan(scenario, po).plan;
            std::optional<ctl::ExecutionReport> r;
            if (p && !renderNoExecute)
                r = execute(scenario, *p, to);
            std::filesystem::create_directories(renderDir);
            const Plan *planned = p ? &*p : nullptr;
            const ctl::ExecutionReport *executed = r ? &*r : nullptr;
            writeText(renderDir + "/animation.html", render::animationHtml(*scenario, planned, executed));
            writeText(renderDir + "/path.svg", render::pathFigureSvg(*scenario, planned, executed));
            if (r)
                writeText(renderDir + "/tracking.svg", render::trackingFigureSvg(*r, trackingFigure));
            return p ? 0 : 1;
        }
        if (*runCmd)
        {
            auto scenario = std::make_shared<const Scenario>(loadInput(in));
            std::printf("scenario:    %s, %dx%d grid, %zu dynamic obstacles\n", scenario->name.c_str(), scenario->grid.width(),
                        scenario->grid.height(), scenario->obstacles.size());
            if (po.trackingAware)
            {
                po.acceleration = to.tracker.aMax;
                po.inflate = ctl::worstCaseTrackingErrorBound(to.tracker) + 1e-3;
            }
            const PlanOutcome o = plan(scenario, po);
            if (!o.plan)
                return 1;
            verify(*scenario, *o.plan, 0.0, po.planForTurns.value_or(scenario->settings.planForTurns) == false, o.acceleration);
            const ctl::ExecutionReport r = execute(scenario, *o.plan, to);
            if (!outDir.empty())
            {
                std::filesystem::create_directories(outDir);
                io::writePlanJson(outDir + "/plan.json", *o.plan, metadata(o));
                std::printf("wrote %s/plan.json\n", outDir.c_str());
                writeReport(r, outDir + "/execution.csv", outDir + "/execution.json");
            }
            return 0;
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "aatsipp: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
