// MovingAI maps: readMovingAiMap on any bytes must give a grid of the declared size or a FormatError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "FuzzInput.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/MovingAi.h"

using namespace ompl_aatsipp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::string path = fuzz::inputFile(data, size, ".map");
    try
    {
        const Grid grid = io::readMovingAiMap(path, 0.5);
        // Every cell was read from the file, so the grid cannot hold more cells than it has bytes.
        if (grid.numCells() > size || grid.numBlocked() > grid.numCells())
            std::abort();
    }
    catch (const io::FormatError &)
    {
    }
    return 0;
}
