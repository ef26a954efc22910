#ifndef OMPL_AATSIPP_DETAIL_READABLE_FILE_H
#define OMPL_AATSIPP_DETAIL_READABLE_FILE_H

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace ompl_aatsipp::detail
{
    /** The largest input file a reader takes whole into memory. */
    constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;

    /**
     * Why `path` cannot be read as an input file, checked before it is opened: a directory
     * would read as empty, a device (/dev/zero) or a pipe without end, and a huge file would be
     * held whole in memory. Empty when it is a regular file within kMaxInputFileBytes.
     */
    inline std::optional<std::string> unreadableInputFile(const std::string &path)
    {
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(path, error);
        if (error || !std::filesystem::exists(status))
            return std::string("cannot open file");
        if (std::filesystem::is_directory(status))
            return std::string("is a directory, not a file");
        if (!std::filesystem::is_regular_file(status))
            return std::string("is not a regular file (a device, a pipe or a socket)");
        const std::uintmax_t size = std::filesystem::file_size(path, error);
        if (!error && size > kMaxInputFileBytes)
            return "the file has " + std::to_string(size) + " bytes, more than the " + std::to_string(kMaxInputFileBytes >> 20) +
                   " MiB the readers accept";
        return std::nullopt;
    }
}

#endif
