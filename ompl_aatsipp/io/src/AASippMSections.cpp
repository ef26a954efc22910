#include <cmath>

#include "AASippMParts.h"
#include "Text.h"

namespace ompl_aatsipp::io::detail
{
    namespace
    {
        // Cell coordinates are printed by AA-SIPP-m with limited precision; equal prints read equal.
        constexpr double kChainTolerance = 1e-6;

        std::string cellText(double x, double y) { return "(" + formatNumber(x) + ", " + formatNumber(y) + ")"; }
    }

    std::vector<TimedPose> readSections(const XmlDocument &doc, const tinyxml2::XMLElement &parent, const Grid &grid,
                                        const std::string &owner)
    {
        std::vector<TimedPose> waypoints;
        double prevX = 0.0, prevY = 0.0;
        std::string prevId;
        std::size_t index = 0;
        for (const tinyxml2::XMLElement *s = parent.FirstChildElement("section"); s != nullptr;
             s = s->NextSiblingElement("section"), ++index)
        {
            const char *idAttr = s->Attribute("id");
            const std::string id = idAttr != nullptr ? idAttr : std::to_string(index);
            const Attributes a(doc, *s, owner + " section " + id);
            const double sx = a.number("start.x"), sy = a.number("start.y");
            const double gx = a.number("goal.x"), gy = a.number("goal.y");
            const std::optional<double> startHeading = a.optionalNumber("start.heading");
            const std::optional<double> goalHeading = a.optionalNumber("goal.heading");
            const double duration = a.number("duration");
            if (duration < 0.0)
                a.failValue("duration", "is negative");

            const bool moves = gx != sx || gy != sy;
            // Rows grow downwards, so the y-up direction of travel negates the row difference.
            const double travel = std::atan2(-(gy - sy), gx - sx);
            const Point2 from = cellToMetres(grid, sx, sy);
            if (waypoints.empty())
            {
                const double yaw = startHeading ? degreesToRadians(*startHeading) : moves ? travel : 0.0;
                waypoints.push_back({0.0, from.x, from.y, yaw});
            }
            else
            {
                if (std::abs(sx - prevX) > kChainTolerance || std::abs(sy - prevY) > kChainTolerance)
                    a.fail("starts at " + cellText(sx, sy) + " but section " + prevId + " ended at " + cellText(prevX, prevY));
                if (startHeading)
                {
                    const TimedPose &last = waypoints.back();
                    const double yaw = degreesToRadians(*startHeading);
                    if (angularDistance(last.yaw, yaw) > 1e-12)
                        waypoints.push_back({last.t, last.x, last.y, yaw});
                }
            }
            const TimedPose &last = waypoints.back();
            const Point2 to = cellToMetres(grid, gx, gy);
            const double yaw = goalHeading ? degreesToRadians(*goalHeading) : moves ? travel : last.yaw;
            waypoints.push_back({last.t + duration, to.x, to.y, yaw});
            prevX = gx;
            prevY = gy;
            prevId = id;
        }
        return waypoints;
    }
}
