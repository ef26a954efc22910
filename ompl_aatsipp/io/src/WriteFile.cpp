#include "ompl_aatsipp/io/WriteFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ompl_aatsipp::io
{
    WriteError::WriteError(std::string file, const std::string &reason)
      : FormatError(std::move(file), "", "cannot write file: " + reason)
    {
    }

    namespace
    {
        /** Writes every byte to fd; the errno of the failure, or 0. */
        int writeAll(int fd, const std::string &text)
        {
            const char *p = text.data();
            std::size_t left = text.size();
            while (left > 0)
            {
                const ssize_t n = ::write(fd, p, left);
                if (n < 0 && errno == EINTR)
                    continue;
                if (n <= 0)
                    return n < 0 ? errno : EIO;
                p += n;
                left -= static_cast<std::size_t>(n);
            }
            return 0;
        }

        /** Writes a device or a pipe in place. */
        void writeInPlace(const std::string &path, const std::string &text)
        {
            const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
            if (fd < 0)
                throw WriteError(path, std::strerror(errno));
            const int error = writeAll(fd, text);
            const int closed = ::close(fd) == 0 ? 0 : errno;
            if (error != 0 || closed != 0)
                throw WriteError(path, std::strerror(error != 0 ? error : closed));
        }
    }

    void writeFileAtomically(const std::string &path, const std::string &text)
    {
        namespace fs = std::filesystem;
        std::error_code ignored;
        const fs::file_status status = fs::status(path, ignored);
        if (fs::is_directory(status))
            throw WriteError(path, "it is a directory");
        if (fs::exists(status) && !fs::is_regular_file(status))
            return writeInPlace(path, text);

        const fs::path target(path);
        const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
        const std::string pattern = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
        std::vector<char> temporary(pattern.begin(), pattern.end());
        temporary.push_back('\0');
        const int fd = ::mkstemp(temporary.data());
        if (fd < 0)
            throw WriteError(path, std::string("cannot create a temporary file in ") + folder.string() + ": " +
                                       std::strerror(errno));
        // mkstemp creates the file for its owner only; an output gets what the umask allows.
        const mode_t mask = ::umask(0);
        ::umask(mask);
        int error = ::fchmod(fd, 0666 & ~mask) == 0 ? 0 : errno;
        if (error == 0)
            error = writeAll(fd, text);
        if (::close(fd) != 0 && error == 0)
            error = errno;
        if (error == 0 && ::rename(temporary.data(), path.c_str()) != 0)
            error = errno;
        if (error != 0)
        {
            ::unlink(temporary.data());
            throw WriteError(path, std::strerror(error));
        }
    }
}
