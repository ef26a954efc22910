#include "ompl_aatsipp/io/RosMap.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "Pgm.h"
#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/WriteFile.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        /** map_saver's values and thresholds, which the writer uses too. */
        constexpr unsigned kFreePixel = 254;
        constexpr unsigned kOccupiedPixel = 0;

        /** A resolution within this relative distance of the cell size (or of a whole fraction of it) is taken as equal. */
        constexpr double kResolutionTolerance = 1e-9;
        /** A yaw within this many radians of 0 counts as 0 (map savers write it from a quaternion). */
        constexpr double kYawTolerance = 1e-9;

        /** YAML's spellings of NaN and infinity (.nan, .inf, -.inf in their three cases). */
        bool isYamlNonFinite(std::string text)
        {
            if (!text.empty() && (text[0] == '-' || text[0] == '+'))
                text.erase(0, 1);
            return text == ".nan" || text == ".NaN" || text == ".NAN" || text == ".inf" || text == ".Inf" || text == ".INF";
        }

        class YamlFields
        {
        public:
            explicit YamlFields(const std::string &path) : path_(path)
            {
                try
                {
                    root_ = YAML::Load(detail::readFile(path));
                }
                catch (const YAML::Exception &e)
                {
                    throw FormatError(path, e.mark.is_null() ? "" : std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
                }
                if (!root_.IsMap())
                    throw FormatError(path, "", "expected a mapping of map_server keys (image, resolution, origin, negate, "
                                                "occupied_thresh, free_thresh, mode)");
            }

            [[noreturn]] void fail(const YAML::Node &node, const std::string &detail) const
            {
                throw FormatError(path_, node.Mark().is_null() ? "" : std::to_string(node.Mark().line + 1), detail);
            }

            std::optional<YAML::Node> find(const char *key) const
            {
                const YAML::Node n = root_[key];
                if (!n.IsDefined())
                    return std::nullopt;
                return n;
            }

            YAML::Node require(const char *key) const
            {
                const std::optional<YAML::Node> n = find(key);
                if (!n)
                    throw FormatError(path_, "", std::string("missing required key '") + key + "'");
                return *n;
            }

            std::string scalar(const YAML::Node &n, const std::string &key) const
            {
                if (!n.IsScalar())
                    fail(n, "'" + key + "' must be a single value, not a " + (n.IsSequence() ? "list" : n.IsMap() ? "mapping" : "null"));
                return n.Scalar();
            }

            double number(const YAML::Node &n, const std::string &key) const
            {
                const std::string text = scalar(n, key);
                const std::optional<double> v = detail::parseDouble(text);
                if (isYamlNonFinite(text))
                    fail(n, "'" + key + "' = '" + text + "' is not a finite number");
                if (!v)
                    fail(n, "'" + key + "' = '" + text + "' is not a number");
                if (!std::isfinite(*v))
                    fail(n, "'" + key + "' = '" + text + "' is not a finite number");
                return *v;
            }

            double threshold(const char *key) const
            {
                const YAML::Node n = require(key);
                const double v = number(n, key);
                if (v < 0.0 || v > 1.0)
                    fail(n, std::string("'") + key + "' = '" + n.Scalar() + "' must be between 0 and 1");
                return v;
            }

            const std::string &path() const { return path_; }

        private:
            std::string path_;
            YAML::Node root_;
        };

        struct ParsedYaml
        {
            RosMapYaml fields;
            int imageLine = 0;
            int resolutionLine = 0;
        };

        ParsedYaml readYaml(const YamlFields &y)
        {
            ParsedYaml out;
            RosMapYaml &m = out.fields;
            const YAML::Node image = y.require("image");
            m.image = y.scalar(image, "image");
            if (m.image.empty())
                y.fail(image, "'image' is empty; it names the PGM file, relative to this file's folder");
            out.imageLine = image.Mark().is_null() ? 0 : image.Mark().line + 1;

            const YAML::Node resolution = y.require("resolution");
            m.resolution = y.number(resolution, "resolution");
            out.resolutionLine = resolution.Mark().is_null() ? 0 : resolution.Mark().line + 1;
            if (m.resolution <= 0.0)
                y.fail(resolution, "'resolution' = '" + resolution.Scalar() + "' must be positive (metres per pixel)");

            const YAML::Node origin = y.require("origin");
            if (!origin.IsSequence() || origin.size() != 3)
                y.fail(origin, "'origin' must be a list of three numbers [x, y, yaw]");
            m.origin = {y.number(origin[0], "origin.x"), y.number(origin[1], "origin.y")};
            const double yaw = y.number(origin[2], "origin.yaw");
            if (std::abs(yaw) > kYawTolerance)
                y.fail(origin[2], "'origin.yaw' = '" + origin[2].Scalar() +
                                      "': a rotated map is not supported, the grid's rows run along x (yaw must be 0)");

            const YAML::Node negate = y.require("negate");
            const std::string n = y.scalar(negate, "negate");
            if (n == "0" || n == "false" || n == "False" || n == "FALSE")
                m.negate = false;
            else if (n == "1" || n == "true" || n == "True" || n == "TRUE")
                m.negate = true;
            else
                y.fail(negate, "'negate' = '" + n + "' must be 0 or 1");

            m.occupiedThresh = y.threshold("occupied_thresh");
            m.freeThresh = y.threshold("free_thresh");

            if (const std::optional<YAML::Node> mode = y.find("mode"))
            {
                const std::string s = y.scalar(*mode, "mode");
                if (s == "trinary")
                    m.mode = RosMapMode::Trinary;
                else if (s == "scale")
                    m.mode = RosMapMode::Scale;
                else if (s == "raw")
                    m.mode = RosMapMode::Raw;
                else
                    y.fail(*mode, "'mode' = '" + s + "' is not one of trinary, scale, raw");
            }
            if (m.freeThresh > m.occupiedThresh ||
                (m.mode == RosMapMode::Scale && m.freeThresh == m.occupiedThresh))
                y.fail(y.require("free_thresh"),
                       "'free_thresh' = " + detail::formatNumber(m.freeThresh) + " must be below 'occupied_thresh' = " +
                           detail::formatNumber(m.occupiedThresh) +
                           (m.mode == RosMapMode::Scale ? " (scale mode divides by their difference)" : ""));
            return out;
        }

        /**
         * The value map_server publishes for a sample, to the bit: the sample scaled to 8 bits
         * as SDL_image loads it, negated if asked, then the mode's rule. 0 is free, 100
         * occupied, -1 unknown.
         */
        int occupancyValue(unsigned sample, unsigned maxval, const RosMapYaml &m)
        {
            int color = static_cast<int>(maxval == 255 ? sample : sample * 255u / maxval);
            if (m.negate)
                color = 255 - color;
            if (m.mode == RosMapMode::Raw)
                return color;
            const double occ = (255 - color) / 255.0;
            if (occ > m.occupiedThresh)
                return 100;
            if (occ < m.freeThresh)
                return 0;
            if (m.mode == RosMapMode::Trinary)
                return -1;
            return static_cast<int>(99.0 * (occ - m.freeThresh) / (m.occupiedThresh - m.freeThresh));
        }

        /** Pixels along a cell's side: cellSize / resolution when it is a whole number, else a FormatError. */
        int pixelsPerCell(double resolution, double cellSize, const YamlFields &y, int line)
        {
            const double ratio = cellSize / resolution;
            const double k = std::round(ratio);
            if (k >= 1.0 && std::abs(ratio - k) <= kResolutionTolerance * ratio && k <= 1e6)
                return static_cast<int>(k);
            const std::string r = detail::formatNumber(resolution), c = detail::formatNumber(cellSize);
            throw FormatError(y.path(), line > 0 ? std::to_string(line) : "",
                              "'resolution' = " + r + " m does not fit the grid's " + c + " m cells: it must be " + c +
                                  " or " + c + "/k for a whole k (each cell then covers k x k pixels); " +
                                  (ratio < 1.0 ? "a coarser image would have to invent cells" : "resample the image first"));
        }
    }

    RosMap readRosMap(const std::string &yamlPath, double cellSize)
    {
        if (!(cellSize > 0.0) || !std::isfinite(cellSize))
            throw FormatError(yamlPath, "", "the grid's cell size must be a positive number of metres, got " +
                                                detail::formatNumber(cellSize));
        const YamlFields y(yamlPath);
        const ParsedYaml parsed = readYaml(y);
        RosMap map;
        map.yaml = parsed.fields;
        const RosMapYaml &m = map.yaml;

        // As map_server: a relative image path is taken from the YAML file's folder.
        const std::string imagePath = detail::siblingPath(yamlPath, m.image);
        std::error_code error;
        if (!std::filesystem::exists(imagePath, error))
            throw FormatError(yamlPath, parsed.imageLine > 0 ? std::to_string(parsed.imageLine) : "",
                              "'image' = '" + m.image + "': no such file '" + imagePath +
                                  "' (a relative path is taken from this file's folder)");
        const int k = pixelsPerCell(m.resolution, cellSize, y, parsed.resolutionLine);
        const detail::GrayImage image = detail::parsePgm(detail::readFile(imagePath), imagePath);
        map.imageWidth = image.width;
        map.imageHeight = image.height;
        map.pixelsPerCell = k;

        // Cells are counted from the lower-left pixel, the origin; a cell that reaches past the
        // top or right edge covers pixels that are not in the image, which are not known free.
        const int width = (image.width - 1) / k + 1;
        const int height = (image.height - 1) / k + 1;
        Grid grid(width, height, cellSize);
        std::vector<std::uint8_t> free(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 1);
        for (int y0 = 0; y0 < height * k; ++y0)  // pixel row from the bottom
            for (int x = 0; x < width * k; ++x)
            {
                const std::size_t cell = static_cast<std::size_t>(height - 1 - y0 / k) * width + static_cast<std::size_t>(x / k);
                if (x >= image.width || y0 >= image.height)
                {
                    free[cell] = 0;
                    continue;
                }
                const std::size_t pixel = static_cast<std::size_t>(image.height - 1 - y0) * image.width + static_cast<std::size_t>(x);
                if (occupancyValue(image.samples[pixel], image.maxval, m) != 0)
                    free[cell] = 0;
            }
        for (std::size_t i = 0; i < free.size(); ++i)
            grid.setBlocked(grid.cellOf(i), free[i] == 0);
        map.grid = std::move(grid);
        return map;
    }

    void writeRosMap(const std::string &yamlPath, const Grid &grid, Point2 origin)
    {
        if (!std::isfinite(origin.x) || !std::isfinite(origin.y))
            throw WriteError(yamlPath, "the origin (" + detail::formatNumber(origin.x) + ", " +
                                           detail::formatNumber(origin.y) + ") is not finite");
        const std::filesystem::path yaml(yamlPath);
        const std::string imageName = yaml.stem().string() + ".pgm";
        const std::string imagePath = (yaml.parent_path() / imageName).string();

        detail::GrayImage image;
        image.width = grid.width();
        image.height = grid.height();
        image.samples.reserve(grid.numCells());
        for (std::size_t i = 0; i < grid.numCells(); ++i)
            image.samples.push_back(static_cast<std::uint16_t>(grid.isBlocked(grid.cellOf(i)) ? kOccupiedPixel : kFreePixel));
        writeFileAtomically(imagePath, detail::formatPgm(image));

        YAML::Emitter out;
        out << YAML::BeginMap;
        out << YAML::Key << "image" << YAML::Value << imageName;
        out << YAML::Key << "mode" << YAML::Value << "trinary";
        out << YAML::Key << "resolution" << YAML::Value << detail::formatNumber(grid.cellSize());
        out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << detail::formatNumber(origin.x)
            << detail::formatNumber(origin.y) << "0" << YAML::EndSeq;
        out << YAML::Key << "negate" << YAML::Value << 0;
        out << YAML::Key << "occupied_thresh" << YAML::Value << "0.65";
        out << YAML::Key << "free_thresh" << YAML::Value << "0.196";
        out << YAML::EndMap;
        writeFileAtomically(yamlPath, std::string(out.c_str()) + "\n");
    }
}
