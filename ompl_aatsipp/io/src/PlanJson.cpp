#include "ompl_aatsipp/io/PlanJson.h"

#include <cmath>

#include "JsonNode.h"
#include "Text.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        using detail::Json;
        using detail::JsonNode;

        double finite(double v, const std::string &field) { return detail::finiteForJson(v, field); }
    }

    std::string planToJson(const Plan &plan, const PlanMetadata &m)
    {
        Json meta = Json::object();
        if (!m.status.empty())
            meta["status"] = m.status;
        if (!m.planner.empty())
            meta["planner"] = m.planner;
        if (m.cost)
            meta["cost"] = finite(*m.cost, "metadata.cost");
        if (m.expansions)
            meta["expansions"] = *m.expansions;
        if (m.planningTime)
            meta["planningTime"] = finite(*m.planningTime, "metadata.planningTime");
        Json waypoints = Json::array();
        for (std::size_t k = 0; k < plan.waypoints.size(); ++k)
        {
            const TimedPose &w = plan.waypoints[k];
            const std::string at = "waypoints[" + std::to_string(k) + "]";
            waypoints.push_back({{"t", finite(w.t, at + ".t")},
                                 {"x", finite(w.x, at + ".x")},
                                 {"y", finite(w.y, at + ".y")},
                                 {"yaw", finite(w.yaw, at + ".yaw")}});
        }
        const Json doc = {{"format", kPlanJsonFormat}, {"version", kPlanJsonVersion}, {"metadata", meta}, {"waypoints", waypoints}};
        return doc.dump(2) + "\n";
    }

    void writePlanJson(const std::string &path, const Plan &plan, const PlanMetadata &metadata)
    {
        detail::writeFile(path, planToJson(plan, metadata));
    }

    PlanRecord planFromJson(const std::string &text, const std::string &sourceName)
    {
        const Json doc = detail::parseJson(text, sourceName);
        const JsonNode root(doc, "", sourceName);
        root.allowOnly({"format", "version", "metadata", "waypoints"});
        root.requireHeader(kPlanJsonFormat, kPlanJsonVersion);
        PlanRecord r;
        if (const auto meta = root.find("metadata"))
        {
            meta->allowOnly({"status", "planner", "cost", "expansions", "planningTime"});
            if (const auto v = meta->find("status"))
                r.metadata.status = v->string();
            if (const auto v = meta->find("planner"))
                r.metadata.planner = v->string();
            if (const auto v = meta->find("cost"))
                r.metadata.cost = v->number();
            if (const auto v = meta->find("expansions"))
                r.metadata.expansions = v->unsignedInteger();
            if (const auto v = meta->find("planningTime"))
                r.metadata.planningTime = v->number();
        }
        const JsonNode w = root.at("waypoints");
        for (std::size_t i = 0; i < w.size(); ++i)
        {
            const JsonNode p = w.at(i);
            p.allowOnly({"t", "x", "y", "yaw"});
            const TimedPose pose{p.at("t").number(), p.at("x").number(), p.at("y").number(), p.at("yaw").number()};
            if (i > 0 && pose.t < r.plan.waypoints.back().t)
                p.at("t").fail("time " + detail::formatNumber(pose.t) + " is before the previous waypoint's " +
                               detail::formatNumber(r.plan.waypoints.back().t));
            r.plan.waypoints.push_back(pose);
        }
        return r;
    }

    PlanRecord readPlanJson(const std::string &path) { return planFromJson(detail::readFile(path), path); }
}
