#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../../benchmarks/scale/SyntheticScenario.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

// Same inputs, same bits: plans are compared with memcmp, never with a tolerance. Across build
// types the comparison is made by scripts/ci-sanitize.sh, which runs this test in the Release and
// the sanitizer builds with OMPL_AATSIPP_DETERMINISM_DUMP set and compares the two dumps.
namespace
{
    struct Config
    {
        const char *name;
        std::map<std::string, std::string> params;
    };

    const std::vector<Config> &configs()
    {
        static const std::vector<Config> c = {
            {"SIPP", {{"any_angle", "0"}, {"plan_for_turns", "0"}}},
            {"AA-SIPP", {{"any_angle", "1"}, {"plan_for_turns", "0"}, {"connectedness", "3"}}},
            {"AAt-SIPP k=2", {{"any_angle", "1"}, {"plan_for_turns", "1"}}},
            {"AAt-SIPP k=5 inflate 0.1", {{"any_angle", "1"}, {"plan_for_turns", "1"}, {"connectedness", "5"}, {"inflate", "0.1"}}},
        };
        return c;
    }

    struct Outcome
    {
        ob::PlannerStatus status;
        Plan plan;
        unsigned long long expansions = 0;
    };

    Outcome solveOnce(AATSIPP &planner, const ob::ProblemDefinitionPtr &pdef)
    {
        pdef->clearSolutionPaths();
        Outcome out{planner.solve(30.0), {}, 0};
        out.expansions = planner.getExpansions();
        if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
            out.plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        return out;
    }

    Outcome solveFresh(const Scenario &s, const Config &c)
    {
        const ob::SpaceInformationPtr si = createSpaceInformation(std::make_shared<Scenario>(s));
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        EXPECT_TRUE(planner->params().setParams(c.params, false));
        planner->setProblemDefinition(pdef);
        return solveOnce(*planner, pdef);
    }

    /** Every byte of the waypoints equal (memcmp of an empty vector's null data() would be undefined). */
    bool samePlanBits(const Plan &a, const Plan &b)
    {
        return a.waypoints.size() == b.waypoints.size() &&
               (a.waypoints.empty() || std::memcmp(a.waypoints.data(), b.waypoints.data(), a.waypoints.size() * sizeof(TimedPose)) == 0);
    }

    bool sameBits(const Outcome &a, const Outcome &b)
    {
        return ob::PlannerStatus::StatusType(a.status) == ob::PlannerStatus::StatusType(b.status) &&
               a.expansions == b.expansions && samePlanBits(a.plan, b.plan);
    }

    /** Status, expansions and every double of the plan as hexadecimal bits: one line per query. */
    std::string bitsOf(const Outcome &o)
    {
        std::string line = o.status.asString() + " " + std::to_string(o.expansions);
        for (const TimedPose &w : o.plan.waypoints)
            for (double v : {w.t, w.x, w.y, w.yaw})
            {
                std::uint64_t bits;
                std::memcpy(&bits, &v, sizeof bits);
                char buf[20];
                std::snprintf(buf, sizeof buf, " %016llx", static_cast<unsigned long long>(bits));
                line += buf;
            }
        return line;
    }

    std::vector<Scenario> sweep()
    {
        std::vector<Scenario> out;
        for (std::uint32_t seed = 1; seed <= 6; ++seed)
        {
            scale::SyntheticOptions o;
            o.width = 20 + 4 * static_cast<int>(seed);
            o.height = 16 + 2 * static_cast<int>(seed);
            o.numObstacles = 10 * seed;
            o.hop = 6;
            o.seed = seed;
            out.push_back(scale::syntheticScenario(o));
        }
        return out;
    }

    class Determinism : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}

TEST_F(Determinism, FreshPlannersGiveBitIdenticalPlans)
{
    std::ofstream dump;
    if (const char *path = std::getenv("OMPL_AATSIPP_DETERMINISM_DUMP"))
        dump.open(path);
    int solved = 0;
    for (const Scenario &s : sweep())
        for (const Config &c : configs())
        {
            const Outcome a = solveFresh(s, c), b = solveFresh(s, c);
            EXPECT_TRUE(sameBits(a, b)) << s.name << ", " << c.name << ":\n" << bitsOf(a) << "\n" << bitsOf(b);
            solved += a.status == ob::PlannerStatus::EXACT_SOLUTION;
            if (dump)
                dump << s.name << " | " << c.name << " | " << bitsOf(a) << "\n";
        }
    EXPECT_GE(solved, 20);  // the sweep is about plans, not about failures
}

TEST_F(Determinism, ReusedPlannerGivesTheSamePlanAfterClear)
{
    const Scenario s = sweep()[3];
    for (const Config &c : configs())
    {
        const ob::SpaceInformationPtr si = createSpaceInformation(std::make_shared<Scenario>(s));
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        ASSERT_TRUE(planner->params().setParams(c.params, false));
        planner->setProblemDefinition(pdef);
        const Outcome first = solveOnce(*planner, pdef);
        planner->clear();
        const Outcome again = solveOnce(*planner, pdef);
        EXPECT_TRUE(sameBits(first, again)) << c.name;
        EXPECT_TRUE(sameBits(first, solveFresh(s, c))) << c.name;
    }
}

TEST_F(Determinism, ObstacleOrderDoesNotChangeThePlan)
{
    // The safe-interval table merges what all obstacles forbid, so listing them in another order
    // must not move a single bit of the plan.
    const Scenario s = sweep()[4];
    Scenario reversed = s;
    std::reverse(reversed.obstacles.begin(), reversed.obstacles.end());
    for (const Config &c : configs())
    {
        const Outcome a = solveFresh(s, c), b = solveFresh(reversed, c);
        EXPECT_EQ(ob::PlannerStatus::StatusType(a.status), ob::PlannerStatus::StatusType(b.status)) << c.name;
        EXPECT_TRUE(samePlanBits(a.plan, b.plan)) << c.name << ":\n" << bitsOf(a) << "\n" << bitsOf(b);
    }
}
