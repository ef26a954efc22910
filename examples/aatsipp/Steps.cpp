#include "Steps.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "control/ReportWriter.h"
#include "control/Tracker.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/io/PlanJson.h"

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
        std::printf("expansions:  %llu\ngenerated:   %llu\ntime:        %.3f ms\n", o.expansions, o.generated, o.solveSeconds * 1e3);
        return o;
    }

    bool verifyStep(const Scenario &scenario, const Plan &plan, const VerifierOptions &options)
    {
        const VerificationReport v = verifyPlan(scenario, plan, options);
        std::printf("verified:    %s (static clearance %.4f m, dynamic clearance %.4f m at t = %.3f s%s%s)\n",
                    v.valid ? "valid" : "INVALID", v.minStaticClearance, v.minDynamicClearance, v.minDynamicClearanceTime,
                    v.minDynamicClearanceObstacle.empty() ? "" : ", obstacle ", v.minDynamicClearanceObstacle.c_str());
        for (const std::string &msg : v.violations)
            std::printf("  violation: %s\n", msg.c_str());
        return v.valid;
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
        m.planningTime = o.solveSeconds;
        return m;
    }

    void writeText(const std::string &path, const std::string &text)
    {
        const std::string temporary = path + ".tmp";
        {
            std::ofstream out(temporary, std::ios::binary);
            if (!out || !(out << text) || !out.flush())
            {
                std::error_code ignored;
                std::filesystem::remove(temporary, ignored);
                throw std::runtime_error("cannot write " + path);
            }
        }
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        if (error)
        {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error("cannot write " + path + ": " + error.message());
        }
        std::printf("wrote %s\n", path.c_str());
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
