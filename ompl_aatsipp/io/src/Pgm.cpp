#include "Pgm.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"

namespace ompl_aatsipp::io::detail
{
    namespace
    {
        bool isBlank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
        bool isDigit(char c) { return c >= '0' && c <= '9'; }

        /** What kind of file starts with these bytes, when it is a known image that is not a PGM. */
        std::string otherImageKind(const std::string &bytes)
        {
            if (bytes.rfind("\x89PNG", 0) == 0)
                return "a PNG image";
            if (bytes.rfind("\xFF\xD8\xFF", 0) == 0)
                return "a JPEG image";
            if (bytes.rfind("BM", 0) == 0)
                return "a BMP image";
            if (bytes.rfind("GIF8", 0) == 0)
                return "a GIF image";
            if (bytes.rfind("II*", 0) == 0 || bytes.rfind("MM", 0) == 0)
                return "a TIFF image";
            if (bytes.size() >= 2 && bytes[0] == 'P')
            {
                switch (bytes[1])
                {
                    case '1':
                    case '4':
                        return "a PBM (bitmap) image";
                    case '3':
                    case '6':
                        return "a PPM (colour) image";
                    case '7':
                        return "a PAM image";
                }
            }
            return "";
        }

        class Reader
        {
        public:
            Reader(const std::string &bytes, const std::string &path) : bytes_(bytes), path_(path) {}

            [[noreturn]] void fail(const std::string &detail) const { failAt(pos_, detail); }
            [[noreturn]] void failAt(std::size_t at, const std::string &detail) const
            {
                const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                                 bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(std::min(at, bytes_.size())), '\n'));
                throw FormatError(path_, std::to_string(line), detail);
            }

            /** Skips blanks and '#' comments (to the end of their line). */
            void skipBlanks()
            {
                while (pos_ < bytes_.size())
                {
                    if (isBlank(bytes_[pos_]))
                        ++pos_;
                    else if (bytes_[pos_] == '#')
                        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r')
                            ++pos_;
                    else
                        break;
                }
            }

            /** The next blank-separated token (empty at the end). */
            std::string token()
            {
                skipBlanks();
                const std::size_t start = pos_;
                while (pos_ < bytes_.size() && !isBlank(bytes_[pos_]) && bytes_[pos_] != '#')
                    ++pos_;
                return bytes_.substr(start, pos_ - start);
            }

            /** A header value: a decimal integer in [low, high]. */
            unsigned long headerValue(const char *name, unsigned long low, unsigned long high, const std::string &range)
            {
                const std::size_t at = (skipBlanks(), pos_);
                const std::string t = token();
                if (t.empty())
                    failAt(at, std::string("the header ends before the ") + name);
                const bool digits = std::all_of(t.begin(), t.end(), isDigit);
                const auto v = digits ? parseInteger(t) : std::nullopt;
                if (!v || *v < 0 || static_cast<unsigned long long>(*v) < low || static_cast<unsigned long long>(*v) > high)
                    failAt(at, std::string("PGM ") + name + " = '" + printableText(t) + "' must be " + range);
                return static_cast<unsigned long>(*v);
            }

            static std::string printableText(const std::string &t)
            {
                std::string out;
                for (char c : t.substr(0, 32))
                    out += printable(c);
                return t.size() > 32 ? out + "..." : out;
            }

            const std::string &bytes_;
            const std::string &path_;
            std::size_t pos_ = 0;
        };
    }

    GrayImage parsePgm(const std::string &bytes, const std::string &path)
    {
        Reader r(bytes, path);
        const std::string magic = bytes.substr(0, 2);
        if (magic != "P5" && magic != "P2")
        {
            const std::string kind = otherImageKind(bytes);
            if (!kind.empty())
            {
                const std::filesystem::path file(path);
                const std::string pgm = file.stem().string() + ".pgm";
                r.failAt(0, "is " + kind + "; only PGM grey maps (P5 binary or P2 ASCII) are read: convert it, e.g. 'convert " +
                                file.filename().string() + " " + pgm + "' (ImageMagick), and name " + pgm + " in 'image'");
            }
            r.failAt(0, "expected a PGM image, magic number 'P5' (binary) or 'P2' (ASCII), got '" +
                            Reader::printableText(magic) + "'");
        }
        r.pos_ = 2;
        if (r.pos_ < bytes.size() && !isBlank(bytes[r.pos_]) && bytes[r.pos_] != '#')
            r.fail("expected a blank after the magic number '" + magic + "'");
        constexpr auto kMaxSide = static_cast<unsigned long>(std::numeric_limits<int>::max());
        GrayImage image;
        image.width = static_cast<int>(r.headerValue("width", 1, kMaxSide, "a positive integer"));
        image.height = static_cast<int>(r.headerValue("height", 1, kMaxSide, "a positive integer"));
        image.maxval = static_cast<unsigned>(r.headerValue("maxval", 1, 65535, "1..65535"));
        const auto count = static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
        const std::string size = "width " + std::to_string(image.width) + " x height " + std::to_string(image.height);

        if (magic == "P5")
        {
            // Exactly one blank separates maxval from the raster, whose bytes may be anything.
            if (r.pos_ >= bytes.size() || !isBlank(bytes[r.pos_]))
                r.fail("expected one blank after maxval, then the raster");
            ++r.pos_;
            const std::uint64_t bytesPerSample = image.maxval > 255 ? 2 : 1;
            const std::uint64_t need = count * bytesPerSample;
            const std::uint64_t have = bytes.size() - r.pos_;
            if (have < need)
                r.fail("the P5 raster ends after " + std::to_string(have) + " of its " + std::to_string(need) + " bytes (" +
                       size + " x " + std::to_string(bytesPerSample) + " byte" + (bytesPerSample == 1 ? "" : "s") + ")");
            const std::size_t end = r.pos_ + static_cast<std::size_t>(need);
            if (std::any_of(bytes.begin() + static_cast<std::ptrdiff_t>(end), bytes.end(), [](char c) { return !isBlank(c); }))
                r.failAt(end, std::to_string(bytes.size() - end) + " bytes follow the raster of " + size +
                                  ": the size does not match the data");
            image.samples.resize(static_cast<std::size_t>(count));
            for (std::size_t i = 0; i < image.samples.size(); ++i)
            {
                const auto *p = reinterpret_cast<const unsigned char *>(bytes.data() + r.pos_ + i * bytesPerSample);
                const unsigned v = bytesPerSample == 2 ? (unsigned{p[0]} << 8) | p[1] : p[0];
                if (v > image.maxval)
                    r.failAt(r.pos_, "sample at row " + std::to_string(i / image.width) + ", column " +
                                         std::to_string(i % image.width) + " = " + std::to_string(v) +
                                         " exceeds maxval = " + std::to_string(image.maxval));
                image.samples[i] = static_cast<std::uint16_t>(v);
            }
            return image;
        }

        // P2: the samples are blank-separated decimal numbers; the vector grows with the data
        // rather than with the header's claim.
        while (true)
        {
            const std::size_t at = (r.skipBlanks(), r.pos_);
            const std::string t = r.token();
            if (t.empty())
                break;
            const std::uint64_t i = image.samples.size();
            if (i == count)
                r.failAt(at, "more than the " + std::to_string(count) + " samples of " + size +
                                 ": the size does not match the data");
            const std::string where = "sample at row " + std::to_string(i / image.width) + ", column " +
                                      std::to_string(i % image.width);
            const auto v = std::all_of(t.begin(), t.end(), isDigit) ? parseInteger(t) : std::nullopt;
            if (!v)
                r.failAt(at, where + " = '" + Reader::printableText(t) + "' is not a non-negative integer");
            if (*v > static_cast<long long>(image.maxval))
                r.failAt(at, where + " = " + t + " exceeds maxval = " + std::to_string(image.maxval));
            image.samples.push_back(static_cast<std::uint16_t>(*v));
        }
        if (image.samples.size() != count)
            r.fail("the P2 raster ends after " + std::to_string(image.samples.size()) + " of its " + std::to_string(count) +
                   " samples (" + size + ")");
        return image;
    }

    std::string formatPgm(const GrayImage &image)
    {
        std::string out = "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n" +
                          std::to_string(image.maxval) + "\n";
        out.reserve(out.size() + image.samples.size());
        for (const std::uint16_t v : image.samples)
            out += static_cast<char>(static_cast<unsigned char>(v));
        return out;
    }
}
