#ifndef OMPL_AATSIPP_FCL_VALIDITY_CHECKER_H
#define OMPL_AATSIPP_FCL_VALIDITY_CHECKER_H

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /**
     * @brief Time-aware validity of a (x, y, yaw, t) state for the scenario's disk robot.
     *
     * The robot is an FCL sphere at z = 0, tested against the blocked cells (FCL boxes in a
     * broadphase manager; touching a cell's border is allowed) and against every dynamic
     * obstacle's disk at the state's time, which must stay `inflate` metres further away than
     * the sum of radii. It owns the scenario: planners find the environment through it.
     */
    class FclValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        FclValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const Scenario> scenario,
                           double inflate = 0.0);
        ~FclValidityChecker() override;

        bool isValid(const ompl::base::State *state) const override;
        /** @brief Signed clearance: distance to the nearest blocked cell or obstacle (including inflate) minus the robot's radius. */
        double clearance(const ompl::base::State *state) const override;

        const Scenario &scenario() const { return *scenario_; }
        const std::shared_ptr<const Scenario> &scenarioPtr() const { return scenario_; }

        double getInflate() const { return inflate_; }
        /** @brief Throws ompl::Exception unless inflate is finite and non-negative. */
        void setInflate(double inflate);

    private:
        struct Impl;
        std::shared_ptr<const Scenario> scenario_;
        double inflate_;
        std::unique_ptr<Impl> impl_;
    };
}

#endif
