#ifndef OMPL_AATSIPP_ONLINE_SRC_PLAN_MONITOR_H
#define OMPL_AATSIPP_ONLINE_SRC_PLAN_MONITOR_H

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "control/TrackerParams.h"
#include "online/Prediction.h"
#include "ompl_aatsipp/Scenario.h"

// The online executor's monitor: where the active plan puts the robot, and the first time it
// comes too close to a predicted obstacle. Internal to the online library.
namespace ompl_aatsipp::online::detail
{
    /** The same place to within 1e-9 m. */
    bool samePlace(const TimedPose &a, const TimedPose &b);
    /** The same place and heading (to within 1e-9 m and rad); the times may differ. */
    bool samePose(const TimedPose &a, const TimedPose &b);

    struct Conflict
    {
        double time;
        std::size_t obstacle;
    };

    /**
     * The first time from `now` at which the plan's clearance to a predicted obstacle (less
     * radii and tracking margin) falls below the prediction's margin at that lookahead;
     * obstacles the plan was allowed to pass within its inflation (waived) are held to contact
     * only, and no obstacle to more than the margin the plan was made with (`planMargin`: less
     * when no plan kept the prediction's); beyond the prediction's horizon only to contact.
     * Obstacles `which` are checked over the whole plan and until they rest (the robot
     * rests at the plan's end for ever), all the others up to `near`.
     */
    std::optional<Conflict> firstConflict(const std::vector<TimedPose> &plan, double now, double near, const Prediction &p,
                                          const std::vector<std::size_t> &which, const std::vector<std::size_t> &waived,
                                          double robotRadius, double trackingMargin, double planMargin,
                                          const control::TrackerParams &params, double step);
}

#endif
