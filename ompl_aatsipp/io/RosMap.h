#ifndef OMPL_AATSIPP_IO_ROS_MAP_H
#define OMPL_AATSIPP_IO_ROS_MAP_H

#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /** @brief How map_server turns a pixel into an occupancy value (the YAML's `mode`). */
    enum class RosMapMode
    {
        Trinary,  ///< occupied (100), free (0) or unknown (-1) by the thresholds
        Scale,    ///< between the thresholds, 99 * (p - free_thresh) / (occupied_thresh - free_thresh)
        Raw       ///< the (negated) pixel value itself
    };

    /** @brief The fields of a map_server YAML file, as read. */
    struct RosMapYaml
    {
        std::string image;            ///< the image path as written, relative to the YAML file's folder
        double resolution = 1.0;      ///< m per pixel
        Point2 origin;                ///< m: the lower-left pixel's lower-left corner in the map frame
        bool negate = false;          ///< white is occupied, black free
        double occupiedThresh = 0.65; ///< a pixel whose occupancy p exceeds it is occupied
        double freeThresh = 0.196;    ///< a pixel whose occupancy p is below it is free
        RosMapMode mode = RosMapMode::Trinary;
    };

    /** @brief A ROS occupancy map as a planning grid. */
    struct RosMap
    {
        Grid grid;         ///< the grid, row 0 at the top; its lower-left corner is at `yaml.origin`
        RosMapYaml yaml;   ///< the YAML's fields
        int imageWidth = 0, imageHeight = 0;  ///< pixels
        int pixelsPerCell = 1;                ///< pixels along each side of a grid cell
    };

    /**
     * @brief Reads a map_server map: its YAML file and the PGM image it names (P5 binary or P2
     * ASCII, relative to the YAML's folder), with map_server's semantics (layout in
     * docs/file-formats.md).
     *
     * A grid cell is free when map_server would publish 0 (free) for every pixel it covers;
     * occupied, unknown and, in scale and raw mode, every non-zero value block it. The image's
     * resolution must be `cellSize` or finer by a whole factor k: each cell then covers k x k
     * pixels, counted from the lower-left corner (the origin), and cells that reach past the
     * top or right edge of the image are blocked. Throws FormatError naming the YAML file and
     * the key, or the image and the problem: a missing, negative or non-finite value, a
     * rotated origin (yaw other than 0), an unknown mode, a missing image, an image that is not
     * a well-formed PGM.
     */
    RosMap readRosMap(const std::string &yamlPath, double cellSize = 1.0);

    /**
     * @brief Writes the grid as a map_server map: `yamlPath` and, beside it, an 8-bit P5 PGM
     * named after it (map.yaml -> map.pgm), one pixel per cell, free 254 and blocked 0 as
     * map_saver writes them, trinary mode with map_saver's thresholds (0.65, 0.196). Both
     * files are written atomically, the image first. Reading it back gives the same grid.
     */
    void writeRosMap(const std::string &yamlPath, const Grid &grid, Point2 origin = {});
}

#endif
