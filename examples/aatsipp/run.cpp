// aatsipp run: plan, verify and execute one query; write the plan and the execution report.
//
// Two pairings of planner and controller:
// - tracking-aware (the default): every action timed as the controller commands it
//   (acceleration = a_max), inflate = the closed loop's error bound + 1 mm, and feed-forward,
//   so the executed robot follows the plan and keeps within the limits;
// - the paper's (--paper): instantaneous timing, the scenario's inflate, the paper's control law.
// --compare runs both on the same query and prints them side by side.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "Commands.h"
#include "ExitCodes.h"
#include "Options.h"
#include "RunOnline.h"
#include "Steps.h"
#include "control/TrackingErrorBound.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        enum class Pairing
        {
            TrackingAware,
            Paper,
        };

        const char *describe(Pairing p)
        {
            return p == Pairing::TrackingAware
                       ? "tracking-aware (acceleration = a_max, inflate = error bound + 1 mm), feed-forward"
                       : "the paper's (instantaneous timing, the scenario's inflate, the paper's control law)";
        }

        const char *shortName(Pairing p) { return p == Pairing::TrackingAware ? "tracking-aware" : "paper"; }

        /** What one pairing gave: the plan's arrival and, once executed, the report. */
        struct PairingResult
        {
            Pairing pairing;
            std::optional<double> arrival;  // s
            std::optional<control::ExecutionReport> report;
        };

        struct RunCommand
        {
            CLI::App *cmd = nullptr;
            InputOptions input;
            PlanningOptions planning;
            TrackingOptions tracking;
            std::string output;
            bool trackingAware = false;
            bool paper = false;
            bool compare = false;
            OnlineRunOptions online;

            void check() const
            {
                if (!paper)
                    return;
                for (const char *flag : {"--tracking-aware", "--feed-forward", "--compare"})
                    if (cmd->count(flag) > 0)
                        throw std::invalid_argument(std::string("--paper runs the paper's pairing (instantaneous timing, the paper's "
                                                                "control law); ") +
                                                    flag + " belongs to the default pairing: drop one of them");
            }

            /** Plans, verifies and executes with one pairing; writes its files to `folder` when not empty. */
            PairingResult runPairing(const std::shared_ptr<const Scenario> &scenario, Pairing pairing, const std::string &folder) const
            {
                std::printf("pairing:     %s\n", describe(pairing));
                PlanRequest request = planning.request();
                control::TrackerParams tracker = tracking.trackerParams();
                tracker.feedForward = pairing == Pairing::TrackingAware;
                if (pairing == Pairing::TrackingAware)
                {
                    // Given --acceleration and --inflate stay as given.
                    const control::TrackingAwarePlanning aware = control::trackingAwarePlanning(tracker);
                    if (!request.acceleration)
                        request.acceleration = aware.acceleration;
                    if (!request.settings.inflate)
                        request.settings.inflate = aware.inflate;
                }
                PairingResult result{pairing, std::nullopt, std::nullopt};
                const PlanOutcome o = planStep(scenario, request);
                if (!o.plan)
                    return result;
                result.arrival = o.plan->cost();
                requireValidPlan(*scenario, *o.plan, verifierOptionsFor(o), std::string("the ") + shortName(pairing) + " plan");
                result.report = executeStep(scenario, *o.plan, tracker, tracking.integrator);
                if (!folder.empty())
                {
                    std::filesystem::create_directories(folder);
                    writePlan(folder + "/plan.json", o);
                    writeReport(*result.report, folder + "/execution.csv", folder + "/execution.json");
                }
                return result;
            }

            /** Refuses an output folder whose files would replace an input, and removes an earlier run's files from it. */
            void prepareOutput() const
            {
                if (output.empty())
                    return;
                // animation.html: written by --online only, removed by every run so that the folder holds one
                const std::vector<std::string> names = {"plan.json", "execution.csv", "execution.json", "animation.html"};
                std::vector<NamedFile> outputs;
                for (const std::string &folder : {output, output + "/paper"})
                    for (const std::string &name : names)
                        outputs.push_back({"--output", folder + "/" + name});
                requireDistinctFiles(input.files(), outputs);
                removeEarlierOutputs(output, names);
                removeEarlierOutputs(output + "/paper", names);
            }

            int run() const
            {
                check();
                online.check(*cmd);
                tracking.validate();
                prepareOutput();
                auto scenario = std::make_shared<const Scenario>(loadInput(input));
                std::printf("scenario:    %s, %dx%d grid, %zu dynamic obstacles\n", scenario->name.c_str(), scenario->grid.width(),
                            scenario->grid.height(), scenario->obstacles.size());
                if (online.online)
                    return runOnline(scenario, online, planning, tracking, output);
                if (!compare)
                    return exitCode({runPairing(scenario, paper ? Pairing::Paper : Pairing::TrackingAware, output)});

                std::vector<PairingResult> results;
                for (const Pairing p : {Pairing::TrackingAware, Pairing::Paper})
                {
                    std::printf("\n");
                    const std::string folder = output.empty() || p == Pairing::TrackingAware ? output : output + "/paper";
                    results.push_back(runPairing(scenario, p, folder));
                }
                printComparison(results);
                // The paper's pairing is shown for reference: its collisions are the table's, the
                // exit code is the default pairing's.
                return exitCode({results.front()});
            }

            // kNoPlan when a pairing found no plan, else kCollision when an execution collided.
            static int exitCode(const std::vector<PairingResult> &results)
            {
                if (!std::all_of(results.begin(), results.end(), [](const PairingResult &r) { return r.arrival.has_value(); }))
                    return kNoPlan;
                if (!std::all_of(results.begin(), results.end(), [](const PairingResult &r) { return r.report->success; }))
                    return kCollision;
                return kSuccess;
            }

            // One line per pairing: arrival, contacts with obstacles, and the largest speed and
            // acceleration of the reference and of the executed robot against the limits.
            static void printComparison(const std::vector<PairingResult> &results)
            {
                const char *format = "%-16s%-12s%-12s%-10s%-20s%-20s%s\n";
                std::string limits = "within limits";
                for (const PairingResult &r : results)
                    if (r.report)
                    {
                        char text[64];
                        std::snprintf(text, sizeof text, "within %g m/s, %g m/s^2", r.report->limits.vMax, r.report->limits.aMax);
                        limits = text;
                    }
                std::printf("\n");
                std::printf(format, "pairing", "arrival", "collisions", "deepest", "reference |v|, |a|", "executed |v|, |a|",
                            limits.c_str());
                for (const PairingResult &r : results)
                {
                    if (!r.report)
                    {
                        std::printf(format, shortName(r.pairing), "no plan", "", "", "", "", "");
                        continue;
                    }
                    const control::ExecutionReport &e = *r.report;
                    double deepest = 0.0;
                    for (const control::CollisionRecord &c : e.collision->collisions)
                        deepest = std::max(deepest, c.depth);
                    char arrival[32], collisions[32], deepestText[32], reference[48], executed[48];
                    std::snprintf(arrival, sizeof arrival, "%.3f s", *r.arrival);
                    std::snprintf(collisions, sizeof collisions, "%zu", e.collision->collisions.size());
                    std::snprintf(deepestText, sizeof deepestText, "%.4f m", deepest);
                    std::snprintf(reference, sizeof reference, "%.3f, %.3f", e.limits.referenceMaxSpeed, e.limits.referenceMaxAcceleration);
                    std::snprintf(executed, sizeof executed, "%.3f, %.3f", e.limits.executedMaxSpeed, e.limits.executedMaxAcceleration);
                    std::printf(format, shortName(r.pairing), arrival, collisions, deepestText, reference, executed,
                                e.limits.referenceWithinLimits && e.limits.executedWithinLimits ? "yes" : "no");
                }
            }
        };
    }

    Command addRunCommand(CLI::App &app)
    {
        auto c = std::make_shared<RunCommand>();
        CLI::App *cmd = app.add_subcommand("run", "plan, verify and execute; write everything to a folder");
        c->cmd = cmd;
        addInput(cmd, c->input);
        addPlanning(cmd, c->planning);
        addTracking(cmd, c->tracking);
        cmd->add_option("--output", c->output, "folder for plan.json, execution.csv, execution.json (--online: also animation.html; --compare: the paper's in paper/)");
        cmd->add_flag("--paper", c->paper,
                      "the paper's pairing: instantaneous timing and the paper's control law (default: tracking-aware timing, "
                      "inflate = the closed loop's error bound + 1 mm, feed-forward)");
        cmd->add_flag("--compare", c->compare, "run the default pairing and the paper's on the same query and print them side by side");
        addOnlineOptions(cmd, c->online);
        cmd->add_flag("--tracking-aware", c->trackingAware, "the default pairing's timing (kept for old command lines; refused with --paper)");
        return {cmd, [c] { return c->run(); }};
    }
}
