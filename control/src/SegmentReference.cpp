#include "control/SegmentReference.h"

#include <cmath>

#include "Require.h"

namespace ompl_aatsipp::control
{
    namespace
    {
        double lineDistance(const Eigen::Vector3d &start, const Eigen::Vector3d &goal)
        {
            // hypot: neither overflows for far points nor underflows for a drift of 1e-200 m.
            return std::hypot(goal.x() - start.x(), goal.y() - start.y());
        }

        const Eigen::Vector3d &checked(const Eigen::Vector3d &pose, const char *name)
        {
            for (int i = 0; i < 3; ++i)
                detail::requireFinite(std::string("SegmentReference ") + name + "[" + std::to_string(i) + "]", pose[i]);
            return pose;
        }
    }

    SegmentReference::SegmentReference(double t0, double tf, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                       const TrackerParams &params)
      : start_(checked(start, "start"))
      , goal_(checked(goal, "goal"))
      , spatial_(t0, tf, 0.0, lineDistance(start, goal), params.aMax, params.vMax, params.infeasiblePolicy)
    {
        const double distance = spatial_.endPosition();
        if (distance > 0.0)
            unit_ = Eigen::Vector2d(goal.x() - start.x(), goal.y() - start.y()) / distance;
    }

    double SegmentReference::direction() const
    {
        return distance() > 0.0 ? std::atan2(unit_.y(), unit_.x()) : 0.0;
    }

    MotionState SegmentReference::evaluate(double t) const
    {
        return evaluate(t, spatial_.evaluate(t));
    }

    MotionState SegmentReference::evaluate(double t, ProfilePhase phase) const
    {
        return evaluate(t, spatial_.evaluate(t, phase));
    }

    MotionState SegmentReference::evaluate(double t, const ProfilePoint &p) const
    {
        MotionState state;
        const double distance = spatial_.endPosition();
        if (distance > 0.0)
        {
            // (1 - w) a + w b is exactly a at w = 0 and exactly b at w = 1 (w = L / L), unlike a + w (b - a).
            const double w = p.position / distance;
            state.position.x() = (1.0 - w) * start_.x() + w * goal_.x();
            state.position.y() = (1.0 - w) * start_.y() + w * goal_.y();
            state.velocity.head<2>() = p.velocity * unit_;
            state.acceleration.head<2>() = p.acceleration * unit_;
        }
        else
            state.position.head<2>() = start_.head<2>();

        const double t0 = startTime();
        const double duration = endTime() - t0;
        const double tau = t <= t0 ? 0.0 : (t >= endTime() ? 1.0 : (t - t0) / duration);
        const double h = tau * tau * (3.0 - 2.0 * tau);
        const double turn = goal_.z() - start_.z();
        state.position.z() = (1.0 - h) * start_.z() + h * goal_.z();
        if (t >= t0 && t <= endTime())
        {
            state.velocity.z() = turn * 6.0 * tau * (1.0 - tau) / duration;
            state.acceleration.z() = turn * 6.0 * (1.0 - 2.0 * tau) / (duration * duration);
        }
        return state;
    }

    SegmentReference::Breakpoints SegmentReference::breakpoints() const
    {
        Breakpoints result;
        if (spatial_.profileCase() == ProfileCase::AtRest)
            return result;
        const double t0 = startTime();
        const double tf = endTime();
        for (double t : {spatial_.accelerationEnd(), spatial_.decelerationStart()})
            if (t > t0 && t < tf && (result.count == 0 || t > result.times[result.count - 1]))
                result.times[result.count++] = t;
        return result;
    }
}
