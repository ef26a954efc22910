// The search's shortcuts keep its answers: the windowed earliest-departure query equals the
// whole-timeline one, the grid-distance heuristic is a lower bound, cells covered for ever are
// found, and lazy evaluation with the heuristic plans what the straight-line search plans.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "ScenarioFixtures.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/detail/Geometry.h"
#include "ompl_aatsipp/detail/GoalDistance.h"
#include "ompl_aatsipp/detail/SippSearch.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::detail;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    SearchResult plan(const Scenario &s, SearchOptions o, SafeIntervalTable &table, double startTime = 0.0)
    {
        o.moveSpeed = s.robot.moveSpeed;
        o.rotationSpeed = s.robot.rotationSpeed;
        o.radius = s.robot.radius;
        SippSearch search(s.grid, table, o);
        return search.run({s.robot.start, startTime, s.robot.startHeading, s.robot.goal, s.robot.goalHeading}, {});
    }

    // The exact search in A*'s order on grid moves: no greedy phase among ties, no tolerance.
    SearchOptions exactGridAStar()
    {
        SearchOptions o;
        o.anyAngle = false;
        o.connectedness = 3;
        o.greedyTieExpansions = 0;
        o.arrivalTolerance = 0.0;
        return o;
    }

    // A random room whose goal an obstacle rests on until a random time up to latestLeave, then
    // leaves (through walls if need be; sideways by a random offset when `sideways`): keys tie at
    // the goal's free time.
    Scenario roomWithParkedGoal(std::mt19937 &rng, int width, int height, int obstacles, double latestLeave, bool sideways)
    {
        Scenario s = test::randomScenario(rng, width, height, 1.0, 0.35, obstacles);
        const Point2 g = s.grid.center(s.robot.goal);
        const double leave = std::uniform_real_distribution<double>(5.0, latestLeave)(rng);
        const double dx = sideways ? std::uniform_real_distribution<double>(-10.0, 10.0)(rng) : 0.0;
        s.obstacles.push_back(test::obstacle("parked", 0.35, {{0.0, g.x, g.y, 0.0}, {leave, g.x, g.y, 0.0},
                                                              {leave + 10.0, g.x + dx, g.y + 10.0, 0.0}}));
        return s;
    }

    // Two lists of intervals equal bit for bit; otherwise the first difference.
    ::testing::AssertionResult sameIntervals(const std::vector<Interval> &a, const std::vector<Interval> &b)
    {
        if (a.size() != b.size())
            return ::testing::AssertionFailure() << a.size() << " intervals against " << b.size();
        for (std::size_t i = 0; i < a.size(); ++i)
            if (a[i].begin != b[i].begin || a[i].end != b[i].end)
                return ::testing::AssertionFailure() << "interval " << i << ": [" << a[i].begin << ", " << a[i].end
                                                     << "] against [" << b[i].begin << ", " << b[i].end << "]";
        return ::testing::AssertionSuccess();
    }

    // A random cell of a w x h grid and another within `reach` cells of it in each axis (maybe
    // the same one), clamped to the grid.
    std::pair<Cell, Cell> randomMove(std::mt19937 &rng, std::uniform_real_distribution<double> &unit, int w, int h, int reach)
    {
        const Cell a{static_cast<int>(unit(rng) * w), static_cast<int>(unit(rng) * h)};
        const Cell b{std::clamp(a.col + static_cast<int>(unit(rng) * (2 * reach + 1)) - reach, 0, w - 1),
                     std::clamp(a.row + static_cast<int>(unit(rng) * (2 * reach + 1)) - reach, 0, h - 1)};
        return {a, b};
    }
}

TEST(SearchShortcuts, WindowedEarliestDepartureEqualsTheWholeTimeline)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t checked = 0, waited = 0, never = 0;
    for (int sc = 0; sc < 12; ++sc)
    {
        const Scenario s = test::randomScenario(rng, 12, 9, 1.0, 0.35, 8);
        for (double acceleration : {0.0, 2.0})
        {
            SafeIntervalTable table(s, s.robot.radius, MotionTiming{1.0, M_PI, acceleration}, 0.1 * (sc % 3));
            for (int k = 0; k < 300; ++k)
            {
                // Neighbours and short shortcuts use the precomputed cell patterns, longer ones the general walk.
                const auto [a, b] = randomMove(rng, unit, 12, 9, k % 3 == 0 ? 6 : 3);
                if (a == b)
                    continue;
                const double lo = unit(rng) * 18.0, hi = k % 4 == 0 ? kInf : lo + unit(rng) * 6.0;
                const double expected = SafeIntervalTable::earliestSafeDeparture(table.edgeUnsafeDepartures(a, b), lo, hi);
                const double actual = table.earliestSafeDeparture(a, b, lo, hi);
                EXPECT_EQ(actual, expected) << "scenario " << sc << " a " << a.col << "," << a.row << " b " << b.col << ","
                                            << b.row << " lo " << lo << " hi " << hi;
                ++checked;
                waited += std::isfinite(expected) && expected > lo;
                never += !std::isfinite(expected);
            }
        }
    }
    // The sample must exercise waiting and refusal, not only free departures.
    EXPECT_GT(checked, 6000u);
    EXPECT_GT(waited, 300u);
    EXPECT_GT(never, 100u);
}

TEST(SearchShortcuts, WindowedEarliestDepartureHoldsForSlowLongMovesRestsAndAddedObstacles)
{
    // The cell lists keep each moving section with its window for that cell (the times it is
    // near), long windows apart from short ones sorted by time. Long slow crossings, long rests
    // and obstacles added after construction (the prioritized planner's case) must still give
    // the whole-timeline answer.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t checked = 0, waited = 0, longSections = 0;
    for (int sc = 0; sc < 8; ++sc)
    {
        const int w = 14 + sc % 3, h = 9 + sc % 2;
        Scenario s = test::openRoom(w, h, 0.35);
        // Enough obstacles that cell lists outgrow kUnsortedList (64: sorted, with cell windows)
        // in the built table as well as in the one the obstacles are added to.
        for (int k = 0; k < 80; ++k)
        {
            std::vector<TimedPose> path;
            double t = 0.0;
            Point2 p{0.5 + unit(rng) * (w - 1), 0.5 + unit(rng) * (h - 1)};
            for (int n = 0; n < 5; ++n)
            {
                path.push_back({t, p.x, p.y, 0.0});
                const double dt = 0.5 + unit(rng) * 14.0;  // 0.5 to 14.5 s: slow crossings, long rests
                longSections += dt > 4.0;
                t += dt;
                if (n % 2 == 1)
                    path.push_back({t, p.x, p.y, 0.0});  // a rest of dt
                else
                    p = {0.5 + unit(rng) * (w - 1), 0.5 + unit(rng) * (h - 1)};
            }
            path.push_back({t, p.x, p.y, 0.0});
            s.obstacles.push_back(test::obstacle("o" + std::to_string(k), 0.2 + 0.3 * unit(rng), path));
        }
        Scenario first = s;
        first.obstacles.resize(s.obstacles.size() / 2);
        SafeIntervalTable built(s, 0.35, 1.0, 0.05 * (sc % 3));
        SafeIntervalTable added(first, 0.35, 1.0, 0.05 * (sc % 3));
        for (std::size_t i = first.obstacles.size(); i < s.obstacles.size(); ++i)
            added.addObstacle(s.obstacles[i]);
        for (int k = 0; k < 320; ++k)
        {
            const auto [a, b] = randomMove(rng, unit, w, h, 3);
            if (a == b)
                continue;
            const double lo = unit(rng) * 60.0, hi = k % 3 == 0 ? kInf : lo + unit(rng) * 10.0;
            for (SafeIntervalTable *t : {&built, &added})
            {
                const double expected = SafeIntervalTable::earliestSafeDeparture(t->edgeUnsafeDepartures(a, b), lo, hi);
                EXPECT_EQ(t->earliestSafeDeparture(a, b, lo, hi), expected)
                    << (t == &built ? "built" : "added") << " table, scenario " << sc << " a " << a.col << "," << a.row
                    << " b " << b.col << "," << b.row << " lo " << lo;
                ++checked;
                waited += std::isfinite(expected) && expected > lo;
            }
        }
    }
    EXPECT_GT(checked, 3500u);
    EXPECT_GT(waited, 400u);
    EXPECT_GT(longSections, 1600u);
}

TEST(SearchShortcuts, CellListsDoNotDependOnTheOrderOfQueriesOrOfAdditions)
{
    // The table lists each cell's sections the first time a cell of its block is asked about:
    // the answers must not depend on which cells come first, nor on whether an obstacle was in
    // the scenario or added later. Grids not a multiple of the block size, long obstacle paths.
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t compared = 0, unsafe = 0;
    for (int sc = 0; sc < 10; ++sc)
    {
        const int w = 13 + sc % 4, h = 10 + sc % 3;
        Scenario s = test::randomScenario(rng, w, h, 1.0, 0.35, 10);
        Scenario first = s;
        first.obstacles.resize(s.obstacles.size() / 2);
        SafeIntervalTable inOrder(s, s.robot.radius, s.robot.moveSpeed, 0.1);
        SafeIntervalTable reversed(s, s.robot.radius, s.robot.moveSpeed, 0.1);
        SafeIntervalTable added(first, s.robot.radius, s.robot.moveSpeed, 0.1);
        for (std::size_t i = first.obstacles.size(); i < s.obstacles.size(); ++i)
            added.addObstacle(s.obstacles[i]);
        std::vector<std::pair<Cell, Cell>> moves;
        for (int k = 0; k < 200; ++k)
        {
            moves.push_back(randomMove(rng, unit, w, h, 4));
        }
        std::vector<std::vector<Interval>> cellsA, movesA;
        for (const auto &[a, b] : moves)
        {
            cellsA.push_back(inOrder.cellIntervals(a));
            movesA.push_back(inOrder.edgeUnsafeDepartures(a, b));
        }
        for (std::size_t k = moves.size(); k-- > 0;)
        {
            const auto &[a, b] = moves[k];
            for (SafeIntervalTable *t : {&reversed, &added})
            {
                const std::vector<Interval> c = t->cellIntervals(a), m = t->edgeUnsafeDepartures(a, b);
                ASSERT_TRUE(sameIntervals(c, cellsA[k])) << "scenario " << sc << " cell " << a.col << "," << a.row;
                ASSERT_TRUE(sameIntervals(m, movesA[k])) << "scenario " << sc << " move " << a.col << "," << a.row << " to "
                                                         << b.col << "," << b.row;
                ++compared;
                unsafe += !m.empty();
            }
        }
    }
    EXPECT_EQ(compared, 4000u);
    EXPECT_GT(unsafe, 800u);  // the moves do meet obstacles
}

TEST(SearchShortcuts, RegionListsMissNoSectionOnMapsOfManyRegions)
{
    // The built table sorts its sections into regions of cells by chunks, and lists a region's
    // sections on first use; a table whose obstacles are all added later lists each cell's
    // sections directly. Every cell's safe intervals and a sample of moves must agree exactly, on
    // maps of several regions (widths and heights not multiples of the region's 8 cells), with
    // obstacle paths that cross regions, reach the map's borders and rest in place.
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t cells = 0, nonTrivial = 0, moves = 0;
    for (int sc = 0; sc < 4; ++sc)
    {
        const int w = 37 + 5 * sc, h = 19 + 3 * sc;
        Scenario s = test::openRoom(w, h, 0.3);
        for (int k = 0; k < 40; ++k)
        {
            std::vector<TimedPose> path;
            double t = 0.0;
            for (int n = 0; n < 7; ++n)
            {
                // Corners of the map now and then: bands clamped at its borders.
                const bool edge = unit(rng) < 0.2;
                const Point2 p{edge ? (unit(rng) < 0.5 ? 0.3 : w - 0.3) : 0.5 + unit(rng) * (w - 1),
                               edge ? (unit(rng) < 0.5 ? 0.3 : h - 0.3) : 0.5 + unit(rng) * (h - 1)};
                path.push_back({t, p.x, p.y, 0.0});
                t += 0.5 + unit(rng) * 6.0;
                if (n % 3 == 2)
                {
                    path.push_back({t, p.x, p.y, 0.0});  // a rest
                    t += 0.5 + unit(rng) * 3.0;
                }
            }
            s.obstacles.push_back(test::obstacle("o" + std::to_string(k), 0.15 + 0.4 * unit(rng), path));
        }
        Scenario none = s;
        none.obstacles.clear();
        const double inflate = 0.1 * (sc % 2);
        SafeIntervalTable built(s, 0.3, 1.0, inflate);
        SafeIntervalTable added(none, 0.3, 1.0, inflate);
        for (const DynamicObstacle &o : s.obstacles)
            added.addObstacle(o);
        // Cells in a scattered order, so that regions are first listed from different sides.
        std::vector<Cell> order;
        for (int row = 0; row < h; ++row)
            for (int col = 0; col < w; ++col)
                order.push_back({col, row});
        std::shuffle(order.begin(), order.end(), rng);
        for (const Cell c : order)
        {
            const std::vector<Interval> a = built.cellIntervals(c), b = added.cellIntervals(c);
            ASSERT_TRUE(sameIntervals(a, b)) << "scenario " << sc << " cell " << c.col << "," << c.row;
            ++cells;
            nonTrivial += a.size() != 1 || a[0].begin != 0.0 || std::isfinite(a[0].end);
        }
        for (int k = 0; k < 300; ++k)
        {
            const auto [a, b] = randomMove(rng, unit, w, h, k % 4 == 0 ? 9 : 2);
            if (a == b)
                continue;
            ASSERT_TRUE(sameIntervals(built.edgeUnsafeDepartures(a, b), added.edgeUnsafeDepartures(a, b)))
                << "scenario " << sc << " move " << a.col << "," << a.row << " to " << b.col << "," << b.row;
            ++moves;
        }
    }
    EXPECT_EQ(cells, static_cast<std::size_t>(37 * 19 + 42 * 22 + 47 * 25 + 52 * 28));
    EXPECT_GT(nonTrivial, cells / 2);  // most cells do see an obstacle
    EXPECT_GT(moves, 1100u);
}

TEST(SearchShortcuts, BucketTimesBeyondTheFloatRangeStayConservative)
{
    // Bucket entries keep their time windows as floats: times past the float range (valid in a
    // scenario, any finite double is) must still find the section.
    Scenario s = test::openRoom(6, 3, 0.5);
    s.obstacles.push_back(test::obstacle("slow", 0.5, {{0.0, 2.5, 1.5, 0.0}, {1e39, 2.5, 1.5, 0.0}, {2e300, 5.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const Cell a{1, 1}, b{2, 1};
    for (double lo : {0.0, 1e30, 5e38, 1.5e39, 1e299})
    {
        const double expected = SafeIntervalTable::earliestSafeDeparture(table.edgeUnsafeDepartures(a, b), lo, kInf);
        EXPECT_EQ(table.earliestSafeDeparture(a, b, lo, kInf), expected) << "lo " << lo;
        EXPECT_GT(expected, lo) << "lo " << lo;  // the obstacle rests on b, then crawls away through it
        // A fresh table has no window from the earlier questions: its first answer is tried
        // without one, where a move of 1 s no longer changes a time of 1e299 s.
        SafeIntervalTable fresh(s, 0.5, 1.0, 0.0);
        EXPECT_EQ(fresh.earliestSafeDeparture(a, b, lo, kInf), expected) << "fresh table, lo " << lo;
    }
    // As far back: the obstacle rests on (2, 1) before its first waypoint, in the middle of a
    // 4 m move whose end a time of -1e299 s cannot tell from its start.
    const Cell from{0, 1}, to{4, 1};
    for (double lo : {-1e299, -1e30})
    {
        SafeIntervalTable fresh(s, 0.5, 1.0, 0.0);
        const double expected = SafeIntervalTable::earliestSafeDeparture(fresh.edgeUnsafeDepartures(from, to), lo, kInf);
        EXPECT_GT(expected, lo) << "lo " << lo;
        EXPECT_EQ(fresh.earliestSafeDeparture(from, to, lo, kInf), expected) << "fresh table, lo " << lo;
    }
}

namespace
{
    // The grid distance's step weights (in cells): orth and knight from the tangent at beta,
    // half the angle of (2, 1); diag as GoalDistance finds it, checked below by its tangency.
    const double kBeta = std::atan(0.5) / 2.0;
    const double kOrth = std::cos(kBeta), kKnight = 2.0 * std::cos(kBeta) + std::sin(kBeta);

    // The distance on an open grid: the two generators next to the offset's direction.
    double openGridDistance(int dc, int dr, double diag)
    {
        const int a = std::max(std::abs(dc), std::abs(dr)), b = std::min(std::abs(dc), std::abs(dr));
        return 2 * b <= a ? b * kKnight + (a - 2 * b) * kOrth : (a - b) * kKnight + (2 * b - a) * diag;
    }
}

TEST(SearchShortcuts, GridDistanceUsesKnightStepsOnAnOpenGrid)
{
    const Grid g(13, 9);
    GoalDistance d(g);
    d.reset({0, 0}, {12, 8}, {}, {});
    // The diagonal weight: the distance of one diagonal step.
    const double diag = d.distance(static_cast<std::uint32_t>(g.index({11, 7})));
    // Below sqrt 2, and the line from the knight's point (1/2, knight / 2) to (1, diag) touches
    // sqrt(1 + t^2) without crossing it.
    EXPECT_LT(diag, std::sqrt(2.0));
    double worst = 1.0;
    for (int i = 0; i <= 1000; ++i)
    {
        const double t = 0.5 + 0.5 * i / 1000.0;
        const double ratio = ((1.0 - t) * kKnight + (2.0 * t - 1.0) * diag) / std::sqrt(1.0 + t * t);
        EXPECT_LE(ratio, 1.0) << t;
        worst = std::min(worst, ratio);
    }
    EXPECT_GT(worst, 0.97);
    for (int col = 0; col < 13; ++col)
        for (int row = 0; row < 9; ++row)
        {
            const int dc = 12 - col, dr = 8 - row;
            const double actual = d.distance(static_cast<std::uint32_t>(g.index({col, row})));
            EXPECT_NEAR(actual, openGridDistance(dc, dr, diag), 1e-6) << col << "," << row;
            // Never above the straight line between the centres, never far below it.
            EXPECT_LE(actual, std::hypot(dc, dr) + 1e-12);
            EXPECT_GE(actual, kOrth * std::hypot(dc, dr) - 1e-6);
        }
}

TEST(SearchShortcuts, GridDistanceNeverExceedsAStraightMoveTheRobotCanMake)
{
    // The bound's claim, move by move: between any two free cell centres whose swept disk
    // meets no blocked cell, the grid distance is at most the straight line; for robots on
    // either side of a quarter of the cell's diagonal (0.3536 cells), where corner cutting stops.
    std::mt19937 rng(5);
    std::size_t moves = 0;
    for (int sc = 0; sc < 24; ++sc)
    {
        const double radius = sc % 3 == 0 ? 0.35 : sc % 3 == 1 ? 0.36 : 0.5;
        const Scenario s = test::randomScenario(rng, 12, 9, 1.0, radius, 0);
        GoalDistance d(s.grid, radius);
        for (std::uint32_t a = 0; a < s.grid.numCells(); ++a)
        {
            if (s.grid.isBlocked(s.grid.cellOf(a)))
                continue;
            d.reset(s.grid.cellOf(a), s.grid.cellOf(a), {}, {});
            for (std::uint32_t b = 0; b < s.grid.numCells(); ++b)
            {
                const Point2 pa = s.grid.center(s.grid.cellOf(a)), pb = s.grid.center(s.grid.cellOf(b));
                if (a == b || s.grid.isBlocked(s.grid.cellOf(b)) || sweptDiskHitsBlocked(s.grid, pa, pb, s.robot.radius))
                    continue;
                // From b to the goal a: the search resumes toward b, whatever the reset's start.
                const double bound = d.distance(b);
                const double length = std::hypot(pb.x - pa.x, pb.y - pa.y);
                ASSERT_LE(bound, length + 1e-9) << "scenario " << sc << " cells " << a << " -> " << b;
                // And no path is shorter than cos(beta) times the straight line.
                ASSERT_GE(bound, kOrth * length * (1.0 - 1e-8)) << "scenario " << sc << " cells " << a << " -> " << b;
                ++moves;
            }
        }
    }
    EXPECT_GT(moves, 2000u);
}

TEST(SearchShortcuts, AWideRobotsGridDistanceGoesRoundBlockedCorners)
{
    // Cell (1, 0) blocked: the diagonal from (0, 0) to (1, 1) passes its corner, so no robot
    // makes it; the shortest way is round the corner, two orthogonal moves of 1 m.
    Grid g(3, 3);
    g.setBlocked({1, 0}, true);
    EXPECT_TRUE(detail::sweptDiskHitsBlocked(g, g.center({0, 0}), g.center({1, 1}), 0.01));
    const auto bound = [&](double radius) {
        GoalDistance d(g, radius);
        d.reset({0, 0}, {1, 1}, {}, {});
        return d.distance(static_cast<std::uint32_t>(g.index({0, 0})));
    };
    // A robot wider than a quarter of the diagonal cuts no corner anywhere: the bound goes round.
    EXPECT_NEAR(bound(0.5), 2.0 * kOrth, 1e-6);
    EXPECT_NEAR(bound(0.3536), 2.0 * kOrth, 1e-6);
    // A narrower one may pass near corners on longer moves: the bound keeps the diagonal step.
    EXPECT_LT(bound(0.3535), std::sqrt(2.0));
    EXPECT_LT(bound(0.3535), 2.0 * kOrth - 0.5);
}

TEST(SearchShortcuts, GridDistanceHoldsForEveryMoveBesideOneBlockedCell)
{
    // Every move from (0, 0) to (dc, dr), 0 < dr <= dc <= 16, beside each single blocked cell
    // within a cell of its line: the moves a robot can make pass closest to corners (up to
    // sqrt(2) / 4 cell) for slopes near 1, which is where a robot just narrower than the corner
    // rule's threshold still fits and one just wider does not.
    constexpr int N = 17;
    std::size_t checked = 0;
    for (double radius : {0.3, 0.34, 0.3535, 0.3536, 0.5})
        for (int dc = 1; dc < N; ++dc)
            for (int dr = 1; dr <= dc; ++dr)
            {
                for (int col = 0; col <= dc; ++col)
                    for (int row = 0; row <= dr; ++row)
                    {
                        Grid g(N, N);
                        const Point2 a = g.center({0, 0}), b = g.center({dc, dr});
                        if ((col == 0 && row == 0) || (col == dc && row == dr) ||
                            pointSegmentDistance2(g.center({col, row}), a, b) > 1.5 * 1.5)
                            continue;
                        g.setBlocked({col, row}, true);
                        if (sweptDiskHitsBlocked(g, a, b, radius))
                            continue;
                        GoalDistance d(g, radius);
                        d.reset({0, 0}, {dc, dr}, {}, {});
                        ASSERT_LE(d.distance(0), std::hypot(dc, dr) + 1e-9)
                            << "radius " << radius << " move to " << dc << "," << dr << " blocked " << col << "," << row;
                        ++checked;
                    }
            }
    EXPECT_GT(checked, 5000u);
}

TEST(SearchShortcuts, GridDistanceBoundsEveryStaticPlanAndSeesWalls)
{
    std::mt19937 rng(11);
    std::size_t compared = 0, unreachable = 0, detours = 0;
    for (int sc = 0; sc < 30; ++sc)
    {
        Scenario s = test::randomScenario(rng, 14, 10, 1.0, sc % 2 == 0 ? 0.35 : 0.5, 0);
        s.robot.rotationSpeed = 1e6;  // turns cost nothing: the plan's duration is its length
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        GoalDistance d(s.grid, s.robot.radius);
        for (int col = 0; col < 14; ++col)
            for (int row = 0; row < 10; row += 3)
            {
                Scenario q = s;
                q.robot.start = {col, row};
                if (q.grid.isBlocked(q.robot.start) || q.robot.start == q.robot.goal)
                    continue;
                d.reset(q.robot.start, q.robot.goal, {}, {});
                const double bound = d.distance(static_cast<std::uint32_t>(q.grid.index(q.robot.start)));
                SearchOptions o;
                o.gridHeuristic = false;  // the plain search, whose plans the bound must not exceed
                o.connectedness = 3;
                const SearchResult r = plan(q, o, table);
                if (r.outcome != SearchOutcome::Solved)
                {
                    // Where the grid says unreachable, no plan exists either.
                    if (!std::isfinite(bound))
                        ++unreachable;
                    continue;
                }
                ASSERT_TRUE(std::isfinite(bound)) << "scenario " << sc << " start " << col << "," << row;
                EXPECT_LE(bound, r.plan.cost() + 1e-9) << "scenario " << sc << " start " << col << "," << row;
                const Point2 a = q.grid.center(q.robot.start), b = q.grid.center(q.robot.goal);
                detours += bound > std::hypot(b.x - a.x, b.y - a.y) + 1e-6;
                ++compared;
            }
    }
    EXPECT_GT(compared, 300u);
    EXPECT_GT(unreachable, 10u);
    EXPECT_GT(detours, 100u);  // the bound is stronger than the straight line around walls
}

TEST(SearchShortcuts, RemovedCellsAreWallsAndTheStopConditionIsHonoured)
{
    const Grid g(5, 3);
    GoalDistance d(g);
    // A wall of removed cells in column 2 separates the two sides.
    d.reset({0, 1}, {4, 1}, {static_cast<std::uint32_t>(g.index({2, 0})), static_cast<std::uint32_t>(g.index({2, 1})),
                             static_cast<std::uint32_t>(g.index({2, 2}))},
            {});
    EXPECT_EQ(d.distance(static_cast<std::uint32_t>(g.index({0, 1}))), kInf);
    EXPECT_LT(d.distance(static_cast<std::uint32_t>(g.index({3, 1}))), 1.0);
    // Stopped at once: the answer falls back to 0, still a lower bound.
    // The far corner off the line from goal to start needs thousands of cells settled.
    const Grid big(200, 200);
    GoalDistance e(big);
    e.reset({0, 0}, {199, 199}, {}, [] { return true; });
    EXPECT_EQ(e.distance(static_cast<std::uint32_t>(big.index({0, 199}))), 0.0);
    EXPECT_EQ(e.settled(), 1024u);
    GoalDistance f(big);
    f.reset({0, 0}, {199, 199}, {}, {});
    EXPECT_NEAR(f.distance(static_cast<std::uint32_t>(big.index({0, 199}))), 199.0 * kOrth, 1e-6);
}

TEST(SearchShortcuts, AnObstacleParkedForEverCoversItsCellFromItsArrival)
{
    Scenario s = test::openRoom(6, 3, 0.5);
    s.obstacles.push_back(test::obstacle("o", 0.5, {{0.0, 0.5, 1.5, 0.0}, {3.0, 3.5, 1.5, 0.0}}));
    const SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const auto &covered = table.permanentlyCoveredCells();
    // Only the cell it rests in: the corners of the neighbours are farther than 1 m.
    ASSERT_EQ(covered.size(), 1u);
    EXPECT_EQ(covered[0].first, s.grid.index(s.grid.cellAt({3.5, 1.5})));
    EXPECT_DOUBLE_EQ(covered[0].second, 3.0);
    // A smaller disk does not cover a whole cell.
    Scenario small = s;
    small.obstacles[0].radius = 0.1;
    small.robot.radius = 0.1;
    EXPECT_TRUE(SafeIntervalTable(small, 0.1, 1.0, 0.0).permanentlyCoveredCells().empty());
}

TEST(SearchShortcuts, CoveredCellsAreExactlyThoseInsideAParkedDisk)
{
    // Against every cell of the grid: obstacles parked anywhere (cell centres, borders, corners,
    // the map's edge), disks from smaller than a cell to several cells wide, two cell sizes, the
    // robot's radius added; each covered cell listed once with the earliest parking time.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::size_t covered = 0;
    for (double cs : {1.0, 0.5})
        for (int trial = 0; trial < 40; ++trial)
        {
            Scenario s = test::openRoom(9, 7, 0.3, cs);
            const double W = 9 * cs, H = 7 * cs;
            for (int k = 0; k < 6; ++k)
            {
                double x = unit(rng) * W, y = unit(rng) * H;
                if (k == 1)
                    x = std::round(x / cs) * cs;  // on a column border
                if (k == 2)
                    y = std::round(y / cs) * cs;  // on a row border
                if (k == 3)
                    x = 0.0;  // the map's edge
                const double r = 0.1 + unit(rng) * 2.4 * cs, arrive = std::round(unit(rng) * 20.0);
                s.obstacles.push_back(test::obstacle("o" + std::to_string(k), r, {{0.0, x, y, 0.0}, {arrive, x, y, 0.0}}));
            }
            const SafeIntervalTable table(s, 0.3, 1.0, 0.0);
            std::vector<std::pair<std::uint32_t, double>> expected;
            for (int row = 0; row < 7; ++row)
                for (int col = 0; col < 9; ++col)
                {
                    const Cell c{col, row};
                    double since = std::numeric_limits<double>::infinity();
                    for (const DynamicObstacle &o : s.obstacles)
                    {
                        const TimedPose &p = o.waypoints.back();
                        const double R = o.radius + 0.3 - 1e-9;
                        const Point2 lo = s.grid.cellMin(c);
                        const double dx = std::max(std::abs(lo.x - p.x), std::abs(lo.x + cs - p.x));
                        const double dy = std::max(std::abs(lo.y - p.y), std::abs(lo.y + cs - p.y));
                        if (dx * dx + dy * dy < R * R)
                            since = std::min(since, p.t);
                    }
                    if (std::isfinite(since))
                        expected.emplace_back(static_cast<std::uint32_t>(s.grid.index(c)), since);
                }
            EXPECT_EQ(table.permanentlyCoveredCells(), expected) << "cell size " << cs << ", trial " << trial;
            covered += expected.size();
        }
    EXPECT_GT(covered, 200u);
}

TEST(SearchShortcuts, HeuristicAndGoalFreeTimeKeepSippOptimal)
{
    // SIPP is optimal: with the grid heuristic and the goal's free time as bounds it must find
    // plans exactly as early as with the straight line alone, and no less often.
    std::mt19937 rng(3);
    std::size_t solved = 0;
    for (int sc = 0; sc < 120; ++sc)
    {
        const Scenario s = test::randomScenario(rng, 12, 9, 1.0, 0.35, 6);
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        SearchOptions o = exactGridAStar();
        o.gridHeuristic = false;
        const SearchResult plain = plan(s, o, table);
        o.gridHeuristic = true;
        o.greedyTieExpansions = SearchOptions{}.greedyTieExpansions;  // the planner's defaults
        const SearchResult fast = plan(s, o, table);
        ASSERT_EQ(plain.outcome == SearchOutcome::Solved, fast.outcome == SearchOutcome::Solved)
            << "scenario " << sc << ": " << plain.message << " / " << fast.message;
        if (plain.outcome != SearchOutcome::Solved)
            continue;
        ++solved;
        EXPECT_NEAR(fast.plan.cost(), plain.plan.cost(), 1e-9) << "scenario " << sc;
        // The stronger heuristic alone, in the same order, never expands more.
        o.greedyTieExpansions = 0;
        EXPECT_LE(plan(s, o, table).expansions, plain.expansions) << "scenario " << sc;
    }
    EXPECT_GT(solved, 40u);
}

TEST(SearchShortcuts, GreedyOrderAmongTiesKeepsSippOptimal)
{
    // Among states of equal key any order is correct: SIPP finds equally early plans whether the
    // greedy phase is off, switches to A*'s order at once or late, or lasts the whole search.
    std::mt19937 rng(5);
    std::size_t solved = 0, orderMattered = 0;
    for (int sc = 0; sc < 120; ++sc)
    {
        // A random room, and an obstacle resting on the goal until a random time, then leaving
        // (through walls if need be): keys tie at the goal's free time.
        Scenario s = roomWithParkedGoal(rng, 16, 11, 6, 30.0, false);
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        SearchOptions o = exactGridAStar();
        const SearchResult astar = plan(s, o, table);
        for (unsigned int budget : {1u, 16u, 256u, 1u << 30})
        {
            o.greedyTieExpansions = budget;
            const SearchResult r = plan(s, o, table);
            ASSERT_EQ(r.outcome, astar.outcome) << "scenario " << sc << " budget " << budget << ": " << r.message;
            if (r.outcome != SearchOutcome::Solved)
                continue;
            EXPECT_NEAR(r.plan.cost(), astar.plan.cost(), 1e-9) << "scenario " << sc << " budget " << budget;
            orderMattered += r.expansions != astar.expansions;
        }
        solved += astar.outcome == SearchOutcome::Solved;
    }
    EXPECT_GT(solved, 40u);
    EXPECT_GT(orderMattered, 40u);  // the orders really differ on this sample
}

TEST(SearchShortcuts, GreedyPhaseScaledByTheQuerysLengthKeepsSippOptimal)
{
    // The greedy phase may last a number of expansions per cell of the way to the goal: another
    // order among ties, so SIPP's plans are as early as A*'s whatever the factor, and the factor
    // really lengthens the phase (the expansion counts differ) on rooms wider than the floor.
    std::mt19937 rng(7);
    std::size_t solved = 0, lengthMattered = 0;
    for (int sc = 0; sc < 60; ++sc)
    {
        Scenario s = roomWithParkedGoal(rng, 40, 9, 8, 60.0, false);
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        SearchOptions o = exactGridAStar();
        const SearchResult astar = plan(s, o, table);
        o.greedyTieExpansions = 4;
        const SearchResult floorOnly = plan(s, o, table);
        for (double perCell : {1.0, 8.0, 1e6})
        {
            o.greedyTieExpansionsPerCell = perCell;
            const SearchResult r = plan(s, o, table);
            ASSERT_EQ(r.outcome, astar.outcome) << "scenario " << sc << " per cell " << perCell << ": " << r.message;
            if (r.outcome != SearchOutcome::Solved)
                continue;
            EXPECT_NEAR(r.plan.cost(), astar.plan.cost(), 1e-9) << "scenario " << sc << " per cell " << perCell;
            lengthMattered += r.expansions != floorOnly.expansions;
        }
        o.greedyTieExpansionsPerCell = 0.0;
        solved += astar.outcome == SearchOutcome::Solved;
    }
    EXPECT_GT(solved, 20u);
    EXPECT_GT(lengthMattered, 10u);
}

TEST(SearchShortcuts, ArrivalToleranceBoundsTheDelayAndEndsTheSearchSooner)
{
    // The search ends once a plan arrives within the tolerance of its least queue key: the plan
    // is at most that much later than SIPP's optimum, and the run is a prefix of the exact one
    // (same order, earlier end), so it never expands more. Rooms as above, with an obstacle
    // resting on the goal and leaving, so that plans often arrive just after the goal frees.
    std::mt19937 rng(11);
    std::size_t solved = 0, later = 0, shorter = 0;
    for (int sc = 0; sc < 120; ++sc)
    {
        Scenario s = roomWithParkedGoal(rng, 16, 11, 6, 30.0, true);
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        for (bool anyAngle : {false, true})
        {
            SearchOptions o;
            o.anyAngle = anyAngle;
            o.connectedness = 3;
            o.arrivalTolerance = 0.0;
            const SearchResult exact = plan(s, o, table);
            for (double tolerance : {0.05, 0.5, 5.0})
            {
                o.arrivalTolerance = tolerance;
                const SearchResult r = plan(s, o, table);
                ASSERT_EQ(r.outcome, exact.outcome) << "scenario " << sc << " tolerance " << tolerance << ": " << r.message;
                if (r.outcome != SearchOutcome::Solved)
                    continue;
                EXPECT_LE(r.expansions, exact.expansions) << "scenario " << sc << " tolerance " << tolerance;
                // Keys never decrease along the run, so the exact run's plan arrives no earlier
                // than the key at which this one stopped (also for any-angle plans).
                EXPECT_GE(r.plan.cost(), exact.plan.cost() - 1e-9) << "scenario " << sc << " tolerance " << tolerance;
                EXPECT_LE(r.plan.cost(), exact.plan.cost() + tolerance + 1e-9) << "scenario " << sc << " tolerance " << tolerance;
                later += r.plan.cost() > exact.plan.cost() + 1e-9;
                shorter += r.expansions < exact.expansions;
            }
            solved += exact.outcome == SearchOutcome::Solved;
        }
    }
    EXPECT_GT(solved, 80u);
    EXPECT_GT(later, 2u);     // the tolerance is really used: some plans arrive later (5 of 393 here)
    EXPECT_GT(shorter, 40u);  // and searches end sooner (56 here)
}

TEST(SearchShortcuts, RelativeArrivalToleranceBoundsThePlansDurationAfterItsExpansions)
{
    // The relative bound lets a plan take at most that fraction longer than SIPP's optimum (from
    // the query's start), and only once the search has expanded relativeToleranceAfter states:
    // the run is a prefix of the exact one, and before that count it is the exact run. The same
    // rooms and parked obstacle as above; queries start at t = 3 s so the bound is relative to
    // the start, not to time 0.
    std::mt19937 rng(11);
    std::size_t solved = 0, later = 0, shorter = 0, exactBeforeCount = 0;
    for (int sc = 0; sc < 120; ++sc)
    {
        Scenario s = roomWithParkedGoal(rng, 16, 11, 6, 30.0, true);
        SafeIntervalTable table(s, s.robot.radius, s.robot.moveSpeed, 0.0);
        SearchOptions o;
        o.anyAngle = sc % 2 == 1;
        o.connectedness = 3;
        o.arrivalTolerance = 0.0;
        o.diveWindow = 0.0;  // the queue's order throughout: the run is a prefix of the exact one
        const double start = 3.0;
        const SearchResult exact = plan(s, o, table, start);
        if (exact.outcome != SearchOutcome::Solved)
            continue;
        ++solved;
        for (double fraction : {0.03, 0.2})
            for (unsigned int after : {0u, 64u})
            {
                o.relativeArrivalTolerance = fraction;
                o.relativeToleranceAfter = after;
                const SearchResult r = plan(s, o, table, start);
                ASSERT_EQ(r.outcome, SearchOutcome::Solved) << "scenario " << sc << ": " << r.message;
                EXPECT_LE(r.expansions, exact.expansions) << "scenario " << sc << " fraction " << fraction;
                EXPECT_GE(r.plan.cost(), exact.plan.cost() - 1e-9) << "scenario " << sc;
                EXPECT_LE(r.plan.cost() - start, (1.0 + fraction) * (exact.plan.cost() - start) + 1e-9)
                    << "scenario " << sc << " fraction " << fraction;
                if (exact.expansions <= after)
                {
                    // Too short a search for the bound to apply: the exact run, to the expansion.
                    EXPECT_EQ(r.expansions, exact.expansions) << "scenario " << sc;
                    EXPECT_NEAR(r.plan.cost(), exact.plan.cost(), 1e-9) << "scenario " << sc;
                    ++exactBeforeCount;
                }
                later += r.plan.cost() > exact.plan.cost() + 1e-9;
                shorter += r.expansions < exact.expansions;
            }
        o.relativeArrivalTolerance = 0.0;
        o.relativeToleranceAfter = 0;
    }
    EXPECT_GT(solved, 40u);
    EXPECT_GT(later, 2u);    // the bound is really used: some plans arrive later
    EXPECT_GT(shorter, 10u);  // and searches end sooner
    EXPECT_GT(exactBeforeCount, 10u);
}

TEST(SearchShortcuts, FocalDivesFindAPlanAboveTheGoalsFreeTimeWithinTheBoundSooner)
{
    // The goal is the dead end of a corridor one cell wide, and an obstacle rests on it until
    // t = 40 s, then drives out along the corridor and across the room. The goal is free for good
    // a moment after 40 s, but the robot can enter the corridor only once the obstacle has left
    // it, so every plan arrives some 12 s after that. In the queue's order every state the
    // robot reaches before the goal frees ties (the whole room) and comes first; a dive, once the
    // relative bound applies, takes the states nearest the goal within the bound and finds the
    // plan. Both plans keep the bound; with grid moves (SIPP exact) neither beats the optimum.
    Scenario s = test::openRoom(30, 21, 0.4);
    for (int col = 23; col < 30; ++col)
    {
        s.grid.setBlocked({col, 9}, true);
        s.grid.setBlocked({col, 11}, true);
    }
    s.robot.start = {0, 10};
    s.robot.goal = {29, 10};
    const Point2 g = s.grid.center(s.robot.goal);
    s.obstacles.push_back(test::obstacle("parked", 0.4, {{0.0, g.x, g.y, 0.0}, {40.0, g.x, g.y, 0.0},
                                                         {59.0, g.x - 19.0, g.y, 0.0}, {69.0, g.x - 19.0, g.y + 10.0, 0.0}}));
    SafeIntervalTable table(s, 0.4, 1.0, 0.0);
    const double goalFree = table.cellIntervals(s.robot.goal).back().begin;
    ASSERT_GT(goalFree, 40.0);
    ASSERT_LT(goalFree, 41.0);
    for (bool anyAngle : {false, true})
    {
        SearchOptions o;
        o.anyAngle = anyAngle;
        o.arrivalTolerance = 0.0;
        const SearchResult exact = plan(s, o, table);
        ASSERT_EQ(exact.outcome, SearchOutcome::Solved) << exact.message;
        EXPECT_GT(exact.plan.cost(), goalFree + 10.0);  // the corridor's wait
        o.relativeArrivalTolerance = 0.5;
        o.relativeToleranceAfter = 0;
        o.diveWindow = 0.0;
        const SearchResult queue = plan(s, o, table);
        o.diveWindow = std::numeric_limits<double>::infinity();
        const SearchResult dives = plan(s, o, table);
        o.diveWindow = 1.0;  // narrower than the wait: the dives cannot reach the plan
        const SearchResult narrow = plan(s, o, table);
        for (const SearchResult *r : {&queue, &dives, &narrow})
        {
            ASSERT_EQ(r->outcome, SearchOutcome::Solved) << r->message;
            EXPECT_LE(r->plan.cost(), 1.5 * exact.plan.cost() + 1e-9) << "any-angle " << anyAngle;
            if (!anyAngle)
            {
                EXPECT_GE(r->plan.cost(), exact.plan.cost() - 1e-9);
            }
        }
        EXPECT_LT(2 * dives.expansions, queue.expansions) << "any-angle " << anyAngle << ": " << dives.expansions
                                                          << " expansions with dives, " << queue.expansions << " without";
        EXPECT_GT(2 * narrow.expansions, queue.expansions) << "any-angle " << anyAngle << ": " << narrow.expansions;
    }
}

TEST(SearchShortcuts, ADiveThatEmptiesTheQueueReturnsThePlanItFound)
{
    // Along an empty corridor the last open entry is the goal's: a dive drops the entries of
    // terminal nodes (the incumbent stands for them), so the queue runs empty with the plan found.
    Scenario s = test::openRoom(10, 1, 0.4);
    s.robot.start = {0, 0};
    s.robot.goal = {9, 0};
    SafeIntervalTable table(s, 0.4, 1.0, 0.0);
    SearchOptions o;
    o.relativeArrivalTolerance = 0.5;
    o.relativeToleranceAfter = 0;
    for (bool anyAngle : {false, true})
        for (double window : {0.0, 1.0, std::numeric_limits<double>::infinity()})
        {
            o.anyAngle = anyAngle;
            o.diveWindow = window;
            const SearchResult r = plan(s, o, table);
            ASSERT_EQ(r.outcome, SearchOutcome::Solved) << "any-angle " << anyAngle << " window " << window << ": " << r.message;
            EXPECT_NEAR(r.plan.cost(), 9.0, 1e-9) << "any-angle " << anyAngle << " window " << window;
        }
}

TEST(SearchShortcuts, GreedyOrderFindsTheArrivalAtTheGoalsFreeTimeSooner)
{
    // A large obstacle (radius 2 m) rests on the goal until t = 60 s, then leaves east at 1 m/s:
    // the goal and the cells around it are busy until about 60 s, the goal is free for good from
    // 62.5 s, and a robot trailing the obstacle along the row arrives then. Every state the robot
    // can reach before that has the same key: A*'s order expands them all by g + h (the whole
    // room), the greedy order heads for the goal and waits just outside the busy cells.
    Scenario s = test::openRoom(30, 21, 0.5);
    s.robot.start = {0, 10};
    s.robot.goal = {20, 10};
    const Point2 g = s.grid.center(s.robot.goal);
    s.obstacles.push_back(test::obstacle("parked", 2.0, {{0.0, g.x, g.y, 0.0}, {60.0, g.x, g.y, 0.0}, {80.0, g.x + 20.0, g.y, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    const double goalFree = table.cellIntervals(s.robot.goal).back().begin;
    ASSERT_DOUBLE_EQ(goalFree, 62.5);
    for (bool anyAngle : {false, true})
    {
        SearchOptions o;
        o.anyAngle = anyAngle;
        o.greedyTieExpansions = 0;
        const SearchResult astar = plan(s, o, table);
        o.greedyTieExpansions = 256;
        const SearchResult greedy = plan(s, o, table);
        ASSERT_EQ(astar.outcome, SearchOutcome::Solved) << astar.message;
        ASSERT_EQ(greedy.outcome, SearchOutcome::Solved) << greedy.message;
        EXPECT_NEAR(astar.plan.cost(), goalFree, 1e-9);
        EXPECT_NEAR(greedy.plan.cost(), goalFree, 1e-9);
        EXPECT_LT(greedy.expansions, 100u) << "any-angle " << anyAngle;
        EXPECT_LT(4 * greedy.expansions, astar.expansions)
            << "any-angle " << anyAngle << ": " << greedy.expansions << " vs " << astar.expansions;
    }
}

TEST(SearchShortcuts, PlanArrivesWhenTheGoalBecomesFreeForGood)
{
    // An obstacle rests on the goal until t = 20 s, then leaves to the right at 1 m/s: the goal is
    // free for good from t = 21 s, the robot waits on the left and arrives then, exactly.
    Scenario s = test::openRoom(9, 3, 0.5);
    s.robot.start = {0, 1};
    s.robot.goal = {5, 1};
    s.obstacles.push_back(test::obstacle("o", 0.5, {{0.0, 5.5, 1.5, 0.0}, {20.0, 5.5, 1.5, 0.0}, {23.0, 8.5, 1.5, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.0);
    ASSERT_DOUBLE_EQ(table.cellIntervals(s.robot.goal).back().begin, 21.0);
    for (bool anyAngle : {false, true})
    {
        SearchOptions o;
        o.anyAngle = anyAngle;
        const SearchResult r = plan(s, o, table);
        ASSERT_EQ(r.outcome, SearchOutcome::Solved) << r.message;
        EXPECT_NEAR(r.plan.cost(), 21.0, 1e-9);
        // Found as soon as the first state next to the goal was expanded: a handful of states.
        EXPECT_LT(r.expansions, 12u) << "any-angle " << anyAngle;
    }
}

TEST(SearchShortcuts, AnyAngleReachesAGoalWhoseNeighboursAreTakenForGood)
{
    // Two obstacles parked diagonally beside the goal (3, 3): each touches two of its four
    // neighbours, so with a margin no state can rest or pass there, yet the diagonal moves into the
    // goal from (2, 4) and (4, 2) keep 0.41 m from both. Grid moves cannot reach the goal; the
    // any-angle search moves into it straight from a cell within two steps, or from that one's parent.
    Scenario s = test::openRoom(7, 7, 0.5);
    s.robot.start = {0, 6};
    s.robot.goal = {3, 3};
    const Point2 g = s.grid.center(s.robot.goal);
    s.obstacles.push_back(test::obstacle("upper left", 0.5, {{0.0, g.x - 1.0, g.y + 1.0, 0.0}}));
    s.obstacles.push_back(test::obstacle("lower right", 0.5, {{0.0, g.x + 1.0, g.y - 1.0, 0.0}}));
    SafeIntervalTable table(s, 0.5, 1.0, 0.1);
    for (const Cell n : {Cell{2, 3}, Cell{4, 3}, Cell{3, 2}, Cell{3, 4}})
        ASSERT_TRUE(table.cellIntervals(n).empty()) << n.col << ", " << n.row;
    ASSERT_FALSE(table.cellIntervals(s.robot.goal).empty());
    SearchOptions o;
    o.anyAngle = false;
    EXPECT_EQ(plan(s, o, table).outcome, SearchOutcome::NoPath);
    o.anyAngle = true;
    const SearchResult r = plan(s, o, table);
    ASSERT_EQ(r.outcome, SearchOutcome::Solved) << r.message;
    const TimedPose &last = r.plan.waypoints.back(), &before = r.plan.waypoints[r.plan.waypoints.size() - 2];
    EXPECT_DOUBLE_EQ(last.x, g.x);
    EXPECT_DOUBLE_EQ(last.y, g.y);
    // The last move comes straight from farther than a neighbour.
    EXPECT_GT(std::abs(before.x - g.x) + std::abs(before.y - g.y), 1.5);
}

TEST(SearchShortcuts, AnObstacleWaivedAtTheGoalKeepsItsInflationWhileItMoves)
{
    // An obstacle drives along row 2 (y = 2.5) and parks at (6.5, 2.5), touching the goal cell's
    // robot below it: at rest there it is checked at contact, on its way with the inflation.
    Scenario s = test::openRoom(9, 4, 0.5);
    s.robot.start = {0, 2};
    s.robot.goal = {6, 2};
    const Point2 g = s.grid.center(s.robot.goal);
    s.obstacles.push_back(test::obstacle("parker", 0.5, {{0.0, 0.5, g.y + 1.0, 0.0}, {6.0, 6.5, g.y + 1.0, 0.0}}));
    const Cell below{3, 2};  // the obstacle passes right above it at t = 3 s, 1.0 m away
    SafeIntervalTable table(s, 0.5, 1.0, 0.1);
    ASSERT_GT(table.cellIntervals(below).size(), 1u) << "inflated, the pass is unsafe";

    table.waiveInflation({}, {0});
    const std::vector<Interval> &passed = table.cellIntervals(below);
    ASSERT_EQ(passed.size(), 2u);
    EXPECT_NEAR(passed[0].end, 3.0 - std::sqrt(1.1 * 1.1 - 1.0), 1e-6);
    const std::vector<Interval> &goal = table.cellIntervals(s.robot.goal);
    ASSERT_FALSE(goal.empty());
    EXPECT_FALSE(std::isfinite(goal.back().end));
    EXPECT_NEAR(goal.back().begin, 6.0, 1e-6) << "free for good once it rests, touching";

    table.waiveInflation({0});
    EXPECT_EQ(table.cellIntervals(below).size(), 1u) << "at contact on its whole way: a touch only";
}

TEST(SearchShortcuts, AStartWaiverThatEndsSplitsTheObstaclesSectionThere)
{
    // An obstacle touching the start (0.5, 1.5) drives right along the robot's row at 1 m/s from
    // t = 0: at contact only until it has left the inflated distance of the start (1.1 m, at
    // t = 0.1 s), in the middle of its one section, and with the inflation from then on.
    Scenario s = test::openRoom(9, 3, 0.5);
    s.robot.start = {0, 1};
    s.robot.goal = {8, 1};
    s.obstacles.push_back(test::obstacle("leaver", 0.5, {{0.0, 1.5, 1.5, 0.0}, {7.0, 8.5, 1.5, 0.0}}));
    const Cell ahead{4, 1};  // passed at t = 3 s
    SafeIntervalTable table(s, 0.5, 1.0, 0.1);
    table.waiveInflation({0});
    ASSERT_FALSE(table.cellIntervals(ahead).empty());
    EXPECT_NEAR(table.cellIntervals(ahead).front().end, 2.0, 1e-6) << "at contact on its whole way";
    table.waiveInflation({0}, {}, {0.1});
    ASSERT_FALSE(table.cellIntervals(ahead).empty());
    EXPECT_NEAR(table.cellIntervals(ahead).front().end, 1.9, 1e-6) << "inflated after t = 0.1 s";
    ASSERT_FALSE(table.cellIntervals(s.robot.start).empty());
    EXPECT_LE(table.cellIntervals(s.robot.start).front().begin, 0.0) << "the start is safe at t = 0";
    // Applied again, the split stays as it is; lifted, the whole way is inflated again.
    table.waiveInflation({0}, {}, {0.1});
    EXPECT_NEAR(table.cellIntervals(ahead).front().end, 1.9, 1e-6);
    table.waiveInflation({});
    EXPECT_GT(table.cellIntervals(s.robot.start).front().begin, 0.09);
}
