#ifndef OMPL_AATSIPP_IO_SRC_TEXT_H
#define OMPL_AATSIPP_IO_SRC_TEXT_H

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

// Helpers shared by the readers and writers of every format; not installed.
namespace ompl_aatsipp::io::detail
{
    constexpr double kPi = 3.14159265358979323846;

    /** Largest file the readers accept, bytes. */
    constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{64} << 20;

    /**
     * Whole file as text, without a UTF-8 byte-order mark. FormatError when it cannot be read,
     * is a directory or not a regular file, is larger than kMaxFileBytes, or starts with a
     * UTF-16 or UTF-32 byte-order mark.
     */
    std::string readFile(const std::string &path);
    /** The text without a leading UTF-8 byte-order mark; FormatError naming `path` for a UTF-16 or UTF-32 one. */
    std::string withoutByteOrderMark(std::string text, const std::string &path);
    /** writeFileAtomically(). */
    void writeFile(const std::string &path, const std::string &text);

    std::string_view trim(std::string_view s);
    /** The number spelled by the whole of s (surrounding blanks allowed), locale-independent; may be inf or nan. */
    std::optional<double> parseDouble(std::string_view s);
    /** parseDouble's number when it is finite, else none (also for nan and inf). */
    std::optional<double> parseFiniteDouble(std::string_view s);
    std::optional<long long> parseInteger(std::string_view s);

    /** The character itself when printable ASCII, else an escape like \x00, so a message never carries raw control bytes. */
    std::string printable(char c);

    /** Shortest decimal spelling that reads back as the same double. */
    std::string formatNumber(double v);

    double degreesToRadians(double deg);
    /** Degrees in [0, 360), as AA-SIPP-m writes headings; values within 1e-9 of an integer are snapped to it. */
    double radiansToDegrees(double rad);

    /** Lower-case extension including the dot (".json"), or empty. */
    std::string extensionOf(const std::string &path);
    /** A path relative to the directory of another file; absolute paths are kept. */
    std::string siblingPath(const std::string &ofFile, const std::string &relative);
    /** File name without directory and extension. */
    std::string stemOf(const std::string &path);
}

#endif
