#ifndef OMPL_AATSIPP_PLANNER_REGISTRY_H
#define OMPL_AATSIPP_PLANNER_REGISTRY_H

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "ompl_aatsipp/PlannerConfig.h"

/**
 * @file
 * Choosing a planner by name, the way MoveIt and OMPL.app do it with their hard-coded
 * name -> allocator tables, but as a table users can extend. See docs/selecting-by-name.md.
 */
namespace ompl_aatsipp
{
    /** @brief Registry name of AAt-SIPP with its defaults (any-angle, turns planned, 4-connected). */
    inline constexpr const char *kAATSIPPName = "geometric::AATSIPP";
    /** @brief Registry name of the AA-SIPP configuration: any-angle, turns take no time. */
    inline constexpr const char *kAASIPPName = "geometric::AA-SIPP";
    /** @brief Registry name of the SIPP configuration: no any-angle, turns take no time, 8-connected. */
    inline constexpr const char *kSIPPName = "geometric::SIPP";

    /** @brief AAt-SIPP with its defaults, named "AATSIPP"; an ompl::base::PlannerAllocator. */
    ompl::base::PlannerPtr allocateAATSIPP(const ompl::base::SpaceInformationPtr &si);
    /** @brief AATSIPP with any_angle = 1, plan_for_turns = 0, named "AA-SIPP"; an ompl::base::PlannerAllocator. */
    ompl::base::PlannerPtr allocateAASIPP(const ompl::base::SpaceInformationPtr &si);
    /** @brief AATSIPP with any_angle = 0, plan_for_turns = 0, connectedness = 3, named "SIPP"; an ompl::base::PlannerAllocator. */
    ompl::base::PlannerPtr allocateSIPP(const ompl::base::SpaceInformationPtr &si);

    /** @brief What applying a configuration's parameters did. */
    struct ParamReport
    {
        std::vector<std::string> unknown;   ///< keys the planner declares no parameter for (left unset)
        std::vector<std::string> rejected;  ///< "key = 'value': reason" for values the planner refused (it keeps its old value)
        /** @brief True when every key was known and accepted. */
        bool ok() const { return unknown.empty() && rejected.empty(); }
    };

    /**
     * @brief Sets each key through `planner.params().setParam()`, as MoveIt's
     * `params().setParams(config)` does, but one key at a time so that every unknown key and
     * every refused value is reported (and logged with OMPL_WARN) instead of the first failure
     * ending the call or, with ignoreUnknown, nothing being said at all.
     *
     * The values mean what they mean to `params().setParams()`: this project's planners read
     * every string with ParamParsing.h (YAML's boolean spellings, whole numbers only), so a
     * configuration gives the same planner here, through the plugin and through setParams(),
     * and a value that does not parse is refused (in `rejected`) rather than read as a default.
     * For other planners' OMPL boolean parameters, which would read "no" as true, the YAML
     * spellings are translated to 1/0 first and anything else is refused. Keys in `ignored` are
     * skipped silently.
     */
    ParamReport applyPlannerParams(ompl::base::Planner &planner, const std::map<std::string, std::string> &params,
                                   const std::vector<std::string> &ignored = {});

    /** @brief A planner made from a PlannerConfig, with the report of its parameters. */
    struct ConfiguredPlanner
    {
        ompl::base::PlannerPtr planner;  ///< named after the configuration
        ParamReport report;
    };

    /**
     * @brief Names mapped to ompl::base::PlannerAllocators.
     *
     * A default-constructed registry is empty; withBuiltins() and defaultPlannerRegistry() hold
     * this project's planners under kAATSIPPName, kAASIPPName and kSIPPName. Any allocator can be
     * added, e.g. `registry.add("geometric::RRTConnect", [](auto &si) { return std::make_shared<ompl::geometric::RRTConnect>(si); })`.
     * Not synchronised: register at start-up, before planning threads look names up.
     */
    class PlannerRegistry
    {
    public:
        /** @brief A registry holding this project's planners. */
        static PlannerRegistry withBuiltins();

        /** @brief Adds `allocator` under `name`; throws ompl::Exception for an empty name, a taken name or an empty allocator. */
        void add(const std::string &name, ompl::base::PlannerAllocator allocator, const std::string &description = "");
        /** @brief Removes `name`; returns whether it was there. */
        bool remove(const std::string &name);
        bool contains(const std::string &name) const { return entries_.count(name) != 0; }
        /** @brief Registered names in alphabetical order. */
        std::vector<std::string> names() const;
        /** @brief One line on what `name` allocates; throws ompl::Exception naming the known names when unknown. */
        const std::string &description(const std::string &name) const;
        /** @brief The allocator of `name`; throws ompl::Exception naming the known names when unknown. */
        const ompl::base::PlannerAllocator &allocator(const std::string &name) const;

        /** @brief A new planner of type `name` on `si`; throws ompl::Exception naming the known names when unknown. */
        ompl::base::PlannerPtr allocate(const std::string &name, const ompl::base::SpaceInformationPtr &si) const;
        /**
         * @brief A planner of type config.type on `si`, named config.name (when not empty), with
         * config.params applied by applyPlannerParams(). Unknown keys and refused values are in the
         * report, not thrown; an unknown type throws ompl::Exception.
         */
        ConfiguredPlanner allocate(const PlannerConfig &config, const ompl::base::SpaceInformationPtr &si) const;

    private:
        struct Entry
        {
            ompl::base::PlannerAllocator allocator;
            std::string description;
        };
        const Entry &entry(const std::string &name) const;
        std::map<std::string, Entry> entries_;
    };

    /** @brief The process-wide registry, made by PlannerRegistry::withBuiltins() on first use. */
    PlannerRegistry &defaultPlannerRegistry();

    /**
     * @brief MoveIt's planner-allocator call without MoveIt types: a planner of `type` from the
     * default registry on `si`, named `newName` (when not empty), with `config` applied.
     *
     * MoveIt's `ompl_interface::ConfiguredPlannerAllocator` is
     * `std::function<PlannerPtr(const SpaceInformationPtr &si, const std::string &new_name,
     * const ModelBasedPlanningContextSpecification &spec)>`; forward `spec.config_` as `config`
     * (docs/selecting-by-name.md has the three lines). MoveIt leaves its own keys in that map,
     * so "type" and the planning-context keys (longest_valid_segment_fraction,
     * projection_evaluator, max_planning_threads, max_solution_segment_length,
     * minimum_waypoint_count, interpolate, simplify_solutions, hybridize,
     * multi_query_planning_enabled, optimization_objective, enforce_joint_model_state_space,
     * enforce_constrained_state_space) are skipped; any other unknown key is logged with
     * OMPL_WARN, and so is a refused value. Does not call setup(): OMPL calls it before solve().
     * Throws ompl::Exception for an unknown type.
     */
    ompl::base::PlannerPtr allocateConfiguredPlanner(const std::string &type, const ompl::base::SpaceInformationPtr &si,
                                                     const std::string &newName,
                                                     const std::map<std::string, std::string> &config);
}

#endif
