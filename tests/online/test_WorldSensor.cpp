#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "OnlineFixtures.h"
#include "online/Sensor.h"
#include "online/World.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::online;

namespace
{
    std::shared_ptr<const Scenario> room() { return std::make_shared<const Scenario>(test::crossingRoom()); }

    WorldOptions with(const std::string &disturbance, std::uint64_t seed)
    {
        WorldOptions o;
        o.disturbance = parseDisturbance(disturbance);
        o.seed = seed;
        return o;
    }
}

TEST(OnlineWorld, WithoutDisturbanceTheObstaclesKeepTheirSchedule)
{
    const World w(room(), with("none", 1));
    for (double t : {0.0, 0.7, 2.5, 10.0})
    {
        const TimedPose k = room()->obstacles[0].at(t);
        EXPECT_DOUBLE_EQ(w.obstaclePosition(0, t).x, k.x);
        EXPECT_DOUBLE_EQ(w.obstaclePosition(0, t).y, k.y);
    }
    EXPECT_DOUBLE_EQ(w.robotStart().x, room()->startPoint().x);
}

TEST(OnlineWorld, DelayHoldsEachObstacleAtItsStartWithinTheBound)
{
    const World w(room(), with("delay:2", 7));
    const double d = w.obstacleDelay(0);
    EXPECT_GT(d, 0.0);
    EXPECT_LE(d, 2.0);
    // The known schedule leaves the top at t = 0.5; the true one d seconds later.
    EXPECT_DOUBLE_EQ(w.obstaclePosition(0, 0.5 + d).y, 4.5);
    EXPECT_NEAR(w.obstaclePosition(0, 1.5 + d).y, 3.5, 1e-12);
    // Another seed, another delay; the same seed, the same one.
    EXPECT_NE(World(room(), with("delay:2", 8)).obstacleDelay(0), d);
    EXPECT_EQ(World(room(), with("delay:2", 7)).obstacleDelay(0), d);
}

TEST(OnlineWorld, SpeedScalesTheProgressWithinTheBound)
{
    const World w(room(), with("speed:0.2", 3));
    const double f = w.obstacleSpeedFactor(0);
    EXPECT_GE(f, 0.8);
    EXPECT_LE(f, 1.2);
    EXPECT_NE(f, 1.0);
    // Progress p of the schedule is reached at p / f.
    EXPECT_NEAR(w.obstaclePosition(0, 1.5 / f).y, 3.5, 1e-12);
}

TEST(OnlineWorld, ExecutedObstaclesLagTheirScheduleWithoutFeedForward)
{
    const World w(room(), with("executed", 1));
    const double known = room()->obstacles[0].at(1.5).y;
    const double truth = w.obstaclePosition(0, 1.5).y;
    EXPECT_GT(truth, known + 1e-3);  // moving down, behind
    EXPECT_LT(truth - known, 0.5);
}

TEST(OnlineWorld, NoiseMovesTheRobotsStartWithinTheBound)
{
    const World w(room(), with("noise:0.05", 4));
    const Point2 s = room()->startPoint();
    const double off = std::hypot(w.robotStart().x - s.x, w.robotStart().y - s.y);
    EXPECT_GT(off, 0.0);
    EXPECT_LE(off, 0.05);
    EXPECT_DOUBLE_EQ(w.robotState().position.x(), w.robotStart().x);
}

TEST(OnlineWorld, NoiseNeverPutsTheRobotIntoAWallOrAnObstacle)
{
    // A robot of radius 0.5 m at the left border, an obstacle parked in the cell below it:
    // both touch it at its start cell's centre, so a draw towards either is pulled back to it.
    Scenario s = test::crossingRoom();
    s.robot.radius = 0.5;
    const Point2 start = s.startPoint();
    DynamicObstacle parked;
    parked.id = "parked";
    parked.radius = 0.5;
    parked.waypoints = {{0.0, start.x, start.y - 1.0, 0.0}};
    s.obstacles = {parked};
    const auto scenario = std::make_shared<const Scenario>(s);
    int kept = 0, pulledBack = 0;
    for (std::uint64_t seed = 1; seed <= 60; ++seed)
    {
        const Point2 p = World(scenario, with("noise:0.05", seed)).robotStart();
        const double off = std::hypot(p.x - start.x, p.y - start.y);
        EXPECT_LE(off, 0.05) << "seed " << seed;
        EXPECT_GE(p.x - 0.5, -1e-8) << "seed " << seed;  // the disk inside the grid's left border (x = 0)
        EXPECT_GE(std::hypot(p.x - start.x, p.y - (start.y - 1.0)), 1.0 - 1e-8) << "seed " << seed;
        if (p.x > start.x + 1e-6 && p.y > start.y + 1e-6)
            ++kept;  // drawn away from both: the draw itself
        if (off < 1e-6)
            ++pulledBack;
    }
    EXPECT_GT(kept, 5);
    EXPECT_GT(pulledBack, 20);  // about three draws in four point towards the border or the obstacle
}

TEST(OnlineWorld, AdvanceRobotRefusesAGapInTime)
{
    World w(room(), with("none", 1));
    control::TrajectorySample s;
    s.t = 1.0;
    EXPECT_THROW(w.advanceRobot({s}), std::invalid_argument);
}

TEST(OnlineSensor, NoiseIsSeededAndBounded)
{
    const World w(room(), with("none", 1));
    SensorOptions so;
    so.noise = 0.05;
    so.seed = 11;
    Sensor a(w, so), b(w, so);
    so.seed = 12;
    Sensor c(w, so);
    double largest = 0.0;
    bool differs = false;
    for (std::size_t k = 0; k < 200; ++k)
    {
        const double t = a.tickTime(k);
        const Observation oa = a.observe(t).at(0), ob = b.observe(t).at(0), oc = c.observe(t).at(0);
        const Point2 truth = w.obstaclePosition(0, t);
        const double off = std::hypot(oa.position.x - truth.x, oa.position.y - truth.y);
        largest = std::max(largest, off);
        EXPECT_LE(off, 0.05);
        EXPECT_EQ(oa.position.x, ob.position.x);
        EXPECT_EQ(oa.position.y, ob.position.y);
        differs = differs || oa.position.x != oc.position.x;
        EXPECT_EQ(oa.t, t);
    }
    EXPECT_GT(largest, 0.03);  // the bound is used, not just respected
    EXPECT_TRUE(differs);
}

TEST(OnlineSensor, ReadsAtItsRate)
{
    const World w(room(), with("none", 1));
    SensorOptions so;
    so.rate = 20.0;
    const Sensor s(w, so);
    EXPECT_DOUBLE_EQ(s.period(), 0.05);
    EXPECT_DOUBLE_EQ(s.tickTime(7), 0.35);
    so.rate = 0.0;
    EXPECT_THROW(Sensor(w, so), std::invalid_argument);
    so.rate = 10.0;
    so.noise = std::nan("");
    EXPECT_THROW(Sensor(w, so), std::invalid_argument);
}
