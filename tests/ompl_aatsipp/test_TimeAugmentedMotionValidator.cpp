#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

using namespace ompl_aatsipp;
using ompl_aatsipp::test::expectThrowWith;
using ompl_aatsipp::test::kPi;
using Result = TimeAugmentedMotionValidator::Result;

namespace
{
    using State = ompl::base::ScopedState<TimeAugmentedStateSpace>;

    struct Room
    {
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<TimeAugmentedMotionValidator> mv;

        explicit Room(const Scenario &s, double inflate = 0.0)
          : si(createSpaceInformation(std::make_shared<const Scenario>(s), inflate))
          , mv(std::dynamic_pointer_cast<TimeAugmentedMotionValidator>(si->getMotionValidator()))
        {
        }

        State at(double x, double y, double yaw, double t) const
        {
            State s(si);
            s->set(x, y, yaw, t);
            return s;
        }

        Result diagnose(const State &a, const State &b) const { return mv->diagnose(a.get(), b.get()); }
    };

    // 8 x 5 free cells of 1 m, robot radius 0.4 m, 1 m/s, pi/2 rad/s; lanes along y = 2.5.
    Scenario corridor() { return test::openRoom(8, 5, 0.4); }
}

TEST(TimeAugmentedMotionValidator, CatchesAnObstacleCrossingThePathBetweenTheEndStates)
{
    Scenario s = corridor();
    // Radius 0.3, waits at the top, then crosses y = 2.5 at t = 3 s, just when the robot is there.
    s.obstacles.push_back(test::obstacle("7", 0.3, {{0.0, 3.5, 4.6, 0.0}, {2.0, 3.5, 4.6, 0.0}, {4.0, 3.5, 0.4, 0.0}}));
    const Room f(s);
    const State a = f.at(0.5, 2.5, 0.0, 0.0), b = f.at(6.5, 2.5, 0.0, 6.0);
    ASSERT_TRUE(f.si->isValid(a.get()));
    ASSERT_TRUE(f.si->isValid(b.get()));
    EXPECT_FALSE(f.si->checkMotion(a.get(), b.get()));
    EXPECT_EQ(f.diagnose(a, b), Result::DynamicCollision);

    // Leaving 2 s later, the robot meets the crossing only after it has passed.
    const State late = f.at(0.5, 2.5, 0.0, 2.0), lateEnd = f.at(6.5, 2.5, 0.0, 8.0);
    EXPECT_EQ(f.diagnose(late, lateEnd), Result::Valid);
}

TEST(TimeAugmentedMotionValidator, IsExactForAHeadOnPassBetweenWaypoints)
{
    // The obstacle comes the other way in a parallel lane; the closest approach is at t = 3 s,
    // far from any waypoint, and decides validity to a micrometre.
    for (const double offset : {0.7 - 1e-6, 0.7 + 1e-6})
    {
        Scenario s = corridor();
        s.obstacles.push_back(test::obstacle("lane", 0.3, {{0.0, 7.0, 2.5 - offset, kPi}, {6.0, 1.0, 2.5 - offset, kPi}}));
        const Room f(s);
        const State a = f.at(1.0, 2.5, 0.0, 0.0), b = f.at(7.0, 2.5, 0.0, 6.0);
        EXPECT_EQ(f.diagnose(a, b), offset < 0.7 ? Result::DynamicCollision : Result::Valid) << "offset " << offset;
    }
}

TEST(TimeAugmentedMotionValidator, RefusesMotionsBackwardsInTime)
{
    const Room f(corridor());
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 2.0), f.at(1.5, 2.5, 0.0, 1.0)), Result::BackwardsInTime);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 2.0), f.at(2.5, 2.5, 0.0, 1.0)), Result::BackwardsInTime);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 2.0), f.at(1.5, 2.5, 0.0, 2.0)), Result::Valid) << "identical state";
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 2.0), f.at(1.6, 2.5, 0.0, 2.0)), Result::BackwardsInTime)
        << "a move in zero time";
}

TEST(TimeAugmentedMotionValidator, RefusesOverSpeed)
{
    const Room f(corridor());
    EXPECT_EQ(f.diagnose(f.at(0.5, 2.5, 0.0, 0.0), f.at(2.5, 2.5, 0.0, 1.0)), Result::TooFast);
    EXPECT_EQ(f.diagnose(f.at(0.5, 2.5, 0.0, 0.0), f.at(2.5, 2.5, 0.0, 2.0)), Result::Valid) << "exactly moveSpeed";
    EXPECT_EQ(f.diagnose(f.at(0.5, 2.5, 0.0, 0.0), f.at(2.5, 2.5, 0.0, 2.0 * (1.0 - 1e-6))), Result::TooFast);
    EXPECT_EQ(f.diagnose(f.at(0.5, 2.5, 0.0, 0.0), f.at(2.5, 2.5, 0.0, 2.0 * (1.0 - 1e-12))), Result::Valid)
        << "within the 1e-9 relative tolerance";
}

TEST(TimeAugmentedMotionValidator, RefusesOverFastTurnsUnlessTurnsAreInstantaneous)
{
    Room f(corridor());
    const State a = f.at(1.5, 2.5, 0.0, 0.0);
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, kPi, 1.0)), Result::TurnTooFast);
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, kPi, 2.0)), Result::Valid);
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, -kPi / 2.0, 1.0)), Result::Valid) << "the short way round";
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, kPi / 2.0, 0.0)), Result::BackwardsInTime) << "a turn in zero time";
    f.mv->setInstantaneousTurns(true);
    EXPECT_TRUE(f.mv->getInstantaneousTurns());
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, kPi / 2.0, 0.0)), Result::Valid);
    EXPECT_EQ(f.diagnose(a, f.at(1.5, 2.5, kPi, 0.1)), Result::Valid);
    EXPECT_EQ(f.diagnose(a, f.at(1.6, 2.5, kPi / 2.0, 0.0)), Result::BackwardsInTime) << "still no move in zero time";
}

TEST(TimeAugmentedMotionValidator, RefusesSidewaysAndCombinedMotionUnlessAllowed)
{
    Room f(corridor());
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, kPi / 2.0, 0.0), f.at(3.5, 2.5, kPi / 2.0, 2.0)), Result::NotAlongHeading);
    EXPECT_EQ(f.diagnose(f.at(3.5, 2.5, 0.0, 0.0), f.at(1.5, 2.5, 0.0, 2.0)), Result::NotAlongHeading) << "reversing";
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 0.0), f.at(3.5, 2.5, 0.5, 2.0)), Result::NotAlongHeading) << "turning";
    EXPECT_EQ(f.diagnose(f.at(1.5, 1.5, kPi / 4.0, 0.0), f.at(3.5, 3.5, kPi / 4.0, 3.0)), Result::Valid) << "diagonal";
    f.mv->setAllowCombinedMotion(true);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, kPi / 2.0, 0.0), f.at(3.5, 2.5, kPi / 2.0, 2.0)), Result::Valid);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 0.0), f.at(3.5, 2.5, 0.5, 2.0)), Result::Valid);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.5, 0.0, 0.0), f.at(3.5, 2.5, 3.0, 1.5)), Result::TooFast) << "limits still apply";
}

TEST(TimeAugmentedMotionValidator, CatchesACornerCutBetweenValidEnds)
{
    Scenario s = corridor();
    s.grid.setBlocked({3, 2}, true);  // [3, 4] x [2, 3] m
    const Room f(s);
    // Both ends are 0.5 m from the cell, but the diagonal between them runs through its corner (3, 2).
    const double h = -kPi / 4.0;
    const State a = f.at(2.5, 2.5, h, 0.0), b = f.at(3.5, 1.5, h, 1.5);
    ASSERT_TRUE(f.si->isValid(a.get()));
    ASSERT_TRUE(f.si->isValid(b.get()));
    EXPECT_EQ(f.diagnose(a, b), Result::StaticCollision);
    EXPECT_EQ(f.diagnose(f.at(0.5, 2.5, kPi, 0.0), f.at(-0.5, 2.5, kPi, 1.0)), Result::OutsideGrid);
}

TEST(TimeAugmentedMotionValidator, ReportsTheLastValidFraction)
{
    Scenario s = corridor();
    s.grid.setBlocked({5, 2}, true);  // [5, 6] x [2, 3] m: the disk touches it at x = 4.6
    const Room f(s);
    const State a = f.at(0.5, 2.5, 0.0, 0.0), b = f.at(6.5, 2.5, 0.0, 6.0);
    State last(f.si);
    std::pair<ompl::base::State *, double> lastValid{last.get(), -1.0};
    EXPECT_FALSE(f.mv->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, (4.6 - 0.5) / 6.0, 2e-9);
    EXPECT_NEAR(last->getX(), 4.6, 2e-8);
    EXPECT_TRUE(f.si->isValid(last.get()));
    EXPECT_TRUE(f.mv->checkMotion(a.get(), last.get()));

    // Against an obstacle resting at (4.5, 2.5), radius 0.3: contact when the robot reaches x = 3.8.
    Scenario d = corridor();
    d.obstacles.push_back(test::obstacle("rest", 0.3, {{0.0, 4.5, 2.5, 0.0}}));
    const Room g(d);
    State lastDyn(g.si);
    std::pair<ompl::base::State *, double> lv{lastDyn.get(), -1.0};
    EXPECT_FALSE(g.mv->checkMotion(g.at(0.5, 2.5, 0.0, 0.0).get(), g.at(6.5, 2.5, 0.0, 6.0).get(), lv));
    EXPECT_NEAR(lv.second, (3.8 - 0.5) / 6.0, 1e-9);
    EXPECT_NEAR(lastDyn->getTime(), 3.3, 1e-8);
    EXPECT_TRUE(g.mv->checkMotion(g.at(0.5, 2.5, 0.0, 0.0).get(), lastDyn.get()));

    // A motion the robot cannot make has no valid part.
    std::pair<ompl::base::State *, double> back{lastDyn.get(), -1.0};
    EXPECT_FALSE(g.mv->checkMotion(g.at(1.5, 2.5, 0.0, 2.0).get(), g.at(2.5, 2.5, 0.0, 1.0).get(), back));
    EXPECT_DOUBLE_EQ(back.second, 0.0);
    EXPECT_DOUBLE_EQ(lastDyn->getX(), 1.5);
    EXPECT_DOUBLE_EQ(lastDyn->getTime(), 2.0);
}

TEST(TimeAugmentedMotionValidator, CountsMotions)
{
    const Room f(corridor());
    f.mv->resetMotionCounter();
    f.mv->checkMotion(f.at(0.5, 2.5, 0.0, 0.0).get(), f.at(1.5, 2.5, 0.0, 1.0).get());
    f.mv->checkMotion(f.at(0.5, 2.5, 0.0, 0.0).get(), f.at(1.5, 2.5, 0.0, 0.5).get());
    EXPECT_EQ(f.mv->getValidMotionCount(), 1u);
    EXPECT_EQ(f.mv->getInvalidMotionCount(), 1u);
}

TEST(TimeAugmentedMotionValidator, NeedsTheFclCheckerAndTheTimeAugmentedSpace)
{
    auto se2 = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::SE2StateSpace>());
    expectThrowWith<ompl::Exception>([&] { TimeAugmentedMotionValidator mv(se2); }, {"TimeAugmentedStateSpace"});

    auto space = std::make_shared<TimeAugmentedStateSpace>();
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    TimeAugmentedMotionValidator mv(si);
    State a(si), b(si);
    a->set(0.0, 0.0, 0.0, 0.0);
    b->set(1.0, 0.0, 0.0, 1.0);
    expectThrowWith<ompl::Exception>([&] { mv.checkMotion(a.get(), b.get()); }, {"FclValidityChecker"});
}

// Random waits, turns and translations: sampling with the state checker may miss a collision
// the exact validator finds, but must never find one the validator missed; and every collision
// the validator reports is there, right after the last valid fraction.
TEST(TimeAugmentedMotionValidator, AgreesWithDenseSamplingOnRandomMotions)
{
    constexpr unsigned kSeed = 1234567;
    constexpr int kMotions = 30000;
    constexpr int kSamples = 200;
    constexpr int kCoarseEvery = 20;  // 11 samples, which do miss short collisions
    std::mt19937 rng(kSeed);
    int valid = 0, invalid = 0, missedByCoarseSampling = 0;
    for (int scenarioIndex = 0; scenarioIndex < 3; ++scenarioIndex)
    {
        const Scenario s = test::randomScenario(rng, 10, 8, 1.0, 0.35, 5);
        const Room f(s, 0.05 * scenarioIndex);
        const auto *checker = dynamic_cast<const FclValidityChecker *>(f.si->getStateValidityChecker().get());
        std::uniform_real_distribution<double> ux(0.5, 9.5), uy(0.5, 7.5), ut(0.0, 15.0), uyaw(-kPi, kPi);
        std::uniform_real_distribution<double> ulen(0.1, 4.0), uslack(1.0, 2.0), u01(0.0, 1.0);
        for (int i = 0; i < kMotions / 3; ++i)
        {
            // Motions start from valid states, as a planner's do.
            double x, y, t, yaw;
            do
            {
                x = ux(rng), y = uy(rng), t = ut(rng), yaw = uyaw(rng);
            } while (!checker->isValid(f.at(x, y, yaw, t).get()));
            const double kind = u01(rng);
            State a = f.at(x, y, yaw, t), b(f.si);
            if (kind < 0.2)
                b = f.at(x, y, yaw, t + ulen(rng));
            else if (kind < 0.4)
            {
                const double turn = uyaw(rng);
                b = f.at(x, y, yaw + turn, t + std::abs(turn) / s.robot.rotationSpeed * uslack(rng));
            }
            else
            {
                const double len = ulen(rng);
                b = f.at(x + len * std::cos(yaw), y + len * std::sin(yaw), yaw, t + len / s.robot.moveSpeed * uslack(rng));
            }
            const bool exact = f.mv->checkMotion(a.get(), b.get());
            State m(f.si);
            const auto sampledValid = [&](int every) {
                for (int k = 0; k <= kSamples; k += every)
                {
                    f.si->getStateSpace()->interpolate(a.get(), b.get(), static_cast<double>(k) / kSamples, m.get());
                    if (!checker->isValid(m.get()))
                        return false;
                }
                return true;
            };
            const bool dense = sampledValid(1);
            ASSERT_TRUE(dense || !exact) << "seed " << kSeed << ", scenario " << scenarioIndex << ", motion " << i
                                         << ": sampling found a collision the validator missed";
            if (exact)
            {
                ++valid;
                continue;
            }
            ++invalid;
            missedByCoarseSampling += sampledValid(kCoarseEvery);

            // The validator must not invent collisions: one starts right after the last valid
            // fraction it reports, seen by the state checker at some scale.
            std::pair<ompl::base::State *, double> lv{m.get(), -1.0};
            ASSERT_FALSE(f.mv->checkMotion(a.get(), b.get(), lv));
            bool found = false;
            State p(f.si);
            for (double step = 1e-8; step < 2.0 && !found; step *= 2.0)
            {
                f.si->getStateSpace()->interpolate(a.get(), b.get(), std::min(1.0, lv.second + step), p.get());
                found = !checker->isValid(p.get());
            }
            ASSERT_TRUE(found) << "seed " << kSeed << ", scenario " << scenarioIndex << ", motion " << i
                               << ": no collision after the last valid fraction " << lv.second;
        }
    }
    EXPECT_GT(valid, kMotions / 10);
    EXPECT_GT(invalid, kMotions / 10);
    EXPECT_GT(missedByCoarseSampling, 0) << "no motion needed more than coarse sampling";
    RecordProperty("valid", valid);
    RecordProperty("invalid", invalid);
    RecordProperty("missedByCoarseSampling", missedByCoarseSampling);
}

// The clearance model comes from the checker: a waived obstacle is only kept from touching, and
// with inflate waits off a wait (the robot at rest) asks for contact only while a move asks for
// the inflation.
TEST(TimeAugmentedMotionValidator, JudgesWithTheCheckersWaiversAndInflationScope)
{
    Scenario s = corridor();
    s.obstacles.push_back(test::obstacle("parked", 0.4, {{0.0, 1.5, 3.5, 0.0}}));  // 1 m above (1.5, 2.5)
    const Room f(s, 0.3);
    auto &checker = dynamic_cast<FclValidityChecker &>(*f.si->getStateValidityChecker());
    const State a = f.at(0.5, 2.5, 0.0, 0.0), b = f.at(1.5, 2.5, 0.0, 1.0), waitEnd = f.at(1.5, 2.5, 0.0, 3.0);
    EXPECT_EQ(f.diagnose(a, b), Result::DynamicCollision);  // 1 m < 0.8 + 0.3
    EXPECT_EQ(f.diagnose(b, waitEnd), Result::DynamicCollision);
    checker.setInflateWaits(false);
    EXPECT_EQ(f.diagnose(a, b), Result::DynamicCollision) << "a move keeps the inflation";
    EXPECT_EQ(f.diagnose(b, waitEnd), Result::Valid) << "a wait asks for contact only";
    checker.setInflateWaits(true);
    checker.setWaivedObstacles({0});
    EXPECT_EQ(f.diagnose(a, b), Result::Valid);
    EXPECT_EQ(f.diagnose(b, waitEnd), Result::Valid);
    EXPECT_EQ(f.diagnose(f.at(1.5, 2.0, kPi / 2.0, 0.0), f.at(1.5, 2.8, kPi / 2.0, 0.8)), Result::DynamicCollision)
        << "a waived obstacle is still kept from touching";
}
