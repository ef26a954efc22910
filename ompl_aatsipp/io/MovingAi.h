#ifndef OMPL_AATSIPP_IO_MOVING_AI_H
#define OMPL_AATSIPP_IO_MOVING_AI_H

#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /**
     * @brief Reads a grid in the MovingAI benchmark format (Sturtevant, "Benchmarks for
     * Grid-Based Pathfinding", 2012): lines "type octile", "height H", "width W", "map", then H
     * rows of W characters, row 0 at the top. '.', 'G' and 'S' are free; '@', 'O', 'T' and 'W'
     * are blocked. Throws FormatError naming the line (and column) of anything else.
     */
    Grid readMovingAiMap(const std::string &path, double cellSize = 1.0);

    /** @brief Writes '.' for free and '@' for blocked cells; the cell size is not part of the format. */
    void writeMovingAiMap(const std::string &path, const Grid &grid);
}

#endif
