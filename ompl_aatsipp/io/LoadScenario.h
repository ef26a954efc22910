#ifndef OMPL_AATSIPP_IO_LOAD_SCENARIO_H
#define OMPL_AATSIPP_IO_LOAD_SCENARIO_H

#include <cstddef>
#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /** @brief How loadScenario() turns a multi-agent AA-SIPP-m file into one query. */
    struct LoadOptions
    {
        std::size_t agentIndex = 0;             ///< which agent of an AA-SIPP-m task plans
        bool replayEarlierLoggedAgents = false; ///< add the logged paths of agents 0..agentIndex-1 as obstacles
    };

    /**
     * @brief Reads a scenario by extension and validates it.
     *
     * ".json": a scenario file (readScenarioJson()). ".xml": an AA-SIPP-m all-in-one file, or a
     * log that names its split files (filesNamedByLog()), reduced to one agent by
     * scenarioForAgent(). A ".map" file holds only a grid and is refused. Throws FormatError;
     * a failed Scenario::validate() is reported as a FormatError naming the file.
     */
    Scenario loadScenario(const std::string &path, const LoadOptions &options = {});

    /**
     * @brief Throws FormatError naming `source` when two obstacles share a non-empty id (an id
     * names one obstacle in messages, reports and plans). loadScenario() checks it; a scenario
     * put together from a split AA-SIPP-m instance needs the same check.
     */
    void requireUniqueObstacleIds(const Scenario &scenario, const std::string &source);
}

#endif
