#include "ompl_aatsipp/io/MapFile.h"

#include "Text.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/MovingAi.h"
#include "ompl_aatsipp/io/RosMap.h"

namespace ompl_aatsipp::io
{
    Grid readMapFile(const std::string &path, std::optional<double> cellSize)
    {
        const std::string ext = detail::extensionOf(path);
        if (ext == ".map")
            return readMovingAiMap(path, cellSize.value_or(1.0));
        if (ext == ".yaml" || ext == ".yml")
            return readRosMap(path, cellSize.value_or(1.0)).grid;
        if (ext == ".xml")
        {
            const Grid g = readAASippMMap(path);
            if (!cellSize || *cellSize == g.cellSize())
                return g;
            Grid out(g.width(), g.height(), *cellSize);
            for (std::size_t i = 0; i < g.numCells(); ++i)
                out.setBlocked(g.cellOf(i), g.isBlocked(g.cellOf(i)));
            return out;
        }
        throw FormatError(path, "", "unknown map file extension '" + ext +
                                        "', expected .map (MovingAI), .xml (AA-SIPP-m) or .yaml (ROS map_server)");
    }
}
