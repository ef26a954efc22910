// JSON scenarios: scenarioFromJson on any text, then Scenario::validate on what it accepts, and a
// write/read round trip of a valid scenario, which must be exact.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;

namespace
{
    bool samePose(const TimedPose &a, const TimedPose &b) { return a.t == b.t && a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

    bool same(const Scenario &a, const Scenario &b)
    {
        if (a.grid.width() != b.grid.width() || a.grid.height() != b.grid.height() || a.grid.cellSize() != b.grid.cellSize() ||
            a.obstacles.size() != b.obstacles.size() || a.robot.radius != b.robot.radius ||
            a.robot.start != b.robot.start || a.robot.goal != b.robot.goal || a.robot.goalHeading != b.robot.goalHeading)
            return false;
        for (std::size_t i = 0; i < a.grid.numCells(); ++i)
            if (a.grid.isBlocked(a.grid.cellOf(i)) != b.grid.isBlocked(b.grid.cellOf(i)))
                return false;
        for (std::size_t i = 0; i < a.obstacles.size(); ++i)
        {
            const auto &wa = a.obstacles[i].waypoints, &wb = b.obstacles[i].waypoints;
            if (wa.size() != wb.size() || a.obstacles[i].radius != b.obstacles[i].radius)
                return false;
            for (std::size_t k = 0; k < wa.size(); ++k)
                if (!samePose(wa[k], wb[k]))
                    return false;
        }
        return true;
    }
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    // A "map" reference is resolved beside this name; the directory holds no map files.
    const std::string source = "/tmp/ompl_aatsipp_fuzz_scenario.json";
    Scenario s;
    try
    {
        s = io::scenarioFromJson(text, source);
        s.validate();
    }
    catch (const ScenarioError &)
    {
        return 0;
    }
    if (!same(s, io::scenarioFromJson(io::scenarioToJson(s), source)))
        std::abort();
    return 0;
}
