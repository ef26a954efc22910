// JSON plans: planFromJson on any text; an accepted plan goes through the plan verifier against a
// small fixed scenario (it must answer, never crash) and through an exact write/read round trip.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "FuzzRoom.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/PlanJson.h"

using namespace ompl_aatsipp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    static const Scenario scenario = fuzz::room();
    const std::string text(reinterpret_cast<const char *>(data), size);
    io::PlanRecord r;
    try
    {
        r = io::planFromJson(text, "fuzz-plan.json");
    }
    catch (const io::FormatError &)
    {
        return 0;
    }
    for (bool instant : {false, true})
    {
        VerifierOptions options;
        options.instantaneousTurns = instant;
        options.inflate = 0.05;
        const VerificationReport report = verifyPlan(scenario, r.plan, options);
        if (report.valid != report.violations.empty())
            std::abort();
    }
    const io::PlanRecord back = io::planFromJson(io::planToJson(r.plan, r.metadata), "fuzz-plan.json");
    if (back.metadata != r.metadata || back.plan.waypoints.size() != r.plan.waypoints.size())
        std::abort();
    for (std::size_t k = 0; k < r.plan.waypoints.size(); ++k)
    {
        const TimedPose &a = r.plan.waypoints[k], &b = back.plan.waypoints[k];
        if (a.t != b.t || a.x != b.x || a.y != b.y || a.yaw != b.yaw)
            std::abort();
    }
    return 0;
}
