#ifndef OMPL_AATSIPP_SRC_COVERED_CELLS_H
#define OMPL_AATSIPP_SRC_COVERED_CELLS_H

// Private to the library (not installed): heuristic support, the cells that obstacles resting
// for ever cover entirely, which the search's heuristic treats as walls from then on.

#include <cstdint>
#include <utility>
#include <vector>

#include "ObstacleIndex.h"

namespace ompl_aatsipp::detail
{
    /**
     * Replaces `covered` by the cells that an obstacle resting for ever covers entirely (a robot
     * anywhere in the cell would touch it, even without inflation), each with the time from which
     * it does: (cell index, time), one entry per cell with the earliest time, sorted by cell.
     */
    void permanentlyCoveredCells(const ObstacleIndex &index, std::vector<std::pair<std::uint32_t, double>> &covered);
}

#endif
