#ifndef OMPL_AATSIPP_IO_PLAN_JSON_H
#define OMPL_AATSIPP_IO_PLAN_JSON_H

#include <string>

#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/io/PlanMetadata.h"

namespace ompl_aatsipp::io
{
    /** @brief The "format" value of plan files. */
    inline constexpr const char *kPlanJsonFormat = "ompl_aatsipp.plan";
    /** @brief The plan format version this library writes and reads. */
    inline constexpr int kPlanJsonVersion = 1;

    /** @brief A plan file's content. */
    struct PlanRecord
    {
        Plan plan;
        PlanMetadata metadata;
    };

    /**
     * @brief The plan as JSON text: waypoints {t, x, y, yaw} (s, m, m, rad) and the metadata
     * fields that are set. Doubles round-trip exactly; a non-finite one is a ScenarioError.
     */
    std::string planToJson(const Plan &plan, const PlanMetadata &metadata = {});
    /** @brief Writes planToJson() to a file; FormatError when it cannot be written. */
    void writePlanJson(const std::string &path, const Plan &plan, const PlanMetadata &metadata = {});

    /** @brief Parses a plan; waypoint times must not decrease. sourceName names the text in errors. */
    PlanRecord planFromJson(const std::string &text, const std::string &sourceName);
    /** @brief Reads a plan file; see planFromJson(). */
    PlanRecord readPlanJson(const std::string &path);
}

#endif
