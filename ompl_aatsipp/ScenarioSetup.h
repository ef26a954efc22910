#ifndef OMPL_AATSIPP_SCENARIO_SETUP_H
#define OMPL_AATSIPP_SCENARIO_SETUP_H

#include <memory>
#include <optional>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief A goal pose whose heading may be "any"; time is free. */
    class SpaceTimeGoal : public ompl::base::GoalState
    {
    public:
        explicit SpaceTimeGoal(const ompl::base::SpaceInformationPtr &si) : ompl::base::GoalState(si) {}
        /** @brief Empty = any heading satisfies the goal. */
        void setHeading(std::optional<double> heading) { heading_ = heading; }
        const std::optional<double> &getHeading() const { return heading_; }
        /** @brief Distance in (x, y) (plus heading, when one is required); time is ignored. */
        double distanceGoal(const ompl::base::State *st) const override;

    private:
        std::optional<double> heading_;
    };

    /**
     * @brief SpaceInformation for a scenario: TimeAugmentedStateSpace bounded by the grid, an
     * FclValidityChecker owning the scenario, and a TimeAugmentedMotionValidator. Calls setup().
     * Validates the scenario first (throws ScenarioError). The validator's turns are instantaneous
     * when scenario->settings.planForTurns is false. The checker demands `inflate` metres of
     * clearance from dynamic obstacles (0: contact), not settings.inflate; AATSIPP plans with
     * the checker's value unless its own `inflate` is set.
     */
    ompl::base::SpaceInformationPtr createSpaceInformation(std::shared_ptr<const Scenario> scenario, double inflate = 0.0);

    /** @brief Start (start cell, start heading, t = 0) and SpaceTimeGoal (goal cell, goal heading or any). */
    ompl::base::ProblemDefinitionPtr createProblemDefinition(const ompl::base::SpaceInformationPtr &si);
    /**
     * @brief The same for another robot task on si's map and obstacles (its start and goal cells and
     * headings; speeds and radius stay si's scenario's): one SpaceInformation, and one planner
     * keeping its safe-interval work, serve many queries. Throws ompl::Exception for a blocked cell.
     */
    ompl::base::ProblemDefinitionPtr createProblemDefinition(const ompl::base::SpaceInformationPtr &si, const RobotSpec &robot);

    /**
     * @brief A ready og::SimpleSetup for a scenario: createSpaceInformation(scenario, inflate), the
     * start and goal of createProblemDefinition() set through setStartState() and setGoal() (so
     * that SimpleSetup's PathSimplifier knows the goal), an ArrivalTimeObjective, and no planner
     * (setPlanner() one, e.g. from the PlannerRegistry). SimpleSetup::solve() and
     * simplifySolution() then work as in any OMPL program; docs/user-guide.md says what
     * simplification does to a time-augmented path. Throws like createSpaceInformation().
     */
    ompl::geometric::SimpleSetupPtr createSimpleSetup(std::shared_ptr<const Scenario> scenario, double inflate = 0.0);

    /** @brief The scenario owned by si's FclValidityChecker; throws ompl::Exception when si has none. */
    std::shared_ptr<const Scenario> scenarioOf(const ompl::base::SpaceInformation &si);

    /** @brief Waypoints of a time-augmented path. */
    Plan toPlan(const ompl::geometric::PathGeometric &path);
    /** @brief A time-augmented path through the plan's waypoints. */
    ompl::geometric::PathGeometric toPath(const ompl::base::SpaceInformationPtr &si, const Plan &plan);
}

#endif
