#include "online/ResultJson.h"

#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "control/ReportWriter.h"

namespace ompl_aatsipp::online
{
    void writeOnlineJson(const OnlineResult &result, const std::string &disturbance, std::ostream &out, bool withSamples)
    {
        std::ostringstream report;
        control::writeJson(result.execution, report, withSamples);
        nlohmann::json j = nlohmann::json::parse(report.str());

        nlohmann::json r;
        r["disturbance"] = disturbance;
        r["count"] = result.replans();
        std::map<std::string, std::size_t> reasons;
        for (std::size_t k = 1; k < result.plans.size(); ++k)
            ++reasons[reasonName(result.plans[k].reason)];
        r["reasons"] = reasons;
        r["latency_ms"] = {{"p50", 1e3 * result.latency.p50}, {"p99", 1e3 * result.latency.p99}, {"max", 1e3 * result.latency.max}};
        r["cpu_latency_ms"] = {
            {"p50", 1e3 * result.cpuLatency.p50}, {"p99", 1e3 * result.cpuLatency.p99}, {"max", 1e3 * result.cpuLatency.max}};
        r["arrived"] = result.arrived;
        r["arrival"] = result.arrival;
        r["rechecks"] = result.rechecks;
        r["all_verified"] = result.allVerified();
        nlohmann::json failures = nlohmann::json::array();
        for (const Failure &f : result.failures)
            failures.push_back({{"obstacle", f.obstacleId}, {"time", f.time}, {"depth", f.depth}, {"kind", failureName(f.kind)}});
        r["failures"] = failures;
        nlohmann::json plans = nlohmann::json::array();
        for (const ReplanRecord &p : result.plans)
            plans.push_back({{"time", p.time},
                             {"start_time", p.startTime},
                             {"reason", reasonName(p.reason)},
                             {"conflict_time", p.conflictTime},
                             {"conflict_obstacle", p.conflictObstacle},
                             {"latency_ms", 1e3 * p.latency},
                             {"cpu_latency_ms", 1e3 * p.cpuLatency},
                             {"verify_ms", 1e3 * p.verifyTime},
                             {"solved", p.solved},
                             {"verified", p.verified},
                             {"verification", p.verification},
                             {"arrival", p.arrival},
                             {"margin", p.margin}});
        r["plans"] = plans;
        j["replanning"] = r;
        out << j.dump(1) << '\n';
    }
}
