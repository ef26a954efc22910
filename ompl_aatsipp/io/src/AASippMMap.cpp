#include <cstdint>
#include <string_view>
#include <vector>

#include "AASippMParts.h"
#include "Text.h"
#include "ompl_aatsipp/io/AASippM.h"

namespace ompl_aatsipp::io
{
    namespace detail
    {
        Grid readGrid(const XmlDocument &doc, const tinyxml2::XMLElement &map)
        {
            if (const char *type = map.Attribute("type"); type != nullptr && std::string_view(type) != "grid")
                doc.fail(map, "<map>: attribute 'type' = '" + std::string(type) + "' is not supported, expected 'grid'");
            const tinyxml2::XMLElement &g = doc.require(map, "grid");
            const Attributes a(doc, g, "<grid>");
            const int width = a.integer("width");
            const int height = a.integer("height");
            const double cellSize = a.number("cellsize", 1.0);
            if (width <= 0)
                a.failValue("width", "must be positive");
            if (height <= 0)
                a.failValue("height", "must be positive");
            if (cellSize <= 0.0)
                a.failValue("cellsize", "must be positive");

            // Cells are collected before the grid is allocated, so width and height claiming
            // billions of cells over a few bytes of rows are a FormatError, not an exhausted heap.
            std::vector<std::uint8_t> cells;
            int row = 0;
            for (const tinyxml2::XMLElement *r = g.FirstChildElement("row"); r != nullptr; r = r->NextSiblingElement("row"), ++row)
            {
                const std::string where = "row " + std::to_string(row);
                if (row >= height)
                    doc.fail(*r, "<grid> has more <row> elements than height = " + std::to_string(height));
                const std::string_view text = r->GetText() == nullptr ? "" : r->GetText();
                int col = 0;
                std::size_t i = 0;
                while (true)
                {
                    i = text.find_first_not_of(" \t\r\n", i);
                    if (i == std::string_view::npos)
                        break;
                    const std::size_t end = std::min(text.find_first_of(" \t\r\n", i), text.size());
                    const std::string_view token = text.substr(i, end - i);
                    i = end;
                    if (token != "0" && token != "1")
                        doc.fail(*r, where + ", column " + std::to_string(col) + ": '" + std::string(token) +
                                         "' is neither 0 nor 1");
                    if (col >= width)
                        doc.fail(*r, where + " has more cells than width = " + std::to_string(width));
                    cells.push_back(token == "1" ? 1 : 0);
                    ++col;
                }
                if (col != width)
                    doc.fail(*r, where + " has " + std::to_string(col) + " cells, expected width = " + std::to_string(width));
            }
            if (row != height)
                doc.fail(g, "<grid> has " + std::to_string(row) + " <row> elements, expected height = " +
                                std::to_string(height));

            Grid grid(width, height, cellSize);
            for (std::size_t k = 0; k < cells.size(); ++k)
                grid.setBlocked(grid.cellOf(k), cells[k] != 0);
            return grid;
        }
    }

    Grid readAASippMMap(const std::string &path)
    {
        const detail::XmlDocument doc(path);
        return detail::readGrid(doc, doc.require(doc.root(), "map"));
    }
}
