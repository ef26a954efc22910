#include "control/ExecutionReport.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::control
{
    void summarizeDeviations(ExecutionReport &report)
    {
        double sum1 = 0.0;
        double sum2 = 0.0;
        report.maxDeviation1 = report.maxDeviation2 = 0.0;
        report.maxDeviation1Time = report.maxDeviation2Time = 0.0;
        report.maxYawDeviation1 = report.maxYawDeviation2 = 0.0;
        for (const TrajectorySample &s : report.samples)
        {
            const double d1 = (s.executed.position.head<2>() - s.planned.head<2>()).norm();
            const double d2 = (s.executed.position.head<2>() - s.reference.position.head<2>()).norm();
            sum1 += d1 * d1;
            sum2 += d2 * d2;
            if (d1 > report.maxDeviation1)
            {
                report.maxDeviation1 = d1;
                report.maxDeviation1Time = s.t;
            }
            if (d2 > report.maxDeviation2)
            {
                report.maxDeviation2 = d2;
                report.maxDeviation2Time = s.t;
            }
            report.maxYawDeviation1 = std::max(report.maxYawDeviation1, std::abs(s.executed.position.z() - s.planned.z()));
            report.maxYawDeviation2 =
                std::max(report.maxYawDeviation2, std::abs(s.executed.position.z() - s.reference.position.z()));
        }
        // No samples: the sums are 0, and so are the errors.
        const double n = static_cast<double>(std::max<std::size_t>(report.samples.size(), 1));
        report.rmse1 = std::sqrt(sum1 / n);
        report.rmse2 = std::sqrt(sum2 / n);
    }
}
