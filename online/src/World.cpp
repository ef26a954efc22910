#include "online/World.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/Tracker.h"
#include "ompl_aatsipp/detail/Geometry.h"
#include "Random.h"

namespace ompl_aatsipp::online
{
    namespace
    {
        // s an executed obstacle's controller keeps holding its last waypoint: the paper's law
        // lags its reference, and settles onto the goal (poles -4, -5: to ~1e-5 m) instead of
        // parking where the schedule's last time found it.
        constexpr double kSettleTime = 3.0;

        /** True if the robot's disk at p overlaps a blocked cell or an obstacle at time 0 (touching is allowed). */
        bool overlapsAtStart(const Scenario &s, Point2 p)
        {
            if (ompl_aatsipp::detail::sweptDiskHitsBlocked(s.grid, p, p, s.robot.radius))
                return true;
            for (const DynamicObstacle &o : s.obstacles)
            {
                if (o.waypoints.empty())
                    continue;
                const TimedPose q = o.at(0.0);
                if (std::hypot(q.x - p.x, q.y - p.y) < s.robot.radius + o.radius)
                    return true;
            }
            return false;
        }

        /**
         * The noisy start: start + f (dx, dy) for the largest f in [0, 1] such that the robot's disk
         * overlaps nothing on the way from the start (a robot cannot stand inside a wall or an
         * obstacle, so a draw that would is pulled back along its direction to where it touches).
         */
        Point2 physicalStart(const Scenario &s, Point2 start, double dx, double dy)
        {
            const auto at = [&](double f) { return Point2{start.x + f * dx, start.y + f * dy}; };
            constexpr int kSteps = 64;  // the overlaps are convex, 0.8 mm apart at the 5 cm bound
            double lo = 0.0, hi = 1.0;
            bool blocked = false;
            for (int k = 1; k <= kSteps && !blocked; ++k)
            {
                const double f = static_cast<double>(k) / kSteps;
                if (overlapsAtStart(s, at(f)))
                {
                    hi = f;
                    blocked = true;
                }
                else
                    lo = f;
            }
            if (!blocked)
                return at(1.0);
            for (int i = 0; i < 40; ++i)
            {
                const double mid = 0.5 * (lo + hi);
                (overlapsAtStart(s, at(mid)) ? hi : lo) = mid;
            }
            return at(lo);
        }
    }

    World::World(std::shared_ptr<const Scenario> known, const WorldOptions &options) : options_(options)
    {
        if (!known)
            throw std::invalid_argument("World: the scenario is null");
        if (!(options.obstacleSampleStep > 0.0 && std::isfinite(options.obstacleSampleStep)))
            throw std::invalid_argument("WorldOptions.obstacleSampleStep must be finite and > 0, got " +
                                        std::to_string(options.obstacleSampleStep));
        const Disturbance &d = options.disturbance;
        if (!(d.value >= 0.0 && std::isfinite(d.value)) || (d.kind == DisturbanceKind::Speed && d.value >= 1.0))
            throw std::invalid_argument("WorldOptions.disturbance " + d.str() + ": value out of range");

        detail::Random rng(detail::deriveSeed(options.seed, 1));
        auto truth = std::make_shared<Scenario>(*known);
        delays_.assign(truth->obstacles.size(), 0.0);
        factors_.assign(truth->obstacles.size(), 1.0);
        control::TrackerParams tp = options.obstacleTracker;
        tp.feedForward = false;
        control::IntegratorParams ip;
        ip.sampleStep = options.obstacleSampleStep;
        ip.settleTime = kSettleTime;
        const control::Tracker obstacleTracker(tp, ip);
        for (std::size_t i = 0; i < truth->obstacles.size(); ++i)
        {
            DynamicObstacle &o = truth->obstacles[i];
            switch (d.kind)
            {
                case DisturbanceKind::None:
                case DisturbanceKind::Noise:
                    break;
                case DisturbanceKind::Delay:
                {
                    delays_[i] = rng.uniform(0.0, d.value);
                    if (delays_[i] > 0.0 && !o.waypoints.empty())
                    {
                        for (TimedPose &w : o.waypoints)
                            w.t += delays_[i];
                        TimedPose first = o.waypoints.front();
                        first.t = 0.0;
                        o.waypoints.insert(o.waypoints.begin(), first);
                    }
                    break;
                }
                case DisturbanceKind::Speed:
                    factors_[i] = rng.uniform(1.0 - d.value, 1.0 + d.value);
                    for (TimedPose &w : o.waypoints)
                        w.t /= factors_[i];
                    break;
                case DisturbanceKind::Executed:
                {
                    if (o.waypoints.size() < 2)
                        break;
                    control::PlannedPath path;
                    for (const TimedPose &w : o.waypoints)
                        path.push_back({w.t, w.x, w.y, w.yaw});
                    const control::ExecutionReport r = obstacleTracker.execute(path);
                    o.waypoints.clear();
                    for (const control::TrajectorySample &s : r.samples)
                        o.waypoints.push_back({s.t, s.executed.position.x(), s.executed.position.y(), s.executed.position.z()});
                    break;
                }
            }
        }
        const Point2 start = truth->startPoint();
        robotStart_ = start;
        if (d.kind == DisturbanceKind::Noise)
        {
            double dx = 0.0, dy = 0.0;
            rng.inDisk(d.value, dx, dy);
            robotStart_ = overlapsAtStart(*truth, start) ? Point2{start.x + dx, start.y + dy}
                                                         : physicalStart(*truth, start, dx, dy);
        }
        robotState_.position = {robotStart_.x, robotStart_.y, truth->robot.startHeading};
        truth_ = std::move(truth);
    }

    Point2 World::obstaclePosition(std::size_t i, double t) const
    {
        const TimedPose p = truth_->obstacles.at(i).at(t);
        return {p.x, p.y};
    }

    void World::advanceRobot(const std::vector<control::TrajectorySample> &motion)
    {
        if (motion.empty())
            return;
        if (std::abs(motion.front().t - time_) > 1e-9)
            throw std::invalid_argument("World::advanceRobot: motion starts at t = " + std::to_string(motion.front().t) +
                                        " s, the world is at t = " + std::to_string(time_) + " s");
        for (std::size_t k = 1; k < motion.size(); ++k)
            if (!(motion[k].t > motion[k - 1].t))
                throw std::invalid_argument("World::advanceRobot: sample " + std::to_string(k) + " does not advance in time");
        if (!motion_.empty())
            motion_.pop_back();  // the boundary sample belongs to the segment that starts there
        motion_.insert(motion_.end(), motion.begin(), motion.end());
        robotState_ = motion.back().executed;
        time_ = motion.back().t;
    }
}
