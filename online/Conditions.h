#ifndef OMPL_AATSIPP_ONLINE_CONDITIONS_H
#define OMPL_AATSIPP_ONLINE_CONDITIONS_H

#include <cstdint>

#include "control/TrackerParams.h"
#include "online/Disturbance.h"
#include "online/Predictor.h"
#include "online/Sensor.h"
#include "online/World.h"

namespace ompl_aatsipp::online
{
    /** @brief The world, the sensor and the belief of one closed-loop run under a disturbance. */
    struct Conditions
    {
        WorldOptions world;
        SensorOptions sensor;
        PredictorOptions predictor;
    };

    /**
     * @brief What the command line and the study run under `disturbance`, with one seed for the
     * world and the sensor. The robot knows its sensor and what kind of obstacles it meets:
     * - noise:M: the sensor's readings are off by up to M, and so is the robot's start;
     * - executed: the obstacles are robots tracked by the paper's controller at `tracker`'s a_max,
     *   so they stray up to that controller's error bound from their schedule;
     * the predictor's position tolerance is its default plus both.
     */
    Conditions conditionsFor(const Disturbance &disturbance, std::uint64_t seed, const control::TrackerParams &tracker);
}

#endif
