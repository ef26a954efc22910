// The incremental update of the planner's safe-interval data: replacing an obstacle's trajectory
// in a table (and through AATSIPP) answers exactly as a table built afresh on the new scenario.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "../ompl_aatsipp/ScenarioFixtures.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/ScenarioSetup.h"

using namespace ompl_aatsipp;

namespace
{
    /** Obstacle i of s moved onto another random trajectory, starting where it starts (so s stays valid). */
    DynamicObstacle moved(const Scenario &s, std::size_t i, std::mt19937 &rng)
    {
        DynamicObstacle o = s.obstacles[i];
        std::uniform_real_distribution<double> ux(0.0, s.grid.width() * s.grid.cellSize()),
            uy(0.0, s.grid.height() * s.grid.cellSize()), dt(0.3, 3.0);
        double t = 0.0;
        o.waypoints.resize(1);
        for (int w = 1; w < 5; ++w)
        {
            t += dt(rng);
            o.waypoints.push_back({t, ux(rng), uy(rng), 0.0});
        }
        return o;
    }

    bool sameIntervals(const std::vector<Interval> &a, const std::vector<Interval> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t k = 0; k < a.size(); ++k)
            if (std::abs(a[k].begin - b[k].begin) > 1e-9 || (std::isfinite(a[k].end) ? std::abs(a[k].end - b[k].end) > 1e-9
                                                                                        : std::isfinite(b[k].end)))
                return false;
        return true;
    }

    /** Every cell's intervals and a sample of moves' earliest departures agree between two tables. */
    void expectSameAnswers(SafeIntervalTable &updated, SafeIntervalTable &fresh, const Grid &grid, std::mt19937 &rng)
    {
        for (std::size_t idx = 0; idx < grid.numCells(); ++idx)
        {
            const Cell c = grid.cellOf(idx);
            if (grid.isBlocked(c))
                continue;
            ASSERT_TRUE(sameIntervals(updated.cellIntervals(c), fresh.cellIntervals(c))) << "cell " << c.col << "," << c.row;
        }
        std::uniform_int_distribution<int> col(0, grid.width() - 1), row(0, grid.height() - 1);
        std::uniform_real_distribution<double> lo(0.0, 15.0);
        for (int k = 0; k < 200; ++k)
        {
            const Cell a{col(rng), row(rng)}, b{col(rng), row(rng)};
            if (grid.isBlocked(a) || grid.isBlocked(b) || a == b)
                continue;
            const double from = lo(rng);
            const double u = updated.earliestSafeDeparture(a, b, from, from + 20.0);
            const double f = fresh.earliestSafeDeparture(a, b, from, from + 20.0);
            ASSERT_TRUE(u == f || std::abs(u - f) < 1e-9) << "move " << a.col << "," << a.row << " -> " << b.col << "," << b.row
                                                          << " from " << from << ": " << u << " vs " << f;
        }
    }
}

TEST(IncrementalUpdate, AReplacedObstacleAnswersAsATableBuiltAfresh)
{
    for (const double acceleration : {0.0, 5.0})
        for (unsigned seed = 1; seed <= 8; ++seed)
        {
            std::mt19937 rng(seed);
            Scenario s = test::randomScenario(rng, 12, 9, 1.0, 0.4, 6);
            const MotionTiming timing{1.0, 3.14159265358979323846, acceleration};
            SafeIntervalTable updated(s, 0.4, timing, 0.1);
            // Warm the caches first, as a planner that already searched would have them.
            std::mt19937 queries(100 + seed);
            SafeIntervalTable before(s, 0.4, timing, 0.1);
            expectSameAnswers(updated, before, s.grid, queries);
            for (std::size_t i : {std::size_t{1}, std::size_t{4}, std::size_t{1}})
            {
                s.obstacles[i] = moved(s, i, rng);
                updated.replaceObstacle(i, s.obstacles[i]);
            }
            SafeIntervalTable fresh(s, 0.4, timing, 0.1);
            expectSameAnswers(updated, fresh, s.grid, queries);
            EXPECT_EQ(updated.numObstacles(), s.obstacles.size());
        }
}

TEST(IncrementalUpdate, AReplacedObstacleKeepsItsWaiver)
{
    std::mt19937 rng(3);
    Scenario s = test::randomScenario(rng, 12, 9, 1.0, 0.4, 6);
    SafeIntervalTable updated(s, 0.4, 1.0, 0.2);
    updated.waiveInflation({2});
    s.obstacles[2] = moved(s, 2, rng);
    updated.replaceObstacle(2, s.obstacles[2]);
    SafeIntervalTable fresh(s, 0.4, 1.0, 0.2);
    fresh.waiveInflation({2});
    std::mt19937 queries(7);
    expectSameAnswers(updated, fresh, s.grid, queries);
    EXPECT_THROW(updated.replaceObstacle(s.obstacles.size(), s.obstacles[0]), std::out_of_range);
}

TEST(IncrementalUpdate, ThePlannerPlansAgainstTheReplacedTrajectories)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    int compared = 0;
    for (unsigned seed = 1; seed <= 60; ++seed)
    {
        std::mt19937 rng(seed);
        const Scenario original = test::randomScenario(rng, 12, 9, 1.0, 0.4, 6);
        Scenario changed = original;
        for (std::size_t i : {std::size_t{0}, std::size_t{3}})
            changed.obstacles[i] = moved(changed, i, rng);

        auto planWith = [](const std::shared_ptr<const Scenario> &sc, const Scenario *replacement) {
            auto si = createSpaceInformation(sc);
            auto pdef = createProblemDefinition(si);
            AATSIPP planner(si);
            planner.setAcceleration(5.0);
            planner.setInflate(0.05);
            planner.setProblemDefinition(pdef);
            planner.setup();
            if (replacement)
            {
                planner.solve(1.0);  // caches of the original obstacles, then the update
                pdef->clearSolutionPaths();
                for (std::size_t i = 0; i < replacement->obstacles.size(); ++i)
                    planner.replaceObstacle(i, replacement->obstacles[i]);
            }
            const ompl::base::PlannerStatus status = planner.solve(1.0);
            std::optional<Plan> plan;
            if (status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            return plan;
        };
        // Planning for the changed scenario from scratch, and for the original then updated.
        const std::optional<Plan> fresh = planWith(std::make_shared<const Scenario>(changed), nullptr);
        const std::optional<Plan> updated = planWith(std::make_shared<const Scenario>(original), &changed);
        ASSERT_EQ(fresh.has_value(), updated.has_value()) << "seed " << seed;
        if (fresh)
        {
            EXPECT_TRUE(test::sameWaypoints(fresh->waypoints, updated->waypoints)) << "seed " << seed;
            ++compared;
        }
    }
    EXPECT_GE(compared, 8);
}

TEST(IncrementalUpdate, ThePlannerRefusesAnUpdateBeforeSetup)
{
    std::mt19937 rng(1);
    auto sc = std::make_shared<const Scenario>(test::randomScenario(rng, 8, 6, 1.0, 0.4, 2));
    auto si = createSpaceInformation(sc);
    AATSIPP planner(si);
    EXPECT_THROW(planner.replaceObstacle(0, sc->obstacles[0]), ompl::Exception);
}
