#ifndef OMPL_AATSIPP_IO_WRITE_FILE_H
#define OMPL_AATSIPP_IO_WRITE_FILE_H

#include <string>

#include "ompl_aatsipp/io/FormatError.h"

namespace ompl_aatsipp::io
{
    /** @brief Thrown when an output file cannot be written; the message names the file and the system's reason. */
    class WriteError : public FormatError
    {
    public:
        WriteError(std::string file, const std::string &reason);
    };

    /**
     * @brief Replaces the file at `path` with `text`, or leaves it as it was: the text goes to a
     * temporary file in the same folder, which is renamed over `path` once every byte is written
     * and closed. A device or a pipe (/dev/null, /dev/full) is written in place, never replaced.
     * Throws WriteError naming `path` on any failure (a full disk, a folder that cannot be
     * written, `path` being a directory). Every writer of this module writes through it.
     */
    void writeFileAtomically(const std::string &path, const std::string &text);
}

#endif
