#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include <malloc.h>

#include <ompl/base/PlannerTerminationCondition.h>

#include "../../benchmarks/scale/SyntheticScenario.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

// The real latency target (TIMEOUT within 60 ms of a 50 ms condition) is measured on a quiet
// machine by benchmarks/scale/termination_latency (docs/hardening.md). Here the bound is generous,
// for a shared 2-core CI machine, and wider still under the sanitizers.
namespace
{
#if defined(__SANITIZE_ADDRESS__)
    constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    constexpr bool kSanitized = true;
#else
    constexpr bool kSanitized = false;
#endif
#else
    constexpr bool kSanitized = false;
#endif

    double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

    /** Resident-set high-water mark of this process, MiB (each TEST runs in a process of its own under ctest). */
    double peakRssMiB()
    {
        std::ifstream in("/proc/self/status");
        for (std::string line; std::getline(in, line);)
            if (line.rfind("VmHWM:", 0) == 0)
                return std::stod(line.substr(6)) / 1024.0;
        return 0.0;
    }

    /** Heap in use, mmapped blocks included (glibc; meaningless under ASan, which has its own allocator). */
    double heapInUseMiB()
    {
        const struct mallinfo2 m = mallinfo2();
        return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
    }

    struct Big
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    Big bigQuery()
    {
        scale::SyntheticOptions o;  // 1024 x 1024, 2,000 obstacles
        auto scenario = std::make_shared<Scenario>(scale::syntheticScenario(o));
        Big b;
        b.si = createSpaceInformation(scenario);
        b.pdef = createProblemDefinition(b.si);
        return b;
    }
}

TEST(Termination, TimeoutOnA1024MapWith2000ObstaclesIsPromptAndMemoryIsBounded)
{
    const Big big = bigQuery();
    ASSERT_EQ(scenarioOf(*big.si)->obstacles.size(), 2000u);
    const double bound = kSanitized ? 5.0 : 0.25;

    const double heapBefore = heapInUseMiB();
    for (int run = 0; run < 3; ++run)
    {
        double held = 0.0;
        {
            auto planner = std::make_shared<AATSIPP>(big.si);
            planner->setProblemDefinition(big.pdef);
            planner->setup();
            const auto t0 = std::chrono::steady_clock::now();
            const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(0.05));
            const double latency = seconds(std::chrono::steady_clock::now() - t0);
            EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
            EXPECT_FALSE(planner->searchExhausted());
            EXPECT_LT(latency, bound) << "run " << run;
            held = heapInUseMiB() - heapBefore;
            RecordProperty("latency_ms_run" + std::to_string(run), std::to_string(latency * 1000.0));
            std::printf("run %d: TIMEOUT after %.1f ms, %llu expansions, the planner holds %.1f MiB\n", run, latency * 1000.0,
                        planner->getExpansions(), held);
        }
        if (!kSanitized)
        {
            // Bounded: the table for 2^20 cells and a 50 ms search fit in far less than 512 MiB,
            // and a destroyed planner gives it all back.
            EXPECT_LT(held, 512.0) << "run " << run;
            EXPECT_LT(heapInUseMiB() - heapBefore, 1.0) << "run " << run;
        }
    }
    const double peak = peakRssMiB();
    RecordProperty("peak_rss_mib", std::to_string(peak));
    std::printf("peak RSS %.1f MiB\n", peak);
    EXPECT_LT(peak, kSanitized ? 4096.0 : 1024.0);
}

TEST(Termination, ReusedPlannerAnswersTimeoutAgainAndThenSolvesWithMoreTime)
{
    scale::SyntheticOptions o;
    o.width = o.height = 96;
    o.numObstacles = 200;
    auto scenario = std::make_shared<Scenario>(scale::syntheticScenario(o));
    const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
    const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
    auto planner = std::make_shared<AATSIPP>(si);
    planner->setProblemDefinition(pdef);
    // An already-fired condition: the search stops at its first poll. clear() between queries
    // hands the start state to the planner again (the safe-interval table is kept).
    for (int run = 0; run < 2; ++run)
    {
        EXPECT_EQ(planner->solve(ob::PlannerTerminationCondition([] { return true; })), ob::PlannerStatus::TIMEOUT);
        EXPECT_FALSE(pdef->hasSolution());
        planner->clear();
    }
    EXPECT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(pdef->hasExactSolution());
}
