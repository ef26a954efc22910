#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/detail/ContinuousCollision.h"

using namespace ompl_aatsipp;
using ompl_aatsipp::test::expectThrowWith;
using ompl_aatsipp::test::kPi;

namespace
{
    // 6 x 4 cells of 1 m; the robot (radius 0.4 m, 1 m/s, pi/2 rad/s) goes along the bottom row
    // from (0.5, 0.5) to (5.5, 0.5), 0.1 m from the bottom border; obstacle 'far' rests at (3, 2.5).
    Scenario bottomRow()
    {
        Scenario s = test::openRoom(6, 4, 0.4);
        s.obstacles.push_back(test::obstacle("far", 0.3, {{0.0, 3.0, 2.5, 0.0}}));
        return s;
    }

    Plan straightPlan() { return Plan{{{0.0, 0.5, 0.5, 0.0}, {5.0, 5.5, 0.5, 0.0}}}; }

    // Expects exactly the violations that contain each of `parts` (in the same message).
    ::testing::AssertionResult hasViolation(const VerificationReport &r, const std::vector<std::string> &parts)
    {
        for (const std::string &v : r.violations)
        {
            bool all = true;
            for (const std::string &p : parts)
                all = all && v.find(p) != std::string::npos;
            if (all)
                return ::testing::AssertionSuccess();
        }
        auto failure = ::testing::AssertionFailure() << "no violation contains all of:";
        for (const std::string &p : parts)
            failure << " \"" << p << "\"";
        failure << "; violations:";
        for (const std::string &v : r.violations)
            failure << "\n  " << v;
        return failure;
    }
}

TEST(PlanVerifier, AcceptsAHandMadeValidPlanAndReportsClearances)
{
    Scenario s = bottomRow();
    s.robot.goalHeading = kPi / 2.0;
    // Wait 1 s, drive 5 m in 5 s, turn a quarter in 1 s.
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {1.0, 0.5, 0.5, 0.0}, {6.0, 5.5, 0.5, 0.0}, {7.0, 5.5, 0.5, kPi / 2.0}}};
    const VerificationReport r = verifyPlan(s, plan);
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(r.violations.empty()) << r.violations.front();
    EXPECT_NEAR(r.minStaticClearance, 0.1, 1e-9);
    EXPECT_NEAR(r.minDynamicClearance, 2.0 - 0.7, 1e-9);
    EXPECT_NEAR(r.minDynamicClearanceTime, 3.5, 1e-9);
    EXPECT_EQ(r.minDynamicClearanceObstacle, "far");

    VerifierOptions inflated;
    inflated.inflate = 0.1;
    EXPECT_NEAR(verifyPlan(s, plan, inflated).minDynamicClearance, 2.0 - 0.8, 1e-9);
}

TEST(PlanVerifier, NamesAnEmptyPlan)
{
    const VerificationReport r = verifyPlan(bottomRow(), Plan{});
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(hasViolation(r, {"empty"}));
}

TEST(PlanVerifier, NamesAWrongStart)
{
    const VerificationReport r =
        verifyPlan(bottomRow(), Plan{{{0.5, 1.5, 0.5, 0.3}, {4.5, 5.5, 0.5, 0.0}}});
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(hasViolation(r, {"waypoint 0", "starts at t = 0.5 s"}));
    EXPECT_TRUE(hasViolation(r, {"waypoint 0", "not at the start cell (col 0, row 3) centre (0.5, 0.5) m"}));
    EXPECT_TRUE(hasViolation(r, {"waypoint 0", "heading 0.3 rad, the start heading is 0 rad"}));
}

TEST(PlanVerifier, AStartPointOffTheGridReplacesTheStartCellsCentre)
{
    // The robot came to rest at (0.9, 0.5), off its start cell's centre, and goes on from there.
    const Plan plan{{{0.0, 0.9, 0.5, 0.0}, {4.6, 5.5, 0.5, 0.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(bottomRow(), plan), {"waypoint 0", "not at the start cell"}));
    VerifierOptions o;
    o.startPoint = Point2{0.9, 0.5};
    const VerificationReport r = verifyPlan(bottomRow(), plan, o);
    EXPECT_TRUE(r.valid) << (r.violations.empty() ? "" : r.violations.front());
    // Elsewhere is still wrong, and the other checks still apply: a move too fast for the robot.
    o.startPoint = Point2{1.2, 0.5};
    EXPECT_TRUE(hasViolation(verifyPlan(bottomRow(), plan, o), {"waypoint 0", "not at the start point (1.2, 0.5) m"}));
    o.startPoint = Point2{0.9, 0.5};
    const Plan fast{{{0.0, 0.9, 0.5, 0.0}, {2.0, 5.5, 0.5, 0.0}}};
    EXPECT_FALSE(verifyPlan(bottomRow(), fast, o).valid);
}

TEST(PlanVerifier, NamesAWrongGoal)
{
    Scenario s = bottomRow();
    s.robot.goalHeading = kPi;
    const VerificationReport r = verifyPlan(s, Plan{{{0.0, 0.5, 0.5, 0.0}, {4.0, 4.5, 0.5, 0.0}}});
    EXPECT_TRUE(hasViolation(r, {"waypoint 1 (t 4 s)", "not at the goal cell (col 5, row 3)"}));
    EXPECT_TRUE(hasViolation(r, {"waypoint 1 (t 4 s)", "the goal heading is 3.14159 rad"}));
    s.robot.goalHeading.reset();
    EXPECT_FALSE(hasViolation(verifyPlan(s, straightPlan()), {"goal"})) << "any heading will do";
}

TEST(PlanVerifier, NamesTimeGoingBackwards)
{
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {3.0, 3.5, 0.5, 0.0}, {2.0, 3.5, 0.5, 0.0}, {5.0, 5.5, 0.5, 0.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(bottomRow(), plan),
                             {"segment 1 (t 3 .. 2 s): goes back in time from waypoint 1 to waypoint 2"}));
}

TEST(PlanVerifier, NamesOverSpeed)
{
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {2.0, 5.5, 0.5, 0.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(bottomRow(), plan),
                             {"segment 0 (t 0 .. 2 s): covers 5 m in 2 s, faster than moveSpeed 1 m/s (needs 5 s)"}));
}

TEST(PlanVerifier, NamesOverFastTurnsUnlessTurnsAreInstantaneous)
{
    Scenario s = bottomRow();
    s.robot.goalHeading = kPi / 2.0;
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {5.0, 5.5, 0.5, 0.0}, {5.5, 5.5, 0.5, kPi / 2.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(s, plan), {"segment 1 (t 5 .. 5.5 s): turns 1.5708 rad in 0.5 s, faster than "
                                                   "rotationSpeed 1.5708 rad/s (needs 1 s)"}));
    VerifierOptions aaSipp;
    aaSipp.instantaneousTurns = true;
    EXPECT_TRUE(verifyPlan(s, plan, aaSipp).valid);
    const Plan zeroTime{{{0.0, 0.5, 0.5, 0.0}, {5.0, 5.5, 0.5, 0.0}, {5.0, 5.5, 0.5, kPi / 2.0}}};
    EXPECT_TRUE(verifyPlan(s, zeroTime, aaSipp).valid);
    EXPECT_FALSE(verifyPlan(s, zeroTime).valid);
}

TEST(PlanVerifier, NamesATranslationOffTheHeading)
{
    Scenario s = bottomRow();
    s.robot.startHeading = kPi / 2.0;
    const Plan plan{{{0.0, 0.5, 0.5, kPi / 2.0}, {5.0, 5.5, 0.5, kPi / 2.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(s, plan), {"segment 0 (t 0 .. 5 s): not a wait, a turn in place or a translation "
                                                   "along the heading: moves 5 m towards 0 rad with heading 1.5708 rad"}));
}

TEST(PlanVerifier, NamesStaticCollisions)
{
    Scenario s = bottomRow();
    s.grid.setBlocked({2, 3}, true);
    EXPECT_TRUE(hasViolation(verifyPlan(s, straightPlan()), {"segment 0 (t 0 .. 5 s): the robot overlaps blocked cell "
                                                             "(col 2, row 3)"}));
    EXPECT_LT(verifyPlan(s, straightPlan()).minStaticClearance, 0.0);

    Scenario down = bottomRow();
    down.robot.startHeading = -kPi / 2.0;
    const Plan intoBorder{{{0.0, 0.5, 0.5, -kPi / 2.0}, {0.2, 0.5, 0.3, -kPi / 2.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(down, intoBorder), {"segment 0 (t 0 .. 0.2 s): the robot overlaps the grid border"}));
    const Plan outside{{{0.0, 0.5, 0.5, -kPi / 2.0}, {1.0, 0.5, -0.5, -kPi / 2.0}}};
    EXPECT_TRUE(hasViolation(verifyPlan(down, outside), {"waypoint 1 (t 1 s): centre (0.5, -0.5) m is outside the grid"}));
}

TEST(PlanVerifier, NamesACollisionInsideASegment)
{
    Scenario s = bottomRow();
    // 'B' drops down to cross the bottom row at x = 3 exactly when the robot is there (t = 2.5 s).
    s.obstacles.push_back(
        test::obstacle("B", 0.3, {{0.0, 3.0, 3.5, 0.0}, {1.5, 3.0, 3.5, 0.0}, {2.5, 3.0, 0.5, 0.0}, {3.5, 3.0, 3.5, 0.0}}));
    const VerificationReport r = verifyPlan(s, straightPlan());
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(hasViolation(r, {"segment 0 (t 0 .. 5 s): collides with obstacle 'B' at t = 2.5 s (centre distance 0 m < 0.7 m)"}));
    EXPECT_FALSE(hasViolation(r, {"'far'"}));
    EXPECT_NEAR(r.minDynamicClearance, -0.7, 1e-9);
    EXPECT_NEAR(r.minDynamicClearanceTime, 2.5, 1e-9);
    EXPECT_EQ(r.minDynamicClearanceObstacle, "B");
}

TEST(PlanVerifier, NamesACollisionAfterThePlanEnds)
{
    Scenario s = bottomRow();
    // 'C' comes down onto the goal at t = 8 s, after the robot has arrived and while it rests there.
    s.obstacles.push_back(test::obstacle("C", 0.3, {{0.0, 5.5, 3.5, 0.0}, {5.0, 5.5, 3.5, 0.0}, {8.0, 5.5, 0.5, 0.0}}));
    const VerificationReport r = verifyPlan(s, straightPlan());
    EXPECT_TRUE(hasViolation(r, {"after the plan ends (resting at waypoint 1, t >= 5 s): collides with obstacle 'C' at t = 8 s"}));
    EXPECT_EQ(r.violations.size(), 1u);
}

TEST(PlanVerifier, NamesNonFiniteWaypoints)
{
    Plan plan = straightPlan();
    plan.waypoints[1].x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(hasViolation(verifyPlan(bottomRow(), plan), {"waypoint 1 has a non-finite value"}));
}

TEST(PlanVerifier, RefusesBadOptionsAndScenarios)
{
    VerifierOptions o;
    o.inflate = -1.0;
    expectThrowWith<ScenarioError>([&] { verifyPlan(bottomRow(), straightPlan(), o); }, {"inflate", "-1"});
    o = {};
    o.timeTolerance = std::numeric_limits<double>::infinity();
    expectThrowWith<ScenarioError>([&] { verifyPlan(bottomRow(), straightPlan(), o); }, {"timeTolerance", "inf"});
    Scenario s = bottomRow();
    s.grid.setBlocked(s.robot.start, true);
    expectThrowWith<ScenarioError>([&] { verifyPlan(s, straightPlan()); }, {"robot.start"});
}

// Regression (fuzz finding F6): a waypoint 1.8e42 m away reached an out-of-range float-to-int
// cast in the cell search; it must be an ordinary violation (UBSan checks this in CI).
TEST(PlanVerifier, AFarAwayWaypointIsAViolationNotUndefinedBehaviour)
{
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {10.0, 1.8e42, 0.5, 0.0}, {15.0, 5.5, 0.5, 0.0}}};
    const VerificationReport r = verifyPlan(bottomRow(), plan);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(hasViolation(r, {"waypoint 1", "outside the grid"}));
}

TEST(PlanVerifier, WithRampsEveryObstacleThatComesNearIsFoundAndTheLeastClearanceIsTheSameAsWithoutThem)
{
    // At 1 m/s^2 the 5 m drive ramps for 1 s at each end. Obstacles far from the bottom row are
    // passed over on the ramps' chords; those that come near during the drive are not.
    Scenario s = bottomRow();
    // 'B' crosses the row at x = 1 at t = 1.5 s, where the robot is on its first ramp and cruise.
    s.obstacles.push_back(test::obstacle("B", 0.3, {{0.0, 1.0, 3.5, 0.0}, {1.0, 1.0, 3.5, 0.0}, {1.5, 1.0, 0.5, 0.0}, {2.0, 1.0, 3.5, 0.0}}));
    // 'D' rests 1.2 m from the goal's row and comes no nearer.
    s.obstacles.push_back(test::obstacle("D", 0.3, {{0.0, 5.5, 1.7, 0.0}}));
    VerifierOptions ramps;
    ramps.acceleration = 1.0;
    const Plan plan{{{0.0, 0.5, 0.5, 0.0}, {6.0, 5.5, 0.5, 0.0}}};
    const VerificationReport r = verifyPlan(s, plan, ramps);
    EXPECT_FALSE(r.valid);
    EXPECT_TRUE(hasViolation(r, {"segment 0", "collides with obstacle 'B'"}));
    EXPECT_FALSE(hasViolation(r, {"'D'"}));
    EXPECT_FALSE(hasViolation(r, {"'far'"}));
    EXPECT_EQ(r.minDynamicClearanceObstacle, "B");

    // Without 'B' the least clearance is 'D''s, 1.2 - 0.7 m, reached on the last ramp.
    s.obstacles.erase(s.obstacles.begin() + 1);
    const VerificationReport clear = verifyPlan(s, plan, ramps);
    EXPECT_TRUE(clear.valid);
    EXPECT_NEAR(clear.minDynamicClearance, 1.2 - 0.7, 1e-9);
    EXPECT_EQ(clear.minDynamicClearanceObstacle, "D");
    EXPECT_NEAR(clear.minDynamicClearanceTime, 6.0, 1e-9);
}

TEST(PlanVerifier, AnObstaclesPositionBoxHoldsItsPositionsWithinTheSpan)
{
    const DynamicObstacle o = test::obstacle("o", 0.3, {{1.0, 0.0, 0.0, 0.0}, {3.0, 2.0, 0.0, 0.0}, {5.0, 2.0, 4.0, 0.0}});
    const detail::Box before = detail::positionBox(o, 0.0, 0.5);  // resting at its first waypoint
    EXPECT_EQ(before.lo.x, 0.0);
    EXPECT_EQ(before.hi.x, 0.0);
    const detail::Box mid = detail::positionBox(o, 2.0, 4.0);  // (1, 0) .. (2, 0) .. (2, 2)
    EXPECT_NEAR(mid.lo.x, 1.0, 1e-12);
    EXPECT_NEAR(mid.lo.y, 0.0, 1e-12);
    EXPECT_NEAR(mid.hi.x, 2.0, 1e-12);
    EXPECT_NEAR(mid.hi.y, 2.0, 1e-12);
    const detail::Box after = detail::positionBox(o, 6.0, 9.0);  // resting at its last waypoint
    EXPECT_EQ(after.lo.y, 4.0);
    EXPECT_EQ(after.hi.y, 4.0);
}
