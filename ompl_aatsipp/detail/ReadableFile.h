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
     * held whole in memory. Empty when it is a regular file within kMaxInputFileBytes; then
     * `size`, when given, holds its size in bytes (0 when the size could not be read).
     */
    inline std::optional<std::string> unreadableInputFile(const std::string &path, std::uintmax_t *size = nullptr)
    {
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(path, error);
        if (error || !std::filesystem::exists(status))
            return std::string("cannot open file");
        if (std::filesystem::is_directory(status))
            return std::string("is a directory, not a file");
        if (!std::filesystem::is_regular_file(status))
            return std::string("is not a regular file (a device, a pipe or a socket)");
        const std::uintmax_t bytes = std::filesystem::file_size(path, error);
        if (!error && bytes > kMaxInputFileBytes)
            return "the file has " + std::to_string(bytes) + " bytes, more than the " + std::to_string(kMaxInputFileBytes >> 20) +
                   " MiB the readers accept";
        if (size != nullptr)
            *size = error ? 0 : bytes;
        return std::nullopt;
    }
}

#endif
