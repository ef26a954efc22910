#ifndef OMPL_AATSIPP_ONLINE_PREDICTOR_H
#define OMPL_AATSIPP_ONLINE_PREDICTOR_H

#include <utility>
#include <vector>

#include "online/Prediction.h"
#include "online/Sensor.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::online
{
    /** @brief What the predictor assumes and how far it trusts its estimates. */
    struct PredictorOptions
    {
        /// m: a reading this close to the belief agrees with it (no correction), and this close to
        /// the known path is on it; at least the sensor's noise; finite, >= 0
        double positionTolerance = 0.05;
        /// s of progress per s of lookahead by which an obstacle may drift from its estimated timing
        /// (the margin's growth, times the obstacles' speed); finite, >= 0
        double rateUncertainty = 0.05;
        double horizon = 2.0;       ///< s: the margin grows up to this lookahead and is held there; finite, > 0
        double holdTime = 0.5;      ///< s an obstacle seen waiting behind its schedule is predicted to keep waiting; finite, >= 0
        double fitWindow = 4.0;     ///< s of readings on the move the progress is fitted over; finite, > 0
        double minFitSpan = 1.0;    ///< s: fixes spanning less give no rate (only the progress); finite, > 0
        /// a fitted rate within this of 1 is taken as 1, and so is one whose drift from the schedule
        /// over the fixes' span is within positionTolerance: an obstacle that lags its schedule and
        /// catches up (a tracked robot) keeps its schedule's rate; finite, >= 0
        double rateDeadband = 0.005;
        double searchWindow = 3.0;  ///< s of progress around the belief in which a reading is placed on the path; finite, > 0

        /** @brief Throws std::invalid_argument naming the field and its limit. */
        void validate() const;
        /** @brief No tolerance, no growth: the known trajectories are trusted until a reading departs from them. */
        static PredictorOptions exact();
    };

    /**
     * @brief The robot's belief of the obstacles: each keeps to its known path, its timing is
     * re-estimated from the readings.
     *
     * Assumptions: an obstacle never leaves its known path (by more than positionTolerance), never
     * goes back along it, and its progress along it (in seconds of its known schedule) is an
     * affine function of time (a start delay and a rate), up to rateUncertainty per second.
     * Each reading is placed on the path near the current belief (the times of the known schedule
     * at which the path passes within positionTolerance). A reading on the move is a fix; when a
     * reading departs from the belief by more than positionTolerance, the rate is refitted by least
     * squares over every fix since the belief was last lost (rests included: a start delay or a
     * scaled schedule keeps one affine timing across them; a rate within rateDeadband of 1, or whose
     * drift over the fixes' span is within positionTolerance, taken as 1), and the progress over the fixes of the last fitWindow seconds since the last rest. A reading
     * at rest behind the schedule holds the obstacle there for holdTime more seconds; ahead of
     * it, moves the belief on.
     */
    class Predictor
    {
    public:
        /** @brief The known trajectories (at least one waypoint each). Throws std::invalid_argument for bad options. */
        Predictor(std::vector<DynamicObstacle> known, const PredictorOptions &options);

        const PredictorOptions &options() const { return options_; }
        std::size_t numObstacles() const { return known_.size(); }
        /** @brief Takes readings (in time order per obstacle; an index out of range throws std::out_of_range). */
        void update(const std::vector<Observation> &readings);
        const ObstacleBelief &belief(std::size_t i) const { return beliefs_.at(i); }
        /** @brief Estimated start delay of obstacle i, s: progress = rate (t - delay). */
        double estimatedDelay(std::size_t i) const;
        double estimatedRate(std::size_t i) const { return beliefs_.at(i).rate; }
        /** @brief Readings that corrected the belief, over all obstacles. */
        std::size_t corrections() const { return corrections_; }
        /**
         * @brief Obstacles whose prediction the last update() changed: corrected by a reading, or
         * held (their predicted wait ends holdTime after each reading). The others' predictions are
         * the same functions of time as before.
         */
        const std::vector<std::size_t> &changed() const { return changed_; }
        /** @brief The belief at time `now`, as trajectories and a margin. */
        Prediction predict(double now) const;

    private:
        /** Fixes (t, progress) on the move: every one since the belief was last lost, as sums for the rate, and the recent ones. */
        struct Track
        {
            std::vector<std::pair<double, double>> recent;  // within the fit window of the newest
            double first = 0.0, last = 0.0;                 // times of the first and newest fixes
            double n = 0.0, st = 0.0, sp = 0.0, stt = 0.0, stp = 0.0;  // sums over t - first and p

            void add(double t, double p, double window);
            double span() const { return n >= 2.0 ? last - first : 0.0; }
            double slope() const;  // least squares, over every fix; span() > 0
        };
        void take(const Observation &o);

        std::vector<DynamicObstacle> known_;
        std::vector<double> speeds_;  // largest speed along each known path, m/s
        PredictorOptions options_;
        std::vector<ObstacleBelief> beliefs_;
        std::vector<Track> tracks_;
        std::size_t corrections_ = 0;
        std::vector<std::size_t> changed_;
    };
}

#endif
