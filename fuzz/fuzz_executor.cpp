// The executor: scenario and plan bytes in (split at the first NUL byte; without one, the bytes
// are the plan for a small fixed scenario). A plan the verifier accepts is executed among the
// scenario's obstacles, every other readable plan too, as a library user could. Oracle beyond
// "no crash": the work stays within the sample budget (samples <= maxSamples + waypoints + 2),
// and only invalid_argument refuses a plan.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "control/Tracker.h"
#include "ompl_aatsipp/ControlAdapter.h"
#include "FuzzRoom.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    static const auto fixed = std::make_shared<const Scenario>(fuzz::room());
    const std::string bytes(reinterpret_cast<const char *>(data), size);
    const std::size_t split = bytes.find('\0');
    std::shared_ptr<const Scenario> scenario = fixed;
    io::PlanRecord r;
    try
    {
        if (split != std::string::npos)
        {
            Scenario s = io::scenarioFromJson(bytes.substr(0, split), "fuzz-scenario.json");
            s.validate();
            scenario = std::make_shared<const Scenario>(std::move(s));
        }
        r = io::planFromJson(split == std::string::npos ? bytes : bytes.substr(split + 1), "fuzz-plan.json");
    }
    catch (const ScenarioError &)
    {
        return 0;
    }
    const VerificationReport verdict = verifyPlan(*scenario, r.plan);
    control::IntegratorParams integrator;
    integrator.maxSamples = 2000;  // small budgets keep each execution within the fuzzer's time
    integrator.maxSteps = 2e5;
    const control::Tracker tracker(control::TrackerParams(), integrator);
    const ScenarioWorkspace workspace(scenario);
    control::ExecutionReport report;
    try
    {
        report = tracker.execute(toPlannedPath(r.plan), &workspace);
    }
    catch (const std::invalid_argument &)
    {
        return 0;
    }
    if (report.samples.size() > integrator.maxSamples + r.plan.waypoints.size() + 2)
        std::abort();
    (void)verdict;
    return 0;
}
