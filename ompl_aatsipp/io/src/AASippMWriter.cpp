#include "ompl_aatsipp/io/AASippMWriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <tinyxml2.h>

#include "Text.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        using tinyxml2::XMLDocument;
        using tinyxml2::XMLElement;

        void set(XMLElement &e, const char *name, double v) { e.SetAttribute(name, detail::formatNumber(v).c_str()); }

        double snap(double v) { return std::abs(v - std::round(v)) < 1e-9 ? std::round(v) : v; }

        /** AA-SIPP-m's cell coordinates (x = column, y = row from the top) of a workspace point. */
        std::pair<double, double> metresToCell(const Grid &grid, double x, double y)
        {
            return {snap(x / grid.cellSize() - 0.5), snap(grid.height() - y / grid.cellSize() - 0.5)};
        }

        XMLElement &child(XMLDocument &doc, XMLElement &parent, const char *name)
        {
            XMLElement *e = doc.NewElement(name);
            parent.InsertEndChild(e);
            return *e;
        }

        void textChild(XMLDocument &doc, XMLElement &parent, const char *name, const std::string &text)
        {
            child(doc, parent, name).SetText(text.c_str());
        }

        XMLElement &newRoot(XMLDocument &doc)
        {
            doc.InsertEndChild(doc.NewDeclaration());
            XMLElement *root = doc.NewElement("root");
            doc.InsertEndChild(root);
            return *root;
        }

        std::string print(const XMLDocument &doc)
        {
            tinyxml2::XMLPrinter printer;
            doc.Print(&printer);
            return printer.CStr();
        }

        void save(const XMLDocument &doc, const std::string &path) { detail::writeFile(path, print(doc)); }

        /** Where the root element's closing tag begins, with the line break before it. */
        std::size_t rootEnd(const std::string &text) { return text.rfind("\n</root>"); }

        void appendMap(XMLDocument &doc, XMLElement &root, const Grid &grid)
        {
            XMLElement &g = child(doc, child(doc, root, "map"), "grid");
            g.SetAttribute("width", grid.width());
            g.SetAttribute("height", grid.height());
            if (grid.cellSize() != 1.0)
                set(g, "cellsize", grid.cellSize());
            for (int r = 0; r < grid.height(); ++r)
            {
                std::string row;
                for (int c = 0; c < grid.width(); ++c)
                    row += grid.isBlocked({c, r}) ? "1 " : "0 ";
                row.pop_back();
                textChild(doc, g, "row", row);
            }
        }

        void setAgentAttributes(XMLElement &e, const AASippMAgent &a, const Grid &grid)
        {
            e.SetAttribute("id", a.id.c_str());
            e.SetAttribute("start.x", a.start.col);
            e.SetAttribute("start.y", a.start.row);
            set(e, "start.heading", detail::radiansToDegrees(a.startHeading));
            e.SetAttribute("goal.x", a.goal.col);
            e.SetAttribute("goal.y", a.goal.row);
            set(e, "goal.heading", a.goalHeading ? detail::radiansToDegrees(*a.goalHeading) : -1.0);
            set(e, "size", a.radius / grid.cellSize());
            set(e, "movespeed", a.moveSpeed / grid.cellSize());
            set(e, "rotationspeed", a.rotationSpeed / detail::kPi);
        }

        void appendAgents(XMLDocument &doc, XMLElement &root, const Scenario &s)
        {
            XMLElement &agents = child(doc, root, "agents");
            agents.SetAttribute("number", 1);
            setAgentAttributes(child(doc, agents, "agent"), toAASippMAgent(s.robot, "0"), s.grid);
        }

        void appendAlgorithm(XMLDocument &doc, XMLElement &root, const Scenario &s)
        {
            XMLElement &a = child(doc, root, "algorithm");
            textChild(doc, a, "allowanyangle", s.settings.anyAngle ? "true" : "false");
            textChild(doc, a, "connectedness", std::to_string(s.settings.connectedness));
            textChild(doc, a, "planforturns", s.settings.planForTurns ? "true" : "false");
            textChild(doc, a, "inflatecollisionintervals", detail::formatNumber(s.settings.inflate / s.grid.cellSize()));
        }

        void appendOptions(XMLDocument &doc, XMLElement &root)
        {
            XMLElement &o = child(doc, root, "options");
            textChild(doc, o, "loglevel", "1");
            child(doc, o, "logpath");
            child(doc, o, "logfilename");
        }

        void appendSections(XMLDocument &doc, XMLElement &parent, const std::vector<TimedPose> &w, const Grid &grid)
        {
            if (w.empty())
                return;
            const std::size_t n = std::max<std::size_t>(w.size(), 2) - 1;
            for (std::size_t i = 0; i < n; ++i)
            {
                const TimedPose &a = w[i];
                const TimedPose &b = w.size() > 1 ? w[i + 1] : w[i];
                XMLElement &s = child(doc, parent, "section");
                const auto [sx, sy] = metresToCell(grid, a.x, a.y);
                const auto [gx, gy] = metresToCell(grid, b.x, b.y);
                s.SetAttribute("id", static_cast<int>(i));
                set(s, "start.x", sx);
                set(s, "start.y", sy);
                set(s, "start.heading", detail::radiansToDegrees(a.yaw));
                set(s, "goal.x", gx);
                set(s, "goal.y", gy);
                set(s, "goal.heading", detail::radiansToDegrees(b.yaw));
                set(s, "duration", b.t - a.t);
            }
        }

        void appendObstacles(XMLDocument &doc, XMLElement &root, const Grid &grid, const std::vector<DynamicObstacle> &obstacles)
        {
            XMLElement &list = child(doc, root, "dynamicobstacles");
            for (std::size_t i = 0; i < obstacles.size(); ++i)
            {
                const DynamicObstacle &o = obstacles[i];
                XMLElement &e = child(doc, list, "obstacle");
                e.SetAttribute("id", o.id.empty() ? std::to_string(i).c_str() : o.id.c_str());
                set(e, "size", o.radius / grid.cellSize());
                appendSections(doc, e, o.waypoints, grid);
            }
        }

        /** The all-in-one document's elements before <dynamicobstacles>, which comes last. */
        void appendAllButObstacles(XMLDocument &doc, XMLElement &root, const Scenario &s)
        {
            appendAgents(doc, root, s);
            appendMap(doc, root, s.grid);
            appendAlgorithm(doc, root, s);
            appendOptions(doc, root);
        }

        void requireFile(const std::string &path, const char *what)
        {
            if (path.empty())
                throw ScenarioError(std::string("AASippMFiles: the ") + what + " file is required for writing");
        }
    }

    void writeAASippM(const std::string &allInOnePath, const Scenario &scenario)
    {
        XMLDocument doc;
        XMLElement &root = newRoot(doc);
        appendAllButObstacles(doc, root, scenario);
        appendObstacles(doc, root, scenario.grid, scenario.obstacles);
        save(doc, allInOnePath);
    }

    SharedObstaclesXml::SharedObstaclesXml(const Grid &grid, const std::vector<DynamicObstacle> &obstacles)
      : height_(grid.height()), cellSize_(grid.cellSize())
    {
        // A document of the element alone prints it as the full one does: the last child of
        // <root>, at the same depth.
        XMLDocument doc;
        appendObstacles(doc, newRoot(doc), grid, obstacles);
        const std::string text = print(doc);
        const std::size_t open = text.find("<root>") + std::string("<root>").size();
        rendered_ = text.substr(open, rootEnd(text) - open);
    }

    std::string SharedObstaclesXml::toXml(const Scenario &scenario) const
    {
        if (!scenario.obstacles.empty())
            throw std::invalid_argument("SharedObstaclesXml::toXml: scenario \"" + scenario.name + "\" has " +
                                        std::to_string(scenario.obstacles.size()) +
                                        " obstacles of its own; it is written with the shared ones only");
        if (scenario.grid.height() != height_ || scenario.grid.cellSize() != cellSize_)
            throw std::invalid_argument("SharedObstaclesXml::toXml: scenario \"" + scenario.name + "\" has a grid " +
                                        std::to_string(scenario.grid.height()) + " cells high with cells of " +
                                        detail::formatNumber(scenario.grid.cellSize()) + " m; the shared obstacles were written for " +
                                        std::to_string(height_) + " cells of " + detail::formatNumber(cellSize_) + " m");
        XMLDocument doc;
        appendAllButObstacles(doc, newRoot(doc), scenario);
        std::string text = print(doc);
        text.insert(rootEnd(text), rendered_);
        return text;
    }

    void SharedObstaclesXml::write(const std::string &path, const Scenario &scenario) const { detail::writeFile(path, toXml(scenario)); }

    void writeAASippM(const AASippMFiles &files, const Scenario &scenario)
    {
        requireFile(files.map, "map");
        requireFile(files.task, "task");
        const auto writeOne = [&](const std::string &path, auto append) {
            XMLDocument doc;
            append(doc, newRoot(doc));
            save(doc, path);
        };
        writeOne(files.map, [&](XMLDocument &d, XMLElement &r) { appendMap(d, r, scenario.grid); });
        writeOne(files.task, [&](XMLDocument &d, XMLElement &r) { appendAgents(d, r, scenario); });
        if (!files.config.empty())
            writeOne(files.config, [&](XMLDocument &d, XMLElement &r) {
                appendAlgorithm(d, r, scenario);
                appendOptions(d, r);
            });
        if (!files.obstacles.empty())
            writeOne(files.obstacles, [&](XMLDocument &d, XMLElement &r) { appendObstacles(d, r, scenario.grid, scenario.obstacles); });
    }

    void writeAASippMLog(const std::string &path, const Grid &grid, const std::vector<AASippMAgent> &agents,
                         const std::vector<Plan> &plans, const std::vector<PlanMetadata> &metadata)
    {
        if (plans.size() != agents.size())
            throw ScenarioError("writeAASippMLog: " + std::to_string(agents.size()) + " agents but " +
                                std::to_string(plans.size()) + " plans");
        if (!metadata.empty() && metadata.size() != agents.size())
            throw ScenarioError("writeAASippMLog: " + std::to_string(agents.size()) + " agents but " +
                                std::to_string(metadata.size()) + " metadata entries");
        std::size_t solved = 0;
        double flowtime = 0.0, makespan = 0.0, runtime = 0.0;
        for (std::size_t i = 0; i < plans.size(); ++i)
        {
            if (!plans[i].waypoints.empty())
            {
                ++solved;
                flowtime += plans[i].cost();
                makespan = std::max(makespan, plans[i].cost());
            }
            if (!metadata.empty() && metadata[i].planningTime)
                runtime += *metadata[i].planningTime;
        }

        XMLDocument doc;
        XMLElement &log = child(doc, newRoot(doc), "log");
        XMLElement &summary = child(doc, log, "summary");
        set(summary, "runtime", runtime);
        summary.SetAttribute("tries", 1);
        char solvedText[64];
        std::snprintf(solvedText, sizeof solvedText, "%zu (%f%%)", solved,
                      agents.empty() ? 0.0 : 100.0 * static_cast<double>(solved) / static_cast<double>(agents.size()));
        summary.SetAttribute("agentssolved", solvedText);
        set(summary, "flowtime", flowtime);
        set(summary, "makespan", makespan);
        for (std::size_t i = 0; i < agents.size(); ++i)
        {
            XMLElement &agent = child(doc, log, "agent");
            setAgentAttributes(agent, agents[i], grid);
            XMLElement &p = child(doc, agent, "path");
            const bool found = !plans[i].waypoints.empty();
            p.SetAttribute("pathfound", found ? "true" : "false");
            if (!metadata.empty() && metadata[i].planningTime)
                set(p, "runtime", *metadata[i].planningTime);
            set(p, "duration", plans[i].cost());
            if (found)
                appendSections(doc, p, plans[i].waypoints, grid);
        }
        save(doc, path);
    }
}
