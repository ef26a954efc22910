#include "Experiment.h"

#include <cmath>
#include <random>

#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/PlanVerifier.h"

namespace ompl_aatsipp::paper
{
    std::string classify(const Collision &c)
    {
        if (c.plannedClearance < 0.05)
        {
            if (c.plannedAtRest)
                return "zero-margin plan - robot at rest in the plan";
            return c.alongTrack < 0 ? "zero-margin plan - executed robot lags" : "zero-margin plan - executed robot leads";
        }
        return c.deviationPlan > c.plannedClearance ? "deviation exceeds planned margin" : "other";
    }

    PlanResult planTask(const std::shared_ptr<const Scenario> &scenario, unsigned connectedness, double inflate,
                        double acceleration, double timeLimit, bool inflateWaits)
    {
        PlanRequest request;
        request.inflateWaits = inflateWaits;
        request.settings.connectedness = static_cast<int>(connectedness);
        request.settings.inflate = inflate;
        request.acceleration = acceleration;
        request.timeLimit = timeLimit;
        const PlanOutcome o = planScenario(scenario, request);
        PlanResult pr;
        pr.solved = o.plan.has_value();
        pr.planningTime = o.setupSeconds + o.solveSeconds;
        if (pr.solved)
        {
            pr.plan = *o.plan;
            pr.cost = pr.plan.cost();
            // Physical validity (no contact), with the plan's own timing law.
            pr.verified = verifyPlan(*scenario, pr.plan, verifierOptionsFor(o)).valid;
        }
        return pr;
    }

    Execution execute(const std::shared_ptr<const Scenario> &scenario, const PlanResult &pr, const ctl::TrackerParams &tp,
                      const std::shared_ptr<const Scenario> &truth, double noise, std::uint32_t seed)
    {
        Execution e;
        if (!pr.solved)
            return e;
        // The robot is the task's; the obstacles are the truth's (a shared world, not copied per run).
        const ScenarioWorkspace ws(truth ? truth : scenario, scenario->robot.radius);
        const ctl::PlannedPath path = toPlannedPath(pr.plan);
        ctl::MotionState initial;
        initial.position = {path.front().x, path.front().y, path.front().yaw};
        if (noise > 0.0)
        {
            std::mt19937 rng(seed);
            std::normal_distribution<double> n(0.0, noise);
            initial.position.x() += n(rng);
            initial.position.y() += n(rng);
        }
        const ctl::ExecutionReport r = ctl::Tracker(tp).execute(path, initial, &ws);
        e.rmse1 = r.rmse1;
        e.rmse2 = r.rmse2;
        e.maxDeviation2 = r.maxDeviation2;
        e.referenceWithinLimits = r.limits.referenceWithinLimits;
        e.executedWithinLimits = r.limits.executedWithinLimits;
        e.referenceMaxSpeed = r.limits.referenceMaxSpeed;
        e.referenceMaxAcceleration = r.limits.referenceMaxAcceleration;
        e.executedMaxSpeed = r.limits.executedMaxSpeed;
        e.executedMaxAcceleration = r.limits.executedMaxAcceleration;
        e.minDynamicClearance = r.collision->minDynamicClearance;
        e.dynamicFree = e.staticFree = true;
        for (const ctl::CollisionRecord &c : r.collision->collisions)
        {
            if (c.kind == ctl::CollisionKind::Static)
            {
                e.staticFree = false;
                continue;
            }
            e.dynamicFree = false;
            Collision k;
            k.obstacle = c.obstacleId;
            k.time = c.deepestTime;
            k.depth = c.depth;
            // The plan's section at that time: at rest (a wait or a turn) or moving along a heading.
            const std::vector<TimedPose> &w = pr.plan.waypoints;
            const std::size_t section = pr.plan.sectionAt(c.deepestTime);
            const bool inside = section > 0 && section < w.size();
            k.plannedAtRest = !inside || (w[section].x == w[section - 1].x && w[section].y == w[section - 1].y);
            const double heading = inside ? std::atan2(w[section].y - w[section - 1].y, w[section].x - w[section - 1].x) : 0.0;
            const TimedPose planned = pr.plan.at(c.deepestTime);
            const auto &o = (truth ? truth : scenario)->obstacles[c.obstacleIndex];
            const TimedPose op = o.at(c.deepestTime);
            k.plannedClearance = std::hypot(planned.x - op.x, planned.y - op.y) - scenario->robot.radius - o.radius;
            const double ex = c.robotPosition.x() - planned.x, ey = c.robotPosition.y() - planned.y;
            k.deviationPlan = std::hypot(ex, ey);
            k.alongTrack = k.plannedAtRest ? 0.0 : ex * std::cos(heading) + ey * std::sin(heading);
            auto it = std::lower_bound(r.samples.begin(), r.samples.end(), c.deepestTime,
                                       [](const ctl::TrajectorySample &s, double t) { return s.t < t; });
            if (it == r.samples.end())
                --it;
            k.deviationReference = std::hypot(c.robotPosition.x() - it->reference.position.x(),
                                              c.robotPosition.y() - it->reference.position.y());
            k.cause = classify(k);
            e.collisions.push_back(k);
        }
        return e;
    }
}
