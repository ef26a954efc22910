#include <cmath>
#include <cstring>
#include <optional>

#include "AASippMParts.h"
#include "Text.h"

namespace ompl_aatsipp::io::detail
{
    namespace
    {
        // Cell coordinates are printed by AA-SIPP-m with limited precision; equal prints read equal.
        constexpr double kChainTolerance = 1e-6;

        std::string cellText(double x, double y) { return "(" + formatNumber(x) + ", " + formatNumber(y) + ")"; }

        /**
         * A section's attributes, found in one pass over them: the sections are most of a file
         * (every obstacle's path), and looking each name up walks the list again. The context of
         * messages is spelled out only when something is wrong, by Attributes, which words them.
         */
        struct SectionAttributes
        {
            const char *id = nullptr, *startX = nullptr, *startY = nullptr, *goalX = nullptr, *goalY = nullptr;
            const char *startHeading = nullptr, *goalHeading = nullptr, *duration = nullptr;

            explicit SectionAttributes(const tinyxml2::XMLElement &s)
            {
                for (const tinyxml2::XMLAttribute *a = s.FirstAttribute(); a != nullptr; a = a->Next())
                {
                    const char *n = a->Name();
                    const char **slot = std::strcmp(n, "start.x") == 0        ? &startX
                                        : std::strcmp(n, "start.y") == 0      ? &startY
                                        : std::strcmp(n, "goal.x") == 0       ? &goalX
                                        : std::strcmp(n, "goal.y") == 0       ? &goalY
                                        : std::strcmp(n, "duration") == 0     ? &duration
                                        : std::strcmp(n, "id") == 0           ? &id
                                        : std::strcmp(n, "start.heading") == 0 ? &startHeading
                                        : std::strcmp(n, "goal.heading") == 0 ? &goalHeading
                                                                               : nullptr;
                    if (slot != nullptr)
                        *slot = a->Value();
                }
            }
        };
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
            const SectionAttributes f(*s);
            const std::string id = f.id != nullptr ? f.id : std::to_string(index);
            const auto attributes = [&] { return Attributes(doc, *s, owner + " section " + id); };
            // Attributes reads a value that is missing or not a finite number again, to fail.
            const auto number = [&](const char *text, const char *name) {
                const std::optional<double> v = text != nullptr ? parseFiniteDouble(text) : std::nullopt;
                return v ? *v : attributes().number(name);
            };
            const auto optionalNumber = [&](const char *text, const char *name) {
                return text == nullptr ? std::nullopt : std::optional<double>(number(text, name));
            };
            const double sx = number(f.startX, "start.x"), sy = number(f.startY, "start.y");
            const double gx = number(f.goalX, "goal.x"), gy = number(f.goalY, "goal.y");
            const std::optional<double> startHeading = optionalNumber(f.startHeading, "start.heading");
            const std::optional<double> goalHeading = optionalNumber(f.goalHeading, "goal.heading");
            const double duration = number(f.duration, "duration");
            if (duration < 0.0)
                attributes().failValue("duration", "is negative");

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
                    attributes().fail("starts at " + cellText(sx, sy) + " but section " + prevId + " ended at " + cellText(prevX, prevY));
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
