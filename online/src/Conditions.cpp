#include "online/Conditions.h"

#include "control/TrackingErrorBound.h"

namespace ompl_aatsipp::online
{
    Conditions conditionsFor(const Disturbance &disturbance, std::uint64_t seed, const control::TrackerParams &tracker)
    {
        Conditions c;
        c.world.disturbance = disturbance;
        c.world.seed = seed;
        c.world.obstacleTracker = tracker;
        c.world.obstacleTracker.feedForward = false;
        c.sensor.seed = seed;
        if (disturbance.kind == DisturbanceKind::Noise)
        {
            c.sensor.noise = disturbance.value;
            c.predictor.positionTolerance += disturbance.value;
        }
        if (disturbance.kind == DisturbanceKind::Executed)
            c.predictor.positionTolerance += control::worstCaseTrackingErrorBound(c.world.obstacleTracker);
        return c;
    }
}
