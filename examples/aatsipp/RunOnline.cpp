#include "RunOnline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "ExitCodes.h"
#include "Steps.h"
#include "control/ReportWriter.h"
#include "online/Conditions.h"
#include "online/OnlineExecutor.h"
#include "online/ResultJson.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/render/Animation.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        /** The robot's true centre at time t, between the samples of its motion. */
        Point2 robotAt(const control::ExecutionReport &e, double t)
        {
            const auto &s = e.samples;
            if (s.empty())
                return {};
            const auto b = std::lower_bound(s.begin(), s.end(), t, [](const control::TrajectorySample &x, double v) { return x.t < v; });
            if (b == s.begin() || b == s.end())
            {
                const auto &p = (b == s.end() ? s.back() : s.front()).executed.position;
                return {p.x(), p.y()};
            }
            const auto &a = *(b - 1);
            const double u = b->t > a.t ? (t - a.t) / (b->t - a.t) : 1.0;
            const Eigen::Vector3d p = a.executed.position + u * (b->executed.position - a.executed.position);
            return {p.x(), p.y()};
        }

        /** What the animation page shows of the run: the true obstacles, and each planner call with its prediction. */
        render::OnlineOverlay overlay(const online::OnlineResult &r, const online::World &world)
        {
            render::OnlineOverlay o;
            o.trueObstacles = world.truth()->obstacles;
            for (std::size_t k = 0; k < r.plans.size(); ++k)
            {
                const online::ReplanRecord &p = r.plans[k];
                render::ReplanMark m;
                m.time = p.time;
                m.robot = robotAt(r.execution, p.time);
                m.reason = online::reasonName(p.reason);
                m.latency = p.latency;
                m.solved = p.solved;
                if (k < r.predicted.size())
                    m.predicted = r.predicted[k];
                o.replans.push_back(std::move(m));
            }
            return o;
        }
    }

    void addOnlineOptions(CLI::App *cmd, OnlineRunOptions &o)
    {
        cmd->add_flag("--online", o.online,
                      "closed loop: read the obstacles with a sensor, re-estimate their timing, replan when the plan no longer "
                      "keeps its margin (tracking-aware, feed-forward)");
        cmd->add_option("--disturbance", o.disturbance,
                        "with --online: how the true world departs from the scenario: none, executed, delay:S, speed:F, noise:M")
            ->capture_default_str();
        cmd->add_option("--seed", o.seed, "with --online: seed of the disturbance and of the sensor's noise")->capture_default_str();
        cmd->add_option("--sensor-rate", o.sensorRate, "with --online: sensor readings per second, Hz")->capture_default_str();
    }

    void OnlineRunOptions::check(const CLI::App &cmd) const
    {
        if (!online)
        {
            for (const char *flag : {"--disturbance", "--seed", "--sensor-rate"})
                if (cmd.count(flag) > 0)
                    throw std::invalid_argument(std::string(flag) + " belongs to the closed loop: add --online");
            return;
        }
        for (const char *flag : {"--paper", "--compare", "--acceleration", "--inflate"})
            if (cmd.count(flag) > 0)
                throw std::invalid_argument(std::string("--online plans tracking-aware with its own margin; ") + flag +
                                            " cannot be combined with it");
        online::parseDisturbance(disturbance);
        if (seed < 0)
            throw std::invalid_argument("--seed " + std::to_string(seed) + ": give a number >= 0");
        if (!(sensorRate > 0.0 && std::isfinite(sensorRate)))
            throw std::invalid_argument("--sensor-rate " + std::to_string(sensorRate) + ": give a positive number of readings per second");
    }

    int runOnline(const std::shared_ptr<const Scenario> &scenario, const OnlineRunOptions &online, const PlanningOptions &planning,
                  const TrackingOptions &tracking, const std::string &output)
    {
        Scenario known = *scenario;
        if (planning.anyAngle)
            known.settings.anyAngle = *planning.anyAngle;
        if (planning.planForTurns)
            known.settings.planForTurns = *planning.planForTurns;
        if (planning.connectedness)
            known.settings.connectedness = static_cast<int>(*planning.connectedness);
        auto knownPtr = std::make_shared<const Scenario>(known);

        online::OnlineOptions oo;
        oo.tracker = tracking.trackerParams();
        oo.tracker.feedForward = true;
        oo.integrator = tracking.integrator;
        oo.planningTimeLimit = planning.timeLimit;
        if (planning.relativeArrivalTolerance)
            oo.searchTuning.relativeArrivalTolerance = *planning.relativeArrivalTolerance;
        if (planning.diveWindow)
            oo.searchTuning.diveWindow = *planning.diveWindow;
        const online::Conditions conditions =
            online::conditionsFor(online::parseDisturbance(online.disturbance), static_cast<std::uint64_t>(online.seed), oo.tracker);
        const online::WorldOptions &wo = conditions.world;
        online::SensorOptions so = conditions.sensor;
        so.rate = online.sensorRate;
        const online::PredictorOptions &po = conditions.predictor;
        online::World world(knownPtr, wo);
        online::Sensor sensor(world, so);
        online::Predictor predictor(known.obstacles, po);
        const online::OnlineExecutor executor(knownPtr, oo);
        std::printf("online:      disturbance %s, seed %lld, sensor %g Hz, a_max=%g m/s^2, tracking margin %.4f m, margin %.3f m "
                    "growing to %.3f m at %.1f s\n",
                    wo.disturbance.str().c_str(), online.seed, so.rate, oo.tracker.aMax,
                    executor.trackingMargin(), po.positionTolerance, predictor.predict(0.0).maxMargin(), po.horizon);
        const online::OnlineResult r = executor.run(world, sensor, predictor);

        const online::ReplanRecord &first = r.plans.front();
        std::printf("plan:        %s, arrival %.3f s, %.2f ms, verified %s\n", first.solved ? "found" : "none", first.arrival,
                    1e3 * first.latency, first.verified ? "yes" : ("no: " + first.verification).c_str());
        std::size_t unverified = 0;
        for (const online::ReplanRecord &p : r.plans)
            unverified += p.solved && !p.verified;
        std::printf("replans:     %zu (", r.replans());
        for (std::size_t k = 1; k < r.plans.size(); ++k)
            std::printf("%s%s at %.1f s", k > 1 ? ", " : "", online::reasonName(r.plans[k].reason).c_str(), r.plans[k].time);
        std::printf("), %zu unverified\n", unverified);
        std::printf("latency:     p50 %.2f ms, p99 %.2f ms, max %.2f ms (CPU: p50 %.2f ms, p99 %.2f ms, max %.2f ms)\n",
                    1e3 * r.latency.p50, 1e3 * r.latency.p99, 1e3 * r.latency.max, 1e3 * r.cpuLatency.p50, 1e3 * r.cpuLatency.p99,
                    1e3 * r.cpuLatency.max);
        std::printf("arrival:     %s at %.3f s\n", r.arrived ? "arrived" : "not arrived", r.arrival);
        const control::ExecutionReport &e = r.execution;
        std::printf("RMSE1:       %.5f m (executed vs carried-out plan), RMSE2 %.5f m (executed vs reference)\n", e.rmse1, e.rmse2);
        std::printf("limits:      reference |v| %.3f, |a| %.3f; executed |v| %.3f, |a| %.3f (limits %g, %g)%s\n",
                    e.limits.referenceMaxSpeed, e.limits.referenceMaxAcceleration, e.limits.executedMaxSpeed,
                    e.limits.executedMaxAcceleration, e.limits.vMax, e.limits.aMax,
                    e.limits.referenceWithinLimits && e.limits.executedWithinLimits ? "" : "  EXCEEDED");
        std::printf("collisions:  %zu with the true motion (min dynamic clearance %.4f m)\n", e.collision->collisions.size(),
                    e.collision->minDynamicClearance);
        for (const online::Failure &f : r.failures)
            std::printf("  obstacle '%s' t = %.3f s, depth %.4f m: %s\n", f.obstacleId.c_str(), f.time, f.depth,
                        online::failureName(f.kind).c_str());
        std::printf("success:     %s\n", r.success ? "yes (arrived, collision-free)" : "no");

        if (!output.empty())
        {
            std::filesystem::create_directories(output);
            io::PlanMetadata m;
            m.planner = "AATSIPP (online, " + wo.disturbance.str() + ")";
            m.cost = r.executed.cost();
            writeText(output + "/plan.json", io::planToJson(r.executed, m));
            std::ostringstream csv, json;
            control::writeCsv(e, csv);
            writeText(output + "/execution.csv", csv.str());
            online::writeOnlineJson(r, wo.disturbance.str(), json);
            writeText(output + "/execution.json", json.str());
            render::AnimationOptions ao;
            ao.title = (known.name.empty() ? std::string("scenario") : known.name) + " (online, " + wo.disturbance.str() + ", seed " +
                       std::to_string(online.seed) + ")";
            writeText(output + "/animation.html", render::animationHtml(known, &r.executed, &e, overlay(r, world), ao));
        }
        if (!r.arrived)
            return kNoPlan;
        return e.collision->collisions.empty() ? kSuccess : kCollision;
    }
}
