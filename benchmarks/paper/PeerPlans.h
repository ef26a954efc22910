// Table 2 beside the authors' planner: AA-SIPP-m plans the same task at the same inflate (its
// `inflatecollisionintervals`, a margin in its move checks only), and its logged path is executed
// with the same controller as ours.
#ifndef OMPL_AATSIPP_BENCHMARKS_PAPER_PEER_PLANS_H
#define OMPL_AATSIPP_BENCHMARKS_PAPER_PEER_PLANS_H

#include <string>

#include "Experiment.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::paper
{
    /**
     * @brief Writes the task as an AA-SIPP-m all-in-one file `xmlPath` (any-angle, turns, the given
     * connectedness and inflate), runs the executable `peer` on it and reads the path from the
     * log it writes beside the file (`<stem>_log.xml`). Unsolved when the log says no path was
     * found. The result's planningTime is the log's runtime; `verified` is this project's
     * verifier on the logged path (uniform timing, no margin). Throws std::runtime_error naming
     * the executable and the file when the peer cannot be run, is killed, or writes no log.
     */
    PlanResult planWithAASippM(const std::string &peer, const Scenario &scenario, unsigned connectedness, double inflate,
                               const std::string &xmlPath);
}

#endif
