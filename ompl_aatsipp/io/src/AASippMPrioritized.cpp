#include "ompl_aatsipp/io/AASippMPrioritized.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "Text.h"

namespace ompl_aatsipp::io
{
    std::vector<RobotTask> robotTasks(const AASippMInstance &instance)
    {
        std::vector<RobotTask> tasks;
        tasks.reserve(instance.agents.size());
        for (const AASippMAgent &a : instance.agents)
            tasks.push_back({a.id, toRobotSpec(a)});
        return tasks;
    }

    PrioritizedOptions prioritizedOptions(const AASippMInstance &instance)
    {
        const AASippMSearchOptions &s = instance.searchOptions;
        const auto refuse = [&](const std::string &tag, const std::string &value, const std::string &why) {
            throw std::invalid_argument("AA-SIPP-m instance '" + instance.name + "': <" + tag + "> = '" + value + "' " + why);
        };
        PrioritizedOptions o;
        o.settings = instance.settings;
        if (s.prioritization == "fifo")
            o.order = PrioritizedOptions::Order::AsGiven;
        else if (s.prioritization == "shortest_first")
            o.order = PrioritizedOptions::Order::ShortestFirst;
        else if (s.prioritization == "longest_first")
            o.order = PrioritizedOptions::Order::LongestFirst;
        else if (s.prioritization == "random")
            o.order = PrioritizedOptions::Order::Random;
        else
            refuse("prioritization", s.prioritization, "is not one of fifo, shortest_first, longest_first, random");
        if (s.rescheduling == "no")
            o.reorderOnFailure = false;
        else if (s.rescheduling == "rules")
            o.reorder = PrioritizedOptions::Reorder::FailedFirst;
        else if (s.rescheduling == "random")
            o.reorder = PrioritizedOptions::Reorder::Shuffle;
        else
            refuse("rescheduling", s.rescheduling, "is not one of no, rules, random");
        if (!(s.startSafeInterval >= 0.0) || !std::isfinite(s.startSafeInterval))
            refuse("startsafeinterval", detail::formatNumber(s.startSafeInterval), "is not a finite number >= 0");
        o.startSafeInterval = s.startSafeInterval;
        if (std::isnan(s.timeLimit))
            refuse("timelimit", "nan", "is not a number");
        // AA-SIPP-m's limit is in seconds; 0 would end the query before it starts, as it is refused here.
        if (s.timeLimit == 0.0)
            refuse("timelimit", "0", "leaves no time (give a positive number of seconds, or a negative one for none)");
        o.timeLimit = s.timeLimit < 0.0 ? std::numeric_limits<double>::infinity() : s.timeLimit;
        if (s.waitBeforeMove != 0.0)
            refuse("waitbeforemove", detail::formatNumber(s.waitBeforeMove),
                   "has no counterpart in this planner (0 only: agents move as soon as their plan says)");
        return o;
    }
}
