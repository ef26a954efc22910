#ifndef OMPL_AATSIPP_PLAN_SCENARIO_H
#define OMPL_AATSIPP_PLAN_SCENARIO_H

#include <memory>
#include <optional>

#include <ompl/base/PlannerStatus.h>

#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief One query of a scenario for AATSIPP: what to set beyond the scenario's own settings. */
    struct PlanRequest
    {
        PlannerSettingsOverrides settings;       ///< over the scenario's settings
        std::optional<double> acceleration;      ///< m/s^2; empty = AATSIPP's default (0, instantaneous timing)
        std::optional<double> arrivalTolerance;  ///< s; empty = AATSIPP's default
        std::optional<double> relativeArrivalTolerance;  ///< fraction of the plan's duration; empty = AATSIPP's default
        std::optional<double> diveWindow;        ///< s, SearchTuning::diveWindow; empty = AATSIPP's default
        std::optional<bool> inflateWaits;        ///< empty = AATSIPP's default (waits and moves); false = moves only (AA-SIPP-m's)
        double timeLimit = 10.0;                 ///< s of wall time for solve()
    };

    /** @brief What planning one query gave, and the settings it ran with. */
    struct PlanOutcome
    {
        ompl::base::PlannerStatus status;
        std::optional<Plan> plan;             ///< with EXACT_SOLUTION
        bool searchExhausted = false;         ///< no path exists for the query
        PlannerSettings settings;             ///< any-angle, turns, connectedness and inflate the planner used
        double acceleration = 0.0;            ///< m/s^2, the planner's timing (0 = instantaneous)
        bool inflateWaits = true;             ///< the inflation also held the waits (false: moves only)
        unsigned long long expansions = 0;
        unsigned long long generated = 0;
        double setupSeconds = 0.0;            ///< s of wall time for setup() (the safe-interval table)
        double solveSeconds = 0.0;            ///< s of wall time for solve()
    };

    /**
     * @brief Plans the scenario's query with a fresh AATSIPP on createSpaceInformation(scenario):
     * the scenario's settings with request.settings over them, then the request's timing and
     * tolerance. Throws ScenarioError for an invalid scenario and ompl::Exception for a refused
     * setting (naming it).
     */
    PlanOutcome planScenario(const std::shared_ptr<const Scenario> &scenario, const PlanRequest &request = {});

    /** @brief Verifier options for an outcome's plan: no contact, under the timing it was planned with. */
    VerifierOptions verifierOptionsFor(const PlanOutcome &outcome);
}

#endif
