#ifndef OMPL_AATSIPP_ONLINE_SENSOR_H
#define OMPL_AATSIPP_ONLINE_SENSOR_H

#include <cstdint>
#include <vector>

#include "online/World.h"

namespace ompl_aatsipp::online
{
    /** @brief How the robot sees the obstacles. */
    struct SensorOptions
    {
        double rate = 10.0;     ///< Hz, observations per second; finite, > 0
        double noise = 0.0;     ///< m, each reading is off by up to this (uniform in a disk); finite, >= 0
        std::uint64_t seed = 1; ///< the readings' noise

        /** @brief Throws std::invalid_argument naming the field and its limit. */
        void validate() const;
    };

    /** @brief One reading: where obstacle `obstacle` was seen at time t. */
    struct Observation
    {
        double t = 0.0;            ///< s
        std::size_t obstacle = 0;  ///< index into the scenario's obstacles
        Point2 position;           ///< m, the centre as read (true centre + noise)
    };

    /**
     * @brief Observes every obstacle of a World at a fixed rate, with bounded noise.
     *
     * The sensor sees all obstacles (no occlusion, no range limit) and knows which is which.
     * Readings are reproducible: the same seed and the same calls give the same readings.
     */
    class Sensor
    {
    public:
        /** @brief The world must outlive the sensor. Throws std::invalid_argument for bad options. */
        Sensor(const World &world, const SensorOptions &options);

        const SensorOptions &options() const { return options_; }
        /** @brief Seconds between two readings of the same obstacle. */
        double period() const { return 1.0 / options_.rate; }
        /** @brief Time of reading number k (k * period, exact for every k). */
        double tickTime(std::size_t k) const { return static_cast<double>(k) / options_.rate; }
        /** @brief Reads every obstacle at time t (one Observation per obstacle, in index order). */
        std::vector<Observation> observe(double t);

    private:
        const World &world_;
        SensorOptions options_;
        std::uint64_t state_;
    };
}

#endif
