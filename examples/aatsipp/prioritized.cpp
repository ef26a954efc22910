// aatsipp prioritized: every agent of an AA-SIPP-m instance planned in priority order, as
// AA-SIPP-m plans it; its log, and each agent's query and plan as files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "Commands.h"
#include "Options.h"
#include "Steps.h"
#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/AASippMWriter.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        /** The command line's changes to what the AA-SIPP-m instance says, and what to write. */
        struct PrioritizedCommand
        {
            InputOptions input;
            std::optional<std::string> order, rescheduling;
            std::optional<double> timeLimit, startSafeInterval, arrivalTolerance;
            PlannerSettingsOverrides settings;
            std::optional<unsigned int> connectedness;
            std::uint32_t seed = 1;
            unsigned int maxTries = 10, concurrentRobots = 1, robotsAhead = 0;
            std::string log, outDir;

            io::AASippMInstance readInstance() const
            {
                checkOneSource(input);
                if (input.isSplit())
                    return io::readAASippM(input.split);
                if (std::filesystem::path(input.scenario).extension() != ".xml")
                    throw std::invalid_argument("prioritized planning reads AA-SIPP-m instances (.xml), got " + input.scenario);
                return io::readAASippM(input.scenario);
            }

            PrioritizedOptions options(const io::AASippMInstance &inst) const
            {
                if (startSafeInterval && !(*startSafeInterval >= 0.0 && std::isfinite(*startSafeInterval)))
                    throw std::invalid_argument("--start-safe-interval " + std::to_string(*startSafeInterval) +
                                                ": give a finite number of seconds >= 0");
                io::AASippMInstance tuned = inst;
                if (order)
                    tuned.searchOptions.prioritization = *order;
                if (rescheduling)
                    tuned.searchOptions.rescheduling = *rescheduling;
                if (startSafeInterval)
                    tuned.searchOptions.startSafeInterval = *startSafeInterval;
                if (timeLimit)
                    tuned.searchOptions.timeLimit = *timeLimit;
                PrioritizedOptions opt = io::prioritizedOptions(tuned);
                PlannerSettingsOverrides overrides = settings;
                if (connectedness)
                    overrides.connectedness = static_cast<int>(*connectedness);
                opt.settings = overrides.over(opt.settings);
                if (arrivalTolerance)
                    opt.arrivalTolerance = *arrivalTolerance;
                opt.seed = seed;
                opt.maxTries = maxTries;
                opt.concurrentRobots = concurrentRobots;
                opt.robotsAhead = robotsAhead;
                return opt;
            }

            /** Plans every agent; 0 when all have a plan. */
            int run() const
            {
                requireDistinctFiles(input.files(), {{"--log", log}});
                removeEarlierOutputs(outDir, {}, "agent_[0-9]{3,}(\\.plan)?\\.json");
                const io::AASippMInstance inst = readInstance();
                const PrioritizedOptions opt = options(inst);
                const std::vector<RobotTask> tasks = io::robotTasks(inst);
                // Each agent's query as a scenario checks its start, goal and size before anything is planned.
                const std::string source = input.isSplit() ? input.split.task : input.scenario;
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
                for (std::size_t i = 0; i < tasks.size(); ++i)
                {
                    if (r.plans[i])
                        std::printf("agent %s: arrival %.6f s, %zu waypoints\n", tasks[i].id.c_str(), r.plans[i]->cost(),
                                    r.plans[i]->waypoints.size());
                    else
                        std::printf("agent %s: no plan\n", tasks[i].id.c_str());
                }
                std::string priorities;
                for (const std::size_t i : r.order)
                    priorities += (priorities.empty() ? "" : " ") + tasks[i].id;
                std::printf("priority order: %s\n", priorities.c_str());
                std::printf("%zu of %zu agents planned in %.3f s (%u %s, %zu searched again%s); sum of arrivals %.6f s, makespan %.6f s\n",
                            r.solved, tasks.size(), r.runtime, r.tries, r.tries == 1 ? "order" : "orders", r.replanned,
                            r.timedOut ? ", time limit reached" : "", r.sumOfCosts(), r.makespan());

                if (!outDir.empty())
                    writeAgents(tasks, queries, r);
                if (!log.empty())
                {
                    std::vector<Plan> plans;  // an empty plan: no path found
                    for (const std::optional<Plan> &p : r.plans)
                        plans.push_back(p ? *p : Plan{});
                    io::writeAASippMLog(log, inst.grid, inst.agents, plans);
                    std::printf("wrote %s\n", log.c_str());
                }
                return r.allSolved() ? 0 : 1;
            }

            // Agent i's query among the instance's obstacles and every other agent's trajectory,
            // with its plan beside it: `aatsipp verify agent_NNN.json --plan agent_NNN.plan.json`
            // checks it against all of them.
            void writeAgents(const std::vector<RobotTask> &tasks, std::vector<Scenario> &queries, const PrioritizedResult &r) const
            {
                std::filesystem::create_directories(outDir);
                for (std::size_t i = 0; i < tasks.size(); ++i)
                {
                    char name[32];
                    std::snprintf(name, sizeof name, "agent_%03zu", i);
                    Scenario &s = queries[i];
                    for (std::size_t k = 0; k < tasks.size(); ++k)
                        if (k != i && r.plans[k])
                            s.obstacles.push_back(asObstacle("agent " + tasks[k].id, tasks[k].robot.radius, *r.plans[k]));
                    io::writeScenarioJson(outDir + "/" + name + ".json", s);
                    if (r.plans[i])
                    {
                        io::PlanMetadata m;
                        m.planner = "AATSIPP (prioritized)";
                        m.cost = r.plans[i]->cost();
                        io::writePlanJson(outDir + "/" + name + ".plan.json", *r.plans[i], m);
                    }
                }
                std::printf("wrote %zu agent scenarios (agent_NNN.json) and %zu plans (agent_NNN.plan.json) to %s\n", tasks.size(),
                            r.solved, outDir.c_str());
            }
        };
    }

    Command addPrioritizedCommand(CLI::App &app)
    {
        auto c = std::make_shared<PrioritizedCommand>();
        CLI::App *cmd = app.add_subcommand(
            "prioritized", "plan every agent of an AA-SIPP-m instance in priority order, as AA-SIPP-m does; write its log");
        addInstanceFiles(cmd, c->input, "AA-SIPP-m all-in-one .xml (or --map and --task)");
        cmd->add_option("--order", c->order, "priority order; default: the instance's <prioritization>")
            ->check(CLI::IsMember(io::prioritizationNames()));
        cmd->add_option("--rescheduling", c->rescheduling,
                        "after a failure: no, rules (the failed agent first), random (a new random order); default: the instance's")
            ->check(CLI::IsMember(io::reschedulingNames()));
        cmd->add_option("--seed", c->seed, "seed of the random orders")->capture_default_str();
        cmd->add_option("--max-tries", c->maxTries, "orders tried at most")->capture_default_str()->check(CLI::PositiveNumber);
        cmd->add_option("--time-limit", c->timeLimit, "s for the whole query (inf for none); default: the instance's <timelimit>")
            ->check(timeLimitSeconds());
        cmd->add_option("--start-safe-interval", c->startSafeInterval,
                        "s: start cells of agents not yet planned are reserved during [0, this]; default: the instance's");
        cmd->add_option("--any-angle", c->settings.anyAngle, "any-angle shortcuts (0 = SIPP); default: the instance's");
        cmd->add_option("--plan-for-turns", c->settings.planForTurns, "count turn durations (0 = AA-SIPP); default: the instance's");
        cmd->add_option("--connectedness", c->connectedness, "2^k neighbourhood, k in 2..5; default: the instance's");
        cmd->add_option("--inflate", c->settings.inflate, "extra clearance from dynamic obstacles and agents, m; default: the instance's");
        cmd->add_option("--arrival-tolerance", c->arrivalTolerance,
                        "s: each plan may arrive this much later than the best its search can prove (0 = exact); default 0.05");
        cmd->add_option("--concurrent-robots", c->concurrentRobots, "agents searched at once, each on a thread")
            ->capture_default_str()
            ->check(CLI::Range(1u, kMaxConcurrentRobots));
        cmd->add_option("--robots-ahead", c->robotsAhead,
                        "agent r is searched among those of ranks up to r - this (0: --concurrent-robots), see generate")
            ->capture_default_str();
        cmd->add_option("--log", c->log, "AA-SIPP-m log to write (<log> with a <path> per agent)");
        cmd->add_option("--output", c->outDir,
                        "folder for agent_NNN.json (the agent's query among the obstacles and the other agents) and agent_NNN.plan.json");
        return {cmd, [c] { return c->run(); }};
    }
}
