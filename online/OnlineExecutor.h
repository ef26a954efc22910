#ifndef OMPL_AATSIPP_ONLINE_ONLINEEXECUTOR_H
#define OMPL_AATSIPP_ONLINE_ONLINEEXECUTOR_H

#include <memory>

#include "control/IntegratorParams.h"
#include "control/TrackerParams.h"
#include "online/OnlineResult.h"
#include "online/Predictor.h"
#include "online/Replanner.h"
#include "online/Sensor.h"
#include "online/World.h"

namespace ompl_aatsipp::online
{
    /** @brief How the robot's loop runs. */
    struct OnlineOptions
    {
        /// the robot's controller; with feedForward the closed loop follows a tracking-aware plan
        /// exactly, so the tracking margin is the rounding's 1 mm
        control::TrackerParams tracker;
        control::IntegratorParams integrator;
        double planningTimeLimit = 1.0;  ///< s of wall time per planner call; > 0, infinity for none
        /// m kept beyond the prediction's margin for the closed loop's own error; < 0: its bound
        /// (control::worstCaseTrackingErrorBound) + 1 mm
        double trackingMargin = -1.0;
        /// m planned beyond the prediction's margin (ReplannerOptions::hysteresis): predictions that
        /// move by less trigger no replan; >= 0
        double replanHysteresis = 0.05;
        SearchTuning searchTuning = ReplannerOptions::onlineTuning();  ///< ReplannerOptions::tuning: how the planner searches
        bool offGridEarliest = false;    ///< ReplannerOptions::offGridEarliest
        bool incrementalUpdate = false;  ///< ReplannerOptions::incremental: one planner, updated with the changed predictions
        double monitorStep = 0.05;       ///< s between the points where the plan's predicted clearance is checked; > 0
        double maxDuration = 600.0;      ///< s of simulated time before the robot gives up; > 0
        /// during a translation that passes no cell centre it can still stop at, brake to rest on
        /// its line and replan from there through a nearby cell centre (Replanner::planFrom);
        /// false: carry the translation to its end
        bool brakeOffGrid = true;
        bool classifyFailures = true;    ///< ask a planner that knows the true motion whether a collision at rest had an escape
        /// also check the plan over the next two sensor periods against the readings themselves:
        /// each obstacle where it was last read, moving on at the velocity of its last two
        /// readings, its radius less what the sensor's noise can move that (the prediction keeps
        /// an obstacle on its known path, its timing within the position tolerance)
        bool checkReadings = true;

        /** @brief Throws std::invalid_argument naming the field and its limit. */
        void validate() const;
    };

    /**
     * @brief The robot's loop: track the plan action by action, read the sensor, update the
     * belief, check the plan against it, replan when it no longer keeps the margin.
     *
     * At each sensor reading the plan's predicted clearance is checked: the distance to each
     * predicted obstacle, less the radii and the tracking margin, must stay at least the
     * prediction's margin at that lookahead (over the horizon for every obstacle; over the whole
     * plan, for contact beyond the horizon, for the obstacles whose prediction just changed).
     * When it does not, a new plan starts from a state the robot will really be in, at rest:
     * while waiting, its cell at once; during a translation, the first cell centre
     * on its line it can still brake for (the shorter rest-to-rest move commands the same until
     * its deceleration); during a translation with no such centre, the point on its line where it
     * can still come to rest, the new plan going on from there through a nearby cell centre
     * (Replanner::planFrom, brakeOffGrid); otherwise the end of the current action (every
     * tracking-aware action ends at rest). When no plan is found the robot waits where it is and
     * tries again a sensor period later. Every plan is verified against the prediction it was
     * made for.
     */
    class OnlineExecutor
    {
    public:
        /** @brief `known`: what the robot knows (grid, its task, the obstacles' known trajectories). */
        OnlineExecutor(std::shared_ptr<const Scenario> known, const OnlineOptions &options);

        const OnlineOptions &options() const { return options_; }
        /** @brief The tracking margin in use, m. */
        double trackingMargin() const { return trackingMargin_; }
        /** @brief Runs the loop until the robot arrives or maxDuration; the world records the robot's motion. */
        OnlineResult run(World &world, Sensor &sensor, Predictor &predictor) const;

    private:
        std::shared_ptr<const Scenario> known_;
        OnlineOptions options_;
        double trackingMargin_ = 0.0;
    };
}

#endif
