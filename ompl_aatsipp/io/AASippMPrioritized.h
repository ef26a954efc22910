#ifndef OMPL_AATSIPP_IO_AASIPPM_PRIORITIZED_H
#define OMPL_AATSIPP_IO_AASIPPM_PRIORITIZED_H

#include <string>
#include <vector>

#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/io/AASippM.h"

/**
 * @file
 * An AA-SIPP-m instance as a prioritized query: its agents as tasks and its <algorithm> as
 * PrioritizedOptions, so that planPrioritized() plans it as AA-SIPP-m does (`aatsipp prioritized`).
 */
namespace ompl_aatsipp::io
{
    /** @brief The agents as prioritized-planning tasks, in file order, with their ids (toRobotSpec()). */
    std::vector<RobotTask> robotTasks(const AASippMInstance &instance);

    /**
     * @brief The options with which AA-SIPP-m plans the instance.
     *
     * - settings: the instance's (<allowanyangle>, <connectedness>, <planforturns>,
     *   <inflatecollisionintervals>);
     * - <prioritization>: fifo, shortest_first, longest_first or random (PrioritizedOptions::Order);
     * - <rescheduling>: no (no new order after a failure), rules (the failed agent first) or
     *   random (a fresh random order) (reorderOnFailure, PrioritizedOptions::Reorder);
     * - <startsafeinterval>: time units, seconds at AA-SIPP-m's unit speeds (startSafeInterval);
     * - <timelimit>: seconds, none when negative (timeLimit +infinity).
     *
     * Refused with std::invalid_argument naming the tag and its value: a name not listed, a
     * negative or infinite start safe interval, a time limit of 0 or NaN, and <waitbeforemove>
     * other than 0, which has no counterpart here. The rest keep PrioritizedOptions' defaults.
     */
    PrioritizedOptions prioritizedOptions(const AASippMInstance &instance);

    /**
     * @brief The order a <prioritization> name stands for: fifo, shortest_first, longest_first or
     * random. Refused with std::invalid_argument naming the value and the choices.
     */
    PrioritizedOptions::Order prioritizationOrder(const std::string &name);

    /** @brief The <prioritization> names prioritizationOrder() knows, in the order it lists them. */
    std::vector<std::string> prioritizationNames();

    /** @brief The <rescheduling> names prioritizedOptions() knows: no, rules, random. */
    std::vector<std::string> reschedulingNames();
}

#endif
