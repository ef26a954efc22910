#include "ompl_aatsipp/ControlAdapter.h"

#include <algorithm>
#include <cmath>

#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp
{
    control::PlannedPath toPlannedPath(const Plan &plan)
    {
        control::PlannedPath out;
        out.reserve(plan.waypoints.size());
        for (const TimedPose &w : plan.waypoints)
            out.push_back({w.t, w.x, w.y, w.yaw});
        return out;
    }

    control::PlannedPath toPlannedPath(const ompl::geometric::PathGeometric &path) { return toPlannedPath(toPlan(path)); }

    ScenarioWorkspace::ScenarioWorkspace(std::shared_ptr<const Scenario> scenario, double robotRadius)
      : scenario_(std::move(scenario)), radius_(robotRadius > 0.0 ? robotRadius : scenario_->robot.radius)
    {
        for (const DynamicObstacle &o : scenario_->obstacles)
            for (std::size_t k = 1; k < o.waypoints.size(); ++k)
            {
                const TimedPose &a = o.waypoints[k - 1], &b = o.waypoints[k];
                const double d = std::hypot(b.x - a.x, b.y - a.y);
                if (b.t > a.t)
                    maxSpeed_ = std::max(maxSpeed_, d / (b.t - a.t));
            }
    }

    double ScenarioWorkspace::staticDistance(double x, double y, double range) const
    {
        const Point2 p{x, y};
        return detail::clearanceToBlocked(scenario_->grid, p, p, range);
    }

    control::ObstacleDisk ScenarioWorkspace::obstacleAt(std::size_t i, double t) const
    {
        const DynamicObstacle &o = scenario_->obstacles[i];
        const TimedPose p = o.at(t);
        return {p.x, p.y, o.radius};
    }

    bool ScenarioWorkspace::obstacleSections(std::size_t i, double t0, double t1,
                                             std::vector<control::ObstacleSection> &sections) const
    {
        const DynamicObstacle &o = scenario_->obstacles[i];
        sections.clear();
        if (o.waypoints.empty() || !(t1 > t0))
            return false;
        double t = t0;
        TimedPose from = o.at(t0);
        auto next = std::upper_bound(o.waypoints.begin(), o.waypoints.end(), t0,
                                     [](double time, const TimedPose &w) { return time < w.t; });
        // Waypoints that share a time add no section.
        for (; next != o.waypoints.end() && next->t < t1; ++next)
            if (next->t > t)
            {
                sections.push_back({t, next->t, from.x, from.y, next->x, next->y, o.radius});
                t = next->t;
                from = *next;
            }
        const TimedPose to = o.at(t1);
        sections.push_back({t, t1, from.x, from.y, to.x, to.y, o.radius});
        return true;
    }
}
