#include "Text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_aatsipp/detail/ReadableFile.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/WriteFile.h"

namespace ompl_aatsipp::io::detail
{
    static_assert(kMaxFileBytes == ompl_aatsipp::detail::kMaxInputFileBytes, "one size cap for every reader");

    std::string readFile(const std::string &path)
    {
        std::uintmax_t size = 0;
        if (const auto problem = ompl_aatsipp::detail::unreadableInputFile(path, &size))
            throw FormatError(path, "", *problem);
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw FormatError(path, "", "cannot open file");
        // Read at most one byte past the cap, in case the file grows while it is read.
        std::string text(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kMaxFileBytes)), '\0');
        in.read(text.data(), static_cast<std::streamsize>(text.size()));
        text.resize(static_cast<std::size_t>(in.gcount()));
        if (in.bad())
            throw FormatError(path, "", "cannot read file");
        if (in)
        {
            char more[4096];
            while (in.read(more, sizeof more), in.gcount() > 0)
            {
                text.append(more, static_cast<std::size_t>(in.gcount()));
                if (text.size() > kMaxFileBytes)
                    throw FormatError(path, "", "the file has more than the " + std::to_string(kMaxFileBytes >> 20) +
                                                    " MiB the readers accept");
            }
            if (in.bad())
                throw FormatError(path, "", "cannot read file");
        }
        return withoutByteOrderMark(text, path);
    }

    std::string withoutByteOrderMark(std::string text, const std::string &path)
    {
        // Every format is read as UTF-8: its byte-order mark is skipped, a UTF-16 or UTF-32 one refused.
        if (text.rfind("\xEF\xBB\xBF", 0) == 0)
            return text.substr(3);
        if (text.rfind(std::string("\xFF\xFE", 2), 0) == 0 || text.rfind(std::string("\xFE\xFF", 2), 0) == 0 ||
            text.rfind(std::string("\x00\x00\xFE\xFF", 4), 0) == 0)
            throw FormatError(path, "", "the file starts with a UTF-16 or UTF-32 byte-order mark; save it as UTF-8");
        return text;
    }

    void writeFile(const std::string &path, const std::string &text) { writeFileAtomically(path, text); }

    std::string_view trim(std::string_view s)
    {
        const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
        while (!s.empty() && blank(s.front()))
            s.remove_prefix(1);
        while (!s.empty() && blank(s.back()))
            s.remove_suffix(1);
        return s;
    }

    std::optional<double> parseDouble(std::string_view s)
    {
        s = trim(s);
        // from_chars rejects a leading '+', which hand-written files sometimes carry.
        if (s.size() > 1 && s.front() == '+' && s[1] != '-')
            s.remove_prefix(1);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size())
            return std::nullopt;
        return v;
    }

    std::optional<double> parseFiniteDouble(std::string_view s)
    {
        const auto v = parseDouble(s);
        return v && std::isfinite(*v) ? v : std::nullopt;
    }

    std::optional<long long> parseInteger(std::string_view s)
    {
        s = trim(s);
        if (s.size() > 1 && s.front() == '+' && s[1] != '-')
            s.remove_prefix(1);
        long long v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size())
            return std::nullopt;
        return v;
    }

    std::string printable(char c)
    {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7f)
            return std::string(1, c);
        static const char *hex = "0123456789abcdef";
        return std::string("\\x") + hex[u >> 4] + hex[u & 15];
    }

    std::string formatNumber(double v)
    {
        std::array<char, 64> buf{};
        const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
        return ec == std::errc() ? std::string(buf.data(), end) : std::string("nan");
    }

    double degreesToRadians(double deg)
    {
        // Wrap in degrees so that 180 gives exactly +pi rather than a rounded value past it.
        deg = std::fmod(deg, 360.0);
        if (deg > 180.0)
            deg -= 360.0;
        else if (deg <= -180.0)
            deg += 360.0;
        return deg == 180.0 ? kPi : deg * kPi / 180.0;
    }

    double radiansToDegrees(double rad)
    {
        double deg = std::fmod(rad * 180.0 / kPi, 360.0);
        if (deg < 0.0)
            deg += 360.0;
        if (std::abs(deg - std::round(deg)) < 1e-9)
            deg = std::round(deg);
        return deg >= 360.0 ? deg - 360.0 : deg;
    }

    std::string extensionOf(const std::string &path)
    {
        std::string ext = std::filesystem::path(path).extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return ext;
    }

    std::string siblingPath(const std::string &ofFile, const std::string &relative)
    {
        const std::filesystem::path rel(relative);
        if (rel.is_absolute())
            return relative;
        return (std::filesystem::path(ofFile).parent_path() / rel).string();
    }

    std::string stemOf(const std::string &path) { return std::filesystem::path(path).stem().string(); }
}
