#ifndef OMPL_AATSIPP_ARRIVAL_TIME_OBJECTIVE_H
#define OMPL_AATSIPP_ARRIVAL_TIME_OBJECTIVE_H

#include <ompl/base/OptimizationObjective.h>

#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ompl_aatsipp
{
    /**
     * @brief Cost of a motion = the time it takes, so a path's cost is its duration (its arrival
     * time for a start at t = 0), the quantity AATSIPP minimises. OMPL's default objective, path
     * length, would rate a wait as free and a shortcut through time as an improvement.
     */
    class ArrivalTimeObjective : public ompl::base::OptimizationObjective
    {
    public:
        explicit ArrivalTimeObjective(const ompl::base::SpaceInformationPtr &si) : ompl::base::OptimizationObjective(si)
        {
            description_ = "arrival time";
        }
        ompl::base::Cost stateCost(const ompl::base::State *) const override { return identityCost(); }
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return ompl::base::Cost(TimeAugmentedStateSpace::getStateTime(s2) - TimeAugmentedStateSpace::getStateTime(s1));
        }
    };
}

#endif
