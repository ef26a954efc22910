#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "OnlineFixtures.h"
#include "online/Predictor.h"
#include "online/Sensor.h"
#include "online/World.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::online;

namespace
{
    /** An obstacle that waits 1 s, crosses 6 m, waits 1 s and crosses 6 m back along another line. */
    Scenario longRoom()
    {
        Scenario s;
        s.grid = Grid(12, 4, 1.0);
        s.robot.start = {0, 0};
        s.robot.goal = {11, 0};
        DynamicObstacle o;
        o.id = "walker";
        o.radius = 0.5;
        o.waypoints = {{0.0, 0.5, 1.5, 0.0}, {1.0, 0.5, 1.5, 0.0}, {7.0, 6.5, 1.5, 0.0}, {8.0, 6.5, 1.5, 0.0},
                       {14.0, 11.5, 2.5, 0.0}};
        s.obstacles.push_back(o);
        return s;
    }


    /** The first seed whose delay draw exceeds `least` seconds. */
    std::uint64_t seedWithDelay(const std::shared_ptr<const Scenario> &known, double bound, double least)
    {
        for (std::uint64_t s = 1; s < 100; ++s)
        {
            WorldOptions wo;
            wo.disturbance = parseDisturbance("delay:" + std::to_string(bound));
            wo.seed = s;
            if (World(known, wo).obstacleDelay(0) > least)
                return s;
        }
        return 0;
    }

    Predictor runOn(const std::shared_ptr<const Scenario> &known, const std::string &disturbance, std::uint64_t seed,
                    double until, const World **worldOut = nullptr)
    {
        WorldOptions wo;
        wo.disturbance = parseDisturbance(disturbance);
        wo.seed = seed;
        static std::unique_ptr<World> world;
        world = std::make_unique<World>(known, wo);
        Sensor sensor(*world, SensorOptions{});
        Predictor p(known->obstacles, PredictorOptions{});
        for (std::size_t k = 0; sensor.tickTime(k) <= until; ++k)
            p.update(sensor.observe(sensor.tickTime(k)));
        if (worldOut)
            *worldOut = world.get();
        return p;
    }
}

TEST(OnlinePredictor, RecoversADelayFromCleanReadings)
{
    const auto known = std::make_shared<const Scenario>(longRoom());
    const World *w = nullptr;
    const Predictor p = runOn(known, "delay:2", seedWithDelay(known, 2.0, 0.2), 5.0, &w);
    const double d = w->obstacleDelay(0);
    ASSERT_GT(d, 0.2);
    EXPECT_NEAR(p.estimatedDelay(0), d, 1e-6);
    EXPECT_NEAR(p.estimatedRate(0), 1.0, 1e-9);
    EXPECT_GT(p.corrections(), 0u);
}

TEST(OnlinePredictor, RecoversASpeedFactorFromCleanReadings)
{
    const auto known = std::make_shared<const Scenario>(longRoom());
    const World *w = nullptr;
    const Predictor p = runOn(known, "speed:0.2", 9, 5.0, &w);
    const double f = w->obstacleSpeedFactor(0);
    ASSERT_GT(std::abs(f - 1.0), 0.02);
    EXPECT_NEAR(p.estimatedRate(0), f, 1e-6);
    EXPECT_NEAR(p.estimatedDelay(0), 0.0, 1e-6);
    // The prediction then follows the truth, beyond the wait it has not seen yet.
    const Prediction pr = p.predict(5.0);
    for (double t : {5.0, 7.5, 9.0, 12.0})
    {
        const Point2 a = pr.position(0, t), b = w->obstaclePosition(0, t);
        EXPECT_NEAR(a.x, b.x, 1e-6) << t;
        EXPECT_NEAR(a.y, b.y, 1e-6) << t;
    }
}

TEST(OnlinePredictor, AScheduleNeverContradictedIsPredictedAsKnown)
{
    const auto known = std::make_shared<const Scenario>(longRoom());
    const Predictor p = runOn(known, "none", 1, 6.0);
    EXPECT_EQ(p.corrections(), 0u);
    const Prediction pr = p.predict(6.0);
    ASSERT_EQ(pr.obstacles().size(), 1u);
    EXPECT_EQ(pr.obstacles()[0].waypoints.size(), known->obstacles[0].waypoints.size());
    // The margin starts at the tolerance and grows with the lookahead up to the horizon.
    const PredictorOptions o;
    EXPECT_DOUBLE_EQ(pr.margin(0.0), o.positionTolerance);
    EXPECT_GT(pr.margin(1.0), pr.margin(0.5));
    EXPECT_DOUBLE_EQ(pr.margin(o.horizon), pr.margin(10.0 * o.horizon));
    EXPECT_NEAR(pr.maxMargin(), o.positionTolerance + o.rateUncertainty * 1.0 * o.horizon, 1e-12);
}

TEST(OnlinePredictor, AnObstacleWaitingBehindItsScheduleIsHeld)
{
    const auto known = std::make_shared<const Scenario>(longRoom());
    const World *w = nullptr;
    const Predictor p = runOn(known, "delay:2", seedWithDelay(known, 2.0, 0.6), 1.5, &w);
    ASSERT_GT(w->obstacleDelay(0), 0.6);  // still at its start at t = 1.5
    EXPECT_TRUE(p.belief(0).held);
    const Prediction pr = p.predict(1.5);
    // Predicted to wait on for holdTime, then to walk at the known speed.
    const double hold = PredictorOptions{}.holdTime;
    const double tol = PredictorOptions{}.positionTolerance;
    EXPECT_NEAR(pr.position(0, 1.5 + hold).x, 0.5, tol + 1e-12);
    EXPECT_NEAR(pr.position(0, 2.5 + hold).x, 1.5, tol + 1e-12);
    EXPECT_DOUBLE_EQ(pr.position(0, 2.5 + hold).x - pr.position(0, 1.5 + hold).x, 1.0);
    // Its predicted trajectory still starts at the known start at t = 0.
    EXPECT_EQ(pr.obstacles()[0].waypoints.front().t, 0.0);
    EXPECT_DOUBLE_EQ(pr.obstacles()[0].waypoints.front().x, 0.5);
}

TEST(OnlinePredictor, RefusesBadOptionsByName)
{
    PredictorOptions o;
    o.horizon = 0.0;
    try
    {
        Predictor p({}, o);
        FAIL() << "accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "PredictorOptions.horizon must be finite and > 0 s, got 0.000000");
    }
    o = PredictorOptions{};
    o.positionTolerance = std::nan("");
    EXPECT_THROW(Predictor({}, o), std::invalid_argument);
}

TEST(OnlinePredictor, ARateSeenBeforeARestIsKeptAfterIt)
{
    // A first move too short to fit a rate on (0.8 s of schedule), a long wait, a long move.
    Scenario s = longRoom();
    s.obstacles[0].waypoints = {{0.0, 0.5, 1.5, 0.0}, {0.8, 1.3, 1.5, 0.0}, {5.0, 1.3, 1.5, 0.0}, {14.0, 10.3, 1.5, 0.0}};
    const auto known = std::make_shared<const Scenario>(s);
    std::uint64_t seed = 0;
    for (std::uint64_t k = 1; k < 100 && seed == 0; ++k)
    {
        WorldOptions wo;
        wo.disturbance = parseDisturbance("speed:0.2");
        wo.seed = k;
        const double f = World(known, wo).obstacleSpeedFactor(0);
        if (f < 0.9 && 0.8 / f < PredictorOptions{}.minFitSpan)
            seed = k;
    }
    ASSERT_NE(seed, 0u);
    // Readings up to 0.3 s after the obstacle leaves its wait: enough to depart from the belief
    // that holds it there, far too few to fit a rate on.
    const World *w = nullptr;
    WorldOptions wo;
    wo.disturbance = parseDisturbance("speed:0.2");
    wo.seed = seed;
    const double f = World(known, wo).obstacleSpeedFactor(0), until = 5.0 / f + 0.3;
    const Predictor p = runOn(known, "speed:0.2", seed, until, &w);
    // One timing across the rest: the rate is the factor, and the prediction the truth.
    EXPECT_NEAR(p.estimatedRate(0), f, 1e-6);
    const Prediction pr = p.predict(until);
    for (double t : {until + 1.0, until + 4.0})
        EXPECT_NEAR(pr.position(0, t).x, w->obstaclePosition(0, t).x, 1e-6) << t;
}

TEST(OnlinePredictor, ASmallRateIsBelievedOnceItsDriftExceedsTheTolerance)
{
    // A speed factor within 1 to 4 % of 1: over the first second of readings the drift it
    // implies is within the tolerance, so the schedule's rate is kept; over 13 s it is not.
    Scenario s = longRoom();
    s.obstacles[0].waypoints = {{0.0, 0.5, 1.5, 0.0}, {1.0, 0.5, 1.5, 0.0}, {12.0, 11.5, 1.5, 0.0}};
    const auto known = std::make_shared<const Scenario>(s);
    std::uint64_t seed = 0;
    double f = 1.0;
    for (std::uint64_t k = 1; k < 200 && seed == 0; ++k)
    {
        WorldOptions wo;
        wo.disturbance = parseDisturbance("speed:0.2");
        wo.seed = k;
        f = World(known, wo).obstacleSpeedFactor(0);
        if (std::abs(f - 1.0) > 0.01 && std::abs(f - 1.0) < 0.04)
            seed = k;
    }
    ASSERT_NE(seed, 0u);
    const World *w = nullptr;
    const Predictor late = runOn(known, "speed:0.2", seed, 12.0 / f - 0.1, &w);
    EXPECT_NEAR(late.estimatedRate(0), f, 1e-6);
    const Predictor early = runOn(known, "speed:0.2", seed, 2.3, &w);
    EXPECT_EQ(early.estimatedRate(0), 1.0);
}
