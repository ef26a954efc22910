#include "online/OnlineExecutor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>

#include "control/CollisionCheck.h"
#include "control/SegmentReference.h"
#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"
#include "PlanMonitor.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "ompl_aatsipp/MotionTiming.h"

namespace ompl_aatsipp::online
{
    namespace
    {
        using detail::Conflict;
        using detail::firstConflict;
        using detail::samePlace;
        using detail::samePose;

        constexpr double kTimeSlack = 1e-9;  // s
        constexpr double kMoveSlack = 1e-6;  // s added to a move the executor times itself
        constexpr double kRestSpeed = 0.05;  // m/s: slower counts as at rest when a collision is classified

        /**
         * The first cell centre strictly inside the translation a -> b (on its line) at which the
         * robot can still come to rest at time t: the rest-to-rest move a -> c has not begun its
         * deceleration by t, so until then it commands what a -> b does. None for a wait, a turn,
         * a move timed otherwise or a line through no cell centre.
         */
        std::optional<TimedPose> brakingStop(const TimedPose &a, const TimedPose &b, double t, const Grid &grid,
                                             const MotionTiming &timing)
        {
            const double L = std::hypot(b.x - a.x, b.y - a.y);
            if (L < 1e-9 || std::abs(b.t - a.t - timing.moveDuration(L)) > 1e-6)
                return std::nullopt;
            if (!grid.cellCenteredAt({a.x, a.y}) || !grid.cellCenteredAt({b.x, b.y}))
                return std::nullopt;
            const Cell ca = grid.cellAt({a.x, a.y}), cb = grid.cellAt({b.x, b.y});
            const int g = std::gcd(std::abs(cb.col - ca.col), std::abs(cb.row - ca.row));
            for (int k = 1; k < g; ++k)
            {
                const double f = static_cast<double>(k) / g;
                const double l = f * L;
                const MotionTiming::Phases ph = timing.phases(l);
                const double end = a.t + timing.moveDuration(l);
                if (l * timing.acceleration < timing.moveSpeed * timing.moveSpeed)
                    continue;  // a shorter move would not reach the cruise speed: another reference
                if (end - ph.rampTime >= t - kTimeSlack)
                    return TimedPose{end, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw};
            }
            return std::nullopt;
        }

        TimedPose restOnLine(const TimedPose &a, const TimedPose &b, double l, const MotionTiming &timing);

        /**
         * The nearest point on the translation a -> b at which the robot, braking as early as it
         * still can at time t, comes to rest: the rest-to-rest move a -> p that cruises until t
         * commands what a -> b does until then (its deceleration begins when a -> b's cruise reaches
         * p less the ramp). None for a wait, a turn, a move timed otherwise, or a stop that would
         * save less than `minSaving` metres of the move.
         */
        std::optional<TimedPose> offGridStop(const TimedPose &a, const TimedPose &b, double t, const MotionTiming &timing,
                                             double minSaving)
        {
            const double L = std::hypot(b.x - a.x, b.y - a.y);
            if (L < 1e-9 || timing.uniform() || std::abs(b.t - a.t - timing.moveDuration(L)) > 1e-6)
                return std::nullopt;
            const double full = timing.moveSpeed * timing.moveSpeed / timing.acceleration;
            if (L < full)
                return std::nullopt;  // a -> b never cruises: any shorter move is another reference
            // A cruising move of length l begins to brake at a.t + l / v; one at least 1 cm longer
            // than both ramps, since the reference's cruise speed (the root of a discriminant that
            // vanishes without a cruise) loses precision as the cruise vanishes.
            const double l = std::max(full + 0.01, timing.moveSpeed * (t - a.t) + 1e-6);
            if (l > L - minSaving)
                return std::nullopt;
            return restOnLine(a, b, l, timing);
        }

        /**
         * The rest-to-rest move a -> p of length l along the translation a -> b (l at least
         * offGridStop's): it commands what a -> b does until it begins to brake for p.
         */
        TimedPose restOnLine(const TimedPose &a, const TimedPose &b, double l, const MotionTiming &timing)
        {
            const double f = l / std::hypot(b.x - a.x, b.y - a.y);
            // 1 us longer than the profile needs: the reference's cruise speed stays below v_max when the
            // robot starts a rounding error off its plan (a duration just long enough puts it a hair above).
            return TimedPose{a.t + timing.moveDuration(l) + kMoveSlack, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.yaw};
        }

        /** Each trajectory from time t on: its pose at t, then its waypoints after t. */
        std::vector<DynamicObstacle> from(const std::vector<DynamicObstacle> &obstacles, double t)
        {
            std::vector<DynamicObstacle> out;
            out.reserve(obstacles.size());
            for (const DynamicObstacle &o : obstacles)
            {
                DynamicObstacle c;
                c.id = o.id;
                c.radius = o.radius;
                if (!o.waypoints.empty())
                {
                    c.waypoints.push_back(o.at(t));
                    for (const TimedPose &w : o.waypoints)
                        if (w.t > t)
                            c.waypoints.push_back(w);
                }
                out.push_back(std::move(c));
            }
            return out;
        }

        void mergeLimits(control::LimitUsage &total, const control::LimitUsage &l, std::size_t segmentOffset)
        {
            if (l.referenceMaxSpeed > total.referenceMaxSpeed)
            {
                total.referenceMaxSpeed = l.referenceMaxSpeed;
                total.referenceMaxSpeedSegment = l.referenceMaxSpeedSegment + segmentOffset;
            }
            if (l.referenceMaxAcceleration > total.referenceMaxAcceleration)
            {
                total.referenceMaxAcceleration = l.referenceMaxAcceleration;
                total.referenceMaxAccelerationSegment = l.referenceMaxAccelerationSegment + segmentOffset;
            }
            if (l.executedMaxSpeed > total.executedMaxSpeed)
            {
                total.executedMaxSpeed = l.executedMaxSpeed;
                total.executedMaxSpeedTime = l.executedMaxSpeedTime;
            }
            if (l.executedMaxAcceleration > total.executedMaxAcceleration)
            {
                total.executedMaxAcceleration = l.executedMaxAcceleration;
                total.executedMaxAccelerationTime = l.executedMaxAccelerationTime;
            }
            total.infeasibleSegments += l.infeasibleSegments;
            total.referenceWithinLimits = total.referenceWithinLimits && l.referenceWithinLimits;
            total.executedWithinLimits = total.executedWithinLimits && l.executedWithinLimits;
        }
    }

    void OnlineOptions::validate() const
    {
        tracker.validate();
        integrator.validate();
        auto require = [](bool ok, const std::string &field, const std::string &what, double v) {
            if (!ok)
                throw std::invalid_argument("OnlineOptions." + field + " must be " + what + ", got " + std::to_string(v));
        };
        require(planningTimeLimit > 0.0, "planningTimeLimit", "> 0 s (inf for none)", planningTimeLimit);
        require(std::isfinite(trackingMargin), "trackingMargin", "finite (< 0: the closed loop's bound)", trackingMargin);
        require(replanHysteresis >= 0.0 && std::isfinite(replanHysteresis), "replanHysteresis", "finite and >= 0 m",
                replanHysteresis);
        require(monitorStep > 0.0 && std::isfinite(monitorStep), "monitorStep", "finite and > 0 s", monitorStep);
        require(maxDuration > 0.0 && std::isfinite(maxDuration), "maxDuration", "finite and > 0 s", maxDuration);
    }

    OnlineExecutor::OnlineExecutor(std::shared_ptr<const Scenario> known, const OnlineOptions &options)
      : known_(std::move(known)), options_(options)
    {
        if (!known_)
            throw std::invalid_argument("OnlineExecutor: the scenario is null");
        options_.validate();
        trackingMargin_ = options_.trackingMargin >= 0.0 ? options_.trackingMargin
                                                          : control::worstCaseTrackingErrorBound(options_.tracker) + 1e-3;
    }

    OnlineResult OnlineExecutor::run(World &world, Sensor &sensor, Predictor &predictor) const
    {
        const Scenario &known = *known_;
        const Grid &grid = known.grid;
        ReplannerOptions ro;
        ro.acceleration = options_.tracker.aMax;
        ro.trackingMargin = trackingMargin_;
        ro.timeLimit = options_.planningTimeLimit;
        ro.hysteresis = options_.replanHysteresis;
        ro.incremental = options_.incrementalUpdate;
        ro.tuning = options_.searchTuning;
        ro.offGridEarliest = options_.offGridEarliest;
        const Replanner replanner(known_, ro);
        const control::Tracker tracker(options_.tracker, options_.integrator);
        const double robotRadius = known.robot.radius;

        OnlineResult result;
        std::size_t tick = 0;
        Prediction prediction;
        std::vector<Observation> readings, previous;  // the last two readings of every obstacle
        // Reads the sensor up to time t; returns the prediction of the last reading.
        auto readUntil = [&](double t) -> bool {
            bool any = false;
            while (sensor.tickTime(tick) <= t + kTimeSlack)
            {
                const double ts = sensor.tickTime(tick++);
                previous = std::move(readings);
                readings = sensor.observe(ts);
                predictor.update(readings);
                prediction = predictor.predict(ts);
                any = true;
            }
            return any;
        };
        // The next two sensor periods as the readings show them: each obstacle where it was last
        // read, moving on at the velocity of its last two readings, and smaller by what the
        // sensor's noise can move that extrapolation (a reading, and the velocity made from two).
        const double readAhead = 2.0 * sensor.period();
        const double readError = sensor.options().noise * (1.0 + 2.0 * readAhead / sensor.period());
        auto asRead = [&](double ts) {
            // Only an obstacle not read keeps its predicted trajectory (the sensor reads them all).
            const std::vector<DynamicObstacle> &predicted = prediction.obstacles();
            std::vector<DynamicObstacle> moved(predicted.size());
            std::vector<char> read(predicted.size(), 0);
            for (std::size_t k = 0; k < readings.size(); ++k)
            {
                const Observation &o = readings[k];
                Point2 v{0.0, 0.0};
                if (k < previous.size() && previous[k].obstacle == o.obstacle && o.t > previous[k].t)
                    v = {(o.position.x - previous[k].position.x) / (o.t - previous[k].t),
                         (o.position.y - previous[k].position.y) / (o.t - previous[k].t)};
                DynamicObstacle &m = moved[o.obstacle];
                m.id = predicted[o.obstacle].id;
                m.radius = std::max(0.0, predicted[o.obstacle].radius - readError);
                m.waypoints = {{o.t, o.position.x, o.position.y, 0.0}, {o.t + 1.0, o.position.x + v.x, o.position.y + v.y, 0.0}};
                read[o.obstacle] = 1;
            }
            for (std::size_t i = 0; i < predicted.size(); ++i)
                if (!read[i])
                    moved[i] = predicted[i];
            return Prediction(ts, std::move(moved), {}, 0.0, 0.0, prediction.horizon());
        };

        std::vector<TimedPose> active;  // the plan from the current action's start on
        std::vector<std::size_t> waived;
        double planMargin = std::numeric_limits<double>::infinity();  // the prediction's margin the plan keeps
        bool needPlan = false;
        std::optional<double> lastStart;  // start time of the last replan
        std::optional<double> offGridFailed;  // end time of the action an off-grid stop was last refused for
        const MotionTiming timing{known.robot.moveSpeed, known.robot.rotationSpeed, options_.tracker.aMax};
        std::string conflictObstacle;
        const Point2 goal = known.goalPoint();
        // The start pose and the readings taken (tick) of the last call from a cell centre that
        // found no plan without running out of time: a retry with both unchanged gives the same answer.
        std::optional<std::pair<TimedPose, std::size_t>> refused;
        // From a cell centre with AATSIPP, from a point off the grid through a nearby centre.
        auto callPlanner = [&](ReplanReason reason, double seen, double conflictTime, const TimedPose &start,
                               bool verifiedOnly = false) -> std::optional<Plan> {
            const double t0 = start.t;
            const std::optional<Cell> cell = grid.cellCenteredAt({start.x, start.y});
            // The plan in force, when there is one, is what a larger margin may cost arrival against.
            std::optional<double> reference;
            if (!needPlan && !active.empty() && std::hypot(active.back().x - goal.x, active.back().y - goal.y) < 1e-6)
                reference = active.back().t;
            const PlanAttempt a = cell ? replanner.plan(prediction, *cell, start.yaw, t0, reference)
                                       : replanner.planFrom(prediction, {start.x, start.y}, start.yaw, t0, reference);
            ReplanRecord rec;
            rec.time = seen;
            rec.startTime = t0;
            rec.reason = reason;
            rec.conflictTime = conflictTime;
            if (reason != ReplanReason::Initial && reason != ReplanReason::Retry)
                rec.conflictObstacle = conflictObstacle;
            rec.latency = a.latency;
            rec.cpuLatency = a.cpuLatency;
            rec.verifyTime = a.verifyTime;
            rec.solved = a.plan.has_value();
            rec.verified = a.verified;
            rec.verification = a.plan ? a.verification : a.status;
            rec.arrival = a.plan ? a.plan->cost() : 0.0;
            rec.margin = a.inflate;
            result.plans.push_back(rec);
            result.predicted.push_back(from(prediction.obstacles(), prediction.time()));
            if (!a.plan && cell && !a.timedOut)
                refused.emplace(start, tick);
            if (a.plan && verifiedOnly && !a.verified)
                return std::nullopt;
            if (a.plan)
            {
                waived = a.waived;
                planMargin = std::max(0.0, a.inflate - trackingMargin_ - ro.hysteresis);
            }
            return a.plan;
        };

        // A robot that does not start at its start cell's centre first moves there, rest to rest,
        // in the time that move takes at a_max; the first plan starts when it arrives.
        const Point2 startCentre = known.startPoint();
        const Eigen::Vector3d &p0 = world.robotState().position;
        const double offset = std::hypot(p0.x() - startCentre.x, p0.y() - startCentre.y);
        const double planStart = offset > 1e-9 ? timing.moveDuration(offset) : 0.0;
        readUntil(planStart);
        {
            const std::optional<Plan> first =
                callPlanner(ReplanReason::Initial, planStart, 0.0, {planStart, startCentre.x, startCentre.y, known.robot.startHeading});
            if (first)
                active = first->waypoints;
            else
            {
                active = {{planStart, startCentre.x, startCentre.y, known.robot.startHeading}};
                needPlan = true;
            }
            if (planStart > 0.0)
                active.insert(active.begin(), TimedPose{0.0, p0.x(), p0.y(), known.robot.startHeading});
        }
        result.executed.waypoints.push_back(active.front());
        control::ExecutionReport &report = result.execution;
        report.limits.vMax = options_.tracker.vMax;
        report.limits.aMax = options_.tracker.aMax;
        std::size_t actionIndex = 0;

        while (world.time() < options_.maxDuration - kTimeSlack)
        {
            if (active.size() < 2)
            {
                const TimedPose here = active.front();
                const Cell cell = grid.cellAt({here.x, here.y});
                if (!needPlan && cell == known.robot.goal && std::hypot(here.x - goal.x, here.y - goal.y) < 1e-6)
                {
                    result.arrived = true;
                    break;
                }
                // No plan: try again from the cell, else wait a sensor period there.
                readUntil(here.t);
                const bool unchanged = refused && refused->second == tick && samePose(refused->first, here) &&
                                       std::abs(refused->first.t - here.t) < kTimeSlack;
                const std::optional<Plan> p = unchanged ? std::nullopt : callPlanner(ReplanReason::Retry, here.t, 0.0, here);
                if (p && p->waypoints.size() >= 1)
                {
                    active = p->waypoints;
                    needPlan = false;
                    if (active.size() < 2)
                        continue;
                }
                else
                {
                    // Until the next reading (its tick time, so that waits do not drift from the
                    // sensor's clock by rounding).
                    TimedPose wait = here;
                    wait.t = std::max(sensor.tickTime(tick), here.t + kTimeSlack);
                    active = {here, wait};
                }
            }
            const TimedPose a = active[0];
            TimedPose b = active[1];
            if (!(b.t > a.t + kTimeSlack))
            {
                active.erase(active.begin());
                continue;
            }
            const bool waiting = samePose(a, b);
            // The robot gives up at maxDuration: a wait beyond it ends there, so readings stop too.
            if (waiting && b.t > options_.maxDuration)
                b.t = options_.maxDuration;

            // Readings during the action: check the plan against each new prediction.
            bool cut = false;
            while (!cut && sensor.tickTime(tick) <= b.t + kTimeSlack)
            {
                const double ts = sensor.tickTime(tick);
                readUntil(ts);
                const double until = std::max(ts + prediction.horizon(), b.t);
                std::optional<Conflict> c = firstConflict(active, ts, until, prediction, predictor.changed(), waived, robotRadius,
                                                          trackingMargin_, planMargin, options_.tracker, options_.monitorStep);
                if (options_.checkReadings && !readings.empty())
                {
                    const std::optional<Conflict> r = firstConflict(active, ts, ts + readAhead, asRead(ts), {}, waived,
                                                                    robotRadius, trackingMargin_, planMargin, options_.tracker,
                                                                    options_.monitorStep);
                    if (r && (!c || r->time < c->time))
                        c = r;
                }
                if (!c)
                    continue;
                ++result.rechecks;
                conflictObstacle = known.obstacles[c->obstacle].id;
                // The wait ends now; with a plan from here, the robot goes on with it at once.
                const auto endWaitNow = [&](const std::optional<Plan> &p) {
                    b.t = ts;
                    cut = true;
                    if (!p)
                        return;
                    active = {a};
                    active.insert(active.end(), p->waypoints.begin(), p->waypoints.end());
                    active[1].t = ts;
                };
                if (waiting && c->time <= b.t + kTimeSlack)
                {
                    // At rest at a cell: replan from here, now.
                    const std::optional<Plan> p = callPlanner(ReplanReason::WaitUnsafe, ts, c->time, {ts, a.x, a.y, a.yaw});
                    endWaitNow(p);
                    if (!p)
                    {
                        active = {a, b};
                        needPlan = true;
                    }
                }
                else
                {
                    // A translation can stop at a cell centre on its line that it has not begun to
                    // brake for: the shorter rest-to-rest move follows the same reference until then.
                    const std::optional<TimedPose> stop = brakingStop(a, b, ts, grid, timing);
                    const bool inAction = c->time <= b.t + kTimeSlack;
                    TimedPose end = stop ? *stop : b;
                    // Whether coming to rest at q on the line and resting there until the
                    // prediction's horizon past the conflict falls below `margin` of an obstacle.
                    const auto restingMeets = [&](const TimedPose &q, double margin) {
                        const std::vector<TimedPose> rest = {a, q, {std::max(q.t, c->time) + prediction.horizon(), q.x, q.y, q.yaw}};
                        return firstConflict(rest, ts, rest.back().t, prediction, {}, waived, robotRadius, trackingMargin_, margin,
                                             options_.tracker, options_.monitorStep)
                            .has_value();
                    };
                    // No cell centre to stop at: brake to rest on the line, and go on from there
                    // through a nearby centre when such a plan verifies (also after a replan from
                    // the action's end: braking shortens the action). One failed try per action.
                    const auto brakeOffTheGrid = [&]() -> bool {
                        if (stop || !options_.brakeOffGrid || (offGridFailed && std::abs(*offGridFailed - b.t) < kTimeSlack))
                            return false;
                        const std::optional<TimedPose> off = offGridStop(a, b, ts, timing, options_.monitorStep * timing.moveSpeed);
                        if (!off)
                            return false;
                        const std::optional<Plan> p = callPlanner(ReplanReason::BrakingOffGrid, ts, c->time, *off, true);
                        if (!p)
                        {
                            offGridFailed = b.t;
                            if (!inAction)
                                return false;
                            // No plan on from the stop, and the conflict lies in this action: the
                            // robot comes to rest on its line, at the nearest stop (from the
                            // earliest on, a quarter of a cell apart) where resting keeps the margin
                            // until the prediction's horizon past the conflict, and plans again
                            // from there, rather than running on into the conflict.
                            const double L = std::hypot(b.x - a.x, b.y - a.y);
                            const double first = std::hypot(off->x - a.x, off->y - a.y);
                            for (double l = first; l <= L - options_.monitorStep * timing.moveSpeed; l += 0.25 * grid.cellSize())
                            {
                                const TimedPose q = l == first ? *off : restOnLine(a, b, l, timing);
                                if (restingMeets(q, planMargin))
                                    continue;
                                active = {a, q};
                                b = q;
                                needPlan = true;
                                return true;
                            }
                            return false;
                        }
                        lastStart = off->t;
                        active = {a};
                        active.insert(active.end(), p->waypoints.begin(), p->waypoints.end());
                        b = *off;
                        needPlan = false;
                        return true;
                    };
                    if (inAction && brakeOffTheGrid())
                        continue;
                    if (!stop && inAction && lastStart && std::abs(*lastStart - b.t) < kTimeSlack)
                        continue;  // already replanned from this action's end, which cannot be changed
                    // A conflict beyond this action: the plan in force keeps the margin up to the
                    // action's end, so a plan from there is tried first; braking at a cell centre
                    // adds a stop, and the centre may lie in another obstacle's way.
                    std::optional<Plan> p;
                    if (!stop || !inAction)
                        p = callPlanner(inAction ? ReplanReason::ActionUnsafe : ReplanReason::ConflictAhead, ts, c->time, b);
                    if (!p && stop)
                        p = callPlanner(ReplanReason::BrakingStop, ts, c->time, *stop);
                    else
                        end = b;
                    if (!p && stop)
                    {
                        // No plan from the stop either: the robot brakes there unless resting there
                        // meets an obstacle, by the prediction at contact, where running on to the
                        // move's end and resting there does not.
                        if (restingMeets(*stop, 0.0) && !restingMeets(b, 0.0))
                            end = b;
                    }
                    // With no plan, a conflict more than the prediction's horizon beyond this
                    // action leaves the plan in force: it keeps the margin until then, and stopping
                    // at the action's end may leave the robot in another obstacle's way; the next
                    // reading tries again. A nearer conflict: the robot brakes on its line instead
                    // of running on into it.
                    if (!p && !inAction && c->time > b.t + prediction.horizon())
                        continue;
                    if (!p && waiting)
                    {
                        // At rest at a cell with no plan from the wait's end: the robot may leave
                        // now instead, before the obstacle closes the way out.
                        const std::optional<Plan> q = callPlanner(ReplanReason::ConflictAhead, ts, c->time, {ts, a.x, a.y, a.yaw});
                        if (q)
                        {
                            endWaitNow(q);
                            continue;
                        }
                    }
                    if (!p && !inAction && brakeOffTheGrid())
                        continue;
                    lastStart = end.t;
                    active.resize(1);
                    active.push_back(end);
                    if (p)
                        active.insert(active.end(), p->waypoints.begin() + 1, p->waypoints.end());
                    else
                        needPlan = true;
                    b = end;
                }
            }

            // The tracker carries the action out from the robot's true state.
            control::PlannedPath action = {{a.t, a.x, a.y, a.yaw}, {b.t, b.x, b.y, b.yaw}};
            control::ExecutionReport piece = tracker.execute(action, world.robotState());
            for (control::TrajectorySample &s : piece.samples)
                s.segment = actionIndex;
            for (control::SegmentSummary &s : piece.segments)
            {
                s.index = actionIndex;
                report.segments.push_back(s);
            }
            mergeLimits(report.limits, piece.limits, report.segments.size() - piece.segments.size());
            world.advanceRobot(piece.samples);
            result.executed.waypoints.push_back(b);
            ++actionIndex;
            active.erase(active.begin());
            active.front() = b;
            if (active.size() < 2 && !needPlan && std::hypot(b.x - goal.x, b.y - goal.y) < 1e-6)
            {
                result.arrived = true;
                break;
            }
        }
        result.arrival = world.time();

        report.samples = world.robotMotion();
        control::summarizeDeviations(report);
        const ScenarioWorkspace truth(world.truth(), robotRadius);
        report.collision = control::checkCollisions(report.samples, truth);
        report.success = report.collision->collisionFree();
        result.success = result.arrived && report.success;

        std::vector<double> latencies, cpu;
        for (std::size_t k = 1; k < result.plans.size(); ++k)
        {
            latencies.push_back(result.plans[k].latency);
            cpu.push_back(result.plans[k].cpuLatency);
        }
        result.latency = latencyStats(latencies);
        result.cpuLatency = latencyStats(cpu);

        for (const control::CollisionRecord &c : report.collision->collisions)
        {
            if (c.kind != control::CollisionKind::Dynamic)
                continue;
            Failure f;
            f.obstacleId = c.obstacleId;
            f.time = c.startTime;
            f.depth = c.depth;
            f.kind = FailureKind::Moving;
            // The robot's speed when the contact began, and since when it had been at rest.
            std::size_t k = 0;
            while (k + 1 < report.samples.size() && report.samples[k + 1].t <= c.startTime)
                ++k;
            const auto speed = [&](std::size_t j) { return report.samples[j].executed.velocity.head<2>().norm(); };
            if (!report.samples.empty() && speed(k) < kRestSpeed)
            {
                f.kind = FailureKind::AtRest;
                std::size_t r = k;
                while (r > 0 && speed(r - 1) < kRestSpeed)
                    --r;
                if (options_.classifyFailures)
                {
                    const control::TrajectorySample &s = report.samples[r];
                    const Cell cell = grid.cellAt({s.executed.position.x(), s.executed.position.y()});
                    const Point2 centre = grid.center(cell);
                    // A planner that knows the true motion, from where the robot came to rest.
                    const Prediction oracle(s.t, world.truth()->obstacles, {}, 0.0, 0.0, 1.0);
                    ReplannerOptions oo = ro;
                    const Replanner truthPlanner(known_, oo);
                    const bool atCentre = std::hypot(centre.x - s.executed.position.x(), centre.y - s.executed.position.y()) < 0.05;
                    const PlanAttempt escape = atCentre ? truthPlanner.plan(oracle, cell, s.executed.position.z(), s.t) : PlanAttempt{};
                    if (atCentre && !escape.plan)
                        f.kind = FailureKind::Unavoidable;
                }
            }
            result.failures.push_back(f);
        }
        return result;
    }
}
