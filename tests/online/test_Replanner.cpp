#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "OnlineFixtures.h"
#include "online/Replanner.h"
#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/PlanVerifier.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::online;

namespace
{
    constexpr double kA = 5.0;  // m/s^2

    ReplannerOptions options()
    {
        ReplannerOptions o;
        o.acceleration = kA;
        o.trackingMargin = 1e-3;
        o.hysteresis = 0.0;
        return o;
    }

    /** The room of crossingRoom() with the crosser replaced by `obstacle`. */
    std::shared_ptr<const Scenario> roomWith(const DynamicObstacle &obstacle)
    {
        Scenario s = test::crossingRoom();
        s.obstacles = {obstacle};
        return std::make_shared<const Scenario>(s);
    }

    Prediction exactly(const Scenario &s) { return Prediction(0.0, s.obstacles, {}, 0.0, 0.0, 1.0); }

    class ReplannerTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}

TEST_F(ReplannerTest, APlanFromAPointOffTheGridGoesThroughANearbyCentreAndVerifies)
{
    // The crosser rests at the bottom long before: the robot, at rest at (2.3, 2.6), goes on freely.
    const auto known = std::make_shared<const Scenario>(test::crossingRoom());
    const Replanner replanner(known, options());
    const double t0 = 6.0;
    const PlanAttempt a = replanner.planFrom(exactly(*known), {2.3, 2.6}, 0.0, t0);
    ASSERT_TRUE(a.plan) << a.status;
    EXPECT_TRUE(a.verified) << a.verification;
    const std::vector<TimedPose> &w = a.plan->waypoints;
    ASSERT_GE(w.size(), 3u);
    EXPECT_DOUBLE_EQ(w.front().t, t0);
    EXPECT_DOUBLE_EQ(w.front().x, 2.3);
    EXPECT_DOUBLE_EQ(w.front().y, 2.6);
    EXPECT_DOUBLE_EQ(w.front().yaw, 0.0);
    // The nearest centre (2.5, 2.5) first, reached by a turn and a straight rest-to-rest move.
    const MotionTiming timing{known->robot.moveSpeed, known->robot.rotationSpeed, kA};
    const double dir = std::atan2(-0.1, 0.2), length = std::hypot(0.2, 0.1);
    EXPECT_NEAR(w[1].t, t0 + timing.turnDuration(std::abs(dir)), 1e-9);
    EXPECT_NEAR(w[1].yaw, dir, 1e-9);
    EXPECT_NEAR(w[2].x, 2.5, 1e-9);
    EXPECT_NEAR(w[2].y, 2.5, 1e-9);
    EXPECT_GE(w[2].t, w[1].t + timing.moveDuration(length));
    EXPECT_NEAR(w[2].t, w[1].t + timing.moveDuration(length), 1e-5);
    const Point2 goal = known->goalPoint();
    EXPECT_NEAR(w.back().x, goal.x, 1e-9);
    EXPECT_NEAR(w.back().y, goal.y, 1e-9);
    // From the centre on, the plan is the one plan() makes from there at that time.
    const PlanAttempt fromCentre = replanner.plan(exactly(*known), {2, 2}, dir, w[2].t);
    ASSERT_TRUE(fromCentre.plan);
    EXPECT_NEAR(a.plan->cost(), fromCentre.plan->cost(), 1e-9);
}

TEST_F(ReplannerTest, AnOffGridStartWhoseWayToEveryCentreMeetsAnObstacleGetsNoPlan)
{
    // An obstacle sweeps down through the robot's point 0.34 s after it stops there, then rests
    // far below: from any centre the rest of the way is free, but no turn or move away from the
    // point is quick enough, so every composed plan fails verification.
    DynamicObstacle sweeper;
    sweeper.id = "sweeper";
    sweeper.radius = 0.4;
    const double t0 = 1.0;
    sweeper.waypoints = {{0.0, 2.3, 4.2, 0.0}, {t0, 2.3, 4.2, 0.0}, {t0 + 0.74, 2.3, 0.5, 0.0}};
    const auto known = roomWith(sweeper);
    const Replanner replanner(known, options());
    const PlanAttempt a = replanner.planFrom(exactly(*known), {2.3, 2.5}, 0.0, t0);
    EXPECT_FALSE(a.plan);
    EXPECT_FALSE(a.status.empty());
    // Its way on from the centre behind it, once the sweeper has passed, is free: only the move
    // there was refused.
    const PlanAttempt behind = replanner.plan(exactly(*known), {1, 2}, 0.0, t0 + 2.5);
    EXPECT_TRUE(behind.plan) << behind.status;
}

TEST_F(ReplannerTest, AnObstacleWithinTheInflationOfTheStartIsWaitedOutNotWaivedForTheWholePlan)
{
    // An obstacle next to the start, within the plan's inflation (0.201 m) of it at t = 0, drives
    // off along the robot's row and up out of the way.
    DynamicObstacle leaver;
    leaver.id = "leaver";
    leaver.radius = 0.5;
    leaver.waypoints = {{0.0, 1.5, 2.5, 0.0}, {3.0, 4.5, 2.5, 0.0}, {5.0, 4.5, 4.5, 1.5707963267948966}};
    const auto known = roomWith(leaver);
    const Prediction prediction(0.0, known->obstacles, {}, 0.2, 0.0, 2.0);
    const double inflate = 0.201;
    VerifierOptions vo;
    vo.acceleration = kA;
    vo.inflate = inflate;

    // The largest margin at any price: the wait is what keeps it.
    ReplannerOptions keep = options();
    keep.marginPrice = std::numeric_limits<double>::infinity();
    const PlanAttempt a = Replanner(known, keep).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(a.plan) << a.status;
    EXPECT_TRUE(a.verified) << a.verification;
    EXPECT_NEAR(a.inflate, inflate, 1e-12);
    ASSERT_GE(a.plan->waypoints.size(), 3u);
    const TimedPose &first = a.plan->waypoints[0], &second = a.plan->waypoints[1];
    EXPECT_DOUBLE_EQ(first.t, 0.0);
    EXPECT_DOUBLE_EQ(second.x, first.x);
    EXPECT_DOUBLE_EQ(second.y, first.y);
    EXPECT_GE(second.t, 0.1) << "the leaver is within the inflation of the start until t = 0.1 s";
    ASSERT_EQ(a.waived.size(), 1u);  // at contact during the wait
    // From the end of the wait on, the plan keeps the whole inflation from the leaver.
    Plan rest;
    rest.waypoints.assign(a.plan->waypoints.begin() + 1, a.plan->waypoints.end());
    const VerificationReport after = verifyPlan(predictionFrom(*known, prediction, {0}, second.t), shiftPlan(rest, second.t), vo);
    EXPECT_TRUE(after.valid) << (after.violations.empty() ? "" : after.violations.front());

    // Planned at once, the plan keeps only contact with it.
    ReplannerOptions atOnce = keep;
    atOnce.waitOutStartWaiver = false;
    const PlanAttempt b = Replanner(known, atOnce).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(b.plan) << b.status;
    ASSERT_EQ(b.waived.size(), 1u);
    EXPECT_FALSE(verifyPlan(predictionFrom(*known, prediction, {0}, 0.0), *b.plan, vo).valid);
}

TEST_F(ReplannerTest, TheMarginLadderBuysMarginWithArrivalTimeOnlyUpToItsPrice)
{
    // The crosser goes down the robot's way; a plan that keeps 0.4 m from it waits longer. The
    // prediction's margin is 0.1 m now, growing to 0.4 m at its horizon.
    const auto known = std::make_shared<const Scenario>(test::crossingRoom());
    const Prediction prediction(0.0, known->obstacles, {}, 0.1, 0.15, 2.0);
    const double full = 1e-3 + 0.4, floor = 1e-3 + 0.1;

    ReplannerOptions largest = options();
    largest.marginPrice = std::numeric_limits<double>::infinity();
    const PlanAttempt a = Replanner(known, largest).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(a.plan) << a.status;
    EXPECT_NEAR(a.inflate, full, 1e-12);

    // Without a price, the earliest plan of the ladder that keeps the prediction's margin of the
    // present (with the largest margin among the equally early).
    ReplannerOptions free = options();
    free.marginPrice = 0.0;
    free.arrivalSlack = 0.0;
    const PlanAttempt b = Replanner(known, free).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(b.plan) << b.status;
    EXPECT_TRUE(b.verified) << b.verification;
    EXPECT_LT(b.inflate, full);
    EXPECT_GE(b.inflate, floor - 1e-12);  // never below the margin of the present, while a plan keeps it
    EXPECT_LT(b.plan->cost(), a.plan->cost() - 0.05);

    // Against a plan in force that arrives later anyway, the largest margin is taken at once.
    const PlanAttempt c = Replanner(known, free).plan(prediction, known->robot.start, 0.0, 0.0, a.plan->cost());
    ASSERT_TRUE(c.plan) << c.status;
    EXPECT_NEAR(c.inflate, full, 1e-12);
    EXPECT_DOUBLE_EQ(c.plan->cost(), a.plan->cost());

    // A price just above what the largest margin costs here: it is kept.
    ReplannerOptions priced = options();
    priced.arrivalSlack = 0.0;
    priced.marginPrice = (a.plan->cost() - b.plan->cost()) / b.plan->cost() + 1e-6;
    const PlanAttempt d = Replanner(known, priced).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(d.plan) << d.status;
    EXPECT_NEAR(d.inflate, full, 1e-12);

    ReplannerOptions bad = options();
    bad.marginPrice = -1.0;
    EXPECT_THROW(Replanner(known, bad), std::invalid_argument);
    bad = options();
    bad.arrivalSlack = std::nan("");
    EXPECT_THROW(Replanner(known, bad), std::invalid_argument);
}

TEST_F(ReplannerTest, AHeadingOutsideMinusPiToPiPlansAsTheSameDirection)
{
    // A tracker's yaw grows with every turn; the planner's states hold [-pi, pi]. Before, such a
    // heading made OMPL skip the start ("no start state"), and the failure classification took
    // the missing plan for a robot without an escape.
    const auto known = std::make_shared<const Scenario>(test::crossingRoom());
    const Replanner replanner(known, options());
    const Prediction p = exactly(*known);
    const double pi = 3.14159265358979323846;
    const PlanAttempt a = replanner.plan(p, known->robot.start, 0.3, 0.0);
    ASSERT_TRUE(a.plan) << a.status;
    for (double turns : {-2.0, 1.0, 3.0})
    {
        const PlanAttempt b = replanner.plan(p, known->robot.start, 0.3 + 2.0 * pi * turns, 0.0);
        ASSERT_TRUE(b.plan) << turns << ": " << b.status;
        EXPECT_TRUE(b.verified) << b.verification;
        EXPECT_NEAR(b.plan->cost(), a.plan->cost(), 1e-9) << turns;
    }
    const PlanAttempt off = replanner.planFrom(p, {2.3, 2.6}, 0.0, 6.0);
    const PlanAttempt offTurned = replanner.planFrom(p, {2.3, 2.6}, -4.0 * pi, 6.0);
    ASSERT_TRUE(off.plan) << off.status;
    ASSERT_TRUE(offTurned.plan) << offTurned.status;
    EXPECT_NEAR(offTurned.plan->cost(), off.plan->cost(), 1e-9);
}

TEST_F(ReplannerTest, AStartThatIsNotANumberIsRefusedWithItsReason)
{
    const auto known = std::make_shared<const Scenario>(test::crossingRoom());
    const Replanner replanner(known, options());
    const Prediction p = exactly(*known);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const PlanAttempt h = replanner.plan(p, known->robot.start, nan, 0.0);
    EXPECT_FALSE(h.plan);
    EXPECT_NE(h.status.find("start heading"), std::string::npos) << h.status;
    const PlanAttempt t = replanner.plan(p, known->robot.start, 0.0, inf);
    EXPECT_FALSE(t.plan);
    EXPECT_NE(t.status.find("start time inf s is not a finite number"), std::string::npos) << t.status;
    const PlanAttempt q = replanner.planFrom(p, {nan, 2.6}, 0.0, 6.0);
    EXPECT_FALSE(q.plan);
    EXPECT_NE(q.status.find("is not a finite point"), std::string::npos) << q.status;
    const PlanAttempt r = replanner.planFrom(p, {2.3, 2.6}, inf, 6.0);
    EXPECT_FALSE(r.plan);
    EXPECT_NE(r.status.find("start heading inf rad"), std::string::npos) << r.status;
}

TEST_F(ReplannerTest, WhenNoPlanKeepsHalfTheMarginAQuarterOrAnEighthIsTriedBeforeTheTrackingMarginAlone)
{
    // Two obstacles rest for ever 0.95 m either side of the robot's only way through a room three
    // cells high: a plan passes between them with at most 0.15 m beyond contact (0.8 m).
    Scenario s = test::crossingRoom();
    s.grid = Grid(7, 3, 1.0);
    s.robot.start = {0, 1};
    s.robot.goal = {6, 1};
    s.obstacles.clear();
    for (double y : {1.5 - 0.95, 1.5 + 0.95})
    {
        DynamicObstacle o;
        o.id = y < 1.5 ? "below" : "above";
        o.radius = 0.4;
        o.waypoints = {{0.0, 3.5, y, 0.0}};
        s.obstacles.push_back(o);
    }
    const auto known = std::make_shared<const Scenario>(s);
    // The margin grows to 0.399 m at the horizon: the ladder's full margin is 0.4 m, half of it
    // about 0.2 m, a quarter 0.1 m, an eighth 0.05 m, then the tracking margin 0.001 m.
    const Prediction prediction(0.0, known->obstacles, {}, 0.0, 0.1995, 2.0);
    const double full = 1e-3 + 0.399, track = 1e-3;

    const PlanAttempt finer = Replanner(known, options()).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(finer.plan) << finer.status;
    EXPECT_TRUE(finer.verified) << finer.verification;
    EXPECT_NEAR(finer.inflate, track + 0.25 * (full - track), 1e-12);

    ReplannerOptions coarse = options();
    coarse.finerLadder = false;
    const PlanAttempt a = Replanner(known, coarse).plan(prediction, known->robot.start, 0.0, 0.0);
    ASSERT_TRUE(a.plan) << a.status;
    EXPECT_NEAR(a.inflate, track, 1e-12);
}
