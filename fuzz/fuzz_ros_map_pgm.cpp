// ROS map images: readRosMap of a fixed map_server YAML naming any bytes as its PGM must give a
// grid of the image's size or a FormatError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>

#include "FuzzInput.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/RosMap.h"

using namespace ompl_aatsipp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::string image = fuzz::inputFile(data, size, ".pgm");
    const std::string yaml = image + ".yaml";
    static const bool written = [&] {
        std::ofstream(yaml) << "image: " << image << "\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                            << "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n";
        return true;
    }();
    (void)written;
    try
    {
        const io::RosMap map = io::readRosMap(yaml, 1.0);
        // Two pixels per cell side, counted from the lower-left: every cell covers at least one pixel.
        if (map.grid.width() != (map.imageWidth + 1) / 2 || map.grid.height() != (map.imageHeight + 1) / 2 ||
            map.grid.numCells() > size)
            std::abort();
    }
    catch (const io::FormatError &)
    {
    }
    return 0;
}
