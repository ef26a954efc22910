#include <cmath>

#include <gtest/gtest.h>

#include "control/ExecutionReport.h"

using namespace ompl_aatsipp::control;

namespace
{
    TrajectorySample sample(double t, const Eigen::Vector3d &executed, const Eigen::Vector3d &reference,
                            const Eigen::Vector3d &planned)
    {
        TrajectorySample s;
        s.t = t;
        s.executed.position = executed;
        s.reference.position = reference;
        s.planned = planned;
        return s;
    }
}

TEST(SummarizeDeviations, NoSamplesGiveZeroErrors)
{
    ExecutionReport r;
    r.rmse1 = r.rmse2 = 7.0;  // stale values are replaced
    r.maxDeviation1 = r.maxDeviation2 = r.maxYawDeviation1 = r.maxYawDeviation2 = 7.0;
    r.maxDeviation1Time = r.maxDeviation2Time = 7.0;
    summarizeDeviations(r);
    EXPECT_EQ(r.rmse1, 0.0);
    EXPECT_EQ(r.rmse2, 0.0);
    EXPECT_EQ(r.maxDeviation1, 0.0);
    EXPECT_EQ(r.maxDeviation2, 0.0);
    EXPECT_EQ(r.maxDeviation1Time, 0.0);
    EXPECT_EQ(r.maxDeviation2Time, 0.0);
    EXPECT_EQ(r.maxYawDeviation1, 0.0);
    EXPECT_EQ(r.maxYawDeviation2, 0.0);
}

TEST(SummarizeDeviations, KnownValues)
{
    ExecutionReport r;
    // Deviations from the plan 5 and 0, from the reference 1 and 2; in yaw 0.25 and 1 from the
    // plan, 0.25 and 0.5 from the reference.
    r.samples.push_back(sample(0.5, {3.0, 4.0, 0.25}, {3.0, 5.0, 0.0}, {0.0, 0.0, 0.0}));
    r.samples.push_back(sample(1.5, {1.0, 1.0, 1.0}, {1.0, 3.0, 1.5}, {1.0, 1.0, 0.0}));
    summarizeDeviations(r);
    EXPECT_DOUBLE_EQ(r.rmse1, std::sqrt((25.0 + 0.0) / 2.0));
    EXPECT_DOUBLE_EQ(r.rmse2, std::sqrt((1.0 + 4.0) / 2.0));
    EXPECT_DOUBLE_EQ(r.maxDeviation1, 5.0);
    EXPECT_DOUBLE_EQ(r.maxDeviation1Time, 0.5);
    EXPECT_DOUBLE_EQ(r.maxDeviation2, 2.0);
    EXPECT_DOUBLE_EQ(r.maxDeviation2Time, 1.5);
    EXPECT_DOUBLE_EQ(r.maxYawDeviation1, 1.0);
    EXPECT_DOUBLE_EQ(r.maxYawDeviation2, 0.5);
}
