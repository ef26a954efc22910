#ifndef OMPL_AATSIPP_IO_SRC_PGM_H
#define OMPL_AATSIPP_IO_SRC_PGM_H

#include <cstdint>
#include <string>
#include <vector>

// Netpbm's grey-map format, as map_server's images use it; not installed.
namespace ompl_aatsipp::io::detail
{
    /** A grey image: samples 0..maxval, row-major, row 0 at the top. */
    struct GrayImage
    {
        int width = 0;
        int height = 0;
        unsigned maxval = 255;
        std::vector<std::uint16_t> samples;
    };

    /**
     * The PGM image held in `bytes` (P5 binary with 1- or 2-byte samples, or P2 ASCII; '#'
     * comments in the header). FormatError naming `path` and the line for a bad magic number
     * (other image kinds are named), a width, height or maxval out of range, a truncated raster,
     * data past the raster, or a sample above maxval.
     */
    GrayImage parsePgm(const std::string &bytes, const std::string &path);

    /** The image as a P5 PGM; maxval must be at most 255. */
    std::string formatPgm(const GrayImage &image);
}

#endif
