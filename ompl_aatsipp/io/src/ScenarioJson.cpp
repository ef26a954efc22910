#include "ompl_aatsipp/io/ScenarioJson.h"

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "JsonNode.h"
#include "Text.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/MapFile.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        using detail::Json;
        using detail::JsonNode;

        double finite(double v, const std::string &field) { return detail::finiteForJson(v, field); }

        Json cellJson(Cell c) { return Json{{"col", c.col}, {"row", c.row}}; }

        Cell readCell(const JsonNode &n)
        {
            n.allowOnly({"col", "row"});
            return {n.at("col").integer(), n.at("row").integer()};
        }

        Grid gridFromRows(const JsonNode &rows, double cellSize)
        {
            const std::size_t height = rows.size();
            if (height == 0)
                rows.fail("the grid has no rows");
            const std::size_t width = rows.at(std::size_t{0}).string().size();
            if (width == 0)
                rows.at(std::size_t{0}).fail("the first row is empty");
            Grid grid(static_cast<int>(width), static_cast<int>(height), cellSize);
            for (std::size_t r = 0; r < height; ++r)
            {
                const JsonNode row = rows.at(r);
                const std::string text = row.string();
                if (text.size() != width)
                    row.fail("row has " + std::to_string(text.size()) + " cells, expected " + std::to_string(width) +
                             " like row 0");
                for (std::size_t c = 0; c < width; ++c)
                {
                    if (text[c] != '.' && text[c] != '@')
                        row.fail("character '" + detail::printable(text[c]) + "' at column " + std::to_string(c) +
                                 " is neither '.' (free) nor '@' (blocked)");
                    grid.setBlocked({static_cast<int>(c), static_cast<int>(r)}, text[c] == '@');
                }
            }
            return grid;
        }

        Grid readGrid(const JsonNode &n, const std::string &sourceName)
        {
            n.allowOnly({"cellSize", "rows", "map"});
            const std::optional<JsonNode> cellSizeNode = n.find("cellSize");
            const double cellSize = cellSizeNode ? cellSizeNode->number() : 1.0;
            if (cellSize <= 0.0)
                cellSizeNode->fail("cell size must be positive, got " + detail::formatNumber(cellSize));
            const std::optional<JsonNode> rows = n.find("rows");
            const std::optional<JsonNode> map = n.find("map");
            if (rows.has_value() == map.has_value())
                n.fail("give exactly one of \"rows\" and \"map\"");
            if (rows)
                return gridFromRows(*rows, cellSize);

            // A referenced AA-SIPP-m map keeps its own cell size unless "cellSize" overrides it.
            const std::string path = detail::siblingPath(sourceName, map->string());
            const std::string ext = detail::extensionOf(path);
            if (ext != ".map" && ext != ".xml" && ext != ".yaml" && ext != ".yml")
                map->fail("map file \"" + map->string() + "\" is neither a MovingAI .map, an AA-SIPP-m .xml nor a ROS "
                          "map_server .yaml");
            return readMapFile(path, cellSizeNode ? std::optional<double>(cellSize) : std::nullopt);
        }

        RobotSpec readRobot(const JsonNode &n)
        {
            n.allowOnly({"radius", "moveSpeed", "rotationSpeed", "start", "goal", "startHeading", "goalHeading"});
            RobotSpec r;
            r.radius = n.at("radius").number();
            r.moveSpeed = n.at("moveSpeed").number();
            r.rotationSpeed = n.at("rotationSpeed").number();
            r.start = readCell(n.at("start"));
            r.goal = readCell(n.at("goal"));
            r.startHeading = n.at("startHeading").number();
            if (const auto g = n.find("goalHeading"); g && !g->isNull())
                r.goalHeading = g->number();
            return r;
        }

        DynamicObstacle readObstacle(const JsonNode &n)
        {
            n.allowOnly({"id", "radius", "waypoints"});
            DynamicObstacle o;
            if (const auto id = n.find("id"))
                o.id = id->string();
            o.radius = n.at("radius").number();
            const JsonNode w = n.at("waypoints");
            for (std::size_t i = 0; i < w.size(); ++i)
            {
                const JsonNode p = w.at(i);
                p.allowOnly({"t", "x", "y", "yaw"});
                o.waypoints.push_back({p.at("t").number(), p.at("x").number(), p.at("y").number(), p.at("yaw").number()});
            }
            return o;
        }

        PlannerSettings readSettings(const JsonNode &n)
        {
            n.allowOnly({"anyAngle", "planForTurns", "connectedness", "inflate"});
            PlannerSettings s;
            if (const auto v = n.find("anyAngle"))
                s.anyAngle = v->boolean();
            if (const auto v = n.find("planForTurns"))
                s.planForTurns = v->boolean();
            if (const auto v = n.find("connectedness"))
                s.connectedness = v->integer();
            if (const auto v = n.find("inflate"))
                s.inflate = v->number();
            return s;
        }
    }

    namespace
    {
        Json obstaclesJson(const std::vector<DynamicObstacle> &list)
        {
            Json obstacles = Json::array();
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const DynamicObstacle &o = list[i];
                const std::string name = "obstacles[" + std::to_string(i) + "]";
                Json waypoints = Json::array();
                for (std::size_t k = 0; k < o.waypoints.size(); ++k)
                {
                    const TimedPose &w = o.waypoints[k];
                    const std::string at = name + ".waypoints[" + std::to_string(k) + "]";
                    waypoints.push_back({{"t", finite(w.t, at + ".t")},
                                         {"x", finite(w.x, at + ".x")},
                                         {"y", finite(w.y, at + ".y")},
                                         {"yaw", finite(w.yaw, at + ".yaw")}});
                }
                obstacles.push_back({{"id", o.id}, {"radius", finite(o.radius, name + ".radius")}, {"waypoints", waypoints}});
            }
            return obstacles;
        }

        /** The document of everything but the obstacles, which are `obstacles` (null for a placeholder). */
        Json documentJson(const Scenario &s, Json obstacles)
        {
            Json rows = Json::array();
            for (int r = 0; r < s.grid.height(); ++r)
            {
                std::string row;
                for (int c = 0; c < s.grid.width(); ++c)
                    row += s.grid.isBlocked({c, r}) ? '@' : '.';
                rows.push_back(row);
            }
            const RobotSpec &r = s.robot;
            Json robot = {{"radius", finite(r.radius, "robot.radius")},
                          {"moveSpeed", finite(r.moveSpeed, "robot.moveSpeed")},
                          {"rotationSpeed", finite(r.rotationSpeed, "robot.rotationSpeed")},
                          {"start", cellJson(r.start)},
                          {"goal", cellJson(r.goal)},
                          {"startHeading", finite(r.startHeading, "robot.startHeading")},
                          {"goalHeading", r.goalHeading ? Json(finite(*r.goalHeading, "robot.goalHeading")) : Json(nullptr)}};
            return {{"format", kScenarioJsonFormat},
                    {"version", kScenarioJsonVersion},
                    {"name", s.name},
                    {"grid", {{"cellSize", finite(s.grid.cellSize(), "grid.cellSize")}, {"rows", rows}}},
                    {"robot", robot},
                    {"obstacles", std::move(obstacles)},
                    {"settings",
                     {{"anyAngle", s.settings.anyAngle},
                      {"planForTurns", s.settings.planForTurns},
                      {"connectedness", s.settings.connectedness},
                      {"inflate", finite(s.settings.inflate, "settings.inflate")}}}};
        }

        // The top-level key as dump(2) writes it: strings are dumped with their newlines escaped,
        // so a raw newline followed by this can only be the key itself.
        constexpr std::string_view kObstaclesKey = "\n  \"obstacles\": ";
    }

    std::string scenarioToJson(const Scenario &s) { return documentJson(s, obstaclesJson(s.obstacles)).dump(2) + "\n"; }

    SharedObstaclesJson::SharedObstaclesJson(const std::vector<DynamicObstacle> &obstacles)
    {
        // Rendered as dump(2) renders the array one level down: every line after the first
        // indented by two more spaces.
        const std::string alone = obstaclesJson(obstacles).dump(2);
        rendered_.reserve(alone.size() + alone.size() / 8);
        for (const char c : alone)
        {
            rendered_ += c;
            if (c == '\n')
                rendered_ += "  ";
        }
    }

    std::string SharedObstaclesJson::toJson(const Scenario &scenario) const
    {
        if (!scenario.obstacles.empty())
            throw std::invalid_argument("SharedObstaclesJson::toJson: scenario \"" + scenario.name + "\" has " +
                                        std::to_string(scenario.obstacles.size()) +
                                        " obstacles of its own; it is written with the shared ones only");
        const std::string text = documentJson(scenario, Json(nullptr)).dump(2) + "\n";
        const std::size_t key = text.find(kObstaclesKey);
        const std::size_t value = key + kObstaclesKey.size();
        // documentJson always writes the key, with null in its place here.
        std::string out;
        out.reserve(text.size() + rendered_.size());
        out.append(text, 0, value).append(rendered_).append(text, value + 4, std::string::npos);
        return out;
    }

    void SharedObstaclesJson::write(const std::string &path, const Scenario &scenario) const
    {
        detail::writeFile(path, toJson(scenario));
    }

    void writeScenarioJson(const std::string &path, const Scenario &scenario)
    {
        detail::writeFile(path, scenarioToJson(scenario));
    }

    Scenario scenarioFromJson(const std::string &text, const std::string &sourceName)
    {
        const Json doc = detail::parseJson(text, sourceName);
        const JsonNode root(doc, "", sourceName);
        root.allowOnly({"format", "version", "name", "grid", "robot", "obstacles", "settings"});
        root.requireHeader(kScenarioJsonFormat, kScenarioJsonVersion);
        Scenario s;
        if (const auto name = root.find("name"))
            s.name = name->string();
        s.grid = readGrid(root.at("grid"), sourceName);
        s.robot = readRobot(root.at("robot"));
        if (const auto obstacles = root.find("obstacles"))
            for (std::size_t i = 0; i < obstacles->size(); ++i)
                s.obstacles.push_back(readObstacle(obstacles->at(i)));
        if (const auto settings = root.find("settings"))
            s.settings = readSettings(*settings);
        return s;
    }

    Scenario readScenarioJson(const std::string &path) { return scenarioFromJson(detail::readFile(path), path); }
}
