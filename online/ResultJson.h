#ifndef OMPL_AATSIPP_ONLINE_RESULTJSON_H
#define OMPL_AATSIPP_ONLINE_RESULTJSON_H

#include <ostream>
#include <string>

#include "online/OnlineResult.h"

namespace ompl_aatsipp::online
{
    /**
     * @brief Writes the closed-loop execution as one JSON object: control::writeJson's report of
     * the true motion ("summary", "segments", "collision", "samples") plus "replanning": count,
     * reasons (count per reason), latency_ms and cpu_latency_ms (p50, p99, max over the replans; wall and CPU time), arrived, arrival,
     * rechecks, failures (each classified) and "plans" (every planner call). `disturbance` is
     * written as given (e.g. "delay:1").
     */
    void writeOnlineJson(const OnlineResult &result, const std::string &disturbance, std::ostream &out, bool withSamples = true);
}

#endif
