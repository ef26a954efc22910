#include <algorithm>
#include <string>
#include <vector>

#include "AASippMParts.h"
#include "Text.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/RosMap.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        using tinyxml2::XMLElement;

        // AA-SIPP-m's defaults for attributes neither the element nor <defaultparameters> gives.
        constexpr double kDefaultSize = 0.5;           // cells
        constexpr double kDefaultMoveSpeed = 1.0;      // cells per time unit
        constexpr double kDefaultRotationSpeed = 1.0;  // half turns per time unit
        constexpr double kDefaultStartHeading = 0.0;   // degrees
        constexpr double kAnyHeading = -1.0;

        std::string idOf(const XMLElement &e, std::size_t index)
        {
            const char *id = e.Attribute("id");
            return id != nullptr ? id : std::to_string(index);
        }

        AASippMAgent readAgent(const detail::XmlDocument &doc, const XMLElement &e, const XMLElement *defaults,
                               const Grid &grid, std::size_t index)
        {
            AASippMAgent agent;
            agent.id = idOf(e, index);
            const detail::Attributes a(doc, e, "agent " + agent.id, defaults);
            agent.start = {a.integer("start.x"), a.integer("start.y")};
            agent.goal = {a.integer("goal.x"), a.integer("goal.y")};
            const auto inside = [&](Cell c, const char *what) {
                if (!grid.contains(c))
                    a.fail(std::string(what) + " (" + std::to_string(c.col) + ", " + std::to_string(c.row) +
                           ") is outside the " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()) + " grid");
            };
            inside(agent.start, "start");
            inside(agent.goal, "goal");

            const auto positive = [&](const char *name, double fallback) {
                const double v = a.number(name, fallback);
                if (v <= 0.0)
                    a.failValue(name, "must be positive");
                return v;
            };
            agent.radius = positive("size", kDefaultSize) * grid.cellSize();
            agent.moveSpeed = positive("movespeed", kDefaultMoveSpeed) * grid.cellSize();
            agent.rotationSpeed = positive("rotationspeed", kDefaultRotationSpeed) * detail::kPi;
            agent.startHeading = detail::degreesToRadians(a.number("start.heading", kDefaultStartHeading));
            // AA-SIPP-m writes "whatever" (its word for any heading, as -1) when it restates an agent in its log.
            const double goalHeading =
                a.optionalText("goal.heading") == std::optional<std::string>("whatever") ? kAnyHeading : a.number("goal.heading", kAnyHeading);
            if (goalHeading != kAnyHeading)
                agent.goalHeading = detail::degreesToRadians(goalHeading);
            return agent;
        }

        std::vector<AASippMAgent> readAgents(const detail::XmlDocument &doc, const XMLElement &agents, const Grid &grid)
        {
            const XMLElement *defaults = doc.find(agents, "defaultparameters");
            std::vector<AASippMAgent> result;
            for (const XMLElement *e = agents.FirstChildElement("agent"); e != nullptr; e = e->NextSiblingElement("agent"))
                result.push_back(readAgent(doc, *e, defaults, grid, result.size()));
            if (result.empty())
                doc.fail(agents, "<agents> has no <agent>");
            const detail::Attributes a(doc, agents, "<agents>");
            if (a.has("number") && a.integer("number") != static_cast<int>(result.size()))
                a.failValue("number", "but there are " + std::to_string(result.size()) + " <agent> elements");
            return result;
        }

        std::string oneOf(const detail::XmlDocument &doc, const XMLElement &e, const std::vector<std::string> &allowed)
        {
            const std::string v = doc.text(e);
            if (std::find(allowed.begin(), allowed.end(), v) != allowed.end())
                return v;
            std::string list;
            for (const std::string &s : allowed)
                list += (list.empty() ? "" : ", ") + s;
            doc.fail(e, "<" + std::string(e.Name()) + "> = '" + v + "' is not one of " + list);
        }

        double nonNegative(const detail::XmlDocument &doc, const XMLElement &e)
        {
            const double v = doc.number(e);
            if (v < 0.0)
                doc.fail(e, "<" + std::string(e.Name()) + "> = '" + doc.text(e) + "' is negative");
            return v;
        }

        /** AA-SIPP-m's defaults, which differ from PlannerSettings' for planforturns. */
        PlannerSettings defaultSettings()
        {
            PlannerSettings s;
            s.planForTurns = false;
            return s;
        }

        void readAlgorithm(const detail::XmlDocument &doc, const XMLElement &algorithm, double cellSize,
                           PlannerSettings &settings, AASippMSearchOptions &options)
        {
            if (const XMLElement *e = doc.find(algorithm, "allowanyangle"))
                settings.anyAngle = doc.boolean(*e);
            if (const XMLElement *e = doc.find(algorithm, "connectedness"))
            {
                settings.connectedness = doc.integer(*e);
                if (settings.connectedness < 2 || settings.connectedness > 5)
                    doc.fail(*e, "<connectedness> = '" + doc.text(*e) + "' is not one of 2, 3, 4, 5");
            }
            if (const XMLElement *e = doc.find(algorithm, "planforturns"))
                settings.planForTurns = doc.boolean(*e);
            if (const XMLElement *e = doc.find(algorithm, "inflatecollisionintervals"))
                settings.inflate = nonNegative(doc, *e) * cellSize;
            if (const XMLElement *e = doc.find(algorithm, "rescheduling"))
                options.rescheduling = oneOf(doc, *e, reschedulingNames());
            if (const XMLElement *e = doc.find(algorithm, "prioritization"))
                options.prioritization = oneOf(doc, *e, prioritizationNames());
            if (const XMLElement *e = doc.find(algorithm, "startsafeinterval"))
                options.startSafeInterval = nonNegative(doc, *e);
            if (const XMLElement *e = doc.find(algorithm, "timelimit"))
                options.timeLimit = doc.number(*e);
            if (const XMLElement *e = doc.find(algorithm, "waitbeforemove"))
                options.waitBeforeMove = nonNegative(doc, *e);
        }

        void readOptions(const detail::XmlDocument &doc, const XMLElement &options)
        {
            // Only output options live here; check the one number so a typo is not silently kept.
            if (const XMLElement *e = doc.find(options, "loglevel"))
                doc.number(*e);
        }

        std::vector<DynamicObstacle> readObstacles(const detail::XmlDocument &doc, const XMLElement &obstacles,
                                                   const Grid &grid)
        {
            const XMLElement *defaults = doc.find(obstacles, "defaultparameters");
            std::vector<DynamicObstacle> result;
            for (const XMLElement *e = obstacles.FirstChildElement("obstacle"); e != nullptr;
                 e = e->NextSiblingElement("obstacle"))
            {
                DynamicObstacle o;
                o.id = idOf(*e, result.size());
                const std::string owner = "obstacle " + o.id;
                const detail::Attributes a(doc, *e, owner, defaults);
                const double size = a.number("size", kDefaultSize);
                if (size <= 0.0)
                    a.failValue("size", "must be positive");
                o.radius = size * grid.cellSize();
                o.waypoints = detail::readSections(doc, *e, grid, owner);
                if (o.waypoints.empty())
                    a.fail("has no <section>");
                result.push_back(std::move(o));
            }
            return result;
        }

        std::vector<LoggedPath> readLog(const detail::XmlDocument &doc, const XMLElement &log, const Grid &grid)
        {
            std::vector<LoggedPath> result;
            for (const XMLElement *e = log.FirstChildElement("agent"); e != nullptr; e = e->NextSiblingElement("agent"))
            {
                LoggedPath p;
                p.agent = readAgent(doc, *e, nullptr, grid, result.size());
                const std::string owner = "logged agent " + p.agent.id;
                const XMLElement *path = doc.find(*e, "path");
                if (path == nullptr)
                    doc.fail(*e, owner + ": <agent> has no <path> element");
                const detail::Attributes a(doc, *path, owner + " path");
                const std::optional<bool> found = a.optionalBoolean("pathfound");
                if (!found)
                    a.fail("missing required attribute 'pathfound'");
                p.pathFound = *found;
                p.runtime = a.optionalNumber("runtime");
                p.trajectory.id = "agent " + p.agent.id;
                p.trajectory.radius = p.agent.radius;
                if (p.pathFound)
                {
                    p.duration = a.number("duration");
                    p.trajectory.waypoints = detail::readSections(doc, *path, grid, owner);
                    if (p.trajectory.waypoints.empty())
                        a.fail("pathfound is true but there is no <section>");
                }
                else
                    p.duration = a.number("duration", 0.0);
                result.push_back(std::move(p));
            }
            return result;
        }

        /** One file of a split instance, or the all-in-one file, with the element it must hold. */
        const XMLElement &requireIn(const detail::XmlDocument &doc, const char *name)
        {
            const XMLElement *e = doc.find(doc.root(), name);
            if (e == nullptr)
                doc.fail(doc.root(), "<root> has no <" + std::string(name) + "> element");
            return *e;
        }
    }

    RobotSpec toRobotSpec(const AASippMAgent &agent)
    {
        RobotSpec r;
        r.radius = agent.radius;
        r.moveSpeed = agent.moveSpeed;
        r.rotationSpeed = agent.rotationSpeed;
        r.start = agent.start;
        r.goal = agent.goal;
        r.startHeading = agent.startHeading;
        r.goalHeading = agent.goalHeading;
        return r;
    }

    AASippMAgent toAASippMAgent(const RobotSpec &robot, std::string id)
    {
        AASippMAgent a;
        a.id = std::move(id);
        a.start = robot.start;
        a.goal = robot.goal;
        a.startHeading = robot.startHeading;
        a.goalHeading = robot.goalHeading;
        a.radius = robot.radius;
        a.moveSpeed = robot.moveSpeed;
        a.rotationSpeed = robot.rotationSpeed;
        return a;
    }

    AASippMInstance readAASippM(const std::string &allInOnePath)
    {
        const detail::XmlDocument doc(allInOnePath);
        return detail::readAASippM(doc, allInOnePath);
    }

    AASippMInstance detail::readAASippM(const detail::XmlDocument &doc, const std::string &allInOnePath)
    {
        AASippMInstance inst;
        inst.name = detail::stemOf(allInOnePath);
        inst.grid = detail::readGrid(doc, requireIn(doc, "map"));
        inst.agents = readAgents(doc, requireIn(doc, "agents"), inst.grid);
        inst.settings = defaultSettings();
        if (const tinyxml2::XMLElement *e = doc.find(doc.root(), "algorithm"))
            readAlgorithm(doc, *e, inst.grid.cellSize(), inst.settings, inst.searchOptions);
        if (const tinyxml2::XMLElement *e = doc.find(doc.root(), "options"))
            readOptions(doc, *e);
        if (const tinyxml2::XMLElement *e = doc.find(doc.root(), "dynamicobstacles"))
            inst.obstacles = readObstacles(doc, *e, inst.grid);
        if (const tinyxml2::XMLElement *e = doc.find(doc.root(), "log"))
            inst.log = readLog(doc, *e, inst.grid);
        return inst;
    }

    AASippMInstance readAASippM(const AASippMFiles &files)
    {
        if (files.map.empty() || files.task.empty())
            throw ScenarioError("AASippMFiles: the map and task files are required, got map '" + files.map +
                                "' and task '" + files.task + "'");
        AASippMInstance inst;
        inst.name = detail::stemOf(files.task);
        // The map of a split instance may also be a ROS map_server map; its grid has 1 m cells.
        const std::string mapExt = detail::extensionOf(files.map);
        inst.grid = mapExt == ".yaml" || mapExt == ".yml" ? readRosMap(files.map).grid : readAASippMMap(files.map);
        {
            const detail::XmlDocument doc(files.task);
            inst.agents = readAgents(doc, requireIn(doc, "agents"), inst.grid);
        }
        inst.settings = defaultSettings();
        if (!files.config.empty())
        {
            const detail::XmlDocument doc(files.config);
            readAlgorithm(doc, requireIn(doc, "algorithm"), inst.grid.cellSize(), inst.settings, inst.searchOptions);
            if (const tinyxml2::XMLElement *e = doc.find(doc.root(), "options"))
                readOptions(doc, *e);
        }
        if (!files.obstacles.empty())
        {
            const detail::XmlDocument doc(files.obstacles);
            inst.obstacles = readObstacles(doc, requireIn(doc, "dynamicobstacles"), inst.grid);
        }
        if (!files.log.empty())
            inst.log = readAASippMLog(files.log, inst.grid);
        return inst;
    }

    std::vector<LoggedPath> readAASippMLog(const std::string &path, const Grid &grid)
    {
        const detail::XmlDocument doc(path);
        return readLog(doc, requireIn(doc, "log"), grid);
    }

    AASippMFiles filesNamedByLog(const std::string &logPath)
    {
        const detail::XmlDocument doc(logPath);
        const tinyxml2::XMLElement &log = requireIn(doc, "log");
        const auto named = [&](const char *tag, bool required) -> std::string {
            const tinyxml2::XMLElement *e = doc.find(log, tag);
            const std::string name = e != nullptr ? doc.text(*e) : std::string();
            if (name.empty())
            {
                if (required)
                    doc.fail(e != nullptr ? *e : log, "<log> does not name its " + std::string(tag) + " in <" + tag + ">");
                return name;
            }
            return detail::siblingPath(logPath, name);
        };
        AASippMFiles files;
        files.task = named("taskfilename", true);
        files.map = named("mapfilename", true);
        files.config = named("configfilename", false);
        files.obstacles = named("obstaclesfilename", false);
        files.log = logPath;
        return files;
    }

    Scenario scenarioForAgent(const AASippMInstance &instance, std::size_t agentIndex, bool replayEarlierLoggedAgents)
    {
        if (agentIndex >= instance.agents.size())
            throw ScenarioError("agent index " + std::to_string(agentIndex) + " is out of range: the instance has " +
                                std::to_string(instance.agents.size()) + " agents");
        const AASippMAgent &agent = instance.agents[agentIndex];
        Scenario s;
        s.name = instance.name + " agent " + agent.id;
        s.grid = instance.grid;
        s.robot = toRobotSpec(agent);
        s.settings = instance.settings;
        s.obstacles = instance.obstacles;
        if (!replayEarlierLoggedAgents)
            return s;
        for (std::size_t k = 0; k < agentIndex; ++k)
        {
            const std::string &id = instance.agents[k].id;
            const auto it = std::find_if(instance.log.begin(), instance.log.end(),
                                         [&](const LoggedPath &p) { return p.agent.id == id; });
            if (it == instance.log.end())
                throw ScenarioError("cannot replay agent '" + id + "' before agent '" + agent.id +
                                    "': the instance has no logged path for it");
            if (it->pathFound)
                s.obstacles.push_back(it->trajectory);
        }
        return s;
    }
}
