#include "ompl_aatsipp/io/AASippMPrioritized.h"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "Text.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        using Order = PrioritizedOptions::Order;
        const std::vector<std::pair<const char *, Order>> kOrders = {
            {"fifo", Order::AsGiven}, {"shortest_first", Order::ShortestFirst}, {"longest_first", Order::LongestFirst}, {"random", Order::Random}};
        using Reorder = std::optional<PrioritizedOptions::Reorder>;  // none: no new order after a failure
        const std::vector<std::pair<const char *, Reorder>> kReschedulings = {
            {"no", std::nullopt}, {"rules", PrioritizedOptions::Reorder::FailedFirst}, {"random", PrioritizedOptions::Reorder::Shuffle}};

        template <typename T>
        std::vector<std::string> namesOf(const std::vector<std::pair<const char *, T>> &choices)
        {
            std::vector<std::string> names;
            for (const auto &entry : choices)
                names.emplace_back(entry.first);
            return names;
        }

        /** The meaning of a name among the choices; none when it is not one of them, and then `names` lists them all. */
        template <typename T>
        std::optional<T> chosen(const std::string &value, const std::vector<std::pair<const char *, T>> &choices, std::string &names)
        {
            names.clear();
            for (const auto &[name, meaning] : choices)
            {
                if (value == name)
                    return meaning;
                names += (names.empty() ? "" : ", ") + std::string(name);
            }
            return std::nullopt;
        }
    }

    PrioritizedOptions::Order prioritizationOrder(const std::string &name)
    {
        std::string names;
        if (const std::optional<Order> o = chosen(name, kOrders, names))
            return *o;
        throw std::invalid_argument("prioritization '" + name + "' is not one of " + names);
    }

    std::vector<std::string> prioritizationNames() { return namesOf(kOrders); }

    std::vector<std::string> reschedulingNames() { return namesOf(kReschedulings); }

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
        // The value's entry among a tag's choices, or a refusal that lists them.
        const auto choose = [&](const std::string &tag, const std::string &value, const auto &choices) {
            std::string names;
            const auto meaning = chosen(value, choices, names);
            if (!meaning)
                refuse(tag, value, "is not one of " + names);
            return *meaning;
        };

        PrioritizedOptions o;
        o.settings = instance.settings;
        o.order = choose("prioritization", s.prioritization, kOrders);
        const Reorder reorder = choose("rescheduling", s.rescheduling, kReschedulings);
        o.reorderOnFailure = reorder.has_value();
        o.reorder = reorder.value_or(PrioritizedOptions::Reorder::FailedFirst);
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
