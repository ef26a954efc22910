#ifndef OMPL_AATSIPP_FCL_VALIDITY_CHECKER_H
#define OMPL_AATSIPP_FCL_VALIDITY_CHECKER_H

#include <cstddef>
#include <memory>
#include <vector>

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
     *
     * Besides `inflate` it carries the rest of a clearance model, so that a path is judged by
     * the model it was planned with (AATSIPP gives every path it returns a SpaceInformation whose
     * checker holds its inflation, waivers and inflate_waits): obstacles whose inflation is
     * waived are only kept from touching, and with inflate waits off the inflation applies to
     * moves only, not to the robot at rest.
     */
    class FclValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        FclValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const Scenario> scenario,
                           double inflate = 0.0);
        /**
         * @brief A checker for `si` that shares `other`'s blocked-cell structure (FCL boxes, built
         * once per grid) for `scenario`, which must have other's grid and robot radius (its
         * obstacles may differ). Throws ompl::Exception otherwise.
         */
        FclValidityChecker(const ompl::base::SpaceInformationPtr &si, const FclValidityChecker &other,
                           std::shared_ptr<const Scenario> scenario, double inflate);
        ~FclValidityChecker() override;

        bool isValid(const ompl::base::State *state) const override;
        /** @brief Signed clearance: distance to the nearest blocked cell or obstacle (including inflate) minus the robot's radius. */
        double clearance(const ompl::base::State *state) const override;

        const Scenario &scenario() const { return *scenario_; }
        const std::shared_ptr<const Scenario> &scenarioPtr() const { return scenario_; }

        double getInflate() const { return inflate_; }
        /** @brief Throws ompl::Exception unless inflate is finite and non-negative. */
        void setInflate(double inflate);

        /** @brief Obstacles (indices into the scenario's) only kept from touching; throws ompl::Exception for an index out of range. */
        void setWaivedObstacles(const std::vector<std::size_t> &waived);
        const std::vector<std::size_t> &getWaivedObstacles() const { return waivedList_; }
        /** @brief Whether inflate applies to the robot at rest (states, waits, turns in place); on by default, off = moves only. */
        void setInflateWaits(bool on) { inflateWaits_ = on; }
        bool getInflateWaits() const { return inflateWaits_; }
        /** @brief Clearance demanded from obstacle i beyond contact, m: inflate, or 0 when waived or at rest with inflate waits off. */
        double inflateFor(std::size_t i, bool moving) const
        {
            return (i < waived_.size() && waived_[i]) || (!moving && !inflateWaits_) ? 0.0 : inflate_;
        }

    private:
        struct Impl;
        std::shared_ptr<const Scenario> scenario_;
        double inflate_;
        bool inflateWaits_ = true;
        std::vector<bool> waived_;
        std::vector<std::size_t> waivedList_;
        std::shared_ptr<const Impl> impl_;
    };
}

#endif
