#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/PrioritizedPlanner.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/detail/SippSearch.h"
#include "ScenarioFixtures.h"

using namespace ompl_aatsipp;

namespace
{
    // A warehouse-like grid: shelves of 1x6 cells with aisles between them.
    Grid shelves(int w, int h)
    {
        Grid g(w, h);
        for (int r = 2; r < h - 2; r += 3)
            for (int c = 3; c < w - 3; ++c)
                if ((c - 3) % 8 < 6)
                    g.setBlocked({c, r}, true);
        return g;
    }

    std::vector<RobotTask> randomTasks(const Grid &g, int n, std::uint32_t seed)
    {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> col(0, g.width() - 1), row(0, g.height() - 1);
        std::set<std::pair<int, int>> starts, goals;
        std::vector<RobotTask> tasks;
        while (static_cast<int>(tasks.size()) < n)
        {
            const Cell s{col(rng), row(rng)}, e{col(rng), row(rng)};
            if (g.isBlocked(s) || g.isBlocked(e) || s == e || starts.count({s.col, s.row}) || goals.count({e.col, e.row}))
                continue;
            starts.insert({s.col, s.row});
            goals.insert({e.col, e.row});
            RobotTask t;
            t.id = std::to_string(tasks.size());
            t.robot.start = s;
            t.robot.goal = e;
            tasks.push_back(t);
        }
        return tasks;
    }

    // 24 robots, every third one of 0.35 m at 1.5 m/s (the others 0.5 m at 1 m/s).
    std::vector<RobotTask> mixedFleet(const Grid &g)
    {
        auto tasks = randomTasks(g, 24, 23);
        for (std::size_t i = 2; i < tasks.size(); i += 3)
        {
            tasks[i].robot.radius = 0.35;
            tasks[i].robot.moveSpeed = 1.5;
        }
        return tasks;
    }

    // Every robot's plan passes the verifier with the other robots' plans as its obstacles.
    void expectEachPlanValidAmongTheOthers(const Grid &g, const std::vector<RobotTask> &tasks, const PrioritizedResult &r,
                                           const std::string &label)
    {
        for (std::size_t i = 0; i < tasks.size(); ++i)
        {
            if (!r.plans[i])
                continue;
            Scenario s;
            s.grid = g;
            s.robot = tasks[i].robot;
            for (std::size_t j = 0; j < tasks.size(); ++j)
                if (j != i && r.plans[j])
                    s.obstacles.push_back(asObstacle(tasks[j].id, tasks[j].robot.radius, *r.plans[j]));
            const VerificationReport v = verifyPlan(s, *r.plans[i]);
            EXPECT_TRUE(v.valid) << label << "robot " << i << ": " << (v.violations.empty() ? "" : v.violations.front());
        }
    }

    // The plan a fresh search finds for robot `rank` of `order` among the plans of the earlier
    // ranks [0, upto).
    detail::SearchResult searchAmong(const Grid &g, const std::vector<RobotTask> &tasks, const PrioritizedResult &r,
                                     const PrioritizedOptions &opt, std::size_t rank, std::size_t upto)
    {
        Scenario before;
        before.grid = g;
        for (std::size_t k = 0; k < upto; ++k)
            if (r.plans[r.order[k]])
                before.obstacles.push_back(asObstacle(tasks[r.order[k]].id, tasks[r.order[k]].robot.radius, *r.plans[r.order[k]]));
        const RobotSpec &spec = tasks[r.order[rank]].robot;
        SafeIntervalTable table(before, spec.radius, spec.moveSpeed, opt.settings.inflate);
        detail::SearchOptions so;
        so.connectedness = static_cast<unsigned int>(opt.settings.connectedness);
        so.moveSpeed = spec.moveSpeed;
        so.rotationSpeed = spec.rotationSpeed;
        so.radius = spec.radius;
        so.arrivalTolerance = opt.arrivalTolerance;
        detail::SippSearch fresh(g, table, so);
        return fresh.run({spec.start, 0.0, spec.startHeading, spec.goal, spec.goalHeading}, {});
    }

    bool samePlan(const Plan &a, const Plan &b) { return test::sameWaypoints(a.waypoints, b.waypoints); }
}

TEST(PrioritizedPlanner, FleetIsPairwiseCollisionFree)
{
    const Grid g = shelves(40, 26);
    const auto tasks = randomTasks(g, 40, 11);
    PrioritizedOptions opt;
    opt.settings.connectedness = 3;
    const PrioritizedResult r = planPrioritized(g, {}, tasks, opt);
    ASSERT_TRUE(r.allSolved()) << r.solved << " of " << tasks.size();
    expectEachPlanValidAmongTheOthers(g, tasks, r, "");
    double sum = 0.0, latest = 0.0;
    for (const std::optional<Plan> &p : r.plans)
    {
        sum += p->cost();
        latest = std::max(latest, p->cost());
    }
    EXPECT_DOUBLE_EQ(r.sumOfCosts(), sum);
    EXPECT_DOUBLE_EQ(r.makespan(), latest);
    PrioritizedResult partial = r;  // robots without a plan count for neither
    partial.plans.front().reset();
    EXPECT_DOUBLE_EQ(partial.sumOfCosts(), sum - r.plans.front()->cost());
    EXPECT_EQ(PrioritizedResult{}.makespan(), 0.0);
}

TEST(PrioritizedPlanner, MixedFleetsAndStartReservationsStayCollisionFree)
{
    // Robots of two sizes and speeds in turn (a table and a search per geometry, rebuilt at each
    // change, the search reused between robots of one geometry), and with start reservations
    // (a table and a search per robot): every plan is checked against all the others.
    const Grid g = shelves(40, 26);
    const auto tasks = mixedFleet(g);
    PrioritizedOptions opt;
    opt.reorderOnFailure = false;
    const PrioritizedResult mixed = planPrioritized(g, {}, tasks, opt);
    ASSERT_TRUE(mixed.allSolved()) << mixed.solved << " of " << tasks.size();
    expectEachPlanValidAmongTheOthers(g, tasks, mixed, "mixed fleet, ");

    // One geometry: the search reused from robot to robot gives the plans that a fresh search
    // gives on a table built with the earlier robots as the scenario's obstacles.
    const auto same = randomTasks(g, 24, 23);
    const PrioritizedResult a = planPrioritized(g, {}, same, opt);
    ASSERT_TRUE(a.allSolved());
    for (std::size_t rank = 0; rank < same.size(); ++rank)
    {
        const detail::SearchResult sr = searchAmong(g, same, a, opt, rank, rank);
        ASSERT_EQ(sr.outcome, detail::SearchOutcome::Solved) << "rank " << rank;
        EXPECT_TRUE(samePlan(sr.plan, *a.plans[a.order[rank]])) << "rank " << rank;
    }

    opt.startSafeInterval = 2.0;
    const PrioritizedResult reserved = planPrioritized(g, {}, tasks, opt);
    ASSERT_TRUE(reserved.allSolved()) << reserved.solved << " of " << tasks.size();
    expectEachPlanValidAmongTheOthers(g, tasks, reserved, "start reservations, ");
}

TEST(PrioritizedPlanner, ArrivalToleranceKeepsTheFleetCollisionFreeAndBadValuesAreRefused)
{
    // With an exact search and with a generous tolerance, every plan is verified against all
    // the others; the tolerant fleet's arrivals may be later, each by at most the tolerance
    // only for the first robot (later robots meet different obstacles), so only validity and
    // the first robot's bound are checked.
    const Grid g = shelves(40, 26);
    const auto tasks = randomTasks(g, 30, 5);
    for (double tolerance : {0.0, 1.0})
    {
        PrioritizedOptions opt;
        opt.arrivalTolerance = tolerance;
        const PrioritizedResult r = planPrioritized(g, {}, tasks, opt);
        ASSERT_TRUE(r.allSolved()) << "tolerance " << tolerance << ": " << r.solved << " of " << tasks.size();
        expectEachPlanValidAmongTheOthers(g, tasks, r, "tolerance " + std::to_string(tolerance) + " ");
    }
    PrioritizedOptions exact, tolerant;
    exact.arrivalTolerance = 0.0;
    tolerant.arrivalTolerance = 1.0;
    const std::vector<RobotTask> first(tasks.begin(), tasks.begin() + 1);
    const double a = planPrioritized(g, {}, first, exact).plans[0]->cost();
    const double b = planPrioritized(g, {}, first, tolerant).plans[0]->cost();
    EXPECT_GE(b, a - 1e-9);
    EXPECT_LE(b, a + 1.0 + 1e-9);

    PrioritizedOptions bad;
    bad.arrivalTolerance = -0.1;
    try
    {
        planPrioritized(g, {}, tasks, bad);
        ADD_FAILURE() << "a negative tolerance was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()),
                  "planPrioritized: PrioritizedOptions.arrivalTolerance must be a non-negative number of seconds, got -0.100000");
    }
    bad.arrivalTolerance = std::nan("");
    EXPECT_THROW(planPrioritized(g, {}, tasks, bad), std::invalid_argument);

    // A time limit that is not a positive number would never stop (NaN) or stop at once.
    PrioritizedOptions badLimit;
    badLimit.timeLimit = std::nan("");
    try
    {
        planPrioritized(g, {}, tasks, badLimit);
        ADD_FAILURE() << "a NaN time limit was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "planPrioritized: PrioritizedOptions.timeLimit must be a positive number of seconds, got nan");
    }
    badLimit.timeLimit = 0.0;
    EXPECT_THROW(planPrioritized(g, {}, tasks, badLimit), std::invalid_argument);
    badLimit.timeLimit = std::numeric_limits<double>::infinity();  // no limit
    EXPECT_NO_THROW(planPrioritized(g, {}, tasks, badLimit));
}

TEST(PrioritizedPlanner, OrdersAreDeterministicForASeed)
{
    const Grid g = shelves(30, 20);
    const auto tasks = randomTasks(g, 15, 5);
    PrioritizedOptions opt;
    opt.order = PrioritizedOptions::Order::Random;
    opt.seed = 42;
    const auto a = planPrioritized(g, {}, tasks, opt), b = planPrioritized(g, {}, tasks, opt);
    EXPECT_EQ(a.order, b.order);
    ASSERT_EQ(a.solved, b.solved);
    for (std::size_t i = 0; i < tasks.size(); ++i)
        if (a.plans[i])
        {
            EXPECT_EQ(a.plans[i]->cost(), b.plans[i]->cost());
        }
    const auto len = [&](std::size_t i) {
        const Point2 p = g.center(tasks[i].robot.start), q = g.center(tasks[i].robot.goal);
        return std::hypot(p.x - q.x, p.y - q.y);
    };
    opt.reorderOnFailure = false;  // the first order is the one returned
    opt.order = PrioritizedOptions::Order::ShortestFirst;
    const auto c = planPrioritized(g, {}, tasks, opt);
    ASSERT_EQ(c.order.size(), tasks.size());
    opt.order = PrioritizedOptions::Order::LongestFirst;
    const auto d = planPrioritized(g, {}, tasks, opt);
    ASSERT_EQ(d.order.size(), tasks.size());
    for (std::size_t k = 1; k < tasks.size(); ++k)
    {
        EXPECT_LE(len(c.order[k - 1]), len(c.order[k])) << "shortest first, rank " << k;
        EXPECT_GE(len(d.order[k - 1]), len(d.order[k])) << "longest first, rank " << k;
        // Equal lengths keep the given order in both.
        if (len(c.order[k - 1]) == len(c.order[k]))
        {
            EXPECT_LT(c.order[k - 1], c.order[k]);
        }
        if (len(d.order[k - 1]) == len(d.order[k]))
        {
            EXPECT_LT(d.order[k - 1], d.order[k]);
        }
    }
}

TEST(PrioritizedPlanner, ReorderingRescuesABlockedRobot)
{
    // A 1-wide dead-end corridor: robot "deep" must get to the end before robot "near" parks in front of it.
    Grid g(6, 3);
    for (int c = 0; c < 6; ++c)
    {
        g.setBlocked({c, 0}, true);
        g.setBlocked({c, 2}, true);
    }
    RobotTask near, deep;
    near.id = "near";
    near.robot.start = {0, 1};
    near.robot.goal = {4, 1};
    near.robot.moveSpeed = 2.0;  // catches "deep", which can then not run ahead of it
    deep.id = "deep";
    deep.robot.start = {1, 1};
    deep.robot.goal = {5, 1};
    // One by one, and with both searched at once: "deep", searched while "near" is, meets it, is
    // searched again among it and finds nothing, as one by one.
    for (unsigned int width : {1u, 2u})
    {
        PrioritizedOptions opt;
        opt.concurrentRobots = width;
        opt.reorderOnFailure = false;
        // near first parks at (4,1) forever: deep can never reach (5,1).
        EXPECT_EQ(planPrioritized(g, {}, {near, deep}, opt).solved, 1u) << "width " << width;
        opt.reorderOnFailure = true;
        const auto r = planPrioritized(g, {}, {near, deep}, opt);
        EXPECT_TRUE(r.allSolved()) << "width " << width;
        EXPECT_EQ(r.tries, 2u) << "width " << width;
        EXPECT_EQ(r.order.front(), 1u) << "width " << width;
    }
    // Shuffled after each failure (AA-SIPP-m's rescheduling "random"): tries until an order with
    // "deep" first comes up, the same ones for the same seed.
    PrioritizedOptions shuffled;
    shuffled.reorder = PrioritizedOptions::Reorder::Shuffle;
    std::set<unsigned int> tries;
    for (std::uint32_t seed = 1; seed <= 8; ++seed)
    {
        shuffled.seed = seed;
        const auto r = planPrioritized(g, {}, {near, deep}, shuffled);
        ASSERT_TRUE(r.allSolved()) << "seed " << seed;
        EXPECT_EQ(r.order, (std::vector<std::size_t>{1, 0})) << "seed " << seed;
        EXPECT_GE(r.tries, 2u) << "seed " << seed;
        const auto again = planPrioritized(g, {}, {near, deep}, shuffled);
        EXPECT_EQ(again.tries, r.tries) << "seed " << seed;
        tries.insert(r.tries);
    }
    EXPECT_GT(tries.size(), 1u) << "every seed took as many tries: the orders are not shuffled";
    shuffled.maxTries = 1;
    EXPECT_EQ(planPrioritized(g, {}, {near, deep}, shuffled).solved, 1u);
}

TEST(PrioritizedPlanner, ConcurrentRobotsKeepOrSearchAgainAndStayCollisionFree)
{
    // With robots searched at once, robot r's plan is the one a search finds among the robots
    // of ranks up to r - ahead (kept because it avoids the ones in between) or, when it met one
    // of those, among all earlier robots; a robot without a plan has none among the fewer robots
    // either. Each plan avoids all the others, the same options give the same plans, and on this
    // crowded map some plans must be searched again. Robots ahead default to the threads.
    const Grid g = shelves(40, 26);
    const auto tasks = randomTasks(g, 60, 11);
    std::size_t replanned = 0, kept = 0;
    struct Setting
    {
        unsigned int threads, ahead;
    };
    for (const Setting setting : {Setting{2, 0}, Setting{3, 0}, Setting{2, 5}})
    {
        const std::string label = std::to_string(setting.threads) + " threads, " + std::to_string(setting.ahead) + " ahead";
        const std::size_t ahead = setting.ahead == 0 ? setting.threads : setting.ahead;
        PrioritizedOptions opt;
        opt.settings.connectedness = 3;
        opt.concurrentRobots = setting.threads;
        opt.robotsAhead = setting.ahead;
        opt.reorderOnFailure = false;
        const PrioritizedResult r = planPrioritized(g, {}, tasks, opt);
        ASSERT_EQ(r.tries, 1u);
        EXPECT_GE(r.solved, tasks.size() - 3) << label;
        expectEachPlanValidAmongTheOthers(g, tasks, r, label + ", ");
        std::size_t searchedAgain = 0;
        for (std::size_t rank = 0; rank < tasks.size(); ++rank)
        {
            const detail::SearchResult early = searchAmong(g, tasks, r, opt, rank, rank < ahead ? 0 : rank - ahead + 1);
            if (!r.plans[r.order[rank]])
            {
                EXPECT_NE(early.outcome, detail::SearchOutcome::Solved) << label << ", rank " << rank;
                continue;
            }
            const Plan &got = *r.plans[r.order[rank]];
            ASSERT_EQ(early.outcome, detail::SearchOutcome::Solved) << label << ", rank " << rank;
            if (samePlan(got, early.plan))
            {
                ++kept;
                continue;
            }
            const detail::SearchResult all = searchAmong(g, tasks, r, opt, rank, rank);
            ASSERT_EQ(all.outcome, detail::SearchOutcome::Solved) << label << ", rank " << rank;
            EXPECT_TRUE(samePlan(got, all.plan)) << label << ", rank " << rank
                                                 << ": neither the plan among the earlier robots nor the one searched ahead";
            ++searchedAgain;
        }
        EXPECT_EQ(searchedAgain, r.replanned) << label;
        replanned += r.replanned;

        // The same plans again, and with the robots ahead given explicitly and other numbers of
        // threads: the plans depend on the robots ahead alone.
        for (const unsigned int threads : {setting.threads, 1u, 4u})
        {
            PrioritizedOptions other = opt;
            other.concurrentRobots = threads;
            other.robotsAhead = static_cast<unsigned int>(ahead);
            const PrioritizedResult again = planPrioritized(g, {}, tasks, other);
            ASSERT_EQ(again.solved, r.solved) << label << ", again on " << threads << " threads";
            EXPECT_EQ(again.replanned, r.replanned) << label << ", again on " << threads << " threads";
            for (std::size_t i = 0; i < tasks.size(); ++i)
            {
                ASSERT_EQ(again.plans[i].has_value(), r.plans[i].has_value()) << label << ", robot " << i;
                if (r.plans[i])
                {
                    EXPECT_TRUE(samePlan(*again.plans[i], *r.plans[i])) << label << ", again on " << threads << " threads, robot " << i;
                }
            }
        }
    }
    EXPECT_GT(replanned, 5u);
    EXPECT_GT(kept, 130u);
}

TEST(PrioritizedPlanner, ConcurrentRobotsReserveStopAndReportErrorsAsOneByOne)
{
    PrioritizedOptions opt;
    opt.concurrentRobots = 2;

    // Mixed geometries and start reservations (tables of their own) on two threads.
    const Grid g = shelves(40, 26);
    const auto tasks = mixedFleet(g);
    opt.reorderOnFailure = false;
    opt.startSafeInterval = 2.0;
    const PrioritizedResult mixed = planPrioritized(g, {}, tasks, opt);
    ASSERT_TRUE(mixed.allSolved()) << mixed.solved << " of " << tasks.size();
    expectEachPlanValidAmongTheOthers(g, tasks, mixed, "two threads, mixed fleet with reservations, ");
    opt.startSafeInterval = 0.0;

    // The time limit stops the searches of every thread.
    // The same with robots searched further ahead than the threads.
    for (const unsigned int ahead : {0u, 5u})
    {
        PrioritizedOptions quick = opt;
        quick.robotsAhead = ahead;
        quick.timeLimit = 1e-9;
        const PrioritizedResult stopped = planPrioritized(g, {}, tasks, quick);
        EXPECT_TRUE(stopped.timedOut) << ahead << " ahead";
        EXPECT_LT(stopped.solved, tasks.size()) << ahead << " ahead";
    }

    // A robot that cannot be planned for on another thread: its error reaches the caller.
    auto bad = tasks;
    bad[1].robot.radius = -1.0;
    for (const auto &[width, ahead] : {std::pair{1u, 0u}, std::pair{2u, 0u}, std::pair{2u, 5u}})
    {
        opt.concurrentRobots = width;
        opt.robotsAhead = ahead;
        try
        {
            planPrioritized(g, {}, bad, opt);
            ADD_FAILURE() << "width " << width << ", " << ahead << " ahead: no error for a negative radius";
        }
        catch (const ScenarioError &e)
        {
            EXPECT_EQ(std::string(e.what()), "SafeIntervalTable: robot radius must be positive and finite, got -1.000000");
        }
    }
    opt.robotsAhead = 0;

    for (unsigned int width : {0u, kMaxConcurrentRobots + 1})
    {
        opt.concurrentRobots = width;
        try
        {
            planPrioritized(g, {}, tasks, opt);
            ADD_FAILURE() << "concurrentRobots = " << width << " accepted";
        }
        catch (const std::invalid_argument &e)
        {
            EXPECT_EQ(std::string(e.what()), "planPrioritized: PrioritizedOptions.concurrentRobots must be 1 to 64 (a thread and a table each), got " +
                                                 std::to_string(width));
        }
    }
    // More lanes than robots, and no robots at all.
    opt.concurrentRobots = kMaxConcurrentRobots;
    const auto few = randomTasks(g, 5, 3);
    const PrioritizedResult wide = planPrioritized(g, {}, few, opt);
    EXPECT_TRUE(wide.allSolved());
    expectEachPlanValidAmongTheOthers(g, few, wide, "64 lanes for 5 robots, ");
    EXPECT_EQ(planPrioritized(g, {}, {}, opt).solved, 0u);
}
