#ifndef OMPL_AATSIPP_RENDER_SRC_SVG_H
#define OMPL_AATSIPP_RENDER_SRC_SVG_H

#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

// Helpers shared by the animation and the figures; not installed.
namespace ompl_aatsipp::render::detail
{
    /** Shortest decimal text of v with at most `decimals` digits after the point ("-0" becomes "0"). */
    std::string num(double v, int decimals = 3);
    /** Text escaped for HTML/SVG element content and attribute values. */
    std::string escapeXml(const std::string &text);
    /** Text as a JSON string literal, safe inside a <script> element. */
    std::string jsonString(const std::string &text);

    /** The map in scene coordinates (metres, y down from the top edge): blocked cells merged into row runs, the border. */
    std::string gridSvg(const Grid &grid);
    /** Workspace y (up) to scene y (down). */
    inline double sceneY(const Grid &grid, double y) { return grid.height() * grid.cellSize() - y; }

    /** "x1,y1 x2,y2 ..." in scene coordinates. */
    std::string points(const Grid &grid, const std::vector<Point2> &pts);

    /** Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `target` of them. */
    std::vector<double> niceTicks(double lo, double hi, int target = 6);
}

#endif
