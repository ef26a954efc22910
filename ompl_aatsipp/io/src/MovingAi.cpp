#include "ompl_aatsipp/io/MovingAi.h"

#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        std::vector<std::string> splitLines(const std::string &text)
        {
            std::vector<std::string> lines;
            std::istringstream in(text);
            for (std::string line; std::getline(in, line);)
            {
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                lines.push_back(line);
            }
            return lines;
        }

        /** "key value" of a header line, or empty strings. */
        std::pair<std::string, std::string> keyValue(const std::string &line)
        {
            std::istringstream in(line);
            std::string key, value, extra;
            in >> key >> value;
            if (in >> extra)
                return {};
            return {key, value};
        }
    }

    Grid readMovingAiMap(const std::string &path, double cellSize)
    {
        const std::vector<std::string> lines = splitLines(detail::readFile(path));
        const auto fail = [&](std::size_t line, const std::string &detail) {
            throw FormatError(path, std::to_string(line + 1), detail);
        };
        std::size_t i = 0;
        if (lines.empty() || keyValue(lines[0]) != std::make_pair(std::string("type"), std::string("octile")))
            fail(0, "expected 'type octile', got '" + (lines.empty() ? std::string() : lines[0]) + "'");

        int width = 0, height = 0;
        std::size_t heightLine = 0;
        for (i = 1; i < lines.size() && detail::trim(lines[i]) != "map"; ++i)
        {
            const auto [key, value] = keyValue(lines[i]);
            if (key != "height" && key != "width")
                fail(i, "expected 'height <rows>', 'width <columns>' or 'map', got '" + lines[i] + "'");
            const auto n = detail::parseInteger(value);
            if (!n || *n <= 0 || *n > std::numeric_limits<int>::max())
                fail(i, "'" + key + "' = '" + value + "' is not a positive integer");
            (key == "height" ? height : width) = static_cast<int>(*n);
            if (key == "height")
                heightLine = i;
        }
        if (i == lines.size())
            fail(lines.size() - 1, "no 'map' line: the header must end with 'map' before the rows");
        if (height == 0 || width == 0)
            fail(i, std::string("the header has no '") + (height == 0 ? "height" : "width") + "' line");

        // Check every row before allocating: a header claiming 2^31 x 2^31 cells over a few bytes
        // of rows must be a FormatError, not an allocation of exabytes.
        std::vector<std::size_t> rowLines;
        for (++i; i < lines.size(); ++i)
        {
            const std::string &line = lines[i];
            if (rowLines.size() == static_cast<std::size_t>(height))
            {
                if (!detail::trim(line).empty())
                    fail(i, "more map rows than height = " + std::to_string(height));
                continue;
            }
            if (line.size() != static_cast<std::size_t>(width))
                fail(i, "row " + std::to_string(rowLines.size()) + " has " + std::to_string(line.size()) +
                            " characters, expected width = " + std::to_string(width));
            for (int col = 0; col < width; ++col)
            {
                const char c = line[col];
                if (c == '\0' || std::strchr(".GS@OTW", c) == nullptr)
                    throw FormatError(path, std::to_string(i + 1) + ":" + std::to_string(col + 1),
                                      "character '" + detail::printable(c) +
                                          "' is not a MovingAI terrain ('.', 'G', 'S' free; '@', 'O', 'T', 'W' blocked)");
            }
            rowLines.push_back(i);
        }
        if (rowLines.size() != static_cast<std::size_t>(height))
            fail(heightLine, "height = " + std::to_string(height) + " but " + std::to_string(rowLines.size()) +
                                 " map rows follow");

        Grid grid(width, height, cellSize);
        for (int row = 0; row < height; ++row)
            for (int col = 0; col < width; ++col)
                grid.setBlocked({col, row}, std::strchr("@OTW", lines[rowLines[row]][col]) != nullptr);
        return grid;
    }

    void writeMovingAiMap(const std::string &path, const Grid &grid)
    {
        std::string text = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                           std::to_string(grid.width()) + "\nmap\n";
        for (int r = 0; r < grid.height(); ++r)
        {
            for (int c = 0; c < grid.width(); ++c)
                text += grid.isBlocked({c, r}) ? '@' : '.';
            text += '\n';
        }
        detail::writeFile(path, text);
    }
}
