#ifndef OMPL_AATSIPP_CONTROL_REPORTWRITER_H
#define OMPL_AATSIPP_CONTROL_REPORTWRITER_H

#include <ostream>

#include "control/ExecutionReport.h"

namespace ompl_aatsipp::control
{
    /**
     * @brief Writes the samples as CSV: a header line, then one row per grid time with columns
     * t, segment, x, y, yaw, vx, vy, vyaw, ax, ay, ayaw (executed), the same nine prefixed `ref_`,
     * and plan_x, plan_y, plan_yaw. Numbers round-trip (17 significant digits).
     */
    void writeCsv(const ExecutionReport &report, std::ostream &out);

    /**
     * @brief Writes the report as one JSON object: "summary" (RMSEs, deviations, limit usage,
     * success, the grid and the integrator's work), "segments", "collision" (null without a Workspace) and, when `withSamples`,
     * "samples" as column arrays named like the CSV columns. Non-finite numbers are written as null.
     */
    void writeJson(const ExecutionReport &report, std::ostream &out, bool withSamples = true);
}

#endif
