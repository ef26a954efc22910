#ifndef OMPL_AATSIPP_CONTROL_ADAPTER_H
#define OMPL_AATSIPP_CONTROL_ADAPTER_H

#include <memory>

#include <ompl/geometric/PathGeometric.h>

#include "control/Waypoint.h"
#include "control/Workspace.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief The plan's waypoints as the tracking library's planned path. */
    control::PlannedPath toPlannedPath(const Plan &plan);
    /** @brief A time-augmented OMPL path as the tracking library's planned path. */
    control::PlannedPath toPlannedPath(const ompl::geometric::PathGeometric &path);

    /**
     * @brief The scenario as the tracking library's collision environment: blocked cells and
     * the grid border as static geometry, dynamic obstacles on their known trajectories.
     * Keeps the scenario alive; the robot radius defaults to the scenario robot's.
     */
    class ScenarioWorkspace : public control::Workspace
    {
    public:
        explicit ScenarioWorkspace(std::shared_ptr<const Scenario> scenario, double robotRadius = 0.0);

        double robotRadius() const override { return radius_; }
        double staticDistance(double x, double y, double range) const override;
        std::size_t numObstacles() const override { return scenario_->obstacles.size(); }
        std::string obstacleId(std::size_t i) const override { return scenario_->obstacles[i].id; }
        control::ObstacleDisk obstacleAt(std::size_t i, double t) const override;
        double maxObstacleSpeed() const override { return maxSpeed_; }
        /** @brief The obstacle's trajectory between its waypoints, resting before the first and after the last. */
        bool obstacleSections(std::size_t i, double t0, double t1,
                              std::vector<control::ObstacleSection> &sections) const override;

    private:
        std::shared_ptr<const Scenario> scenario_;
        double radius_;
        double maxSpeed_ = 0.0;
    };
}

#endif
