#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <ompl/util/Exception.h>

#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/ContinuousCollision.h"
#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp
{
    namespace
    {
        constexpr double kRelativeSpeedTolerance = 1e-9;
        constexpr double kAbsoluteTolerance = 1e-9;  // m and rad
        constexpr double kHeadingTolerance = 1e-6;   // rad
        constexpr double kTouchTolerance = 1e-9;     // m, open disks may touch
        constexpr double kBisectionTolerance = 1e-9;

        using StateType = TimeAugmentedStateSpace::StateType;

        const StateType *cast(const ompl::base::State *s) { return s->as<StateType>(); }

        Point2 positionAt(const StateType *a, const StateType *b, double u)
        {
            return {a->getX() + u * (b->getX() - a->getX()), a->getY() + u * (b->getY() - a->getY())};
        }

        // A translation, as opposed to a wait or a turn in place (the robot at rest in its cell).
        bool isMove(const StateType *a, const StateType *b)
        {
            return std::hypot(b->getX() - a->getX(), b->getY() - a->getY()) > kAbsoluteTolerance;
        }

        void requireTimeAugmented(const ompl::base::SpaceInformation *si)
        {
            if (!si || !dynamic_cast<const TimeAugmentedStateSpace *>(si->getStateSpace().get()))
                throw ompl::Exception("TimeAugmentedMotionValidator: the space information must use a "
                                      "TimeAugmentedStateSpace");
        }
    }

    TimeAugmentedMotionValidator::TimeAugmentedMotionValidator(const ompl::base::SpaceInformationPtr &si)
      : TimeAugmentedMotionValidator(si.get())
    {
    }

    TimeAugmentedMotionValidator::TimeAugmentedMotionValidator(ompl::base::SpaceInformation *si)
      : ompl::base::MotionValidator(si)
    {
        requireTimeAugmented(si);
    }

    void TimeAugmentedMotionValidator::setAcceleration(double a)
    {
        if (!std::isfinite(a) || a < 0.0)
            throw ompl::Exception("TimeAugmentedMotionValidator: acceleration must be a non-negative number of m/s^2, got " +
                                  std::to_string(a));
        acceleration_ = a;
    }

    const FclValidityChecker &TimeAugmentedMotionValidator::checker() const
    {
        // Looked up on every call: the checker may be installed or replaced after this validator.
        const auto *c = dynamic_cast<const FclValidityChecker *>(si_->getStateValidityChecker().get());
        if (!c)
            throw ompl::Exception("TimeAugmentedMotionValidator: the state validity checker must be an "
                                  "ompl_aatsipp::FclValidityChecker, which provides the scenario");
        return *c;
    }

    TimeAugmentedMotionValidator::Result TimeAugmentedMotionValidator::checkKinematics(const ompl::base::State *s1,
                                                                                       const ompl::base::State *s2) const
    {
        const StateType *a = cast(s1), *b = cast(s2);
        const RobotSpec &robot = checker().scenario().robot;
        const double dt = b->getTime() - a->getTime();
        const double dx = b->getX() - a->getX(), dy = b->getY() - a->getY();
        const double ds = std::hypot(dx, dy);
        const double dyaw = angularDistance(a->getYaw(), b->getYaw());
        if (!(dt >= 0.0) || !std::isfinite(ds) || !std::isfinite(dyaw))
            return Result::BackwardsInTime;
        if (ds > robot.moveSpeed * dt * (1.0 + kRelativeSpeedTolerance) + kAbsoluteTolerance)
            return dt == 0.0 ? Result::BackwardsInTime : Result::TooFast;
        if (!instantaneousTurns_ &&
            dyaw > robot.rotationSpeed * dt * (1.0 + kRelativeSpeedTolerance) + kAbsoluteTolerance)
            return dt == 0.0 ? Result::BackwardsInTime : Result::TurnTooFast;
        if (acceleration_ > 0.0)
        {
            const MotionTiming timing{robot.moveSpeed, robot.rotationSpeed, acceleration_};
            if (ds > kAbsoluteTolerance && dt < timing.moveDuration(ds) * (1.0 - kRelativeSpeedTolerance) - kAbsoluteTolerance)
                return dt == 0.0 ? Result::BackwardsInTime : Result::TooFast;
            if (!instantaneousTurns_ && ds <= kAbsoluteTolerance && dyaw > kAbsoluteTolerance &&
                dt < timing.turnDuration(dyaw) * (1.0 - kRelativeSpeedTolerance) - kAbsoluteTolerance)
                return dt == 0.0 ? Result::BackwardsInTime : Result::TurnTooFast;
        }
        if (!allowCombinedMotion_ && ds > kAbsoluteTolerance)
        {
            const double heading = std::atan2(dy, dx);
            if (dyaw > kHeadingTolerance || angularDistance(a->getYaw(), heading) > kHeadingTolerance ||
                angularDistance(b->getYaw(), heading) > kHeadingTolerance)
                return Result::NotAlongHeading;
        }
        return Result::Valid;
    }

    TimeAugmentedMotionValidator::Result TimeAugmentedMotionValidator::checkCollisions(const ompl::base::State *s1,
                                                                                       const ompl::base::State *s2,
                                                                                       double fraction) const
    {
        const FclValidityChecker &c = checker();
        const Scenario &scenario = c.scenario();
        const Grid &grid = scenario.grid;
        const StateType *a = cast(s1), *b = cast(s2);
        const Point2 p0{a->getX(), a->getY()};
        const Point2 p1 = positionAt(a, b, fraction);
        const double W = grid.width() * grid.cellSize(), H = grid.height() * grid.cellSize();
        // Both ends inside the grid keep the whole (convex) segment inside; far outside the grid
        // the one-cell ring of Geometry.h would not see the centre.
        for (Point2 p : {p0, p1})
            if (!(p.x >= 0.0 && p.y >= 0.0 && p.x <= W && p.y <= H))
                return Result::OutsideGrid;
        const double r = scenario.robot.radius;
        if (detail::sweptDiskHitsBlocked(grid, p0, p1, r))
            return Result::StaticCollision;
        const double t0 = a->getTime();
        const bool moving = isMove(a, b);
        const auto hits = [&](const detail::LinearMotion &motion, double slack) {
            for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
            {
                const DynamicObstacle &o = scenario.obstacles[i];
                if (detail::closestApproach(motion, o).distance < r + o.radius + c.inflateFor(i, moving) - kTouchTolerance - slack)
                    return true;
            }
            return false;
        };
        const double T = b->getTime() - t0;
        if (acceleration_ > 0.0 && moving && fraction >= 1.0 && T > 0.0)
        {
            // The rest-to-rest profile filling T: ramps at a, cruise at v_c = (T a - sqrt(T^2 a^2 - 4 L a)) / 2.
            const double L = detail::norm(detail::sub(p1, p0)), acc = acceleration_;
            const double vc = 0.5 * (T * acc - std::sqrt(std::max(0.0, T * T * acc * acc - 4.0 * L * acc))), tr = vc / acc;
            const auto along = [&](double t) {
                const double e = std::clamp(t - t0, 0.0, T);
                const double d = e <= tr ? 0.5 * acc * e * e
                                         : e <= T - tr ? 0.5 * acc * tr * tr + vc * (e - tr) : L - 0.5 * acc * (T - e) * (T - e);
                const double u = std::clamp(d / L, 0.0, 1.0);
                return Point2{p0.x + u * (p1.x - p0.x), p0.y + u * (p1.y - p0.y)};
            };
            constexpr int kChords = 32;
            const double h = tr / kChords, chordError = acc * h * h / 8.0;
            std::vector<double> cuts;
            for (int k = 0; k <= kChords; ++k)
                cuts.push_back(t0 + k * h);
            for (int k = 0; k <= kChords; ++k)
                cuts.push_back(t0 + T - tr + k * h);
            for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
                if (cuts[k + 1] > cuts[k] && hits({cuts[k], along(cuts[k]), cuts[k + 1], along(cuts[k + 1])}, chordError))
                    return Result::DynamicCollision;
            return Result::Valid;
        }
        return hits({t0, p0, t0 + fraction * T, p1}, 0.0) ? Result::DynamicCollision : Result::Valid;
    }

    TimeAugmentedMotionValidator::Result TimeAugmentedMotionValidator::diagnose(const ompl::base::State *s1,
                                                                                const ompl::base::State *s2) const
    {
        const Result k = checkKinematics(s1, s2);
        return k != Result::Valid ? k : checkCollisions(s1, s2, 1.0);
    }

    double TimeAugmentedMotionValidator::firstInvalidFraction(const ompl::base::State *s1,
                                                              const ompl::base::State *s2) const
    {
        if (checkCollisions(s1, s2, 0.0) != Result::Valid)
            return 0.0;
        const FclValidityChecker &c = checker();
        const Scenario &scenario = c.scenario();
        const StateType *a = cast(s1), *b = cast(s2);
        const double r = scenario.robot.radius;
        const Point2 p0{a->getX(), a->getY()};

        double u = 1.0;
        if (detail::sweptDiskHitsBlocked(scenario.grid, p0, positionAt(a, b, 1.0), r))
        {
            // A longer prefix of the swept disk covers a shorter one, so validity is monotone in u.
            double lo = 0.0, hi = 1.0;
            while (hi - lo > kBisectionTolerance)
            {
                const double mid = 0.5 * (lo + hi);
                (detail::sweptDiskHitsBlocked(scenario.grid, p0, positionAt(a, b, mid), r) ? hi : lo) = mid;
            }
            u = lo;
        }
        const double t0 = a->getTime(), dt = b->getTime() - t0;
        const detail::LinearMotion motion{t0, p0, b->getTime(), positionAt(a, b, 1.0)};
        const bool moving = isMove(a, b);
        for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
        {
            const DynamicObstacle &o = scenario.obstacles[i];
            if (auto t = detail::firstTimeWithin(motion, o, r + o.radius + c.inflateFor(i, moving) - kTouchTolerance))
                u = std::min(u, dt > 0.0 ? (*t - t0) / dt : 0.0);
        }

        // The exact contact time may round to just inside the obstacle: back off until the prefix is valid.
        double step = 1e-12;
        while (u > 0.0 && checkCollisions(s1, s2, u) != Result::Valid)
        {
            u = std::max(0.0, u - step);
            step *= 2.0;
        }
        return u;
    }

    bool TimeAugmentedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        if (diagnose(s1, s2) == Result::Valid)
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        return false;
    }

    bool TimeAugmentedMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                                   std::pair<ompl::base::State *, double> &lastValid) const
    {
        const Result k = checkKinematics(s1, s2);
        if (k == Result::Valid && checkCollisions(s1, s2, 1.0) == Result::Valid)
        {
            ++valid_;
            return true;
        }
        // A motion the robot cannot perform has no valid part beyond its start.
        const double u = k == Result::Valid ? firstInvalidFraction(s1, s2) : 0.0;
        lastValid.second = u;
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, u, lastValid.first);
        ++invalid_;
        return false;
    }

    const char *TimeAugmentedMotionValidator::toString(Result result)
    {
        switch (result)
        {
            case Result::Valid:
                return "valid";
            case Result::BackwardsInTime:
                return "backwards in time (or a change of state in zero time)";
            case Result::TooFast:
                return "translation faster than moveSpeed";
            case Result::TurnTooFast:
                return "turn faster than rotationSpeed";
            case Result::NotAlongHeading:
                return "translation not along the heading";
            case Result::OutsideGrid:
                return "centre outside the grid";
            case Result::StaticCollision:
                return "collides with a blocked cell or the grid border";
            case Result::DynamicCollision:
                return "collides with a dynamic obstacle";
        }
        return "unknown";
    }
}
