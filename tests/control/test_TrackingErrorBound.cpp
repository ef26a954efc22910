#include <gtest/gtest.h>

#include <cmath>

#include "control/Tracker.h"
#include "control/TrackingErrorBound.h"

using namespace ompl_aatsipp::control;

namespace
{
    // One straight move of L metres timed as the rest-to-rest trapezoid at (vMax, aMax): the
    // paper's reference for that duration is exactly the trapezoid.
    double measuredMaxError(const TrackerParams &p, double L)
    {
        const double tr = p.vMax / p.aMax, full = p.vMax * tr;
        const double T = L >= full ? L / p.vMax + tr : 2.0 * std::sqrt(L / p.aMax);
        IntegratorParams ip;
        ip.settleTime = 3.0;
        const ExecutionReport r = Tracker(p, ip).execute({{0.0, 1.0, 1.0, 0.3}, {T, 1.0 + L * std::cos(0.3), 1.0 + L * std::sin(0.3), 0.3}});
        return r.maxDeviation2;
    }
}

TEST(TrackingErrorBound, BoundsAndIsReachedByTheClosedLoop)
{
    for (double a : {5.0, 8.0, 15.0})
    {
        TrackerParams p;
        p.aMax = a;
        const double worst = worstCaseTrackingErrorBound(p);
        for (double L : {0.05, 1.0, std::sqrt(2.0), 3.0, 20.0})
        {
            const double tr = std::min(p.vMax / a, std::sqrt(L / a));
            const double tc = L >= p.vMax * p.vMax / a ? L / p.vMax - p.vMax / a : 0.0;
            const double bound = trackingErrorBound(p, tr, tc);
            const double measured = measuredMaxError(p, L);
            EXPECT_LE(measured, bound + 1e-6) << "a " << a << " L " << L;
            EXPECT_GE(measured, 0.98 * bound) << "a " << a << " L " << L;  // the bound is the closed loop's own maximum
            EXPECT_LE(bound, worst + 1e-12);
        }
    }
}

TEST(TrackingErrorBound, FeedForwardRemovesTheErrorAndBadParametersAreRefused)
{
    TrackerParams p;
    p.feedForward = true;
    EXPECT_EQ(worstCaseTrackingErrorBound(p), 0.0);
    EXPECT_LT(measuredMaxError(p, 3.0), 1e-6);
    p.lambda1 = 1.0;
    EXPECT_THROW(worstCaseTrackingErrorBound(p), std::invalid_argument);
}

TEST(TrackingErrorBound, TrackingAwarePlanningTimesByAMaxAndKeepsTheBoundAsClearance)
{
    TrackerParams p;
    p.aMax = 8.0;
    const TrackingAwarePlanning paperLaw = trackingAwarePlanning(p);
    EXPECT_EQ(paperLaw.acceleration, 8.0);
    EXPECT_DOUBLE_EQ(paperLaw.inflate, worstCaseTrackingErrorBound(p) + kTrackingAwareMargin);
    EXPECT_GT(paperLaw.inflate, 0.05);  // the paper's law lags by centimetres
    p.feedForward = true;
    const TrackingAwarePlanning feedForward = trackingAwarePlanning(p);
    EXPECT_EQ(feedForward.acceleration, 8.0);
    EXPECT_EQ(feedForward.inflate, kTrackingAwareMargin);
    p.aMax = -1.0;
    EXPECT_THROW(trackingAwarePlanning(p), std::invalid_argument);
}
