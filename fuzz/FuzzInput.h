#ifndef OMPL_AATSIPP_FUZZ_FUZZ_INPUT_H
#define OMPL_AATSIPP_FUZZ_FUZZ_INPUT_H

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <unistd.h>

// Shared by the fuzz targets: the readers take paths, so each input goes through a file of the
// process's own (one per extension, rewritten for every input).
namespace ompl_aatsipp::fuzz
{
    inline std::string inputFile(const uint8_t *data, std::size_t size, const std::string &extension)
    {
        const std::string path = "/tmp/ompl_aatsipp_fuzz_" + std::to_string(::getpid()) + extension;
        std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char *>(data),
                                                                       static_cast<std::streamsize>(size));
        return path;
    }
}

#endif
