#include "online/OnlineResult.h"

#include <algorithm>
#include <cmath>

namespace ompl_aatsipp::online
{
    std::string reasonName(ReplanReason reason)
    {
        switch (reason)
        {
            case ReplanReason::Initial:
                return "initial";
            case ReplanReason::ConflictAhead:
                return "conflict_ahead";
            case ReplanReason::ActionUnsafe:
                return "action_unsafe";
            case ReplanReason::BrakingStop:
                return "braking_stop";
            case ReplanReason::WaitUnsafe:
                return "wait_unsafe";
            case ReplanReason::Retry:
                return "retry";
            case ReplanReason::BrakingOffGrid:
                return "braking_off_grid";
        }
        return "initial";
    }

    std::string failureName(FailureKind kind)
    {
        switch (kind)
        {
            case FailureKind::Moving:
                return "moving";
            case FailureKind::AtRest:
                return "at_rest";
            case FailureKind::Unavoidable:
                return "unavoidable";
        }
        return "moving";
    }

    bool OnlineResult::allVerified() const
    {
        return std::all_of(plans.begin(), plans.end(), [](const ReplanRecord &r) { return !r.solved || r.verified; });
    }

    LatencyStats latencyStats(std::vector<double> seconds)
    {
        LatencyStats s;
        if (seconds.empty())
            return s;
        std::sort(seconds.begin(), seconds.end());
        const auto rank = [&](double q) {
            const double k = std::ceil(q * static_cast<double>(seconds.size()));
            return seconds[static_cast<std::size_t>(std::clamp(k, 1.0, static_cast<double>(seconds.size()))) - 1];
        };
        s.p50 = rank(0.5);
        s.p99 = rank(0.99);
        s.max = seconds.back();
        return s;
    }
}
