#ifndef OMPL_AATSIPP_IO_SCENARIO_JSON_H
#define OMPL_AATSIPP_IO_SCENARIO_JSON_H

#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /** @brief The "format" value of scenario files. */
    inline constexpr const char *kScenarioJsonFormat = "ompl_aatsipp.scenario";
    /** @brief The scenario format version this library writes and reads. */
    inline constexpr int kScenarioJsonVersion = 1;

    /**
     * @brief The scenario as JSON text (layout in docs/file-formats.md), grid inline as rows of
     * '.' and '@'. Doubles are written in their shortest exact form, so reading gives back
     * identical values. Throws ScenarioError on a non-finite number, which JSON cannot hold.
     */
    std::string scenarioToJson(const Scenario &scenario);
    /** @brief Writes scenarioToJson() to a file; FormatError when it cannot be written. */
    void writeScenarioJson(const std::string &path, const Scenario &scenario);

    /**
     * @brief Parses a scenario; sourceName names the text in errors and anchors a relative
     * "map" path. Checks the format only: call Scenario::validate() (or use loadScenario()).
     */
    Scenario scenarioFromJson(const std::string &text, const std::string &sourceName);
    /** @brief Reads a scenario file; see scenarioFromJson(). */
    Scenario readScenarioJson(const std::string &path);
}

#endif
