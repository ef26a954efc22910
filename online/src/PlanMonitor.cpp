#include "PlanMonitor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/SegmentReference.h"

namespace ompl_aatsipp::online::detail
{
    bool samePlace(const TimedPose &a, const TimedPose &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y) < 1e-9;
    }

    bool samePose(const TimedPose &a, const TimedPose &b)
    {
        return samePlace(a, b) && std::abs(std::remainder(a.yaw - b.yaw, 6.283185307179586)) < 1e-9;
    }

    namespace
    {
        /** The robot's planned centre along the active plan at time t (the controller's reference from planned poses). */
        class PlannedMotion
        {
        public:
            PlannedMotion(const std::vector<TimedPose> &plan, const control::TrackerParams &params) : plan_(plan), params_(params) {}

            Point2 at(double t)
            {
                if (t <= plan_.front().t)
                    return {plan_.front().x, plan_.front().y};
                if (t >= plan_.back().t)
                    return {plan_.back().x, plan_.back().y};
                while (j_ + 1 < plan_.size() && plan_[j_ + 1].t < t)
                    ++j_;
                const TimedPose &a = plan_[j_], &b = plan_[j_ + 1];
                if (samePlace(a, b) || !(b.t > a.t))
                    return {b.x, b.y};
                if (ref_ != j_ || !reference_)
                {
                    reference_.emplace(a.t, b.t, Eigen::Vector3d(a.x, a.y, 0.0), Eigen::Vector3d(b.x, b.y, 0.0), params_);
                    ref_ = j_;
                }
                const control::MotionState s = reference_->evaluate(t);
                return {s.position.x(), s.position.y()};
            }

            /**
             * A bound on the reference's speed from t to the end of its segment, and that end
             * (+inf after the plan): the segment's peak speed, 0 while the robot waits or turns.
             * Call with times that do not decrease, as at().
             */
            std::pair<double, double> speedUntilSegmentEnd(double t)
            {
                if (t < plan_.front().t)
                    return {0.0, plan_.front().t};
                if (t >= plan_.back().t)
                    return {0.0, std::numeric_limits<double>::infinity()};
                at(t);  // moves to t's segment
                const TimedPose &a = plan_[j_], &b = plan_[j_ + 1];
                if (samePlace(a, b) || !(b.t > a.t))
                    return {0.0, b.t};
                return {reference_->peakSpeed(), b.t};
            }

        private:
            const std::vector<TimedPose> &plan_;
            control::TrackerParams params_;
            std::size_t j_ = 0, ref_ = 0;
            std::optional<control::SegmentReference> reference_;
        };

        /** Obstacle o's speed on its section at time t, and the section's end (+inf after its last waypoint). */
        std::pair<double, double> sectionSpeedAt(const DynamicObstacle &o, double t)
        {
            const std::vector<TimedPose> &w = o.waypoints;
            if (w.empty() || t >= w.back().t)
                return {0.0, std::numeric_limits<double>::infinity()};
            if (t < w.front().t)
                return {0.0, w.front().t};
            const auto next = std::upper_bound(w.begin(), w.end(), t, [](double time, const TimedPose &q) { return time < q.t; });
            const TimedPose &b = *next, &a = *(next - 1);
            return {std::hypot(b.x - a.x, b.y - a.y) / (b.t - a.t), b.t};
        }
    }

    std::optional<Conflict> firstConflict(const std::vector<TimedPose> &plan, double now, double near, const Prediction &p,
                                          const std::vector<std::size_t> &which, const std::vector<std::size_t> &waived,
                                          double robotRadius, double trackingMargin, double planMargin,
                                          const control::TrackerParams &params, double step)
    {
        const std::size_t n = p.obstacles().size();
        std::vector<char> isWaived(n, 0), isFar(n, 0);
        for (std::size_t w : waived)
            if (w < n)
                isWaived[w] = 1;
        double far = near;
        for (std::size_t i : which)
            if (i < n)
            {
                isFar[i] = 1;
                far = std::max({far, plan.back().t, p.obstacles()[i].endTime()});
            }
        PlannedMotion motion(plan, params);
        std::optional<Conflict> first;
        // Times now + k step, up to far. Samples that provably hold no conflict are skipped: each
        // obstacle's clearance above the largest margin it can be held to shrinks no faster than
        // the robot's and the obstacle's speeds together, until either's current piece ends (at
        // rest, not at all), so work follows the pieces and near approaches, not the duration.
        const std::size_t steps = static_cast<std::size_t>(std::ceil((far - now) / step - 1e-9));
        const double largestMargin = std::min(p.maxMargin(), planMargin);
        for (std::size_t k = 0; k <= steps && !first;)
        {
            const double t = std::min(far, now + step * static_cast<double>(k));
            const Point2 r = motion.at(t);
            const auto [robotSpeed, robotUntil] = motion.speedUntilSegmentEnd(t);
            // Within the horizon the margin, beyond it contact: far predictions drift with every
            // refit of a rate, and a near miss there is checked again as it comes closer.
            const double margin = t - now <= p.horizon() ? std::min(p.margin(t - now), planMargin) : 0.0;
            double skip = std::numeric_limits<double>::infinity();  // s from t without a conflict
            for (std::size_t i = 0; i < n; ++i)
            {
                if (t > near && !isFar[i])
                    continue;
                const Point2 o = p.position(i, t);
                const double contact = std::hypot(r.x - o.x, r.y - o.y) - robotRadius - p.obstacles()[i].radius;
                if (isWaived[i] ? contact < -1e-9 : contact - trackingMargin < margin - 1e-9)
                {
                    first = Conflict{t, i};
                    break;
                }
                // The largest threshold from t on: contact for a waived obstacle and beyond the
                // horizon (where the margin is 0), else the tracking margin plus the largest margin.
                const bool beyond = t - now > p.horizon();
                const double held = isWaived[i] ? 0.0 : beyond ? trackingMargin : trackingMargin + largestMargin;
                const double slack = contact - held;
                const auto [obstacleSpeed, obstacleUntil] = sectionSpeedAt(p.obstacles()[i], t);
                const double until = std::min(robotUntil, obstacleUntil) - t;
                const double closing = robotSpeed + obstacleSpeed;
                double clear = 0.0;
                if (closing > 0.0)
                    clear = slack > 0.0 ? std::min(slack / closing, until) : 0.0;
                else if (isWaived[i] || beyond || slack >= 0.0)
                    clear = until;  // both at rest: the clearance holds, against a threshold that does not grow
                skip = std::min(skip, clear);
            }
            const double ahead = std::floor((t + skip - now) / step);  // the last sample skip covers; may be inf
            std::size_t next = k + 1;
            if (ahead > static_cast<double>(next))
                next = ahead >= static_cast<double>(steps) ? std::max(steps, k + 1) : static_cast<std::size_t>(ahead);
            k = next;
        }
        return first;
    }
}
