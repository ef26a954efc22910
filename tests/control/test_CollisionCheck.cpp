#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "control/CollisionCheck.h"
#include "control/Tracker.h"
#include "PlanFixtures.h"
#include "TestWorkspace.h"

using namespace ompl_aatsipp::control;
using ompl_aatsipp::control::test::MovingDisk;
using ompl_aatsipp::control::test::TestWorkspace;

namespace
{
    IntegratorParams sampled(double sampleStep, double settle = 0.0)
    {
        IntegratorParams p;
        p.sampleStep = sampleStep;
        p.settleTime = settle;
        return p;
    }

    // A robot of radius 0.1 waiting at the origin for 3 s, sampled every 0.5 s, and a disk of
    // radius 0.1 passing along y = offset at 10 m/s, at x = 0 at t = 1.25: between the samples at
    // 1.0 and 1.5, where it is 2.5 m away.
    ExecutionReport fastPass(double offset, TestWorkspace &workspace, const CollisionCheckParams &params = {})
    {
        workspace.radius = 0.1;
        workspace.disks = {{"bullet", 0.1, {{0.0, -12.5, offset}, {3.0, 17.5, offset}}}};
        const PlannedPath wait{{0.0, 0.0, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}};
        return Tracker(TrackerParams(), sampled(0.5), params).execute(wait, &workspace);
    }
}

TEST(CollisionCheck, FindsAPlantedCollisionWithACrossingObstacle)
{
    TestWorkspace workspace;
    workspace.radius = 0.3;
    workspace.disks = {{"crosser", 0.3, {{0.0, 5.0, -5.0}, {10.0, 5.0, 5.0}}},
                       {"far", 0.3, {{0.0, 5.0, 20.0}, {10.0, 15.0, 20.0}}}};
    const PlannedPath plan{{0.0, 0.0, 0.0, 0.0}, {10.0, 10.0, 0.0, 0.0}};
    const ExecutionReport report = Tracker().execute(plan, &workspace);
    ASSERT_TRUE(report.collision);
    ASSERT_EQ(report.collision->collisions.size(), 1u);
    const CollisionRecord &c = report.collision->collisions[0];
    EXPECT_EQ(c.kind, CollisionKind::Dynamic);
    EXPECT_EQ(c.obstacleId, "crosser");
    EXPECT_EQ(c.obstacleIndex, 0u);
    EXPECT_LT(c.startTime, 5.0);
    EXPECT_GT(c.endTime, 5.0);
    EXPECT_GT(c.depth, 0.4);
    EXPECT_LE(c.depth, 0.6);
    EXPECT_NEAR((c.robotPosition - c.obstaclePosition).norm(), 0.6 - c.depth, 1e-9);
    EXPECT_FALSE(report.success);
    EXPECT_NEAR(report.collision->minDynamicClearance, -c.depth, 1e-6);
    EXPECT_EQ(report.collision->closestObstacleId, "crosser");

    // The same obstacle crossing 6 s earlier, far ahead of the robot: no collision.
    workspace.disks[0].keys = {{-6.0, 5.0, -5.0}, {4.0, 5.0, 5.0}};
    const ExecutionReport clear = Tracker().execute(plan, &workspace);
    EXPECT_TRUE(clear.collision->collisionFree());
    EXPECT_TRUE(clear.success);
    EXPECT_GT(clear.collision->minDynamicClearance, 0.0);
    // Without a Workspace nothing is claimed.
    EXPECT_FALSE(Tracker().execute(plan).collision);
    EXPECT_FALSE(Tracker().execute(plan).success);
}

TEST(CollisionCheck, FindsACollisionStrictlyBetweenTwoSamples)
{
    TestWorkspace workspace;
    const ExecutionReport report = fastPass(0.05, workspace);
    // No sample is anywhere near contact...
    for (const TrajectorySample &s : report.samples)
    {
        const ObstacleDisk d = workspace.obstacleAt(0, s.t);
        EXPECT_GT(std::hypot(d.x - s.executed.position.x(), d.y - s.executed.position.y()) - 0.2, 1.0) << s.t;
    }
    // ...and still the pass is found: closest distance 0.05, so depth 0.2 - 0.05 at t = 1.25.
    ASSERT_EQ(report.collision->collisions.size(), 1u);
    const CollisionRecord &c = report.collision->collisions[0];
    EXPECT_EQ(c.obstacleId, "bullet");
    EXPECT_NEAR(c.depth, 0.15, 1e-9);
    EXPECT_NEAR(c.deepestTime, 1.25, 1e-7);
    // In contact while |x| < sqrt(0.2^2 - 0.05^2): 0.01936 s either side, to depthTolerance / speed.
    const double half = std::sqrt(0.04 - 0.0025) / 10.0;
    EXPECT_NEAR(c.startTime, 1.25 - half, 3e-5);
    EXPECT_NEAR(c.endTime, 1.25 + half, 3e-5);
    EXPECT_FALSE(report.success);
}

TEST(CollisionCheck, NearMissesAreNotCollisions)
{
    TestWorkspace workspace;
    // Passing 1 mm clear: no contact, and the clearance is found to 1e-9.
    const ExecutionReport miss = fastPass(0.201, workspace);
    EXPECT_TRUE(miss.collision->collisionFree());
    EXPECT_TRUE(miss.success);
    EXPECT_NEAR(miss.collision->minDynamicClearance, 0.001, 1e-9);
    EXPECT_NEAR(miss.collision->minDynamicClearanceTime, 1.25, 1e-6);
    // Penetrating by 5e-5 m, below depthTolerance (1e-4): not a contact, but the clearance shows it.
    const ExecutionReport graze = fastPass(0.2 - 5e-5, workspace);
    EXPECT_TRUE(graze.collision->collisionFree());
    EXPECT_NEAR(graze.collision->minDynamicClearance, -5e-5, 1e-9);
    // With a finer tolerance the same graze is a contact.
    CollisionCheckParams fine;
    fine.depthTolerance = 1e-6;
    const ExecutionReport strict = fastPass(0.2 - 5e-5, workspace, fine);
    ASSERT_EQ(strict.collision->collisions.size(), 1u);
    EXPECT_NEAR(strict.collision->collisions[0].depth, 5e-5, 1e-9);
}

TEST(CollisionCheck, OneRecordPerContactEpisode)
{
    TestWorkspace workspace;
    workspace.radius = 0.2;
    // Through the waiting robot at t = 0.5, away, and back through it at t = 1.5.
    workspace.disks = {{"shuttle", 0.2, {{0.0, -5.0, 0.0}, {1.0, 5.0, 0.0}, {2.0, -5.0, 0.0}}}};
    const PlannedPath wait{{0.0, 0.0, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}};
    const ExecutionReport report = Tracker().execute(wait, &workspace);
    ASSERT_EQ(report.collision->collisions.size(), 2u);
    EXPECT_NEAR(report.collision->collisions[0].deepestTime, 0.5, 1e-6);
    EXPECT_NEAR(report.collision->collisions[1].deepestTime, 1.5, 1e-6);
    EXPECT_NEAR(report.collision->collisions[0].depth, 0.4, 1e-9);
    EXPECT_LT(report.collision->collisions[0].endTime, report.collision->collisions[1].startTime);
}

TEST(CollisionCheck, StaticWallDepthAndClearance)
{
    TestWorkspace workspace;
    workspace.radius = 0.5;
    workspace.hasWall = true;
    workspace.wallX = 5.0;
    auto farthest = [](const ExecutionReport &r) {
        double x = -1e9;
        for (const TrajectorySample &s : r.samples)
            x = std::max(x, s.executed.position.x());
        return x;
    };
    // Planned to stop 0.4 m from the wall with a radius of 0.5: 0.1 m into it, and more, since
    // without feed-forward the robot overshoots the stop (e'' ... = -x*'' while braking).
    const PlannedPath into{{0.0, 0.0, 0.0, 0.0}, {4.6, 4.6, 0.0, 0.0}};
    const ExecutionReport hit = Tracker(TrackerParams(), sampled(0.01, 3.0)).execute(into, &workspace);
    ASSERT_EQ(hit.collision->collisions.size(), 1u);
    const CollisionRecord &c = hit.collision->collisions[0];
    EXPECT_EQ(c.kind, CollisionKind::Static);
    EXPECT_EQ(c.obstacleId, "static");
    EXPECT_GT(c.depth, 0.1);
    // The deepest point lies between samples; a run sampled 100 times finer agrees.
    const double finest = farthest(Tracker(TrackerParams(), sampled(1e-4, 3.0)).execute(into));
    EXPECT_GT(c.depth, farthest(hit) - 4.5);
    EXPECT_NEAR(c.depth, finest - 4.5, 2e-6);
    EXPECT_NEAR(c.depth, c.robotPosition.x() - 4.5, 1e-12);
    EXPECT_FALSE(hit.success);
    EXPECT_EQ(hit.collision->count(CollisionKind::Static), 1u);
    EXPECT_EQ(hit.collision->count(CollisionKind::Dynamic), 0u);

    const PlannedPath shorter{{0.0, 0.0, 0.0, 0.0}, {4.0, 4.0, 0.0, 0.0}};
    const ExecutionReport clear = Tracker(TrackerParams(), sampled(0.01, 3.0)).execute(shorter, &workspace);
    EXPECT_TRUE(clear.success);
    EXPECT_NEAR(clear.collision->minStaticClearance,
                4.5 - farthest(Tracker(TrackerParams(), sampled(1e-4, 3.0)).execute(shorter)), 2e-6);
    EXPECT_LT(clear.collision->minStaticClearance, 0.5);
    EXPECT_EQ(clear.collision->minDynamicClearance, std::numeric_limits<double>::infinity());
}

TEST(CollisionCheck, SlidingAlongAWallAtExactlyTheRadiusIsNotAContact)
{
    // Like a robot passing blocked cells on a 1 m grid with r = 0.5: clearance exactly 0 throughout.
    TestWorkspace workspace;
    workspace.radius = 0.5;
    workspace.hasWall = true;
    workspace.wallX = 1.0;
    const PlannedPath corridor{{0.0, 0.5, 0.0, M_PI / 2.0}, {50.0, 0.5, 50.0, M_PI / 2.0}};
    const ExecutionReport report = Tracker().execute(corridor, &workspace);
    EXPECT_TRUE(report.collision->collisionFree());
    EXPECT_NEAR(report.collision->minStaticClearance, 0.0, 1e-12);
    // The bisection stops at depthTolerance: a bounded number of queries per sample.
    std::cout << workspace.staticQueries << " static queries for " << report.samples.size() << " samples\n";
    EXPECT_LT(workspace.staticQueries, 100 * report.samples.size());
}

TEST(CollisionCheck, HermiteCurveBetweenSamplesFollowsTheIntegratedMotion)
{
    // The check's continuous motion is the cubic Hermite curve through the samples; against the
    // integrator's own states between them it is off by far less than depthTolerance.
    const PlannedPath plan = ompl_aatsipp::control::test::gridPlan(4, 30.0);
    const ExecutionReport fine = Tracker(TrackerParams(), sampled(0.001)).execute(plan);
    for (double sampleStep : {0.02, 0.01})
    {
        const ExecutionReport coarse = Tracker(TrackerParams(), sampled(sampleStep)).execute(plan);
        double worst = 0.0;
        std::size_t j = 0;
        for (std::size_t k = 0; k + 1 < coarse.samples.size(); ++k)
        {
            const TrajectorySample &a = coarse.samples[k];
            const TrajectorySample &b = coarse.samples[k + 1];
            const double h = b.t - a.t;
            for (; j < fine.samples.size() && fine.samples[j].t < b.t; ++j)
            {
                const double s = (fine.samples[j].t - a.t) / h;
                const Eigen::Vector3d hermite =
                    (1 + 2 * s) * (1 - s) * (1 - s) * a.executed.position + s * (1 - s) * (1 - s) * h * a.executed.velocity +
                    s * s * (3 - 2 * s) * b.executed.position - s * s * (1 - s) * h * b.executed.velocity;
                worst = std::max(worst, (hermite - fine.samples[j].executed.position).head<2>().norm());
            }
        }
        std::cout << "Hermite curve through " << sampleStep << " s samples vs integrated motion: " << worst << " m\n";
        EXPECT_LT(worst, 1e-5);
    }
}

TEST(CollisionCheck, RejectsBadParametersAndWorkspaceValues)
{
    TestWorkspace workspace;
    const PlannedPath wait{{0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
    const ExecutionReport report = Tracker().execute(wait);

    CollisionCheckParams params;
    params.depthTolerance = 0.0;
    try
    {
        checkCollisions(report.samples, workspace, params);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "CollisionCheckParams.depthTolerance must be > 0, got 0");
    }
    params = CollisionCheckParams();
    params.clearanceRange = NAN;
    EXPECT_THROW(checkCollisions(report.samples, workspace, params), std::invalid_argument);

    struct Broken : TestWorkspace
    {
        double maxObstacleSpeed() const override { return -1.0; }
    } broken;
    try
    {
        checkCollisions(report.samples, broken);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "Workspace::maxObstacleSpeed() must be >= 0, got -1");
    }
}

// The closed form against the obstacles' linear sections and the bisection bounded by the
// obstacles' speed find the same contacts, to the check's resolution.
TEST(CollisionCheck, LinearSectionsAndTheSpeedBoundAgree)
{
    for (double offset : {0.0, 0.1, 0.19, 0.21, 0.5})
    {
        SCOPED_TRACE(offset);
        TestWorkspace exact;
        TestWorkspace bounded;
        bounded.withSections = false;
        const ExecutionReport a = fastPass(offset, exact);
        const ExecutionReport b = fastPass(offset, bounded);
        ASSERT_EQ(a.collision->collisions.size(), b.collision->collisions.size());
        EXPECT_EQ(a.collision->collisions.size(), offset < 0.2 ? 1u : 0u);
        for (std::size_t i = 0; i < a.collision->collisions.size(); ++i)
        {
            const CollisionRecord &x = a.collision->collisions[i];
            const CollisionRecord &y = b.collision->collisions[i];
            EXPECT_NEAR(x.startTime, y.startTime, 1e-4);
            EXPECT_NEAR(x.endTime, y.endTime, 1e-4);
            EXPECT_NEAR(x.deepestTime, y.deepestTime, 1e-4);
            EXPECT_NEAR(x.depth, y.depth, 1e-4);
        }
        EXPECT_NEAR(a.collision->minDynamicClearance, b.collision->minDynamicClearance, 1e-4);
        EXPECT_NEAR(a.collision->minDynamicClearance, offset - 0.2, 1e-4);
    }
}

namespace
{
    // Sections that leave a gap between 1 s and 2 s.
    class GappedWorkspace : public TestWorkspace
    {
    public:
        bool obstacleSections(std::size_t, double t0, double t1, std::vector<ObstacleSection> &sections) const override
        {
            sections = {{t0, 1.0, 5.0, 5.0, 5.0, 5.0, 0.5}, {2.0, t1, 5.0, 5.0, 5.0, 5.0, 0.5}};
            return true;
        }
    };
}

TEST(CollisionCheck, RefusesSectionsThatDoNotCoverTheMotion)
{
    GappedWorkspace workspace;
    workspace.disks = {{"still", 0.5, {{0.0, 5.0, 5.0}}}};
    const PlannedPath wait{{0.0, 0.0, 0.0, 0.0}, {3.0, 0.0, 0.0, 0.0}};
    try
    {
        Tracker().execute(wait, &workspace);
        ADD_FAILURE() << "gapped sections were accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "Workspace::obstacleSections(0): section 1 does not start where the one before ends, "
                               "ends before it starts or has a negative radius");
    }
}
