#include "online/Replanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/detail/Geometry.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_aatsipp::online
{
    namespace
    {
        constexpr double kPi = 3.14159265358979323846;
        constexpr double kStartWaitStep = 0.05;  // s between the times a start is checked for leaving obstacles

        std::string statusName(const ob::PlannerStatus &status, bool exhausted)
        {
            switch (ob::PlannerStatus::StatusType(status))
            {
                case ob::PlannerStatus::EXACT_SOLUTION:
                    return "solved";
                case ob::PlannerStatus::TIMEOUT:
                    return "no plan within the time limit";
                case ob::PlannerStatus::INVALID_START:
                    return "invalid start";
                case ob::PlannerStatus::INVALID_GOAL:
                    return "invalid goal";
                default:
                    return exhausted ? "no plan exists against the prediction" : "no plan (" + status.asString() + ")";
            }
        }

        double threadSeconds()
        {
            timespec ts{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
            return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
        }

        double seconds(std::chrono::steady_clock::time_point since)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
        }

        /** Why a start pose cannot be planned from (a heading or time that is not a number), none when it can. */
        std::optional<std::string> badStart(double heading, double t0)
        {
            if (!std::isfinite(heading))
                return "start heading " + std::to_string(heading) + " rad is not a finite number";
            if (!std::isfinite(t0))
                return "start time " + std::to_string(t0) + " s is not a finite number";
            return std::nullopt;
        }

        /** An answer without a plan, for the reason given. */
        PlanAttempt refused(std::string why)
        {
            PlanAttempt out;
            out.status = std::move(why);
            return out;
        }
    }

    Scenario predictionFrom(const Scenario &known, const Prediction &prediction, const std::vector<std::size_t> &which, double t0)
    {
        Scenario s;
        s.name = known.name;
        s.grid = known.grid;
        s.robot = known.robot;
        s.settings = known.settings;
        for (std::size_t i : which)
        {
            const DynamicObstacle &o = prediction.obstacles().at(i);
            DynamicObstacle shifted;
            shifted.id = o.id;
            shifted.radius = o.radius;
            const TimedPose first = o.at(t0);
            shifted.waypoints.push_back({0.0, first.x, first.y, first.yaw});
            for (const TimedPose &w : o.waypoints)
                if (w.t > t0)
                    shifted.waypoints.push_back({w.t - t0, w.x, w.y, w.yaw});
            s.obstacles.push_back(std::move(shifted));
        }
        return s;
    }

    Plan shiftPlan(const Plan &plan, double t0)
    {
        Plan out = plan;
        for (TimedPose &w : out.waypoints)
            w.t -= t0;
        return out;
    }

    Replanner::Replanner(std::shared_ptr<const Scenario> known, const ReplannerOptions &options)
      : known_(std::move(known)), options_(options)
    {
        if (!known_)
            throw std::invalid_argument("Replanner: the scenario is null");
        if (!(options.acceleration > 0.0 && std::isfinite(options.acceleration)))
            throw std::invalid_argument("ReplannerOptions.acceleration must be finite and > 0 m/s^2, got " +
                                        std::to_string(options.acceleration));
        if (!(options.trackingMargin >= 0.0 && std::isfinite(options.trackingMargin)))
            throw std::invalid_argument("ReplannerOptions.trackingMargin must be finite and >= 0 m, got " +
                                        std::to_string(options.trackingMargin));
        if (!(options.hysteresis >= 0.0 && std::isfinite(options.hysteresis)))
            throw std::invalid_argument("ReplannerOptions.hysteresis must be finite and >= 0 m, got " + std::to_string(options.hysteresis));
        if (!(options.timeLimit > 0.0))
            throw std::invalid_argument("ReplannerOptions.timeLimit must be > 0 s (inf for none), got " + std::to_string(options.timeLimit));
        if (!(options.marginPrice >= 0.0))
            throw std::invalid_argument("ReplannerOptions.marginPrice must be >= 0 (inf: the largest margin always), got " +
                                        std::to_string(options.marginPrice));
        if (!(options.arrivalSlack >= 0.0 && std::isfinite(options.arrivalSlack)))
            throw std::invalid_argument("ReplannerOptions.arrivalSlack must be finite and >= 0 s, got " +
                                        std::to_string(options.arrivalSlack));
    }

    struct Replanner::Session
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::unique_ptr<AATSIPP> planner;
        std::vector<DynamicObstacle> applied;  // the trajectories in the planner's data
        std::size_t replaced = 0;              // obstacles replaced since it was built
    };

    Replanner::~Replanner() = default;
    Replanner::Replanner(Replanner &&) noexcept = default;

    namespace
    {
        bool sameTrajectory(const DynamicObstacle &a, const DynamicObstacle &b)
        {
            if (a.radius != b.radius || a.waypoints.size() != b.waypoints.size())
                return false;
            for (std::size_t k = 0; k < a.waypoints.size(); ++k)
            {
                const TimedPose &u = a.waypoints[k], &v = b.waypoints[k];
                if (u.t != v.t || u.x != v.x || u.y != v.y)
                    return false;
            }
            return true;
        }
    }

    void Replanner::prepare(const std::shared_ptr<Scenario> &scenario, const Prediction &prediction) const
    {
        const std::size_t n = prediction.obstacles().size();
        if (session_ && options_.incremental && session_->applied.size() == n && session_->replaced <= options_.rebuildAfter * n)
        {
            // Only the trajectories that changed go into the planner's data; the checker that
            // tells OMPL whether the start is valid gets the new scenario (no table of its own).
            Session &s = *session_;
            for (std::size_t i = 0; i < n; ++i)
                if (!sameTrajectory(s.applied[i], prediction.obstacles()[i]))
                {
                    s.planner->replaceObstacle(i, prediction.obstacles()[i]);
                    s.applied[i] = prediction.obstacles()[i];
                    ++s.replaced;
                }
            s.si->setStateValidityChecker(std::make_shared<FclValidityChecker>(s.si, scenario));
            return;
        }
        auto s = std::make_unique<Session>();
        s->si = createSpaceInformation(scenario);
        s->pdef = createProblemDefinition(s->si);
        s->planner = std::make_unique<AATSIPP>(s->si);
        s->planner->applySettings(scenario->settings);
        s->planner->setAcceleration(options_.acceleration);
        s->planner->setTuning(options_.tuning);
        s->planner->setInflate(options_.trackingMargin + prediction.maxMargin() + options_.hysteresis);
        s->planner->setProblemDefinition(s->pdef);
        s->planner->setup();
        s->applied = prediction.obstacles();
        session_ = std::move(s);
    }

    std::optional<std::string> Replanner::verify(const Prediction &prediction, const Plan &plan, double t0, double inflate,
                                                 bool offGridStart, const std::vector<std::size_t> &contactOnly) const
    {
        // Verified in the frame of its start, obstacles in groups that start apart.
        const std::size_t n = prediction.obstacles().size();
        std::vector<std::vector<std::size_t>> groups;
        std::vector<Point2> at(n);
        for (std::size_t i = 0; i < n; ++i)
            at[i] = prediction.position(i, t0);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double ri = prediction.obstacles()[i].radius;
            bool placed = false;
            for (std::vector<std::size_t> &g : groups)
            {
                bool apart = true;
                for (std::size_t j : g)
                    if (std::hypot(at[i].x - at[j].x, at[i].y - at[j].y) < ri + prediction.obstacles()[j].radius - 1e-9)
                    {
                        apart = false;
                        break;
                    }
                if (apart)
                {
                    g.push_back(i);
                    placed = true;
                    break;
                }
            }
            if (!placed)
                groups.push_back({i});
        }
        if (groups.empty())
            groups.emplace_back();
        VerifierOptions vo;
        vo.acceleration = options_.acceleration;
        vo.instantaneousTurns = !known_->settings.planForTurns;
        vo.inflate = inflate;
        if (offGridStart)  // from where the robot came to rest: every other check still counts
            vo.startPoint = Point2{plan.waypoints.front().x, plan.waypoints.front().y};
        const Plan shifted = shiftPlan(plan, t0);
        Scenario robot;
        robot.grid = known_->grid;
        robot.robot = known_->robot;
        robot.settings = known_->settings;
        const TimedPose &first = plan.waypoints.front();
        robot.robot.start = known_->grid.cellAt({first.x, first.y});
        robot.robot.startHeading = first.yaw;
        try
        {
            for (const std::vector<std::size_t> &g : groups)
            {
                std::vector<std::size_t> kept, contact;
                for (std::size_t i : g)
                    (std::binary_search(contactOnly.begin(), contactOnly.end(), i) ? contact : kept).push_back(i);
                for (const bool atContact : {false, true})
                {
                    const std::vector<std::size_t> &which = atContact ? contact : kept;
                    if (which.empty() && (atContact || !contact.empty()))
                        continue;
                    VerifierOptions o = vo;
                    if (atContact)
                        o.inflate = 0.0;
                    Scenario s = predictionFrom(robot, prediction, which, t0);
                    const VerificationReport v = verifyPlan(s, shifted, o);
                    for (const std::string &violation : v.violations)
                        return violation;
                    if (!v.valid && v.violations.empty())
                        return std::string("invalid");
                }
            }
        }
        catch (const std::exception &e)
        {
            return std::string("not checked: ") + e.what();
        }
        return std::nullopt;
    }

    PlanAttempt Replanner::plan(const Prediction &prediction, Cell start, double heading, double t0,
                                std::optional<double> reference) const
    {
        if (const std::optional<std::string> bad = badStart(heading, t0))
            return refused(*bad);
        heading = wrapAngle(heading);  // the planner's states hold headings in [-pi, pi]
        if (!options_.waitOutStartWaiver)
            return search(prediction, start, heading, t0, reference);
        // Obstacles within the plan's inflation of the start would be waived (kept at contact only)
        // for the whole plan: first wait until they are beyond it, when that is within the horizon.
        const double inflate = options_.trackingMargin + prediction.maxMargin() + options_.hysteresis;
        const Point2 p = known_->grid.center(start);
        const auto within = [&](double t) {
            std::vector<std::size_t> out;
            for (std::size_t i = 0; i < prediction.obstacles().size(); ++i)
            {
                const Point2 o = prediction.position(i, t);
                if (std::hypot(o.x - p.x, o.y - p.y) - prediction.obstacles()[i].radius - known_->robot.radius < inflate - 1e-9)
                    out.push_back(i);
            }
            return out;
        };
        const std::vector<std::size_t> near = within(t0);
        if (near.empty())
            return search(prediction, start, heading, t0, reference);
        std::optional<double> clear;
        for (int k = 1; k <= static_cast<int>(std::ceil(prediction.horizon() / kStartWaitStep)) && !clear; ++k)
            if (within(t0 + k * kStartWaitStep).empty())
                clear = t0 + k * kStartWaitStep;
        PlanAttempt later;
        if (clear)
        {
            later = search(prediction, start, heading, *clear, reference);
            if (later.plan)
            {
                later.plan->waypoints.insert(later.plan->waypoints.begin(), TimedPose{t0, p.x, p.y, heading});
                std::vector<std::size_t> contact = later.waived;
                contact.insert(contact.end(), near.begin(), near.end());
                std::sort(contact.begin(), contact.end());
                contact.erase(std::unique(contact.begin(), contact.end()), contact.end());
                const auto vbegin = std::chrono::steady_clock::now();
                const std::optional<std::string> bad =
                    verify(prediction, *later.plan, t0, later.waived.empty() ? later.inflate : 0.0, false, contact);
                later.verifyTime += seconds(vbegin);
                if (!bad)
                {
                    later.verified = true;
                    later.verification.clear();
                    later.waived = contact;
                    return later;
                }
            }
        }
        PlanAttempt now = search(prediction, start, heading, t0, reference);
        now.latency += later.latency;
        now.cpuLatency += later.cpuLatency;
        now.verifyTime += later.verifyTime;
        now.timedOut = now.timedOut || later.timedOut;
        return now;
    }

    PlanAttempt Replanner::search(const Prediction &prediction, Cell start, double heading, double t0,
                                  std::optional<double> reference) const
    {
        PlanAttempt out;
        out.inflate = options_.trackingMargin + prediction.maxMargin() + options_.hysteresis;
        const auto begin = std::chrono::steady_clock::now();
        const double cpuBegin = threadSeconds();

        auto scenario = std::make_shared<Scenario>();
        scenario->name = known_->name;
        scenario->grid = known_->grid;
        scenario->robot = known_->robot;
        scenario->robot.start = start;
        scenario->robot.startHeading = heading;
        scenario->settings = known_->settings;
        scenario->obstacles = prediction.obstacles();
        const Point2 p = scenario->grid.center(start);
        for (std::size_t i = 0; i < prediction.obstacles().size(); ++i)
        {
            const Point2 o = prediction.position(i, t0);
            const double d = std::hypot(o.x - p.x, o.y - p.y) - prediction.obstacles()[i].radius - scenario->robot.radius;
            if (d < 0.0)
            {
                // The planner would skip the start (OMPL logs it): say why instead.
                out.status = "start (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") at t = " + std::to_string(t0) +
                             " s is in collision with the predicted obstacle '" + prediction.obstacles()[i].id + "' (" +
                             std::to_string(-d) + " m deep)";
                out.latency = seconds(begin);
                out.cpuLatency = threadSeconds() - cpuBegin;
                return out;
            }
        }
        try
        {
            prepare(scenario, prediction);
        }
        catch (const std::exception &e)
        {
            session_.reset();
            out.status = std::string("invalid prediction: ") + e.what();
            out.latency = seconds(begin);
            out.cpuLatency = threadSeconds() - cpuBegin;
            return out;
        }
        const ob::SpaceInformationPtr &si = session_->si;
        const ob::ProblemDefinitionPtr &pdef = session_->pdef;
        AATSIPP &planner = *session_->planner;
        pdef->clearSolutionPaths();
        pdef->clearStartStates();
        ob::ScopedState<> st(si);
        st->as<TimeAugmentedStateSpace::StateType>()->set(p.x, p.y, heading, t0);
        pdef->addStartState(st);
        // With the prediction's margin first; when no plan keeps it, with half of the margin beyond
        // the tracking margin (when none keeps that either, a quarter and an eighth of it), then the
        // tracking margin alone (the prediction only to be missed).
        // A larger margin is bought with arrival time only up to the margin price: a plan that
        // arrives later than that beyond the reference (or, without one, beyond the earliest plan
        // of the ladder) makes the next rung be tried too, and the largest margin whose plan arrives
        // within the price of the earliest one is taken.
        // Each attempt has the whole time limit: a search that finds no plan explores everything
        // reachable, and a shorter limit would make the answer depend on the machine's load.
        const double full = out.inflate, track = options_.trackingMargin;
        std::vector<double> ladder = {full, track + 0.5 * (full - track), track};
        // The price buys arrival only down to the prediction's margin at the present (its position
        // tolerance) plus the tracking margin: below it a plan has no margin for what is already
        // known to be uncertain, and is taken only when no plan keeps it.
        const double floor = track + prediction.margin(0.0) - 1e-12;
        const auto slack = [&](double arrival) {
            return std::max(options_.arrivalSlack, options_.marginPrice * std::max(0.0, arrival - t0));
        };
        struct Rung
        {
            double inflate;
            Plan plan;
            std::vector<std::size_t> waived;
        };
        std::vector<Rung> found;
        ob::PlannerStatus status;
        bool exhausted = false;
        double tried = full;
        for (std::size_t k = 0; k < ladder.size(); ++k)
        {
            const bool last = k + 1 == ladder.size() || ladder[k] <= track;
            tried = ladder[k];
            planner.setInflate(ladder[k]);  // the table is rebuilt by solve()
            status = planner.solveWithin(options_.timeLimit);
            exhausted = planner.searchExhausted();
            if (status == ob::PlannerStatus::EXACT_SOLUTION)
            {
                found.push_back({ladder[k], toPlan(*pdef->getSolutionPath()->as<og::PathGeometric>()),
                                 planner.getWaivedObstacles()});
                const double arrival = found.back().plan.cost();
                if (reference ? arrival <= *reference + slack(*reference) : !std::isfinite(options_.marginPrice))
                    break;
                if (k + 1 < ladder.size() && ladder[k + 1] < floor)
                    break;  // the next rung is below the floor: a plan above it is taken
            }
            else if (!exhausted || status == ob::PlannerStatus::TIMEOUT)
                break;  // neither a plan nor a proof that there is none: no smaller margin is tried
            else if (found.empty() && k == 1 && options_.finerLadder)
            {
                // No plan keeps half of the margin: rather than drop to the tracking margin at once,
                // a quarter and an eighth of it are tried first, so that a plan that can keep a few
                // centimetres from the prediction does.
                ladder.insert(ladder.begin() + 2, {track + 0.25 * (full - track), track + 0.125 * (full - track)});
            }
            if (last)
                break;
            pdef->clearSolutionPaths();
        }
        out.latency = seconds(begin);
        out.cpuLatency = threadSeconds() - cpuBegin;
        if (found.empty())
        {
            out.inflate = tried;
            out.status = statusName(status, exhausted);
            out.timedOut = status == ob::PlannerStatus::TIMEOUT;
            return out;
        }
        const auto eligible = [&](const Rung &r) { return r.inflate >= floor || found.front().inflate < floor; };
        double earliest = std::numeric_limits<double>::infinity();
        for (const Rung &r : found)
            if (eligible(r))
                earliest = std::min(earliest, r.plan.cost());
        const Rung *chosen = &found.front();
        for (const Rung &r : found)  // in the order of decreasing margin
            if (eligible(r) && r.plan.cost() <= earliest + slack(earliest))
            {
                chosen = &r;
                break;
            }
        out.status = statusName(ob::PlannerStatus::EXACT_SOLUTION, false);
        out.inflate = chosen->inflate;
        out.plan = chosen->plan;
        out.waived = chosen->waived;

        const auto vbegin = std::chrono::steady_clock::now();
        const std::optional<std::string> bad = verify(prediction, *out.plan, t0, out.waived.empty() ? out.inflate : 0.0, false);
        out.verified = !bad;
        out.verification = bad ? *bad : std::string();
        out.verifyTime = seconds(vbegin);
        return out;
    }

    PlanAttempt Replanner::planFrom(const Prediction &prediction, Point2 p, double heading, double t0,
                                    std::optional<double> reference) const
    {
        if (const std::optional<std::string> bad = badStart(heading, t0))
            return refused(*bad);
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            return refused("start (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ") is not a finite point");
        heading = wrapAngle(heading);
        const Grid &grid = known_->grid;
        const RobotSpec &robot = known_->robot;
        const MotionTiming timing{robot.moveSpeed, robot.rotationSpeed, options_.acceleration};
        // The nearest free centres around p that the robot reaches in a straight line without
        // touching a blocked cell; four at most (those of the cell p is in and its neighbours).
        const Cell here = grid.cellAt(p);
        struct Candidate
        {
            double length = 0.0;  // m from p to the centre
            Cell cell;
            double dir = 0.0, turnEnd = 0.0, arrival = 0.0, bound = 0.0;
        };
        std::vector<Candidate> candidates;
        for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc)
            {
                const Cell c{here.col + dc, here.row + dr};
                if (grid.isBlocked(c))
                    continue;
                const Point2 q = grid.center(c);
                if (detail::sweptDiskHitsBlocked(grid, p, q, robot.radius - 1e-6))
                    continue;
                candidates.push_back({std::hypot(q.x - p.x, q.y - p.y), c});
            }
        const auto byDistance = [](const Candidate &u, const Candidate &v) {
            return u.length < v.length || (u.length == v.length && (u.cell.row < v.cell.row || (u.cell.row == v.cell.row && u.cell.col < v.cell.col)));
        };
        std::sort(candidates.begin(), candidates.end(), byDistance);
        if (candidates.size() > 4)
            candidates.resize(4);
        // Each candidate's arrival is at least its arrival at the centre plus a straight rest-to-rest
        // move from there to the goal (rest-to-rest moves only get longer when split): tried in the
        // order of that bound, and no further once it is no earlier than the best verified arrival.
        const Point2 goal = known_->goalPoint();
        for (Candidate &c : candidates)
        {
            const Point2 q = grid.center(c.cell);
            c.dir = c.length > 1e-9 ? std::atan2(q.y - p.y, q.x - p.x) : heading;
            if (c.dir >= kPi)
                c.dir -= 2.0 * kPi;  // OMPL's SO(2) holds [-pi, pi)
            const double turn = angularDistance(heading, c.dir);
            c.turnEnd = t0 + (turn > 1e-9 ? timing.turnDuration(turn) : 0.0);
            // 1 us longer than the profile needs, so that the reference's cruise speed stays below
            // v_max when the robot starts a rounding error off p.
            c.arrival = c.turnEnd + (c.length > 1e-9 ? timing.moveDuration(c.length) + 1e-6 : 0.0);
            c.bound = c.arrival + timing.moveDuration(std::hypot(goal.x - q.x, goal.y - q.y));
        }
        std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate &u, const Candidate &v) { return u.bound < v.bound; });

        PlanAttempt best, last;
        double latency = 0.0, cpu = 0.0, verifyTime = 0.0;
        last.status = "no free cell centre within reach of (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
        for (const Candidate &c : candidates)
        {
            if (best.plan && (!options_.offGridEarliest || c.bound >= best.plan->cost()))
                break;
            const double dir = c.dir, t1 = c.turnEnd;
            PlanAttempt a = plan(prediction, c.cell, dir, c.arrival, reference);
            latency += a.latency;
            cpu += a.cpuLatency;
            verifyTime += a.verifyTime;
            if (a.plan)
            {
                std::vector<TimedPose> composed = {{t0, p.x, p.y, heading}};
                if (t1 > t0)
                    composed.push_back({t1, p.x, p.y, dir});
                composed.insert(composed.end(), a.plan->waypoints.begin(), a.plan->waypoints.end());
                a.plan->waypoints = std::move(composed);
                const auto vbegin = std::chrono::steady_clock::now();
                const std::optional<std::string> bad = verify(prediction, *a.plan, t0, a.waived.empty() ? a.inflate : 0.0, true);
                verifyTime += seconds(vbegin);
                a.verified = !bad;
                a.verification = bad ? *bad : std::string();
            }
            if (a.plan && a.verified && (!best.plan || a.plan->cost() < best.plan->cost()))
                best = std::move(a);
            else if (!best.plan)
                last = std::move(a);
        }
        PlanAttempt out = best.plan ? std::move(best) : std::move(last);
        if (out.plan && !out.verified)
        {
            out.status = "no composed plan verified: " + out.verification;
            out.plan.reset();
        }
        out.latency = latency;
        out.cpuLatency = cpu;
        out.verifyTime = verifyTime;
        return out;
    }
}
