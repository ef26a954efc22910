#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include "FclBroadphase.h"
#include "ScenarioFixtures.h"
#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/Geometry.h"

using namespace ompl_aatsipp;
using ompl_aatsipp::test::expectThrowWith;

namespace
{
    struct Room
    {
        std::shared_ptr<const Scenario> scenario;
        ompl::base::SpaceInformationPtr si;
        std::shared_ptr<FclValidityChecker> checker;

        explicit Room(Scenario s, double inflate = 0.0) : scenario(std::make_shared<const Scenario>(std::move(s)))
        {
            auto space = std::make_shared<TimeAugmentedStateSpace>(scenario->robot.moveSpeed);
            ompl::base::RealVectorBounds b(2);
            b.setLow(0.0);
            b.setHigh(0, scenario->grid.width() * scenario->grid.cellSize());
            b.setHigh(1, scenario->grid.height() * scenario->grid.cellSize());
            space->setSpaceBounds(b);
            si = std::make_shared<ompl::base::SpaceInformation>(space);
            checker = std::make_shared<FclValidityChecker>(si, scenario, inflate);
            si->setStateValidityChecker(checker);
            si->setup();
        }

        bool valid(double x, double y, double t = 0.0) const { return checker->isValid(at(x, y, t).get()); }
        double clearance(double x, double y, double t = 0.0) const { return checker->clearance(at(x, y, t).get()); }

        ompl::base::ScopedState<TimeAugmentedStateSpace> at(double x, double y, double t) const
        {
            ompl::base::ScopedState<TimeAugmentedStateSpace> s(si);
            s->set(x, y, 0.0, t);
            return s;
        }
    };

    // 5 x 5 cells of 1 m, the centre cell (col 2, row 2) = [2, 3] x [2, 3] m blocked, robot radius 0.4 m.
    Scenario roomWithPillar()
    {
        Scenario s = test::openRoom(5, 5, 0.4);
        s.grid.setBlocked({2, 2}, true);
        return s;
    }
}

TEST(FclValidityChecker, TouchingABlockedCellIsValidOverlappingIsNot)
{
    const Room f(roomWithPillar());
    EXPECT_TRUE(f.valid(1.6, 2.5));
    EXPECT_TRUE(f.valid(1.6 - 1e-6, 2.5));
    EXPECT_FALSE(f.valid(1.6 + 1e-6, 2.5));
    EXPECT_FALSE(f.valid(2.5, 2.5));
    // Diagonally off the corner (2, 3): touching at distance 0.4 exactly.
    const double d = 0.4 / std::sqrt(2.0);
    EXPECT_TRUE(f.valid(2.0 - d, 3.0 + d));
    EXPECT_FALSE(f.valid(2.0 - d + 1e-6, 3.0 + d - 1e-6));
}

TEST(FclValidityChecker, TheGridBorderIsAWall)
{
    const Room f(test::openRoom(5, 5, 0.4));
    EXPECT_TRUE(f.valid(0.4, 2.5));
    EXPECT_FALSE(f.valid(0.4 - 1e-6, 2.5));
    EXPECT_TRUE(f.valid(2.5, 4.6));
    EXPECT_FALSE(f.valid(2.5, 4.6 + 1e-6));
    EXPECT_FALSE(f.valid(4.7, 0.3));
    EXPECT_FALSE(f.valid(-3.0, 2.5)) << "far outside the grid, beyond the ring of boxes";
    EXPECT_FALSE(f.valid(2.5, std::numeric_limits<double>::quiet_NaN()));
}

TEST(FclValidityChecker, SeesAnObstacleAtTheStatesTime)
{
    Scenario s = test::openRoom(5, 5, 0.4);
    // Radius 0.3 along the bottom row, then at rest at (4.5, 0.5) forever.
    s.obstacles.push_back(test::obstacle("bot", 0.3, {{0.0, 0.5, 0.5, 0.0}, {4.0, 4.5, 0.5, 0.0}}));
    const Room f(s);
    EXPECT_TRUE(f.valid(2.5, 1.2, 2.0)) << "touching: centre distance 0.7 = 0.4 + 0.3";
    EXPECT_FALSE(f.valid(2.5, 1.2 - 1e-6, 2.0));
    EXPECT_TRUE(f.valid(2.5, 1.2 - 1e-6, 0.0)) << "the obstacle is elsewhere at t = 0";
    EXPECT_FALSE(f.valid(4.5, 1.19, 4.0));
    EXPECT_FALSE(f.valid(4.5, 1.19, 1000.0)) << "the obstacle rests at its last waypoint forever";
    EXPECT_TRUE(f.valid(4.5, 1.19, 3.0));
    EXPECT_NEAR(f.clearance(2.5, 1.5, 2.0), 1.0 - 0.7, 1e-12);
}

TEST(FclValidityChecker, InflateKeepsObstaclesFurtherAway)
{
    Scenario s = test::openRoom(5, 5, 0.4);
    s.obstacles.push_back(test::obstacle("bot", 0.3, {{0.0, 2.5, 0.5, 0.0}}));
    Room f(s, 0.1);
    EXPECT_DOUBLE_EQ(f.checker->getInflate(), 0.1);
    EXPECT_FALSE(f.valid(2.5, 1.2));
    EXPECT_TRUE(f.valid(2.5, 1.3));
    EXPECT_NEAR(f.clearance(2.5, 1.5), 1.0 - 0.8, 1e-12);
    f.checker->setInflate(0.0);
    EXPECT_TRUE(f.valid(2.5, 1.2));
}

TEST(FclValidityChecker, RefusesBadInflateByValue)
{
    Room f(test::openRoom(3, 3));
    expectThrowWith<ompl::Exception>([&] { f.checker->setInflate(-0.25); }, {"inflate", "-0.25"});
    expectThrowWith<ompl::Exception>([&] { f.checker->setInflate(std::numeric_limits<double>::quiet_NaN()); },
                                     {"inflate", "nan"});
    EXPECT_DOUBLE_EQ(f.checker->getInflate(), 0.0) << "a refused value must not be stored";
    expectThrowWith<ompl::Exception>([&] { FclValidityChecker c(f.si, f.scenario, -1.0); }, {"inflate", "-1"});
}

TEST(FclValidityChecker, RefusesForeignSpacesAndMissingScenarios)
{
    auto se2 = std::make_shared<ompl::base::SpaceInformation>(std::make_shared<ompl::base::SE2StateSpace>());
    auto scenario = std::make_shared<const Scenario>(test::openRoom(3, 3));
    expectThrowWith<ompl::Exception>([&] { FclValidityChecker c(se2, scenario); }, {"TimeAugmentedStateSpace"});
    Room f(test::openRoom(3, 3));
    expectThrowWith<ompl::Exception>([&] { FclValidityChecker c(f.si, nullptr); }, {"scenario"});
}

TEST(FclValidityChecker, ClearanceIsSigned)
{
    const Room f(roomWithPillar());
    EXPECT_NEAR(f.clearance(1.0, 2.5), 0.6, 1e-9) << "0.6 m from the pillar and from the left border";
    EXPECT_NEAR(f.clearance(1.5, 1.5), std::sqrt(0.5) - 0.4, 1e-9) << "nearest is the pillar's corner (2, 2)";
    EXPECT_NEAR(f.clearance(1.8, 2.5), -0.2, 1e-9);
    EXPECT_NEAR(f.clearance(1.6, 2.5), 0.0, 1e-9);
    EXPECT_LT(f.clearance(2.5, 2.5), -0.4) << "centre inside the pillar";
    EXPECT_LT(f.clearance(-1.0, 2.5), -0.4) << "centre outside the grid";
}

// Thousands of random (x, y, t) probes: the FCL checker must agree with the exact disk-vs-cell
// geometry of Geometry.h and with the direct disk distance to every obstacle at that time.
TEST(FclValidityChecker, AgreesWithExactGeometryOnARandomSweep)
{
    constexpr unsigned kSeed = 20240611;
    constexpr int kProbes = 20000;
    std::mt19937 rng(kSeed);
    int validCount = 0, staticHits = 0, dynamicHits = 0, clearanceChecks = 0;
    for (int scenarioIndex = 0; scenarioIndex < 4; ++scenarioIndex)
    {
        const double cs = 0.5 + 0.25 * scenarioIndex;
        const Scenario s = test::randomScenario(rng, 12, 9, cs, 0.3 * cs + 0.05 * scenarioIndex, 4);
        const Room f(s);
        const Grid &g = s.grid;
        const double r = s.robot.radius;
        std::uniform_real_distribution<double> ux(0.0, g.width() * cs), uy(0.0, g.height() * cs), ut(-1.0, 20.0);
        for (int i = 0; i < kProbes / 4; ++i)
        {
            const double x = ux(rng), y = uy(rng), t = ut(rng);
            const Point2 p{x, y};
            const bool staticHit = detail::sweptDiskHitsBlocked(g, p, p, r);
            bool dynamicHit = false;
            double dynamicClearance = std::numeric_limits<double>::infinity();
            for (const DynamicObstacle &o : s.obstacles)
            {
                const TimedPose q = o.at(t);
                const double d = std::hypot(x - q.x, y - q.y);
                dynamicHit = dynamicHit || d < r + o.radius - 1e-9;
                dynamicClearance = std::min(dynamicClearance, d - r - o.radius);
            }
            const bool expected = !staticHit && !dynamicHit;
            ASSERT_EQ(f.valid(x, y, t), expected) << "seed " << kSeed << ", scenario " << scenarioIndex << ", probe " << i
                                                  << " at (" << x << ", " << y << ", t " << t << ")";
            validCount += expected;
            staticHits += staticHit;
            dynamicHits += dynamicHit;

            // Clearance is exact whenever the centre is not inside a blocked cell.
            const double centreToBlocked = detail::clearanceToBlocked(g, p, p, 100.0);
            if (centreToBlocked > 1e-9)
            {
                const double expectedClearance = std::min(centreToBlocked - r, dynamicClearance);
                ASSERT_NEAR(f.clearance(x, y, t), expectedClearance, 1e-9) << "probe " << i;
                ++clearanceChecks;
            }
        }
    }
    // The sweep must exercise every outcome, or it proves nothing.
    EXPECT_GT(validCount, kProbes / 10);
    EXPECT_GT(staticHits, kProbes / 10);
    EXPECT_GT(dynamicHits, kProbes / 100);
    EXPECT_GT(clearanceChecks, kProbes / 2);
}

TEST(FclValidityChecker, WaivedObstaclesAndInflateWaitsLowerTheDemandedClearance)
{
    Scenario s = test::openRoom(5, 5, 0.4);
    s.obstacles.push_back(test::obstacle("bot", 0.3, {{0.0, 2.5, 0.5, 0.0}}));
    s.obstacles.push_back(test::obstacle("far", 0.3, {{0.0, 0.5, 4.5, 0.0}}));
    Room f(s, 0.1);
    EXPECT_FALSE(f.valid(2.5, 1.25));  // 0.75 m from "bot": inside 0.7 + 0.1
    f.checker->setWaivedObstacles({0});
    EXPECT_EQ(f.checker->getWaivedObstacles(), std::vector<std::size_t>{0});
    EXPECT_TRUE(f.valid(2.5, 1.25));
    EXPECT_FALSE(f.valid(2.5, 1.15)) << "a waived obstacle is still kept from touching";
    EXPECT_DOUBLE_EQ(f.checker->inflateFor(0, true), 0.0);
    EXPECT_DOUBLE_EQ(f.checker->inflateFor(1, true), 0.1);
    f.checker->setWaivedObstacles({});
    f.checker->setInflateWaits(false);
    EXPECT_TRUE(f.valid(2.5, 1.25)) << "at rest, inflate applies only with inflate waits on";
    EXPECT_DOUBLE_EQ(f.checker->inflateFor(0, false), 0.0);
    EXPECT_DOUBLE_EQ(f.checker->inflateFor(0, true), 0.1);
    expectThrowWith<ompl::Exception>([&] { f.checker->setWaivedObstacles({2}); }, {"waived obstacle 2 of 2"});
}

TEST(FclValidityChecker, SharesTheCellsOfAnotherCheckerForTheSameGridOnly)
{
    Room f(roomWithPillar());
    Scenario moved = roomWithPillar();
    moved.obstacles.push_back(test::obstacle("bot", 0.3, {{0.0, 0.5, 0.5, 0.0}}));
    FclValidityChecker shared(f.si, *f.checker, std::make_shared<const Scenario>(moved), 0.2);
    EXPECT_FALSE(shared.isValid(f.at(2.5, 2.5, 0.0).get())) << "the pillar";
    EXPECT_FALSE(shared.isValid(f.at(1.3, 0.5, 0.0).get())) << "the new obstacle, 0.8 m away, with the new inflate";
    EXPECT_TRUE(f.checker->isValid(f.at(1.3, 0.5, 0.0).get()));
    EXPECT_DOUBLE_EQ(shared.getInflate(), 0.2);
    Scenario other = roomWithPillar();
    other.grid.setBlocked({0, 0}, true);
    expectThrowWith<ompl::Exception>([&] { FclValidityChecker c(f.si, *f.checker, std::make_shared<const Scenario>(other), 0.0); },
                                     {"grid and robot radius"});
}

namespace
{
    bool fclModuleMapped()
    {
        std::ifstream maps("/proc/self/maps");
        std::string line;
        while (std::getline(maps, line))
            if (line.find("libompl_aatsipp_fcl") != std::string::npos)
                return true;
        return false;
    }
}

TEST(FclValidityChecker, AStateClearOfEveryBlockedCellIsAnsweredWithoutOpeningFcl)
{
    if (fclModuleMapped())
        GTEST_SKIP() << "another test of this process opened the module already";
    const Room f(roomWithPillar());
    EXPECT_TRUE(f.valid(0.5, 0.5)) << "a free cell's centre, its disk inside the cell";
    EXPECT_TRUE(f.valid(4.5, 2.5, 3.0));
    EXPECT_FALSE(fclModuleMapped()) << "FCL was opened for states no blocked cell is near";
    EXPECT_TRUE(f.valid(1.6 - 1e-6, 2.5)) << "within the touch tolerance of the pillar: its box stays clear of it";
    EXPECT_FALSE(fclModuleMapped());
    EXPECT_FALSE(f.valid(1.6 + 1e-6, 2.5)) << "overlapping the pillar: its box meets the pillar, FCL decides";
    EXPECT_TRUE(fclModuleMapped());
}

TEST(FclValidityChecker, AModuleThatCannotBeOpenedIsNamedWithWhy)
{
    char self[4096] = {};
    ASSERT_GT(::readlink("/proc/self/exe", self, sizeof(self) - 1), 0);
    try
    {
        detail::openFclModule({"/nonexistent/libompl_aatsipp_fcl.so", self});
        FAIL() << "opened a module that does not exist";
    }
    catch (const std::runtime_error &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("/nonexistent/libompl_aatsipp_fcl.so: no such readable file"), std::string::npos) << what;
        EXPECT_NE(what.find(std::string(self) + ": "), std::string::npos) << what;
        EXPECT_NE(what.find("OMPL_AATSIPP_FCL_MODULE"), std::string::npos) << what;
    }
    EXPECT_NE(detail::openFclModule(detail::fclModuleCandidates()).make, nullptr) << "this build's own module";
}

TEST(FclValidityChecker, TheEnvironmentNamesTheOnlyModuleTried)
{
    ASSERT_EQ(::setenv("OMPL_AATSIPP_FCL_MODULE", "/opt/elsewhere/libompl_aatsipp_fcl.so", 1), 0);
    const std::vector<std::string> candidates = detail::fclModuleCandidates();
    ::unsetenv("OMPL_AATSIPP_FCL_MODULE");
    EXPECT_EQ(candidates, std::vector<std::string>{"/opt/elsewhere/libompl_aatsipp_fcl.so"});
    EXPECT_GE(detail::fclModuleCandidates().size(), 2u) << "beside this binary, the build tree's, the installed one";
}
