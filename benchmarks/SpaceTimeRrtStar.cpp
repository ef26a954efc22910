#include "SpaceTimeRrtStar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SpaceTimeStateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/STRRTstar.h>

#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace ompl_aatsipp::bench
{
    namespace
    {
        constexpr double kMoveTolerance = 1e-9;  // m: shorter moves are waits

        double xOf(const ob::State *s) { return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values[0]; }
        double yOf(const ob::State *s) { return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values[1]; }
        double tOf(const ob::State *s) { return ob::SpaceTimeStateSpace::getStateTime(s); }

        void setSpaceTime(ob::State *s, double x, double y, double t)
        {
            auto *c = s->as<ob::CompoundState>();
            c->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = x;
            c->as<ob::RealVectorStateSpace::StateType>(0)->values[1] = y;
            c->as<ob::TimeStateSpace::StateType>(1)->position = t;
        }

        /**
         * The project's time-augmented checks, applied to (x, y, t) states: its own SpaceInformation
         * (FclValidityChecker, and a TimeAugmentedMotionValidator whose turns take no time), so
         * that ST-RRT* sees exactly the geometry AAt-SIPP plans against.
         */
        class TimeAugmentedChecks
        {
        public:
            explicit TimeAugmentedChecks(std::shared_ptr<const Scenario> scenario)
              : scenario_(scenario), si_(createSpaceInformation(std::move(scenario)))
            {
                validator_ = dynamic_cast<TimeAugmentedMotionValidator *>(si_->getMotionValidator().get());
                validator_->setInstantaneousTurns(true);
                restUntil_ = 0.0;
                for (const DynamicObstacle &o : scenario_->obstacles)
                    restUntil_ = std::max(restUntil_, o.endTime());
            }

            bool isValid(const ob::State *st) const
            {
                ob::ScopedState<TimeAugmentedStateSpace> s(si_);
                s->set(xOf(st), yOf(st), 0.0, tOf(st));
                return si_->isValid(s.get());
            }

            /** Motion a -> b as a translation along its own direction (a wait when it does not move). */
            bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> *lastValid) const
            {
                const double dx = xOf(b) - xOf(a), dy = yOf(b) - yOf(a);
                const double yaw = std::hypot(dx, dy) > kMoveTolerance ? std::atan2(dy, dx) : 0.0;
                ob::ScopedState<TimeAugmentedStateSpace> s1(si_), s2(si_);
                s1->set(xOf(a), yOf(a), yaw, tOf(a));
                s2->set(xOf(b), yOf(b), yaw, tOf(b));
                if (!lastValid)
                    return validator_->checkMotion(s1.get(), s2.get());
                ob::ScopedState<TimeAugmentedStateSpace> last(si_);
                std::pair<ob::State *, double> lv{last.get(), 0.0};
                const bool ok = validator_->checkMotion(s1.get(), s2.get(), lv);
                lastValid->second = lv.second;
                if (!ok && lastValid->first)
                {
                    const double u = lv.second;
                    setSpaceTime(lastValid->first, xOf(a) + u * dx, yOf(a) + u * dy, tOf(a) + u * (tOf(b) - tOf(a)));
                }
                return ok;
            }

            /** Whether the robot can stay at (x, y) from time t on: a wait past every obstacle's last waypoint. */
            bool canRestFrom(double x, double y, double t) const
            {
                ob::ScopedState<TimeAugmentedStateSpace> s1(si_), s2(si_);
                s1->set(x, y, 0.0, t);
                s2->set(x, y, 0.0, std::max(t, restUntil_) + 1.0);
                return validator_->checkMotion(s1.get(), s2.get());
            }

        private:
            std::shared_ptr<const Scenario> scenario_;
            ob::SpaceInformationPtr si_;
            TimeAugmentedMotionValidator *validator_ = nullptr;
            double restUntil_ = 0.0;  // s, when the last obstacle comes to rest
        };

        /**
         * The cells and disks at the state's time; a state exactly at the goal is valid only when
         * the robot can rest there from then on. ST-RRT* roots its goal tree at goal samples it
         * found valid, and reaches goal roots only, so every solution it returns can end at rest,
         * however its goal tree is rewired.
         */
        class SpaceTimeValidityChecker : public ob::StateValidityChecker
        {
        public:
            SpaceTimeValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const TimeAugmentedChecks> checks,
                                     Point2 goal)
              : ob::StateValidityChecker(si), checks_(std::move(checks)), goal_(goal)
            {
            }
            bool isValid(const ob::State *state) const override
            {
                if (!si_->satisfiesBounds(state) || !checks_->isValid(state))
                    return false;
                return xOf(state) != goal_.x || yOf(state) != goal_.y || checks_->canRestFrom(goal_.x, goal_.y, tOf(state));
            }

        private:
            std::shared_ptr<const TimeAugmentedChecks> checks_;
            Point2 goal_;
        };

        class SpaceTimeMotionValidator : public ob::MotionValidator
        {
        public:
            SpaceTimeMotionValidator(const ob::SpaceInformationPtr &si, std::shared_ptr<const TimeAugmentedChecks> checks)
              : ob::MotionValidator(si), checks_(std::move(checks))
            {
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2) const override
            {
                const bool ok = checks_->checkMotion(s1, s2, nullptr);
                (ok ? valid_ : invalid_)++;
                return ok;
            }
            bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &lastValid) const override
            {
                const bool ok = checks_->checkMotion(s1, s2, &lastValid);
                (ok ? valid_ : invalid_)++;
                return ok;
            }

        private:
            std::shared_ptr<const TimeAugmentedChecks> checks_;
        };

        /** The goal cell's centre at any time (the validity checker asks that the robot can rest there). */
        class SpaceTimeGoalState : public ob::GoalState
        {
        public:
            using ob::GoalState::GoalState;
            /** Distance in the plane; time is free. */
            double distanceGoal(const ob::State *st) const override
            {
                return std::hypot(xOf(st) - xOf(getState()), yOf(st) - yOf(getState()));
            }
        };
    }

    Plan planWithHeadings(const std::vector<TimedPose> &positions, const RobotSpec &robot)
    {
        Plan plan;
        if (positions.empty())
            return plan;
        double heading = robot.startHeading;
        plan.waypoints.push_back({positions.front().t, positions.front().x, positions.front().y, heading});
        for (std::size_t i = 1; i < positions.size(); ++i)
        {
            const TimedPose &a = positions[i - 1], &b = positions[i];
            if (std::hypot(b.x - a.x, b.y - a.y) > kMoveTolerance)
            {
                const double h = std::atan2(b.y - a.y, b.x - a.x);
                if (angularDistance(h, heading) > 0.0)
                    plan.waypoints.push_back({a.t, a.x, a.y, h});
                heading = h;
            }
            else if (b.t == a.t)
                continue;
            plan.waypoints.push_back({b.t, b.x, b.y, heading});
        }
        if (robot.goalHeading && angularDistance(*robot.goalHeading, heading) > 0.0)
        {
            TimedPose last = plan.waypoints.back();
            last.yaw = *robot.goalHeading;
            plan.waypoints.push_back(last);
        }
        return plan;
    }

    ot::Benchmark::CompleteExperiment benchmarkStrrtStar(const std::shared_ptr<const Scenario> &scenario,
                                                         const ot::Benchmark::Request &request,
                                                         const std::function<void(ot::Benchmark &)> &setupExperiment,
                                                         const SpaceTimeJudge &judge)
    {
        const Grid &grid = scenario->grid;
        auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(0, grid.width() * grid.cellSize());
        bounds.setHigh(1, grid.height() * grid.cellSize());
        plane->setBounds(bounds);
        auto space = std::make_shared<ob::SpaceTimeStateSpace>(plane, scenario->robot.moveSpeed);

        auto si = std::make_shared<ob::SpaceInformation>(space);
        auto checks = std::make_shared<const TimeAugmentedChecks>(scenario);
        const Point2 s = scenario->startPoint(), g = scenario->goalPoint();
        si->setStateValidityChecker(std::make_shared<SpaceTimeValidityChecker>(si, checks, g));
        si->setMotionValidator(std::make_shared<SpaceTimeMotionValidator>(si, checks));
        si->setup();

        og::SimpleSetup ss(si);
        ob::ScopedState<> start(si);
        setSpaceTime(start.get(), s.x, s.y, 0.0);
        ss.setStartState(start);
        auto goal = std::make_shared<SpaceTimeGoalState>(si);
        ob::ScopedState<> goalState(si);
        setSpaceTime(goalState.get(), g.x, g.y, 0.0);
        goal->setState(goalState);
        ss.setGoal(goal);

        auto planner = std::make_shared<og::STRRTstar>(si);
        planner->setName(kStrrtStarName);

        ot::Benchmark b(ss);
        setupExperiment(b);
        b.addPlanner(planner);

        // Time to the first solution ST-RRT* reports (it then keeps shortening the arrival time).
        std::chrono::steady_clock::time_point runStart;
        std::optional<double> firstSolution;
        ss.getProblemDefinition()->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost) {
                if (!firstSolution)
                    firstSolution = std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
            });
        b.setPreRunEvent([&](const ob::PlannerPtr &) {
            firstSolution.reset();
            runStart = std::chrono::steady_clock::now();
        });
        b.setPostRunEvent([&](const ob::PlannerPtr &p, ot::Benchmark::RunProperties &run) {
            const ob::ProblemDefinitionPtr &pdef = p->getProblemDefinition();
            if (firstSolution)
                run["time to first solution REAL"] = std::to_string(*firstSolution);
            if (!pdef->hasExactSolution())
            {
                judge(nullptr, run);
                return;
            }
            std::vector<TimedPose> positions;
            for (const ob::State *st : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
                positions.push_back({tOf(st), xOf(st), yOf(st), 0.0});
            const Plan plan = planWithHeadings(positions, scenario->robot);
            judge(&plan, run);
        });
        b.benchmark(request);
        return b.getRecordedExperimentData();
    }
}
