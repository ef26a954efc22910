#ifndef OMPL_AATSIPP_IO_SCENARIO_JSON_H
#define OMPL_AATSIPP_IO_SCENARIO_JSON_H

#include <string>
#include <vector>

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
     * @brief scenarioToJson() for many scenarios that share one list of obstacles, such as the
     * tasks of an instance set: the obstacles are rendered once, and each scenario's text is
     * byte for byte what scenarioToJson() gives for it with those obstacles.
     */
    class SharedObstaclesJson
    {
    public:
        /** Renders the obstacles; throws ScenarioError on a non-finite number, as scenarioToJson(). */
        explicit SharedObstaclesJson(const std::vector<DynamicObstacle> &obstacles);
        /**
         * The text of `scenario` with the shared obstacles; std::invalid_argument when the
         * scenario has obstacles of its own (they would be dropped).
         */
        std::string toJson(const Scenario &scenario) const;
        /** Writes toJson() to a file; FormatError when it cannot be written. */
        void write(const std::string &path, const Scenario &scenario) const;

    private:
        std::string rendered_;  // the obstacles array as it appears in the document
    };

    /**
     * @brief Parses a scenario; sourceName names the text in errors and anchors a relative
     * "map" path. Checks the format only: call Scenario::validate() (or use loadScenario()).
     */
    Scenario scenarioFromJson(const std::string &text, const std::string &sourceName);
    /** @brief Reads a scenario file; see scenarioFromJson(). */
    Scenario readScenarioJson(const std::string &path);
}

#endif
