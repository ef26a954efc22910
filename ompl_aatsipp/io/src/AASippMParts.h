#ifndef OMPL_AATSIPP_IO_SRC_AASIPPM_PARTS_H
#define OMPL_AATSIPP_IO_SRC_AASIPPM_PARTS_H

#include <string>
#include <vector>

#include "XmlDocument.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/Scenario.h"

// The pieces of the AA-SIPP-m reader that several elements share.
namespace ompl_aatsipp::io::detail
{
    /** Centre of the (possibly fractional) cell (x = column, y = row from the top) in metres. */
    inline Point2 cellToMetres(const Grid &grid, double x, double y)
    {
        return {(x + 0.5) * grid.cellSize(), (grid.height() - y - 0.5) * grid.cellSize()};
    }

    /** The <grid> of a <map> element. */
    Grid readGrid(const XmlDocument &doc, const tinyxml2::XMLElement &map);

    /**
     * The <section> children of parent as waypoints at cumulative times from t = 0. Sections
     * must chain; owner ("obstacle 1") prefixes error messages. A waypoint's yaw is the
     * section's heading if given, else its direction of travel, else the previous yaw (0 at
     * the start); a start.heading that differs from the previous yaw adds an instantaneous turn.
     */
    std::vector<TimedPose> readSections(const XmlDocument &doc, const tinyxml2::XMLElement &parent, const Grid &grid,
                                        const std::string &owner);

    /** An all-in-one AA-SIPP-m file already parsed as doc (named by path's stem). */
    AASippMInstance readAASippM(const XmlDocument &doc, const std::string &path);
}

#endif
