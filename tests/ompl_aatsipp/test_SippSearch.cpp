#include <gtest/gtest.h>

#include <cmath>

#include "ompl_aatsipp/detail/SippSearch.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::detail;

namespace
{
    SearchResult plan(const Scenario &s, SearchOptions o, double inflate = 0.0)
    {
        o.moveSpeed = s.robot.moveSpeed;
        o.rotationSpeed = s.robot.rotationSpeed;
        o.radius = s.robot.radius;
        SafeIntervalTable table(s, o.radius, o.moveSpeed, inflate);
        SippSearch search(s.grid, table, o);
        return search.run({s.robot.start, 0.0, s.robot.startHeading, s.robot.goal, s.robot.goalHeading}, {});
    }

    Scenario open(int w, int h, Cell start, Cell goal)
    {
        Scenario s;
        s.grid = Grid(w, h);
        s.robot.start = start;
        s.robot.goal = goal;
        return s;
    }
}

TEST(SippSearch, Neighbourhoods)
{
    EXPECT_EQ(neighbourhood(2).size(), 4u);
    EXPECT_EQ(neighbourhood(3).size(), 8u);
    EXPECT_EQ(neighbourhood(4).size(), 16u);
    EXPECT_EQ(neighbourhood(5).size(), 32u);
}

TEST(SippSearch, EmptyGridAnyAngleCostIsStraightLine)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    s.robot.startHeading = std::atan2(-7.0, 13.0);  // already facing the goal: no turn
    SearchOptions o;
    o.connectedness = 2;
    const SearchResult r = plan(s, o);
    ASSERT_EQ(r.outcome, SearchOutcome::Solved) << r.message;
    EXPECT_NEAR(r.plan.cost(), std::hypot(13.0, 7.0), 1e-9);
}

TEST(SippSearch, EmptyGridSippCostIsGridDistance)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    SearchOptions o;
    o.anyAngle = false;
    o.planForTurns = false;
    o.connectedness = 2;
    EXPECT_NEAR(plan(s, o).plan.cost(), 20.0, 1e-9);
    o.connectedness = 3;
    EXPECT_NEAR(plan(s, o).plan.cost(), 6.0 + 7.0 * std::sqrt(2.0), 1e-9);
}

TEST(SippSearch, TurnCostsAngleOverRotationSpeed)
{
    Scenario s = open(5, 5, {2, 2}, {2, 2});
    s.robot.startHeading = 0.0;
    s.robot.goalHeading = M_PI / 2;
    s.robot.rotationSpeed = M_PI / 4;  // 45 deg/s
    SearchOptions o;
    const SearchResult r = plan(s, o);
    ASSERT_EQ(r.outcome, SearchOutcome::Solved);
    EXPECT_NEAR(r.plan.cost(), 2.0, 1e-12);
    // One cell to the north while facing east: a quarter turn (2 s) then 1 m at 1 m/s.
    s.robot.goal = {2, 1};
    s.robot.goalHeading.reset();
    EXPECT_NEAR(plan(s, o).plan.cost(), 3.0, 1e-9);
    o.planForTurns = false;
    EXPECT_NEAR(plan(s, o).plan.cost(), 1.0, 1e-9);
}

TEST(SippSearch, WaitsInCorridorUntilObstacleHasGone)
{
    // A 1-wide corridor (row 1) with walls above and below; an obstacle crosses the robot's
    // goal side and leaves through a side opening at col 6.
    Scenario s = open(10, 3, {0, 1}, {9, 1});
    for (int c = 0; c < 10; ++c)
    {
        s.grid.setBlocked({c, 0}, c != 6);
        s.grid.setBlocked({c, 2}, true);
    }
    DynamicObstacle o;
    o.id = "0";
    o.radius = 0.5;
    // Comes down from (6,0) into the corridor at (6,1), stays until t = 5, goes back up.
    o.waypoints = {{0.0, 6.5, 2.5, 0.0}, {1.0, 6.5, 1.5, 0.0}, {5.0, 6.5, 1.5, 0.0}, {6.0, 6.5, 2.5, 0.0}};
    s.obstacles.push_back(o);
    SearchOptions opt;
    opt.connectedness = 2;
    const SearchResult r = plan(s, opt);
    ASSERT_EQ(r.outcome, SearchOutcome::Solved) << r.message;
    // The robot waits at (5,1), touching the parked obstacle. Departing at 5 + a while the
    // obstacle rises (y = 1.5 + t - 5), the squared gap along the move is (1 - e)^2 + (a + e)^2,
    // whose minimum (1 + a)^2 / 2 must reach 1: a = sqrt(2) - 1. Then 4 m to the goal.
    EXPECT_NEAR(r.plan.cost(), 8.0 + std::sqrt(2.0), 1e-6);
    bool waited = false;
    for (std::size_t i = 1; i < r.plan.waypoints.size(); ++i)
    {
        const auto &a = r.plan.waypoints[i - 1], &b = r.plan.waypoints[i];
        waited = waited || (a.x == b.x && a.y == b.y && a.yaw == b.yaw && b.t > a.t);
    }
    EXPECT_TRUE(waited);
}

TEST(SippSearch, RunsAheadOfAnObstacleThatTouchesTheStart)
{
    // A 1-wide corridor; an obstacle starts one cell behind the robot, touching it, and drives
    // through the corridor at the robot's own speed. Leaving at once, straight ahead, keeps the
    // two disks touching all the way (found through the rounding of the touch at every cell).
    Scenario s = open(12, 3, {1, 1}, {11, 1});
    for (int c = 0; c < 12; ++c)
    {
        s.grid.setBlocked({c, 0}, true);
        s.grid.setBlocked({c, 2}, true);
    }
    DynamicObstacle o;
    o.id = "0";
    o.radius = 0.5;
    o.waypoints = {{0.0, 0.5, 1.5, 0.0}, {10.0, 10.5, 1.5, 0.0}};
    s.obstacles.push_back(o);
    SearchOptions opt;
    opt.connectedness = 2;
    const SearchResult r = plan(s, opt);
    ASSERT_EQ(r.outcome, SearchOutcome::Solved) << r.message;
    EXPECT_NEAR(r.plan.cost(), 10.0, 1e-6);
    for (const auto &w : r.plan.waypoints)
        EXPECT_NEAR(w.x, 1.5 + w.t, 1e-6) << "t = " << w.t;  // never waits, never falls behind
    // An obstacle that overlaps the start at t = 0 leaves no safe start.
    s.obstacles[0].waypoints = {{0.0, 1.0, 1.5, 0.0}, {9.5, 10.5, 1.5, 0.0}};
    EXPECT_EQ(plan(s, opt).outcome, SearchOutcome::InvalidStart);
}

TEST(SippSearch, InvalidStartAndGoalAndNoPath)
{
    Scenario s = open(5, 5, {0, 0}, {4, 4});
    s.grid.setBlocked({0, 0}, true);
    EXPECT_EQ(plan(s, {}).outcome, SearchOutcome::InvalidStart);
    s.grid.setBlocked({0, 0}, false);
    s.grid.setBlocked({4, 4}, true);
    EXPECT_EQ(plan(s, {}).outcome, SearchOutcome::InvalidGoal);
    s.grid.setBlocked({4, 4}, false);
    for (int r = 0; r < 5; ++r)
        s.grid.setBlocked({2, r}, true);
    // The grid heuristic sees the wall before the search starts; the straight line finds out by search.
    const SearchResult res = plan(s, {});
    EXPECT_EQ(res.outcome, SearchOutcome::NoPath);
    EXPECT_NE(res.message.find("blocked cells (or obstacles resting for ever) separate the start cell (col 0, row 0) "
                               "from the goal cell (col 4, row 4)"),
              std::string::npos)
        << res.message;
    EXPECT_EQ(res.expansions, 0u);
    SearchOptions straight;
    straight.gridHeuristic = false;
    const SearchResult searched = plan(s, straight);
    EXPECT_EQ(searched.outcome, SearchOutcome::NoPath);
    EXPECT_NE(searched.message.find("exhausted"), std::string::npos);
}

TEST(SippSearch, InflationChangesThePlan)
{
    // The obstacle passes one row away from the robot's straight path: clearance exactly 0
    // without inflation, so with inflate the robot must wait or detour.
    Scenario s = open(12, 5, {0, 2}, {11, 2});
    s.robot.startHeading = 0.0;
    DynamicObstacle o;
    o.id = "0";
    o.radius = 0.5;
    o.waypoints = {{0.0, 11.5, 3.5, M_PI}, {11.0, 0.5, 3.5, M_PI}};
    s.obstacles.push_back(o);
    SearchOptions opt;
    const double plain = plan(s, opt, 0.0).plan.cost();
    const double inflated = plan(s, opt, 0.2).plan.cost();
    EXPECT_NEAR(plain, 11.0, 1e-9);
    EXPECT_GT(inflated, plain + 1e-3);
}

TEST(SippSearch, AccelerationAwareTimingIsTheTrapezoidAndTheCubicTurn)
{
    Scenario s = open(20, 20, {0, 0}, {13, 7});
    s.robot.startHeading = std::atan2(-7.0, 13.0);
    SearchOptions o;
    o.acceleration = 5.0;
    const double L = std::hypot(13.0, 7.0);
    EXPECT_NEAR(plan(s, o).plan.cost(), L / 1.0 + 1.0 / 5.0, 1e-9);  // L / v + v / a
    Scenario t = open(5, 5, {2, 2}, {2, 2});
    t.robot.goalHeading = M_PI / 2;
    EXPECT_NEAR(plan(t, o).plan.cost(), 1.5 * (M_PI / 2) / M_PI, 1e-12);  // peak rate of the cubic = w
}
