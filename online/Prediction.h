#ifndef OMPL_AATSIPP_ONLINE_PREDICTION_H
#define OMPL_AATSIPP_ONLINE_PREDICTION_H

#include <algorithm>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::online
{
    /**
     * @brief What the robot believes about one obstacle's timing along its known path.
     *
     * Progress is measured in seconds of the obstacle's known schedule: progress p means the
     * obstacle is where its known trajectory puts it at time p.
     */
    struct ObstacleBelief
    {
        double time = 0.0;      ///< s, when the belief was last corrected
        double progress = 0.0;  ///< s of schedule reached at `time`
        double rate = 1.0;      ///< s of schedule per s
        bool held = false;      ///< seen waiting behind its schedule: predicted to wait on for the predictor's holdTime
        bool corrected = false; ///< false while the known schedule has never been contradicted

        /** @brief Progress at time t >= time (held: no progress until `holdUntil`, then at `rate`). */
        double progressAt(double t, double holdUntil) const
        {
            if (held)
                return progress + rate * std::max(0.0, t - std::max(time, holdUntil));
            return progress + rate * (t - time);
        }
    };

    /**
     * @brief A snapshot of the predictor's belief at one time, in the planner's terms.
     *
     * obstacles[i] is obstacle i's predicted trajectory: its known path, timed by the belief from
     * `time` on. Before `time` it is only shaped to start at the known start at t = 0 (the planner
     * starts at `time` or later and never looks back). margin(h) is the clearance to keep at a
     * lookahead of h seconds: it grows from the position tolerance at h = 0 by the rate
     * uncertainty times the fastest obstacle's speed, up to the horizon, and is held there.
     */
    class Prediction
    {
    public:
        Prediction() = default;
        Prediction(double time, std::vector<DynamicObstacle> obstacles, std::vector<ObstacleBelief> beliefs, double baseMargin,
                   double marginGrowth, double horizon)
          : time_(time)
          , obstacles_(std::move(obstacles))
          , beliefs_(std::move(beliefs))
          , base_(baseMargin)
          , growth_(marginGrowth)
          , horizon_(horizon)
        {
        }

        double time() const { return time_; }
        const std::vector<DynamicObstacle> &obstacles() const { return obstacles_; }
        const std::vector<ObstacleBelief> &beliefs() const { return beliefs_; }
        /** @brief Predicted centre of obstacle i at time t. */
        Point2 position(std::size_t i, double t) const
        {
            const TimedPose p = obstacles_.at(i).at(t);
            return {p.x, p.y};
        }
        /** @brief m, the clearance to keep at `lookahead` s after time() (the margin at 0 before). */
        double margin(double lookahead) const { return base_ + growth_ * std::clamp(lookahead, 0.0, horizon_); }
        /** @brief m, the largest margin: the one the planner keeps for a whole plan. */
        double maxMargin() const { return margin(horizon_); }
        double horizon() const { return horizon_; }

    private:
        double time_ = 0.0;
        std::vector<DynamicObstacle> obstacles_;
        std::vector<ObstacleBelief> beliefs_;
        double base_ = 0.0, growth_ = 0.0, horizon_ = 0.0;
    };
}

#endif
