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
     * @brief The all-in-one writeAASippM() for many scenarios that share one grid and one list of
     * obstacles, such as the tasks of an instance set: the <dynamicobstacles> element is
     * rendered once, and each scenario's file is byte for byte what writeAASippM() writes for it
     * with those obstacles.
     */
    class SharedObstaclesXml
    {
    public:
        /** Renders the obstacles in the grid's cells (AA-SIPP-m's coordinates depend on its height and cell size). */
        SharedObstaclesXml(const Grid &grid, const std::vector<DynamicObstacle> &obstacles);
        /**
         * The document of `scenario` with the shared obstacles; std::invalid_argument when the
         * scenario has obstacles of its own (they would be dropped) or a grid of another height
         * or cell size (the obstacles would be misplaced).
         */
        std::string toXml(const Scenario &scenario) const;
        /** Writes toXml() to a file; FormatError when it cannot be written. */
        void write(const std::string &path, const Scenario &scenario) const;

    private:
        int height_;
        double cellSize_;
        std::string rendered_;  // the <dynamicobstacles> element, with the line break and indentation before it
    };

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
