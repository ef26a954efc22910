#ifndef OMPL_AATSIPP_IO_PLAN_METADATA_H
#define OMPL_AATSIPP_IO_PLAN_METADATA_H

#include <cstdint>
#include <optional>
#include <string>

namespace ompl_aatsipp::io
{
    /** @brief What a plan file may record besides the waypoints; every field is optional. */
    struct PlanMetadata
    {
        std::string status;                    ///< e.g. OMPL's PlannerStatus text "Exact solution"; empty = not recorded
        std::string planner;                   ///< planner name, e.g. "AATSIPP"; empty = not recorded
        std::optional<double> cost;            ///< s, arrival time as the planner reported it
        std::optional<std::uint64_t> expansions;  ///< search nodes expanded
        std::optional<double> planningTime;    ///< s of wall-clock time spent planning

        bool operator==(const PlanMetadata &o) const
        {
            return status == o.status && planner == o.planner && cost == o.cost && expansions == o.expansions &&
                   planningTime == o.planningTime;
        }
        bool operator!=(const PlanMetadata &o) const { return !(*this == o); }
    };
}

#endif
