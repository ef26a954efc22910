#ifndef OMPL_AATSIPP_IO_MAP_FILE_H
#define OMPL_AATSIPP_IO_MAP_FILE_H

#include <optional>
#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /**
     * @brief Reads a grid by the file's extension (any case): ".map" a MovingAI map
     * (readMovingAiMap()), ".xml" an AA-SIPP-m <map> (readAASippMMap()), ".yaml" or ".yml" a ROS
     * map_server map (readRosMap()). `cellSize` (m) overrides the AA-SIPP-m file's own cell size
     * and is the cell size of the other two; empty means 1 m for those. Throws FormatError, also
     * for any other extension.
     */
    Grid readMapFile(const std::string &path, std::optional<double> cellSize = std::nullopt);
}

#endif
