#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

using namespace ompl_aatsipp;
using ompl_aatsipp::test::expectThrowWith;
using ompl_aatsipp::test::kPi;

namespace
{
    using State = ompl::base::ScopedState<TimeAugmentedStateSpace>;

    // 6 x 4 cells of 0.5 m, 2 m/s, pi rad/s; start (col 0, row 3) at (0.25, 0.25) m, goal (col 5, row 3) at (2.75, 0.25) m.
    std::shared_ptr<const Scenario> smallRoom(std::optional<double> goalHeading = std::nullopt, bool planForTurns = true)
    {
        Scenario s = test::openRoom(6, 4, 0.2, 0.5);
        s.robot.moveSpeed = 2.0;
        s.robot.rotationSpeed = kPi;
        s.robot.startHeading = 0.0;
        s.robot.goalHeading = goalHeading;
        s.settings.planForTurns = planForTurns;
        return std::make_shared<const Scenario>(s);
    }

    State at(const ompl::base::SpaceInformationPtr &si, double x, double y, double yaw, double t)
    {
        State s(si);
        s->set(x, y, yaw, t);
        return s;
    }
}

TEST(ScenarioSetup, CreatesASpaceBoundedByTheGrid)
{
    const auto scenario = smallRoom();
    const auto si = createSpaceInformation(scenario, 0.05);
    EXPECT_TRUE(si->isSetup());
    const auto *space = dynamic_cast<const TimeAugmentedStateSpace *>(si->getStateSpace().get());
    ASSERT_NE(space, nullptr);
    EXPECT_DOUBLE_EQ(space->getVMax(), 2.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().low[0], 0.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().low[1], 0.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().high[0], 3.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().high[1], 2.0);
    const auto *checker = dynamic_cast<const FclValidityChecker *>(si->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    EXPECT_DOUBLE_EQ(checker->getInflate(), 0.05);
    const auto *mv = dynamic_cast<const TimeAugmentedMotionValidator *>(si->getMotionValidator().get());
    ASSERT_NE(mv, nullptr);
    EXPECT_FALSE(mv->getInstantaneousTurns());
    EXPECT_FALSE(mv->getAllowCombinedMotion());
}

TEST(ScenarioSetup, TurnsAreInstantaneousWhenTheScenarioDoesNotPlanForThem)
{
    const auto si = createSpaceInformation(smallRoom(std::nullopt, false));
    EXPECT_TRUE(dynamic_cast<const TimeAugmentedMotionValidator &>(*si->getMotionValidator()).getInstantaneousTurns());
}

TEST(ScenarioSetup, RefusesInvalidScenarios)
{
    Scenario s = *smallRoom();
    s.grid.setBlocked(s.robot.start, true);
    expectThrowWith<ScenarioError>([&] { createSpaceInformation(std::make_shared<const Scenario>(s)); },
                                   {"robot.start", "blocked"});
    expectThrowWith<ompl::Exception>([] { createSpaceInformation(nullptr); }, {"null"});
    expectThrowWith<ompl::Exception>([] { createSpaceInformation(smallRoom(), -0.5); }, {"inflate", "-0.5"});
}

TEST(ScenarioSetup, ProblemStartsAtTheStartCellAtTimeZero)
{
    Scenario s = *smallRoom(1.0);
    s.robot.startHeading = kPi / 2.0;
    const auto si = createSpaceInformation(std::make_shared<const Scenario>(s));
    const auto pdef = createProblemDefinition(si);
    ASSERT_EQ(pdef->getStartStateCount(), 1u);
    const auto *start = pdef->getStartState(0)->as<TimeAugmentedStateSpace::StateType>();
    EXPECT_DOUBLE_EQ(start->getX(), 0.25);
    EXPECT_DOUBLE_EQ(start->getY(), 0.25);
    EXPECT_DOUBLE_EQ(start->getYaw(), kPi / 2.0);
    EXPECT_DOUBLE_EQ(start->getTime(), 0.0);
    const auto goal = std::dynamic_pointer_cast<SpaceTimeGoal>(pdef->getGoal());
    ASSERT_NE(goal, nullptr);
    ASSERT_TRUE(goal->getHeading().has_value());
    EXPECT_DOUBLE_EQ(*goal->getHeading(), 1.0);
    const auto *g = goal->getState()->as<TimeAugmentedStateSpace::StateType>();
    EXPECT_DOUBLE_EQ(g->getX(), 2.75);
    EXPECT_DOUBLE_EQ(g->getY(), 0.25);
}

TEST(ScenarioSetup, SpaceTimeGoalWithAHeadingIgnoresOnlyTime)
{
    const auto si = createSpaceInformation(smallRoom(kPi / 2.0));
    const auto pdef = createProblemDefinition(si);
    const auto &goal = *pdef->getGoal();
    EXPECT_TRUE(goal.isSatisfied(at(si, 2.75, 0.25, kPi / 2.0, 0.0).get()));
    EXPECT_TRUE(goal.isSatisfied(at(si, 2.75, 0.25, kPi / 2.0, 42.0).get()));
    EXPECT_FALSE(goal.isSatisfied(at(si, 2.75, 0.25, 0.0, 42.0).get()));
    EXPECT_FALSE(goal.isSatisfied(at(si, 2.25, 0.25, kPi / 2.0, 42.0).get()));
    const auto &stg = dynamic_cast<const SpaceTimeGoal &>(goal);
    EXPECT_NEAR(stg.distanceGoal(at(si, 2.25, 0.25, 0.0, 7.0).get()), 0.5 + kPi / 2.0, 1e-12);
}

TEST(ScenarioSetup, SpaceTimeGoalWithoutAHeadingTakesAnyHeading)
{
    const auto si = createSpaceInformation(smallRoom());
    const auto pdef = createProblemDefinition(si);
    const auto &goal = dynamic_cast<const SpaceTimeGoal &>(*pdef->getGoal());
    EXPECT_FALSE(goal.getHeading().has_value());
    for (const double yaw : {0.0, 1.0, -2.5, kPi})
        EXPECT_TRUE(goal.isSatisfied(at(si, 2.75, 0.25, yaw, 3.0).get())) << "yaw " << yaw;
    EXPECT_NEAR(goal.distanceGoal(at(si, 2.75, 1.25, 2.0, 3.0).get()), 1.0, 1e-12);
}

TEST(ScenarioSetup, ScenarioOfFindsTheCheckersScenario)
{
    const auto scenario = smallRoom();
    const auto si = createSpaceInformation(scenario);
    EXPECT_EQ(scenarioOf(*si).get(), scenario.get());

    auto other = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<TimeAugmentedStateSpace>());
    other->setStateValidityChecker([](const ompl::base::State *) { return true; });
    expectThrowWith<ompl::Exception>([&] { scenarioOf(*other); }, {"FclValidityChecker"});
    expectThrowWith<ompl::Exception>([&] { createProblemDefinition(other); }, {"FclValidityChecker"});
}

TEST(ScenarioSetup, PlanAndPathRoundTrip)
{
    const auto scenario = smallRoom(kPi / 2.0);
    const auto si = createSpaceInformation(scenario);
    // Wait, drive 2.5 m at 2 m/s, turn a quarter at pi rad/s.
    const Plan plan{{{0.0, 0.25, 0.25, 0.0}, {0.5, 0.25, 0.25, 0.0}, {1.75, 2.75, 0.25, 0.0}, {2.25, 2.75, 0.25, kPi / 2.0}}};
    const auto path = toPath(si, plan);
    ASSERT_EQ(path.getStateCount(), plan.waypoints.size());
    EXPECT_TRUE(path.check()) << "every state valid and every motion accepted by the validator";
    const Plan back = toPlan(path);
    ASSERT_EQ(back.waypoints.size(), plan.waypoints.size());
    for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
    {
        EXPECT_DOUBLE_EQ(back.waypoints[i].t, plan.waypoints[i].t);
        EXPECT_DOUBLE_EQ(back.waypoints[i].x, plan.waypoints[i].x);
        EXPECT_DOUBLE_EQ(back.waypoints[i].y, plan.waypoints[i].y);
        EXPECT_DOUBLE_EQ(back.waypoints[i].yaw, plan.waypoints[i].yaw);
    }
    EXPECT_DOUBLE_EQ(back.cost(), 2.25);
    EXPECT_TRUE(verifyPlan(*scenario, back).valid);
    EXPECT_TRUE(createProblemDefinition(si)->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));

    Plan tooFast = plan;
    tooFast.waypoints[2].t = 1.0;
    EXPECT_FALSE(toPath(si, tooFast).check());
    EXPECT_FALSE(verifyPlan(*scenario, tooFast).valid);
}

TEST(ScenarioSetup, ConversionsNeedTheTimeAugmentedSpace)
{
    auto se2 = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::SE2StateSpace>());
    const ompl::geometric::PathGeometric path(se2);
    expectThrowWith<ompl::Exception>([&] { toPlan(path); }, {"TimeAugmentedStateSpace"});
    expectThrowWith<ompl::Exception>([&] { toPath(se2, Plan{}); }, {"TimeAugmentedStateSpace"});
}

TEST(ScenarioSetup, ProblemForAnotherTaskOnTheSameSpaceInformation)
{
    Scenario room = *smallRoom();
    room.grid.setBlocked({2, 0}, true);
    const auto si = createSpaceInformation(std::make_shared<const Scenario>(room));
    RobotSpec other = room.robot;
    other.start = {1, 1};
    other.goal = {4, 2};
    other.startHeading = kPi / 2.0;
    other.goalHeading = -kPi / 2.0;
    const auto pdef = createProblemDefinition(si, other);
    const auto *s = pdef->getStartState(0)->as<TimeAugmentedStateSpace::StateType>();
    EXPECT_DOUBLE_EQ(s->getX(), 0.75);  // col 1 of 0.5 m cells
    EXPECT_DOUBLE_EQ(s->getY(), 1.25);  // row 1 of 4, rows counted from the top
    EXPECT_DOUBLE_EQ(s->getYaw(), kPi / 2.0);
    EXPECT_DOUBLE_EQ(s->getTime(), 0.0);
    const auto *goal = dynamic_cast<const SpaceTimeGoal *>(pdef->getGoal().get());
    ASSERT_NE(goal, nullptr);
    ASSERT_TRUE(goal->getHeading().has_value());
    EXPECT_DOUBLE_EQ(*goal->getHeading(), -kPi / 2.0);
    const auto *g = goal->getState()->as<TimeAugmentedStateSpace::StateType>();
    EXPECT_DOUBLE_EQ(g->getX(), 2.25);
    EXPECT_DOUBLE_EQ(g->getY(), 0.75);
    // A blocked or outside cell is refused by name.
    other.goal = {2, 0};
    expectThrowWith<ompl::Exception>([&] { createProblemDefinition(si, other); }, {"goal cell", "blocked"});
    other.goal = {4, 2};
    other.start = {9, 9};
    expectThrowWith<ompl::Exception>([&] { createProblemDefinition(si, other); }, {"start cell", "outside the grid"});
}

TEST(ScenarioSetup, PlanPoseAndSectionFollowTheWaypoints)
{
    Plan p;
    p.waypoints = {{0.0, 0.5, 0.5, 0.0}, {2.0, 2.5, 0.5, 0.0}, {3.0, 2.5, 0.5, kPi / 2}, {4.0, 2.5, 1.5, kPi / 2}};
    const TimedPose mid = p.at(1.5);
    EXPECT_DOUBLE_EQ(mid.x, 2.0);
    EXPECT_DOUBLE_EQ(mid.y, 0.5);
    EXPECT_DOUBLE_EQ(p.at(-1.0).x, 0.5);  // clamped to the first and the last waypoint
    EXPECT_DOUBLE_EQ(p.at(9.0).y, 1.5);
    DynamicObstacle o;  // the obstacle's interpolation is the plan's
    o.waypoints = p.waypoints;
    for (double t : {0.3, 2.0, 2.7, 3.5})
    {
        EXPECT_DOUBLE_EQ(p.at(t).x, o.at(t).x) << t;
        EXPECT_DOUBLE_EQ(p.at(t).y, o.at(t).y) << t;
    }
    EXPECT_EQ(p.sectionAt(0.0), 0u);
    EXPECT_EQ(p.sectionAt(1.0), 1u);
    EXPECT_EQ(p.sectionAt(2.0), 1u);  // a shared time belongs to the earlier section
    EXPECT_EQ(p.sectionAt(2.5), 2u);
    EXPECT_EQ(p.sectionAt(4.0), 3u);
    EXPECT_EQ(p.sectionAt(4.5), 4u);
    EXPECT_EQ(Plan{}.sectionAt(1.0), 0u);
}

TEST(ScenarioSetup, OverridesReplaceOnlyTheSettingsGiven)
{
    PlannerSettings base;
    base.anyAngle = false;
    base.connectedness = 4;
    base.inflate = 0.3;
    PlannerSettingsOverrides o;
    EXPECT_EQ(o.over(base).connectedness, 4);
    o.connectedness = 3;
    o.planForTurns = false;
    const PlannerSettings s = o.over(base);
    EXPECT_FALSE(s.anyAngle);
    EXPECT_FALSE(s.planForTurns);
    EXPECT_EQ(s.connectedness, 3);
    EXPECT_EQ(s.inflate, 0.3);
}
