#ifndef OMPL_AATSIPP_IO_AASIPPM_WRITER_H
#define OMPL_AATSIPP_IO_AASIPPM_WRITER_H

#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/PlanMetadata.h"

namespace ompl_aatsipp::io
{
    /**
     * @brief Writes a scenario as one AA-SIPP-m file (<agents> with the robot as agent "0",
     * <map>, <algorithm>, <options>, <dynamicobstacles>) so AA-SIPP-m can plan the same instance.
     *
     * Quantities are written in cells, degrees and time units, so AA-SIPP-m needs no cell size;
     * a cell size other than 1 is still recorded as <grid cellsize="..."> for readAASippM().
     * Each obstacle waypoint pair becomes a <section> (a single waypoint a zero-length one).
     * Throws FormatError when the file cannot be written.
     */
    void writeAASippM(const std::string &allInOnePath, const Scenario &scenario);
    /** @brief Writes the split files: map and task are required, config and obstacles are written when named. */
    void writeAASippM(const AASippMFiles &files, const Scenario &scenario);

    /**
     * @brief Writes AA-SIPP-m's log format: a <summary> and, per agent, a <path> whose <section>s
     * are the plan's consecutive waypoint pairs. An empty plan is written as pathfound="false";
     * metadata (empty, or one per agent) supplies each path's runtime. Headings are the plans'
     * true yaw (AA-SIPP-m's own logs mirror some, see docs/file-formats.md).
     */
    void writeAASippMLog(const std::string &path, const Grid &grid, const std::vector<AASippMAgent> &agents,
                         const std::vector<Plan> &plans, const std::vector<PlanMetadata> &metadata = {});
}

#endif
