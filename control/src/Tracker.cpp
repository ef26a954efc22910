#include "control/Tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include "control/SegmentReference.h"
#include "Require.h"
#include "SettledMotion.h"

namespace ompl_aatsipp::control
{
    namespace
    {
        namespace odeint = boost::numeric::odeint;

        // (x, y, yaw, x', y', yaw'): a fixed-size array keeps Odeint's steppers free of allocations.
        using State = std::array<double, 6>;

        constexpr double kTwoPi = 6.283185307179586476925286766559;
        constexpr double kLimitSlack = 1e-9;
        // The executed command carries the feedback on integration-level errors (~1e-9 m times
        // gains ~20), so it is held to the limits with a slack that tolerates that noise.
        constexpr double kExecutedLimitSlack = 1e-6;
        constexpr double kMaxSamples = 1e8;
        // m, m/s, rad, rad/s: once the part of the tracking error that is not forced by the
        // reference is this small, the closed loop is advanced in closed form (SettledMotion).
        constexpr double kSettledTolerance = 1e-9;
        // RK4 steps between two tests for a settled state.
        constexpr std::size_t kSettleTestEvery = 8;
        // The slowest error mode decays by e^-30 (below 1e-13) within this many time constants;
        // a capped grid keeps the asked spacing that long at each end of a segment.
        constexpr double kSettleTimeConstants = 30.0;

        // How many equal pieces of at most `step` cover `length`; the tolerance keeps 0.3 / 0.1
        // at 3 pieces instead of 4. Counts beyond 2^53 (a stretch of 1e29 s) are held there: no
        // loop gets that far (the step budget and the fast-forward end it), and the conversion
        // stays defined.
        std::size_t pieces(double length, double step)
        {
            constexpr double kMostPieces = 9007199254740992.0;  // 2^53
            const double n = std::ceil(length / step - 1e-9);
            return static_cast<std::size_t>(n >= 1.0 ? std::min(n, kMostPieces) : 1.0);
        }

        double command(double gainVelocity, double gainPosition, bool feedForward, double position,
                       double velocity, double refPosition, double refVelocity, double refAcceleration)
        {
            return gainVelocity * (velocity - refVelocity) - gainPosition * (position - refPosition) +
                   (feedForward ? refAcceleration : 0.0);
        }

        struct ClosedLoop
        {
            const SegmentReference *reference;
            double gainVelocity;  // l1 + l2
            double gainPosition;  // l1 l2
            bool feedForward;
            // The phase of the piece being integrated: its end stages sit on phase changes, where
            // they need that phase's one-sided x*''.
            ProfilePhase phase = ProfilePhase::Acceleration;

            void operator()(const State &s, State &ds, double t) const
            {
                const MotionState r = reference->evaluate(t, phase);
                for (int q = 0; q < 3; ++q)
                {
                    ds[q] = s[q + 3];
                    ds[q + 3] = command(gainVelocity, gainPosition, feedForward, s[q], s[q + 3], r.position[q],
                                        r.velocity[q], r.acceleration[q]);
                }
            }
        };

        using Dopri5 = odeint::result_of::make_controlled<odeint::runge_kutta_dopri5<State>>::type;

        class Execution
        {
        public:
            Execution(const TrackerParams &tracker, const IntegratorParams &integrator, const PlannedPath &plan,
                      const MotionState &initial, ExecutionReport &report)
              : tracker_(tracker)
              , integrator_(integrator)
              , plan_(plan)
              , report_(report)
              , dopri5_(odeint::make_controlled(integrator.absTolerance, integrator.relTolerance,
                                                odeint::runge_kutta_dopri5<State>()))
            {
                for (int q = 0; q < 3; ++q)
                {
                    state_[q] = initial.position[q];
                    state_[q + 3] = initial.velocity[q];
                }
                // Plans give yaw modulo 2 pi; a turn is the shortest rotation between consecutive
                // waypoints, and the whole sequence is shifted to start next to the robot's yaw.
                yaw_.resize(plan.size());
                yaw_[0] = plan[0].yaw + kTwoPi * std::round((initial.position.z() - plan[0].yaw) / kTwoPi);
                for (std::size_t i = 1; i < plan.size(); ++i)
                    yaw_[i] = yaw_[i - 1] + std::remainder(plan[i].yaw - plan[i - 1].yaw, kTwoPi);
            }

            void run()
            {
                reserveSamples();
                const std::size_t last = plan_.size() - 1;
                std::optional<SegmentReference> reference;
                std::size_t segment = last;
                for (std::size_t i = 0; i < last; ++i)
                {
                    // A zero-duration segment leaves nothing to track; the next one starts from the
                    // state reached and aims at its own end.
                    if (!(plan_[i + 1].t > plan_[i].t))
                        continue;
                    reference.emplace(plan_[i].t, plan_[i + 1].t, pose(), plannedPose(i + 1), tracker_);
                    segment = i;
                    runSegment(*reference, i);
                }
                double endTime = plan_[last].t;
                if (plan_[last].t + integrator_.settleTime > plan_[last].t)
                {
                    // Holding the last pose continues the last reference, which ends there at rest.
                    endTime += integrator_.settleTime;
                    reference.emplace(plan_[last].t, endTime, plannedPose(last), plannedPose(last), tracker_);
                    segment = last;
                    runSegment(*reference, last);
                }
                MotionState hold;
                hold.position = plannedPose(last);
                record(endTime, segment, reference ? reference->evaluate(endTime) : hold);
                summarize();
            }

        private:
            Eigen::Vector3d pose() const { return {state_[0], state_[1], state_[2]}; }

            Eigen::Vector3d plannedPose(std::size_t i) const { return {plan_[i].x, plan_[i].y, yaw_[i]}; }

            Eigen::Vector3d plannedAt(std::size_t segment, double t) const
            {
                if (segment + 1 >= plan_.size())
                    return plannedPose(plan_.size() - 1);
                const double t0 = plan_[segment].t;
                const double w = (t - t0) / (plan_[segment + 1].t - t0);
                return (1.0 - w) * plannedPose(segment) + w * plannedPose(segment + 1);
            }

            // The grid within the sample budget: the asked spacing while it fits, else the asked
            // spacing (or what the budget allows) over each segment's ends, where the robot
            // settles, and a coarse spacing in between, where it has settled and is advanced in
            // closed form. Memory and time follow the plan's segments and the budgets, not the
            // size of its times.
            void reserveSamples()
            {
                window_ = kSettleTimeConstants / std::min(std::abs(tracker_.lambda1), std::abs(tracker_.lambda2)) +
                          tracker_.vMax / tracker_.aMax;
                double duration = integrator_.settleTime;
                std::vector<double> durations{integrator_.settleTime};
                for (std::size_t i = 0; i + 1 < plan_.size(); ++i)
                {
                    duration += std::max(0.0, plan_[i + 1].t - plan_[i].t);
                    durations.push_back(std::max(0.0, plan_[i + 1].t - plan_[i].t));
                }
                const double budget = static_cast<double>(integrator_.maxSamples);
                spacing_ = denseSpacing_ = integrator_.sampleStep;
                double asked = std::ceil(duration / integrator_.sampleStep);
                if (duration / integrator_.sampleStep > budget)
                {
                    report_.samplesCapped = true;
                    double dense = 0.0;
                    double longSegments = 0.0;
                    for (double d : durations)
                        if (d > 2.0 * window_)
                        {
                            dense += 2.0 * window_;
                            longSegments += 1.0;
                        }
                        else
                            dense += d;
                    // Each long segment's three stretches round up once more than one stretch does.
                    const double usable = budget - 2.0 * longSegments;
                    if (longSegments > 0.0 && usable >= 0.5 * budget)
                    {
                        const double denseCount = std::min(dense / integrator_.sampleStep, 0.5 * usable);
                        denseSpacing_ = std::max(integrator_.sampleStep, dense / denseCount);
                        spacing_ = std::max(integrator_.sampleStep, (duration - dense) / (usable - std::ceil(dense / denseSpacing_)));
                        asked = std::ceil(dense / integrator_.sampleStep);
                    }
                    else
                    {
                        window_ = 0.0;
                        spacing_ = denseSpacing_ = duration / budget;
                        asked = std::ceil(dense / integrator_.sampleStep);
                    }
                }
                else
                    window_ = 0.0;
                // A grid asked for beyond kMaxSamples is a parameter error, not a long plan.
                asked += static_cast<double>(plan_.size()) + 1.0;
                if (!(asked <= kMaxSamples))
                    throw std::invalid_argument("IntegratorParams.sampleStep = " +
                                                detail::formatNumber(integrator_.sampleStep) + " gives about " +
                                                detail::formatNumber(asked) + " samples for this plan; at most " +
                                                detail::formatNumber(kMaxSamples) + " are allowed");
                report_.sampleStep = std::max(spacing_, denseSpacing_);
                const double count = std::min(budget, std::ceil(duration / integrator_.sampleStep)) +
                                     3.0 * static_cast<double>(plan_.size()) + 2.0;
                report_.samples.reserve(static_cast<std::size_t>(count));
            }

            ClosedLoop closedLoop(const SegmentReference &reference) const
            {
                return {&reference, tracker_.lambda1 + tracker_.lambda2, tracker_.lambda1 * tracker_.lambda2,
                        tracker_.feedForward};
            }

            void runSegment(const SegmentReference &reference, std::size_t segment)
            {
                addSummary(reference, segment);
                const ClosedLoop loop = closedLoop(reference);
                const SegmentReference::Breakpoints breaks = reference.breakpoints();
                std::size_t nextBreak = 0;
                const double t0 = reference.startTime();
                const double tf = reference.endTime();
                // Up to three stretches, each split into equal intervals: the settling ends at the
                // dense spacing, the settled middle at the coarse one.
                struct Stretch
                {
                    double from, to, spacing;
                };
                std::array<Stretch, 3> stretches{};
                std::size_t count = 0;
                if (window_ > 0.0 && tf - t0 > 2.0 * window_)
                {
                    const double a = t0 + window_;
                    const double b = tf - window_;
                    stretches = {Stretch{t0, a, denseSpacing_}, Stretch{a, b, spacing_}, Stretch{b, tf, denseSpacing_}};
                    count = 3;
                }
                else
                {
                    stretches[0] = {t0, tf, window_ > 0.0 ? denseSpacing_ : spacing_};
                    count = 1;
                }
                for (std::size_t part = 0; part < count; ++part)
                {
                    const Stretch &stretch = stretches[part];
                    const double duration = stretch.to - stretch.from;
                    const std::size_t intervals = pieces(duration, stretch.spacing);
                    for (std::size_t k = 0; k < intervals; ++k)
                    {
                        const double ta = stretch.from + duration * static_cast<double>(k) / static_cast<double>(intervals);
                        const double tb = k + 1 == intervals ? stretch.to
                                                             : stretch.from + duration * static_cast<double>(k + 1) /
                                                                                  static_cast<double>(intervals);
                        record(ta, segment, reference.evaluate(ta));
                        // x*'' jumps at the phase changes: integrating across one would cost RK4 its order.
                        double a = ta;
                        while (nextBreak < breaks.count && breaks.times[nextBreak] <= a)
                            ++nextBreak;
                        while (nextBreak < breaks.count && breaks.times[nextBreak] < tb)
                        {
                            integrate(loop, a, breaks.times[nextBreak]);
                            a = breaks.times[nextBreak++];
                        }
                        integrate(loop, a, tb);
                    }
                }
                // The command just before the boundary belongs to this segment's reference.
                ClosedLoop ending = loop;
                ending.phase = ProfilePhase::Deceleration;
                State derivative;
                ending(state_, derivative, tf);
                observe(state_, derivative, tf);
            }

            void integrate(ClosedLoop loop, double a, double b)
            {
                loop.phase = loop.reference->spatialProfile().phaseAt(0.5 * (a + b));
                // Where the spatial reference does not accelerate (at rest, or cruising), a
                // settled robot stays settled: its speed and command are constant to within the
                // tolerance, and the rest of the piece is crossed in closed form.
                const bool mayFastForward = integrator_.fastForward &&
                                            (loop.reference->spatialProfile().profileCase() == ProfileCase::AtRest ||
                                             loop.phase == ProfilePhase::Cruise);
                if (integrator_.method == IntegrationMethod::RungeKutta4)
                {
                    const std::size_t steps = pieces(b - a, integrator_.step);
                    const double h = (b - a) / static_cast<double>(steps);
                    State derivative;
                    for (std::size_t j = 0; j < steps; ++j)
                    {
                        const double t = a + static_cast<double>(j) * h;
                        if (mayFastForward && j % kSettleTestEvery == 0 && fastForward(loop, t, b))
                            return;
                        if (++report_.integratorSteps > integrator_.maxSteps)
                            throw std::invalid_argument(
                                "the plan needs more than IntegratorParams.maxSteps = " +
                                detail::formatNumber(integrator_.maxSteps) + " RK4 steps at IntegratorParams.step = " +
                                detail::formatNumber(integrator_.step) + " s (the robot does not settle at t = " +
                                detail::formatNumber(t) + " s)");
                        loop(state_, derivative, t);
                        observe(state_, derivative, t);
                        rk4_.do_step(loop, state_, derivative, t, h);
                    }
                    return;
                }
                if (mayFastForward && fastForward(loop, a, b))
                    return;
                // The FSAL derivative cached by dopri5 belongs to the previous piece's reference.
                dopri5_.reset();
                odeint::integrate_adaptive(dopri5_, loop, state_, a, b, std::min(integrator_.step, b - a),
                                           [this, &loop](const State &s, double t) {
                                               State derivative;
                                               loop(s, derivative, t);
                                               observe(s, derivative, t);
                                               ++report_.integratorSteps;
                                           });
            }

            // Advances the state from t to b in closed form when what the reference does not
            // force of the error is within kSettledTolerance; false (and nothing done) otherwise.
            bool fastForward(const ClosedLoop &loop, double t, double b)
            {
                if (!(b > t))
                    return false;
                const MotionState ra = loop.reference->evaluate(t, loop.phase);
                const MotionState rb = loop.reference->evaluate(b, loop.phase);
                Eigen::Vector3d position = pose();
                Eigen::Vector3d velocity(state_[3], state_[4], state_[5]);
                const detail::SettledMotion motion(tracker_, t, ra, b, rb, position, velocity);
                if (!motion.settled(kSettledTolerance))
                    return false;
                State derivative;
                loop(state_, derivative, t);
                observe(state_, derivative, t);
                motion.at(b, rb, position, velocity);
                for (int q = 0; q < 3; ++q)
                {
                    state_[q] = position[q];
                    state_[q + 3] = velocity[q];
                }
                report_.fastForwardedTime += b - t;
                return true;
            }

            void observe(const State &s, const State &derivative, double t)
            {
                LimitUsage &usage = report_.limits;
                const double speed = std::hypot(s[3], s[4]);
                const double acceleration = std::hypot(derivative[3], derivative[4]);
                if (speed > usage.executedMaxSpeed)
                {
                    usage.executedMaxSpeed = speed;
                    usage.executedMaxSpeedTime = t;
                }
                if (acceleration > usage.executedMaxAcceleration)
                {
                    usage.executedMaxAcceleration = acceleration;
                    usage.executedMaxAccelerationTime = t;
                }
            }

            void record(double t, std::size_t segment, const MotionState &reference)
            {
                TrajectorySample &sample = report_.samples.emplace_back();
                sample.t = t;
                sample.segment = segment;
                sample.reference = reference;
                sample.executed.position = pose();
                sample.executed.velocity = {state_[3], state_[4], state_[5]};
                sample.executed.acceleration =
                    Tracker::control(tracker_, sample.executed.position, sample.executed.velocity, reference);
                sample.planned = plannedAt(segment, t);
            }

            void addSummary(const SegmentReference &reference, std::size_t segment)
            {
                const ThreePhaseProfile &profile = reference.spatialProfile();
                SegmentSummary &summary = report_.segments.emplace_back();
                summary.index = segment;
                summary.t0 = reference.startTime();
                summary.tf = reference.endTime();
                summary.start = reference.start();
                summary.goal = reference.goal();
                summary.distance = reference.distance();
                summary.direction = reference.direction();
                summary.discriminant = profile.discriminant();
                summary.profileCase = profile.profileCase();
                summary.rampTime = profile.rampTime();
                summary.cruiseSpeed = std::abs(profile.cruiseVelocity());
                summary.peakSpeed = reference.peakSpeed();
                summary.peakAcceleration = reference.peakAcceleration();
            }

            void summarize()
            {
                summarizeDeviations(report_);

                LimitUsage &usage = report_.limits;
                usage.vMax = tracker_.vMax;
                usage.aMax = tracker_.aMax;
                for (std::size_t i = 0; i < report_.segments.size(); ++i)
                {
                    const SegmentSummary &segment = report_.segments[i];
                    if (segment.peakSpeed > usage.referenceMaxSpeed)
                    {
                        usage.referenceMaxSpeed = segment.peakSpeed;
                        usage.referenceMaxSpeedSegment = i;
                    }
                    if (segment.peakAcceleration > usage.referenceMaxAcceleration)
                    {
                        usage.referenceMaxAcceleration = segment.peakAcceleration;
                        usage.referenceMaxAccelerationSegment = i;
                    }
                    if (segment.profileCase == ProfileCase::InfeasibleMinimumAcceleration ||
                        segment.profileCase == ProfileCase::InfeasiblePaperVelocity)
                        ++usage.infeasibleSegments;
                }
                const double vLimit = usage.vMax * (1.0 + kLimitSlack);
                const double aLimit = usage.aMax * (1.0 + kLimitSlack);
                usage.referenceWithinLimits = usage.referenceMaxSpeed <= vLimit && usage.referenceMaxAcceleration <= aLimit;
                usage.executedWithinLimits = usage.executedMaxSpeed <= usage.vMax * (1.0 + kExecutedLimitSlack) &&
                                             usage.executedMaxAcceleration <= usage.aMax * (1.0 + kExecutedLimitSlack);
            }

            const TrackerParams &tracker_;
            const IntegratorParams &integrator_;
            const PlannedPath &plan_;
            ExecutionReport &report_;
            std::vector<double> yaw_;  // unwrapped planned yaw per waypoint
            double spacing_ = 0.0;       // s, the grid's spacing: sampleStep, or more within maxSamples
            double denseSpacing_ = 0.0;  // s, the spacing within window_ of a segment's ends
            double window_ = 0.0;        // s, 0 for one spacing everywhere
            State state_{};
            odeint::runge_kutta4<State> rk4_;
            Dopri5 dopri5_;
        };
    }

    Tracker::Tracker(const TrackerParams &tracker, const IntegratorParams &integrator,
                     const CollisionCheckParams &collision)
    {
        setTrackerParams(tracker);
        setIntegratorParams(integrator);
        setCollisionCheckParams(collision);
    }

    void Tracker::setTrackerParams(const TrackerParams &params)
    {
        params.validate();
        tracker_ = params;
    }

    void Tracker::setIntegratorParams(const IntegratorParams &params)
    {
        params.validate();
        integrator_ = params;
    }

    void Tracker::setCollisionCheckParams(const CollisionCheckParams &params)
    {
        params.validate();
        collision_ = params;
    }

    Eigen::Vector3d Tracker::control(const TrackerParams &params, const Eigen::Vector3d &position,
                                     const Eigen::Vector3d &velocity, const MotionState &reference)
    {
        Eigen::Vector3d u;
        for (int q = 0; q < 3; ++q)
            u[q] = command(params.lambda1 + params.lambda2, params.lambda1 * params.lambda2, params.feedForward,
                           position[q], velocity[q], reference.position[q], reference.velocity[q],
                           reference.acceleration[q]);
        return u;
    }

    void Tracker::validatePlan(const PlannedPath &plan)
    {
        if (plan.empty())
            throw std::invalid_argument("PlannedPath is empty: at least one waypoint is needed");
        for (std::size_t i = 0; i < plan.size(); ++i)
        {
            const std::string name = "PlannedPath[" + std::to_string(i) + "]";
            detail::requireFinite(name + ".t", plan[i].t);
            detail::requireFinite(name + ".x", plan[i].x);
            detail::requireFinite(name + ".y", plan[i].y);
            detail::requireFinite(name + ".yaw", plan[i].yaw);
            if (i > 0 && plan[i].t < plan[i - 1].t)
                throw std::invalid_argument(name + ".t = " + detail::formatNumber(plan[i].t) + " is earlier than PlannedPath[" +
                                            std::to_string(i - 1) + "].t = " + detail::formatNumber(plan[i - 1].t) +
                                            ": waypoint times must be non-decreasing");
        }
    }

    ExecutionReport Tracker::execute(const PlannedPath &plan, const Workspace *workspace) const
    {
        validatePlan(plan);
        MotionState initial;
        initial.position = {plan.front().x, plan.front().y, plan.front().yaw};
        return execute(plan, initial, workspace);
    }

    ExecutionReport Tracker::execute(const PlannedPath &plan, const MotionState &initial,
                                     const Workspace *workspace) const
    {
        validatePlan(plan);
        for (int q = 0; q < 3; ++q)
        {
            detail::requireFinite("initial state position[" + std::to_string(q) + "]", initial.position[q]);
            detail::requireFinite("initial state velocity[" + std::to_string(q) + "]", initial.velocity[q]);
        }
        ExecutionReport report;
        Execution(tracker_, integrator_, plan, initial, report).run();
        if (workspace)
        {
            report.collision = checkCollisions(report.samples, *workspace, collision_);
            report.success = report.collision->collisionFree();
        }
        return report;
    }
}
