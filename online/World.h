#ifndef OMPL_AATSIPP_ONLINE_WORLD_H
#define OMPL_AATSIPP_ONLINE_WORLD_H

#include <cstdint>
#include <memory>
#include <vector>

#include "control/MotionState.h"
#include "control/TrackerParams.h"
#include "control/TrajectorySample.h"
#include "online/Disturbance.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::online
{
    /** @brief How the true world is drawn from the scenario the robot knows. */
    struct WorldOptions
    {
        Disturbance disturbance;
        std::uint64_t seed = 1;  ///< every random draw of the world (delays, speed factors, the robot's start offset)
        /// the controller that drives each obstacle under `executed` (feed-forward is forced off:
        /// the paper's law as published); its a_max is the study's
        control::TrackerParams obstacleTracker;
        double obstacleSampleStep = 0.02;  ///< s, spacing of the executed obstacles' trajectories (`executed`); > 0
    };

    /**
     * @brief The truth: the obstacles' real motion and the robot's real state.
     *
     * Nothing in the robot's loop reads it directly: the obstacles only through a Sensor, the
     * robot's state only as the tracker's starting point (the tracker integrates the robot's
     * dynamics and hands the motion back with advanceRobot()). The true obstacle trajectories are
     * piecewise linear and fixed when the world is made, from the scenario's known trajectories
     * and the disturbance, with a seeded generator (the same seed, the same world).
     */
    class World
    {
    public:
        /** @brief Throws std::invalid_argument for a bad option or a null scenario. */
        World(std::shared_ptr<const Scenario> known, const WorldOptions &options);

        /** @brief The scenario with the obstacles' true trajectories (collisions are checked against it). */
        const std::shared_ptr<const Scenario> &truth() const { return truth_; }
        const WorldOptions &options() const { return options_; }
        std::size_t numObstacles() const { return truth_->obstacles.size(); }
        /** @brief Obstacle i's true centre at time t. */
        Point2 obstaclePosition(std::size_t i, double t) const;
        /** @brief Obstacle i's start delay (delay), progress factor (speed), or 0 / 1 otherwise. */
        double obstacleDelay(std::size_t i) const { return delays_[i]; }
        double obstacleSpeedFactor(std::size_t i) const { return factors_[i]; }

        /**
         * @brief Where the robot really starts: its start cell's centre, off by the noise draw (uniform
         * in the disk of the bound, pulled back along its direction to where the robot's disk touches
         * a wall or an obstacle's position at t = 0 when it would overlap one).
         */
        Point2 robotStart() const { return robotStart_; }
        /** @brief The robot's true state (flat outputs x, y, yaw) and its time. */
        const control::MotionState &robotState() const { return robotState_; }
        double time() const { return time_; }
        /**
         * @brief Appends the robot's motion from time() on (the first sample at time()); its state
         * becomes the last sample's. Throws std::invalid_argument for a gap or a step back in time.
         */
        void advanceRobot(const std::vector<control::TrajectorySample> &motion);
        /** @brief Everything the robot did, one sample per time (segment boundaries belong to the later segment). */
        const std::vector<control::TrajectorySample> &robotMotion() const { return motion_; }

    private:
        WorldOptions options_;
        std::shared_ptr<const Scenario> truth_;
        std::vector<double> delays_, factors_;
        Point2 robotStart_;
        control::MotionState robotState_;
        double time_ = 0.0;
        std::vector<control::TrajectorySample> motion_;
    };
}

#endif
