#include "ompl_aatsipp/ScenarioSetup.h"

#include <cmath>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Exception.h>

#include "ompl_aatsipp/ArrivalTimeObjective.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ompl_aatsipp
{
    namespace
    {
        // Planners land on cell centres up to rounding; a tighter threshold would reject them.
        constexpr double kGoalThreshold = 1e-6;

        using StateType = TimeAugmentedStateSpace::StateType;

        void requireTimeAugmented(const ompl::base::SpaceInformation &si, const char *who)
        {
            if (!dynamic_cast<const TimeAugmentedStateSpace *>(si.getStateSpace().get()))
                throw ompl::Exception(std::string(who) + ": the space information must use a TimeAugmentedStateSpace");
        }
    }

    double SpaceTimeGoal::distanceGoal(const ompl::base::State *st) const
    {
        const auto *s = st->as<StateType>();
        const auto *g = state_->as<StateType>();
        double d = std::hypot(s->getX() - g->getX(), s->getY() - g->getY());
        if (heading_)
            d += angularDistance(s->getYaw(), *heading_);
        return d;
    }

    ompl::base::SpaceInformationPtr createSpaceInformation(std::shared_ptr<const Scenario> scenario, double inflate)
    {
        if (!scenario)
            throw ompl::Exception("createSpaceInformation: the scenario is null");
        scenario->validate();

        auto space = std::make_shared<TimeAugmentedStateSpace>(scenario->robot.moveSpeed);
        ompl::base::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(0, scenario->grid.width() * scenario->grid.cellSize());
        bounds.setHigh(1, scenario->grid.height() * scenario->grid.cellSize());
        space->setSpaceBounds(bounds);

        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<FclValidityChecker>(si, scenario, inflate));
        auto validator = std::make_shared<TimeAugmentedMotionValidator>(si);
        // Plans of the AA-SIPP configuration turn in zero time; the validator must accept them.
        validator->setInstantaneousTurns(!scenario->settings.planForTurns);
        si->setMotionValidator(validator);
        si->setup();
        return si;
    }

    ompl::base::ProblemDefinitionPtr createProblemDefinition(const ompl::base::SpaceInformationPtr &si)
    {
        if (!si)
            throw ompl::Exception("createProblemDefinition: the space information is null");
        return createProblemDefinition(si, scenarioOf(*si)->robot);
    }

    ompl::base::ProblemDefinitionPtr createProblemDefinition(const ompl::base::SpaceInformationPtr &si, const RobotSpec &robot)
    {
        if (!si)
            throw ompl::Exception("createProblemDefinition: the space information is null");
        const Grid &grid = scenarioOf(*si)->grid;
        if (grid.isBlocked(robot.start) || grid.isBlocked(robot.goal))
            throw ompl::Exception("createProblemDefinition: the " + std::string(grid.isBlocked(robot.start) ? "start" : "goal") +
                                  " cell is outside the grid or blocked");
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);

        ompl::base::State *state = si->allocState();
        const Point2 start = grid.center(robot.start);
        state->as<StateType>()->set(start.x, start.y, wrapAngle(robot.startHeading), 0.0);
        pdef->addStartState(state);

        // Time is free at the goal; the goal state's t = 0 only matters to planners that sample it.
        const Point2 goal = grid.center(robot.goal);
        state->as<StateType>()->set(goal.x, goal.y, wrapAngle(robot.goalHeading.value_or(0.0)), 0.0);
        auto spaceTimeGoal = std::make_shared<SpaceTimeGoal>(si);
        spaceTimeGoal->setState(state);
        spaceTimeGoal->setHeading(robot.goalHeading);
        spaceTimeGoal->setThreshold(kGoalThreshold);
        pdef->setGoal(spaceTimeGoal);
        si->freeState(state);
        return pdef;
    }

    ompl::geometric::SimpleSetupPtr createSimpleSetup(std::shared_ptr<const Scenario> scenario, double inflate)
    {
        const ompl::base::SpaceInformationPtr si = createSpaceInformation(std::move(scenario), inflate);
        const ompl::base::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto setup = std::make_shared<ompl::geometric::SimpleSetup>(si);
        setup->setStartState(ompl::base::ScopedState<>(si->getStateSpace(), pdef->getStartState(0)));
        setup->setGoal(pdef->getGoal());
        auto objective = std::make_shared<ArrivalTimeObjective>(si);
        setup->setOptimizationObjective(objective);
        // setGoal() made a simplifier for the goal with OMPL's default objective (path length).
        setup->getPathSimplifier() = std::make_shared<ompl::geometric::PathSimplifier>(si, pdef->getGoal(), objective);
        return setup;
    }

    std::shared_ptr<const Scenario> scenarioOf(const ompl::base::SpaceInformation &si)
    {
        const auto *checker = dynamic_cast<const FclValidityChecker *>(si.getStateValidityChecker().get());
        if (!checker)
            throw ompl::Exception("scenarioOf: the space information's state validity checker is not an "
                                  "ompl_aatsipp::FclValidityChecker, so it carries no scenario");
        return checker->scenarioPtr();
    }

    Plan toPlan(const ompl::geometric::PathGeometric &path)
    {
        requireTimeAugmented(*path.getSpaceInformation(), "toPlan");
        Plan plan;
        plan.waypoints.reserve(path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const auto *s = path.getState(i)->as<StateType>();
            plan.waypoints.push_back({s->getTime(), s->getX(), s->getY(), s->getYaw()});
        }
        return plan;
    }

    ompl::geometric::PathGeometric toPath(const ompl::base::SpaceInformationPtr &si, const Plan &plan)
    {
        if (!si)
            throw ompl::Exception("toPath: the space information is null");
        requireTimeAugmented(*si, "toPath");
        ompl::geometric::PathGeometric path(si);
        ompl::base::State *state = si->allocState();
        for (const TimedPose &w : plan.waypoints)
        {
            state->as<StateType>()->set(w.x, w.y, wrapAngle(w.yaw), w.t);
            path.append(state);
        }
        si->freeState(state);
        return path;
    }
}
