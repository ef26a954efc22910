#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

using ompl_aatsipp::TimeAugmentedStateSpace;
using ompl_aatsipp::test::expectThrowWith;
using ompl_aatsipp::test::kPi;

namespace
{
    using State = ompl::base::ScopedState<TimeAugmentedStateSpace>;

    std::shared_ptr<TimeAugmentedStateSpace> boundedSpace(double vMax = 1.0)
    {
        auto space = std::make_shared<TimeAugmentedStateSpace>(vMax);
        ompl::base::RealVectorBounds b(2);
        b.setLow(0.0);
        b.setHigh(0, 10.0);
        b.setHigh(1, 5.0);
        space->setSpaceBounds(b);
        return space;
    }

    State state(const std::shared_ptr<TimeAugmentedStateSpace> &space, double x, double y, double yaw, double t)
    {
        State s(space);
        s->set(x, y, yaw, t);
        return s;
    }
}

TEST(TimeAugmentedStateSpace, AllocatesTheDerivedStateType)
{
    auto space = boundedSpace();
    ompl::base::State *s = space->allocState();
    auto *derived = dynamic_cast<TimeAugmentedStateSpace::StateType *>(s);
    ASSERT_NE(derived, nullptr);
    derived->set(1.0, 2.0, 0.5, 3.0);
    EXPECT_DOUBLE_EQ(derived->getX(), 1.0);
    EXPECT_DOUBLE_EQ(derived->getY(), 2.0);
    EXPECT_DOUBLE_EQ(derived->getYaw(), 0.5);
    EXPECT_DOUBLE_EQ(derived->getTime(), 3.0);
    EXPECT_DOUBLE_EQ(TimeAugmentedStateSpace::getStateTime(s), 3.0);
    space->freeState(s);
}

TEST(TimeAugmentedStateSpace, DescribesItself)
{
    auto space = boundedSpace(2.0);
    EXPECT_EQ(space->getName(), "TimeAugmented");
    EXPECT_FALSE(space->isMetricSpace());
    EXPECT_EQ(space->getDimension(), 4u);
    EXPECT_DOUBLE_EQ(space->getVMax(), 2.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().high[0], 10.0);
    EXPECT_DOUBLE_EQ(space->getSpaceBounds().high[1], 5.0);
    EXPECT_FALSE(space->isTimeBounded());
    EXPECT_TRUE(std::isfinite(space->getMaximumExtent()));
    space->setTimeBounds(0.0, 20.0);
    EXPECT_TRUE(space->isTimeBounded());
    EXPECT_DOUBLE_EQ(space->getTimeComponent().getMaxTimeBound(), 20.0);
}

TEST(TimeAugmentedStateSpace, RefusesBadParametersByValue)
{
    expectThrowWith<ompl::Exception>([] { TimeAugmentedStateSpace s(-1.0); }, {"vMax", "-1"});
    expectThrowWith<ompl::Exception>([] { TimeAugmentedStateSpace s(1.0, 1.5); }, {"time weight", "1.5"});
    auto space = boundedSpace();
    expectThrowWith<ompl::Exception>([&] { space->setVMax(0.0); }, {"vMax", "0"});
    expectThrowWith<ompl::Exception>([&] { space->setVMax(std::numeric_limits<double>::infinity()); }, {"inf"});
    expectThrowWith<ompl::Exception>([&] { space->setTimeBounds(5.0, 1.0); }, {"[5, 1]"});
    EXPECT_DOUBLE_EQ(space->getVMax(), 1.0) << "a refused value must not be stored";
}

TEST(TimeAugmentedStateSpace, DeclaresVMaxAsAParameter)
{
    auto space = boundedSpace();
    ASSERT_TRUE(space->params().hasParam("v_max"));
    EXPECT_TRUE(space->params().setParam("v_max", "2.5"));
    EXPECT_DOUBLE_EQ(space->getVMax(), 2.5);
    EXPECT_EQ(space->params()["v_max"].getValue(), "2.5");
    // The whole string must be a number: OMPL's own parameters would read "3 m/s" as 3.
    expectThrowWith<ompl::Exception>([&] { space->params().setParam("v_max", "3 m/s"); }, {"v_max", "'3 m/s'", "not a number"});
    EXPECT_DOUBLE_EQ(space->getVMax(), 2.5);
}

TEST(TimeAugmentedStateSpace, DistanceIsTheMaximumExtentForTooFastPairs)
{
    auto space = boundedSpace(1.0);
    const double extent = space->getMaximumExtent();
    ASSERT_TRUE(std::isfinite(extent));
    const State a = state(space, 0.0, 0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), state(space, 3.0, 0.0, 0.0, 1.0).get()), extent);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), state(space, 1.0 + 1e-6, 0.0, 0.0, 1.0).get()), extent);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), state(space, 0.5, 0.0, 0.0, 0.0).get()), extent);
    // Exactly at vMax is reachable: 0.5 * 1 m + 0.5 * 1 s.
    EXPECT_NEAR(space->distance(a.get(), state(space, 1.0, 0.0, 0.0, 1.0).get()), 1.0, 1e-12);
    EXPECT_NEAR(space->timeToCoverDistance(a.get(), state(space, 3.0, 4.0, 0.0, 0.0).get()), 5.0, 1e-12);
}

TEST(TimeAugmentedStateSpace, DistanceIsTheMaximumExtentBackwardsInTimeWhenUnreachable)
{
    auto space = boundedSpace(1.0);
    const State a = state(space, 0.0, 0.0, 0.0, 5.0);
    const State past = state(space, 2.0, 0.0, 0.0, 4.0);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), past.get()), space->getMaximumExtent());
    EXPECT_DOUBLE_EQ(space->distance(past.get(), a.get()), space->getMaximumExtent());
    // Symmetric, as OMPL's nearest-neighbour structures need; the motion validator refuses the
    // backwards direction (see test_TimeAugmentedMotionValidator).
    const State reachable = state(space, 0.5, 0.0, 0.0, 4.0);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), reachable.get()), space->distance(reachable.get(), a.get()));
    EXPECT_TRUE(std::isfinite(space->distance(a.get(), reachable.get())));
    EXPECT_DOUBLE_EQ(TimeAugmentedStateSpace::distanceTime(a.get(), reachable.get()), 1.0);
    EXPECT_DOUBLE_EQ(space->distanceSpace(a.get(), reachable.get()), 0.5);
}

TEST(TimeAugmentedStateSpace, DistanceCountsATurnInPlace)
{
    auto space = boundedSpace();
    const State a = state(space, 1.0, 1.0, 0.0, 0.0);
    const State turned = state(space, 1.0, 1.0, kPi / 2.0, 0.0);
    EXPECT_GT(space->distance(a.get(), turned.get()), 0.0);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), a.get()), 0.0);
}

TEST(TimeAugmentedStateSpace, InterpolatesPositionYawAndTime)
{
    auto space = boundedSpace();
    const State a = state(space, 0.0, 0.0, 0.0, 0.0);
    const State b = state(space, 2.0, 2.0, kPi / 2.0, 4.0);
    State m(space);
    space->interpolate(a.get(), b.get(), 0.5, m.get());
    EXPECT_NEAR(m->getX(), 1.0, 1e-12);
    EXPECT_NEAR(m->getY(), 1.0, 1e-12);
    EXPECT_NEAR(m->getYaw(), kPi / 4.0, 1e-12);
    EXPECT_NEAR(m->getTime(), 2.0, 1e-12);

    // The yaw takes the short way across +-pi.
    const State c = state(space, 0.0, 0.0, 3.0, 0.0);
    const State d = state(space, 0.0, 0.0, -3.0, 1.0);
    space->interpolate(c.get(), d.get(), 0.5, m.get());
    EXPECT_NEAR(std::abs(m->getYaw()), kPi, 1e-12);
}

TEST(TimeAugmentedStateSpace, SamplesWithinBounds)
{
    ompl::RNG::setSeed(7);
    auto space = boundedSpace();
    space->setTimeBounds(0.0, 30.0);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setup();
    auto sampler = space->allocStateSampler();
    State s(space);
    for (int i = 0; i < 1000; ++i)
    {
        sampler->sampleUniform(s.get());
        ASSERT_TRUE(space->satisfiesBounds(s.get()));
        ASSERT_GE(s->getTime(), 0.0);
        ASSERT_LE(s->getTime(), 30.0);
    }
}

// OMPL's own checks, as SpaceInformation::printProperties() (and so every ompl::tools::Benchmark
// log) runs them: the default flags, and every flag but the triangle inequality (the distance is
// no metric), with time unbounded and bounded.
TEST(TimeAugmentedStateSpace, PassesOmplSanityChecks)
{
    for (const bool timeBounded : {false, true})
    {
        auto space = boundedSpace(1.0);
        if (timeBounded)
            space->setTimeBounds(0.0, 300.0);
        space->setup();
        SCOPED_TRACE(timeBounded ? "time in [0, 300] s" : "time unbounded");
        EXPECT_NO_THROW(space->sanityChecks());
        const unsigned int all = ~0u & ~static_cast<unsigned int>(ompl::base::StateSpace::STATESPACE_TRIANGLE_INEQUALITY);
        EXPECT_NO_THROW(space->sanityChecks(std::numeric_limits<double>::epsilon(), std::numeric_limits<float>::epsilon(), all));
    }
}

TEST(TimeAugmentedStateSpace, DistanceNeverExceedsTheMaximumExtent)
{
    auto space = boundedSpace(1.0);  // time unbounded: its extent counts as 1 s
    const State a = state(space, 0.0, 0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(space->distance(a.get(), state(space, 0.0, 0.0, 0.0, 1e6).get()), space->getMaximumExtent());
}
