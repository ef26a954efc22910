#include "ompl_aatsipp/PlannerRegistry.h"

#include <algorithm>
#include <cctype>

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_aatsipp/AATSIPP.h"

namespace ob = ompl::base;

namespace ompl_aatsipp
{
    namespace
    {
        ob::PlannerPtr configuredSipp(const ob::SpaceInformationPtr &si, const char *name, bool anyAngle, bool planForTurns,
                                      unsigned int connectedness)
        {
            auto planner = std::make_shared<AATSIPP>(si);
            planner->setName(name);
            planner->setAnyAngle(anyAngle);
            planner->setPlanForTurns(planForTurns);
            planner->setConnectedness(connectedness);
            return planner;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return s;
        }

        // OMPL's SpecificParam<bool> reads every string but "0" and "false" as true ("no" would switch a flag on).
        bool normaliseBool(const std::string &value, std::string &out)
        {
            const std::string v = lower(value);
            if (v == "1" || v == "true" || v == "yes" || v == "on")
                out = "1";
            else if (v == "0" || v == "false" || v == "no" || v == "off")
                out = "0";
            else
                return false;
            return true;
        }

        // Keys MoveIt leaves in ModelBasedPlanningContextSpecification::config_ for its own planning context.
        const std::vector<std::string> &moveItContextKeys()
        {
            static const std::vector<std::string> keys = {
                "type", "longest_valid_segment_fraction", "projection_evaluator", "max_planning_threads",
                "max_solution_segment_length", "minimum_waypoint_count", "interpolate", "simplify_solutions", "hybridize",
                "multi_query_planning_enabled", "optimization_objective", "enforce_joint_model_state_space",
                "enforce_constrained_state_space"};
            return keys;
        }
    }

    ob::PlannerPtr allocateAATSIPP(const ob::SpaceInformationPtr &si) { return std::make_shared<AATSIPP>(si); }
    ob::PlannerPtr allocateAASIPP(const ob::SpaceInformationPtr &si) { return configuredSipp(si, "AA-SIPP", true, false, 2); }
    ob::PlannerPtr allocateSIPP(const ob::SpaceInformationPtr &si) { return configuredSipp(si, "SIPP", false, false, 3); }

    ParamReport applyPlannerParams(ob::Planner &planner, const std::map<std::string, std::string> &params,
                                   const std::vector<std::string> &ignored)
    {
        ParamReport report;
        ob::ParamSet &set = planner.params();
        for (const auto &[key, raw] : params)
        {
            if (std::find(ignored.begin(), ignored.end(), key) != ignored.end())
                continue;
            if (!set.hasParam(key))
            {
                report.unknown.push_back(key);
                std::vector<std::string> names;
                set.getParamNames(names);
                std::string known;
                for (const std::string &n : names)
                    known += (known.empty() ? "" : ", ") + n;
                OMPL_WARN("%s: unknown parameter '%s' ignored (it has: %s)", planner.getName().c_str(), key.c_str(), known.c_str());
                continue;
            }
            std::string value = raw;
            std::string reason;
            if (dynamic_cast<const ob::SpecificParam<bool> *>(set.getParam(key).get()) && !normaliseBool(raw, value))
                reason = "not a boolean (1/0, true/false, yes/no, on/off)";
            else
            {
                try
                {
                    if (!set.setParam(key, value))
                        reason = "not a valid value";
                }
                catch (const std::exception &e)  // AATSIPP's setters throw ompl::Exception; OMPL's number parsing throws too
                {
                    reason = e.what();
                }
            }
            if (!reason.empty())
            {
                report.rejected.push_back(key + " = '" + raw + "': " + reason);
                OMPL_WARN("%s: parameter %s = '%s' refused: %s", planner.getName().c_str(), key.c_str(), raw.c_str(), reason.c_str());
            }
        }
        return report;
    }

    PlannerRegistry PlannerRegistry::withBuiltins()
    {
        PlannerRegistry r;
        r.add(kAATSIPPName, allocateAATSIPP, "AAt-SIPP: any-angle SIPP with turns in place (ICR 2019), 4-connected");
        r.add(kAASIPPName, allocateAASIPP, "AA-SIPP: any-angle SIPP, turns take no time (AATSIPP plan_for_turns=0)");
        r.add(kSIPPName, allocateSIPP, "SIPP on the 8-connected grid, turns take no time (AATSIPP any_angle=0 plan_for_turns=0 connectedness=3)");
        return r;
    }

    void PlannerRegistry::add(const std::string &name, ob::PlannerAllocator allocator, const std::string &description)
    {
        if (name.empty())
            throw ompl::Exception("PlannerRegistry: a planner needs a non-empty name");
        if (!allocator)
            throw ompl::Exception("PlannerRegistry: the allocator of '" + name + "' is empty");
        if (contains(name))
            throw ompl::Exception("PlannerRegistry: '" + name + "' is registered already (remove() it first to replace it)");
        entries_.emplace(name, Entry{std::move(allocator), description});
    }

    bool PlannerRegistry::remove(const std::string &name) { return entries_.erase(name) != 0; }

    std::vector<std::string> PlannerRegistry::names() const
    {
        std::vector<std::string> out;
        for (const auto &kv : entries_)
            out.push_back(kv.first);
        return out;
    }

    const PlannerRegistry::Entry &PlannerRegistry::entry(const std::string &name) const
    {
        const auto it = entries_.find(name);
        if (it != entries_.end())
            return it->second;
        std::string known;
        for (const auto &kv : entries_)
            known += (known.empty() ? "" : ", ") + kv.first;
        throw ompl::Exception("PlannerRegistry: unknown planner '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
    }

    const std::string &PlannerRegistry::description(const std::string &name) const { return entry(name).description; }
    const ob::PlannerAllocator &PlannerRegistry::allocator(const std::string &name) const { return entry(name).allocator; }

    ob::PlannerPtr PlannerRegistry::allocate(const std::string &name, const ob::SpaceInformationPtr &si) const
    {
        ob::PlannerPtr planner = entry(name).allocator(si);
        if (!planner)
            throw ompl::Exception("PlannerRegistry: the allocator of '" + name + "' returned no planner");
        return planner;
    }

    ConfiguredPlanner PlannerRegistry::allocate(const PlannerConfig &config, const ob::SpaceInformationPtr &si) const
    {
        ConfiguredPlanner out;
        out.planner = allocate(config.type, si);
        if (!config.name.empty())
            out.planner->setName(config.name);
        out.report = applyPlannerParams(*out.planner, config.params);
        return out;
    }

    PlannerRegistry &defaultPlannerRegistry()
    {
        static PlannerRegistry registry = PlannerRegistry::withBuiltins();
        return registry;
    }

    ob::PlannerPtr allocateConfiguredPlanner(const std::string &type, const ob::SpaceInformationPtr &si, const std::string &newName,
                                             const std::map<std::string, std::string> &config)
    {
        ob::PlannerPtr planner = defaultPlannerRegistry().allocate(type, si);
        if (!newName.empty())
            planner->setName(newName);
        applyPlannerParams(*planner, config, moveItContextKeys());
        return planner;
    }
}
