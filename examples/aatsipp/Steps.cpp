#include "Steps.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <system_error>
#include <sstream>
#include <stdexcept>

#include "ExitCodes.h"
#include "control/ReportWriter.h"
#include "control/Tracker.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/WriteFile.h"

namespace ctl = ompl_aatsipp::control;
namespace io = ompl_aatsipp::io;
using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    PlanOutcome planStep(const std::shared_ptr<const Scenario> &scenario, const PlanRequest &request)
    {
        const PlanOutcome o = planScenario(scenario, request);
        std::printf("status:      %s\n", o.status.asString().c_str());
        std::printf("planner:     AATSIPP any_angle=%d plan_for_turns=%d connectedness=%d inflate=%g acceleration=%g\n",
                    o.settings.anyAngle, o.settings.planForTurns, o.settings.connectedness, o.settings.inflate, o.acceleration);
        if (o.plan)
            std::printf("cost:        %.6f s (arrival time), %zu waypoints\n", o.plan->cost(), o.plan->waypoints.size());
        else if (o.searchExhausted)
            std::printf("no path exists for this query\n");
        std::printf("expansions:  %llu\ngenerated:   %llu\n", o.expansions, o.generated);
        std::printf("time:        %.3f ms (setup %.3f ms: the obstacle index and the search's arrays; solve %.3f ms)\n",
                    (o.setupSeconds + o.solveSeconds) * 1e3, o.setupSeconds * 1e3, o.solveSeconds * 1e3);
        return o;
    }

    namespace
    {
        void printVerification(const VerificationReport &v)
        {
        std::printf("verified:    %s (static clearance %.4f m, dynamic clearance %.4f m at t = %.3f s%s%s)\n",
                    v.valid ? "valid" : "INVALID", v.minStaticClearance, v.minDynamicClearance, v.minDynamicClearanceTime,
                    v.minDynamicClearanceObstacle.empty() ? "" : ", obstacle ", v.minDynamicClearanceObstacle.c_str());
        for (const std::string &msg : v.violations)
            std::printf("  violation: %s\n", msg.c_str());
        }
    }

    bool verifyStep(const Scenario &scenario, const Plan &plan, const VerifierOptions &options)
    {
        const VerificationReport v = verifyPlan(scenario, plan, options);
        printVerification(v);
        return v.valid;
    }

    void requireValidPlan(const Scenario &scenario, const Plan &plan, const VerifierOptions &options, const std::string &source)
    {
        const VerificationReport v = verifyPlan(scenario, plan, options);
        printVerification(v);
        if (!v.valid)
            throw InvalidPlan(source + ": the verifier rejects the plan (" + std::to_string(v.violations.size()) +
                          (v.violations.size() == 1 ? " violation" : " violations") + "), first: " + v.violations.front());
    }

    ctl::ExecutionReport executeStep(const std::shared_ptr<const Scenario> &scenario, const Plan &plan,
                                     const ctl::TrackerParams &tracker, const ctl::IntegratorParams &integrator)
    {
        const ctl::Tracker controller(tracker, integrator);
        const ScenarioWorkspace workspace(scenario);
        const auto begin = std::chrono::steady_clock::now();
        ctl::ExecutionReport r = controller.execute(toPlannedPath(plan), &workspace);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
        std::printf("execution:   a_max=%g m/s^2 v_max=%g m/s l1=%g l2=%g feed_forward=%d (%.2f ms)\n", tracker.aMax, tracker.vMax,
                    tracker.lambda1, tracker.lambda2, tracker.feedForward, ms);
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
        if (r.samplesCapped)
            std::printf("samples:     %zu, every %g s: the plan is longer than --max-samples %zu at --sample-step %g s\n",
                        r.samples.size(), r.sampleStep, integrator.maxSamples, integrator.sampleStep);
        std::printf("success:     %s\n", r.success ? "yes (collision-free)" : "no");
        return r;
    }

    io::PlanMetadata planMetadata(const PlanOutcome &o)
    {
        io::PlanMetadata m;
        m.status = o.status.asString();
        m.planner = "AATSIPP";
        if (o.plan)
            m.cost = o.plan->cost();
        m.expansions = o.expansions;
        m.planningTime = o.setupSeconds + o.solveSeconds;
        return m;
    }

    void writeText(const std::string &path, const std::string &text)
    {
        io::writeFileAtomically(path, text);
        std::printf("wrote %s\n", path.c_str());
    }

    namespace
    {
        std::string fileKey(const std::string &path)
        {
            std::error_code ignored;
            const std::filesystem::path absolute = std::filesystem::absolute(path, ignored);
            const std::filesystem::path resolved = std::filesystem::weakly_canonical(absolute, ignored);
            return (resolved.empty() ? absolute : resolved).lexically_normal().string();
        }

        bool isDevice(const std::string &path)
        {
            std::error_code ignored;
            const std::filesystem::file_status s = std::filesystem::status(path, ignored);
            return std::filesystem::exists(s) && !std::filesystem::is_regular_file(s) && !std::filesystem::is_directory(s);
        }
    }

    void requireDistinctFiles(const std::vector<NamedFile> &inputs, const std::vector<NamedFile> &outputs)
    {
        for (std::size_t k = 0; k < outputs.size(); ++k)
        {
            const NamedFile &out = outputs[k];
            if (out.path.empty() || isDevice(out.path))
                continue;
            const std::string key = fileKey(out.path);
            for (const NamedFile &in : inputs)
                if (!in.path.empty() && fileKey(in.path) == key)
                    throw std::invalid_argument(out.option + " " + out.path + " is the input " + in.option + " " + in.path +
                                                ": an output never replaces an input");
            for (std::size_t m = 0; m < k; ++m)
                if (!outputs[m].path.empty() && fileKey(outputs[m].path) == key)
                    throw std::invalid_argument(out.option + " " + out.path + " and " + outputs[m].option + " " +
                                                outputs[m].path + " are one file: give each output a path of its own");
        }
    }

    void removeEarlierOutputs(const std::string &folder, const std::vector<std::string> &names, const std::string &pattern)
    {
        namespace fs = std::filesystem;
        std::error_code error;
        if (folder.empty() || !fs::is_directory(folder, error))
            return;
        std::vector<fs::path> earlier;
        for (const std::string &name : names)
            if (fs::is_regular_file(fs::path(folder) / name, error))
                earlier.push_back(fs::path(folder) / name);
        if (!pattern.empty())
        {
            const std::regex re(pattern);
            for (const fs::directory_entry &e : fs::directory_iterator(folder, error))
                if (e.is_regular_file(error) && std::regex_match(e.path().filename().string(), re))
                    earlier.push_back(e.path());
        }
        for (const fs::path &p : earlier)
            if (!fs::remove(p, error) && error)
                throw io::WriteError(p.string(), "cannot remove the earlier run's file: " + error.message());
    }

    void writePlan(const std::string &path, const PlanOutcome &outcome)
    {
        writeText(path, io::planToJson(*outcome.plan, planMetadata(outcome)));
    }

    void writeReport(const ctl::ExecutionReport &r, const std::string &csv, const std::string &json)
    {
        if (!csv.empty())
        {
            std::ostringstream out;
            ctl::writeCsv(r, out);
            writeText(csv, out.str());
        }
        if (!json.empty())
        {
            std::ostringstream out;
            ctl::writeJson(r, out);
            writeText(json, out.str());
        }
    }
}
