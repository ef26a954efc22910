#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TempDir.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/AASippMWriter.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

namespace
{
    constexpr double kPi = 3.14159265358979323846;
    double rad(double deg) { return (deg > 180.0 ? deg - 360.0 : deg) * kPi / 180.0; }

    AASippMFiles exampleFiles()
    {
        AASippMFiles f;
        f.map = dataPath("aa-sipp-m/map_example.xml");
        f.task = dataPath("aa-sipp-m/task_example.xml");
        f.config = dataPath("aa-sipp-m/config_example.xml");
        f.obstacles = dataPath("aa-sipp-m/obstacles_example.xml");
        return f;
    }

    // A 4x3 map with one blocked cell, inlined so error tests stay small.
    const char *kSmallMap = R"(<?xml version="1.0" ?>
<root>
  <map>
    <grid width="4" height="3">
      <row>0 0 0 0</row>
      <row>0 1 0 0</row>
      <row>0 0 0 0</row>
    </grid>
  </map>
</root>
)";

    std::string task(const std::string &agents)
    {
        return "<?xml version=\"1.0\" ?>\n<root>\n<agents>\n" + agents + "</agents>\n</root>\n";
    }

    std::string obstacles(const std::string &body)
    {
        return "<?xml version=\"1.0\" ?>\n<root>\n<dynamicobstacles>\n" + body + "</dynamicobstacles>\n</root>\n";
    }

    struct SmallInstance
    {
        TempDir dir;
        AASippMFiles files;
        SmallInstance() { files.map = dir.write("map.xml", kSmallMap); }
    };

    void expectSameTrajectory(const std::vector<TimedPose> &a, const std::vector<TimedPose> &b, double tol)
    {
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            EXPECT_NEAR(a[i].t, b[i].t, tol) << i;
            EXPECT_NEAR(a[i].x, b[i].x, tol) << i;
            EXPECT_NEAR(a[i].y, b[i].y, tol) << i;
            EXPECT_NEAR(angularDistance(a[i].yaw, b[i].yaw), 0.0, tol) << i;
        }
    }

    void expectSameInstance(const AASippMInstance &a, const AASippMInstance &b)
    {
        ASSERT_EQ(a.grid.width(), b.grid.width());
        ASSERT_EQ(a.grid.height(), b.grid.height());
        for (std::size_t i = 0; i < a.grid.numCells(); ++i)
            EXPECT_EQ(a.grid.isBlocked(a.grid.cellOf(i)), b.grid.isBlocked(b.grid.cellOf(i)));
        ASSERT_EQ(a.agents.size(), b.agents.size());
        for (std::size_t i = 0; i < a.agents.size(); ++i)
        {
            EXPECT_EQ(a.agents[i].id, b.agents[i].id);
            EXPECT_EQ(a.agents[i].start, b.agents[i].start);
            EXPECT_EQ(a.agents[i].goal, b.agents[i].goal);
            EXPECT_EQ(a.agents[i].radius, b.agents[i].radius);
            EXPECT_EQ(a.agents[i].moveSpeed, b.agents[i].moveSpeed);
            EXPECT_EQ(a.agents[i].rotationSpeed, b.agents[i].rotationSpeed);
            EXPECT_EQ(a.agents[i].startHeading, b.agents[i].startHeading);
            EXPECT_EQ(a.agents[i].goalHeading, b.agents[i].goalHeading);
        }
        ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
        for (std::size_t i = 0; i < a.obstacles.size(); ++i)
        {
            EXPECT_EQ(a.obstacles[i].id, b.obstacles[i].id);
            EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
            expectSameTrajectory(a.obstacles[i].waypoints, b.obstacles[i].waypoints, 0.0);
        }
    }
}

TEST(AASippMReaderTest, SplitExampleHasTheGridAgentsSettingsAndObstacles)
{
    const AASippMInstance inst = readAASippM(exampleFiles());
    EXPECT_EQ(inst.name, "task_example");
    EXPECT_EQ(inst.grid.width(), 70);
    EXPECT_EQ(inst.grid.height(), 46);
    EXPECT_EQ(inst.grid.cellSize(), 1.0);
    EXPECT_EQ(inst.grid.numBlocked(), 400u);
    EXPECT_TRUE(inst.grid.isBlocked({13, 6}));
    EXPECT_FALSE(inst.grid.isBlocked({12, 6}));

    ASSERT_EQ(inst.agents.size(), 7u);
    const AASippMAgent &a0 = inst.agents[0];
    EXPECT_EQ(a0.id, "0");
    EXPECT_EQ(a0.start, (Cell{7, 35}));
    EXPECT_EQ(a0.goal, (Cell{0, 12}));
    EXPECT_DOUBLE_EQ(a0.radius, 0.5);
    EXPECT_DOUBLE_EQ(a0.moveSpeed, 0.25);
    EXPECT_DOUBLE_EQ(a0.rotationSpeed, 0.2 * kPi);
    EXPECT_DOUBLE_EQ(a0.startHeading, kPi);
    ASSERT_TRUE(a0.goalHeading.has_value());
    EXPECT_DOUBLE_EQ(*a0.goalHeading, kPi / 2);
    EXPECT_DOUBLE_EQ(*inst.agents[1].goalHeading, 0.0);
    EXPECT_DOUBLE_EQ(inst.agents[2].startHeading, rad(40));
    EXPECT_DOUBLE_EQ(inst.agents[3].moveSpeed, 3.0);
    EXPECT_DOUBLE_EQ(inst.agents[3].rotationSpeed, 2.0 * kPi);
    EXPECT_DOUBLE_EQ(inst.agents[4].radius, 0.4);

    EXPECT_TRUE(inst.settings.anyAngle);
    EXPECT_EQ(inst.settings.connectedness, 2);
    EXPECT_TRUE(inst.settings.planForTurns);
    EXPECT_EQ(inst.settings.inflate, 0.0);
    EXPECT_EQ(inst.searchOptions.rescheduling, "random");
    EXPECT_EQ(inst.searchOptions.prioritization, "fifo");
    EXPECT_EQ(inst.searchOptions.startSafeInterval, 3.0);
    EXPECT_EQ(inst.searchOptions.timeLimit, 60.0);
    EXPECT_EQ(inst.searchOptions.waitBeforeMove, 0.0);
    EXPECT_TRUE(inst.log.empty());
}

TEST(AASippMReaderTest, ObstacleSectionsBecomeWaypointsAtCumulativeDurations)
{
    const AASippMInstance inst = readAASippM(exampleFiles());
    ASSERT_EQ(inst.obstacles.size(), 3u);
    const DynamicObstacle &o1 = inst.obstacles[1];
    EXPECT_EQ(o1.id, "1");
    EXPECT_DOUBLE_EQ(o1.radius, 0.33333);
    const double durations[] = {2.9638679, 62.64209, 1.6123788, 68.410797, 1.7282243, 55.31749, 0.76468909};
    ASSERT_EQ(o1.waypoints.size(), 8u);
    double t = 0.0;
    EXPECT_EQ(o1.waypoints[0].t, 0.0);
    for (std::size_t i = 0; i < 7; ++i)
    {
        t += durations[i];
        EXPECT_DOUBLE_EQ(o1.waypoints[i + 1].t, t) << i;
    }
    // Cell (46, 10) of a 46-row grid: centre x = 46.5, y = 46 - 10 - 0.5.
    EXPECT_DOUBLE_EQ(o1.waypoints[0].x, 46.5);
    EXPECT_DOUBLE_EQ(o1.waypoints[0].y, 35.5);
    EXPECT_DOUBLE_EQ(o1.waypoints[2].x, 36.5);
    EXPECT_DOUBLE_EQ(o1.waypoints[2].y, 32.5);
    // No headings given: the yaw follows the direction of travel, held while at rest.
    EXPECT_DOUBLE_EQ(o1.waypoints[1].yaw, 0.0);
    EXPECT_DOUBLE_EQ(o1.waypoints[2].yaw, std::atan2(-3.0, -10.0));
    EXPECT_DOUBLE_EQ(o1.waypoints[3].yaw, o1.waypoints[2].yaw);

    const DynamicObstacle &o0 = inst.obstacles[0];
    EXPECT_DOUBLE_EQ(o0.radius, 0.5);
    ASSERT_EQ(o0.waypoints.size(), 4u);
    EXPECT_DOUBLE_EQ(o0.waypoints[0].yaw, kPi);
    EXPECT_DOUBLE_EQ(o0.waypoints[1].yaw, rad(355.03027));
    EXPECT_DOUBLE_EQ(o0.waypoints[3].yaw, kPi / 2);
    EXPECT_DOUBLE_EQ(inst.obstacles[2].radius, 0.4);  // from <defaultparameters>
}

TEST(AASippMReaderTest, AllInOneExampleEqualsTheSplitFiles)
{
    const AASippMInstance all = readAASippM(dataPath("aa-sipp-m/all_in_one_example.xml"));
    expectSameInstance(all, readAASippM(exampleFiles()));
    EXPECT_EQ(all.name, "all_in_one_example");
    EXPECT_TRUE(all.settings.planForTurns);
    EXPECT_EQ(all.searchOptions.startSafeInterval, 3.0);
}

TEST(AASippMReaderTest, WarehouseMapIsTheExampleMap)
{
    const Grid g = readAASippMMap(dataPath("warehouse-70x46.xml"));
    EXPECT_EQ(g.width(), 70);
    EXPECT_EQ(g.height(), 46);
    EXPECT_EQ(g.numBlocked(), 400u);
    const Grid example = readAASippMMap(dataPath("aa-sipp-m/map_example.xml"));
    for (std::size_t i = 0; i < g.numCells(); ++i)
        EXPECT_EQ(g.isBlocked(g.cellOf(i)), example.isBlocked(example.cellOf(i)));
}

TEST(AASippMReaderTest, LogNamesItsSplitFiles)
{
    const std::string logPath = dataPath("aa-sipp-m/task_example_log.xml");
    const AASippMFiles files = filesNamedByLog(logPath);
    EXPECT_EQ(files.task, dataPath("aa-sipp-m/task_example.xml"));
    EXPECT_EQ(files.map, dataPath("aa-sipp-m/map_example.xml"));
    EXPECT_EQ(files.config, dataPath("aa-sipp-m/config_example.xml"));
    EXPECT_EQ(files.obstacles, dataPath("aa-sipp-m/obstacles_example.xml"));
    EXPECT_EQ(files.log, logPath);
    const AASippMInstance inst = readAASippM(files);
    EXPECT_EQ(inst.log.size(), 7u);
}

TEST(AASippMReaderTest, LoggedAgentHasDurationAndTurnSections)
{
    for (const std::string file : {"aa-sipp-m/task_example_log.xml", "aa-sipp-m/all_in_one_example_log.xml"})
    {
        SCOPED_TRACE(file);
        const AASippMInstance inst = file == "aa-sipp-m/task_example_log.xml" ? readAASippM(filesNamedByLog(dataPath(file)))
                                                                             : readAASippM(dataPath(file));
        ASSERT_EQ(inst.log.size(), 7u);
        const LoggedPath &p = inst.log[0];
        EXPECT_EQ(p.agent.id, "0");
        EXPECT_TRUE(p.pathFound);
        EXPECT_DOUBLE_EQ(p.duration, 98.666519);
        EXPECT_EQ(p.trajectory.id, "agent 0");
        EXPECT_DOUBLE_EQ(p.trajectory.radius, 0.5);
        EXPECT_DOUBLE_EQ(inst.log[1].trajectory.radius, 0.40000001);
        ASSERT_EQ(p.trajectory.waypoints.size(), 4u);
        const TimedPose &w0 = p.trajectory.waypoints[0];
        const TimedPose &w1 = p.trajectory.waypoints[1];
        EXPECT_EQ(w0.t, 0.0);
        EXPECT_DOUBLE_EQ(w0.x, 7.5);
        EXPECT_DOUBLE_EQ(w0.y, 10.5);
        EXPECT_DOUBLE_EQ(w0.yaw, kPi);
        EXPECT_DOUBLE_EQ(w1.t, 2.0297914);
        EXPECT_DOUBLE_EQ(w1.x, 7.5);
        EXPECT_DOUBLE_EQ(w1.yaw, rad(106.92751));
        EXPECT_NEAR(p.trajectory.endTime(), p.duration, 1e-5);
    }
    // The all-in-one log omits <connectedness>: AA-SIPP-m's default applies.
    EXPECT_EQ(readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml")).settings.connectedness, 2);
}

// The logged section durations follow from movespeed in cells per time unit and rotationspeed in
// half turns per time unit, which is what the unit conversions assume.
TEST(AASippMReaderTest, LoggedSectionDurationsAreDistanceOverSpeedAndTurnOverRotationSpeed)
{
    const AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    std::size_t moves = 0, turns = 0;
    for (const LoggedPath &p : inst.log)
    {
        const std::vector<TimedPose> &w = p.trajectory.waypoints;
        for (std::size_t i = 1; i < w.size(); ++i)
        {
            const double dt = w[i].t - w[i - 1].t;
            const double dist = std::hypot(w[i].x - w[i - 1].x, w[i].y - w[i - 1].y);
            const double expected =
                dist > 0.0 ? dist / p.agent.moveSpeed : angularDistance(w[i - 1].yaw, w[i].yaw) / p.agent.rotationSpeed;
            (dist > 0.0 ? moves : turns)++;
            // AA-SIPP-m prints 8 significant digits.
            EXPECT_NEAR(dt, expected, 1e-7 * std::max(1.0, expected) + 2e-7) << "agent " << p.agent.id << " section " << i - 1;
        }
        EXPECT_NEAR(p.trajectory.endTime(), p.duration, 1e-7 * p.duration);
    }
    EXPECT_EQ(moves, 16u);
    EXPECT_EQ(turns, 23u);
}

// AA-SIPP-m writes the heading of a move that goes down the map (increasing row) mirrored,
// 180 + acos(dx / d) instead of 360 - acos(dx / d), and charges turns by these headings: its
// logged costs of such agents (3, 4, 6 in the example) differ from the true-heading cost.
TEST(AASippMReaderTest, LoggedMoveHeadingsAreMirroredWhenMovingDownTheMap)
{
    const AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    std::size_t up = 0, down = 0;
    for (const LoggedPath &p : inst.log)
    {
        const std::vector<TimedPose> &w = p.trajectory.waypoints;
        for (std::size_t i = 1; i < w.size(); ++i)
        {
            const double dx = w[i].x - w[i - 1].x, dy = w[i].y - w[i - 1].y;
            if (dx == 0.0 && dy == 0.0)
                continue;
            const double trueHeading = std::atan2(dy, dx);
            const double logged = w[i].yaw;
            if (dy >= 0.0)
            {
                ++up;
                EXPECT_NEAR(angularDistance(logged, trueHeading), 0.0, 1e-6);
            }
            else
            {
                ++down;
                EXPECT_NEAR(angularDistance(logged, wrapAngle(kPi - trueHeading)), 0.0, 1e-6);
            }
        }
    }
    EXPECT_EQ(up, 9u);
    EXPECT_EQ(down, 7u);
}

TEST(AASippMReaderTest, GoalHeadingMinusOneMeansAny)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="a" start.x="0" start.y="0" goal.x="3" goal.y="2"/>
<agent id="b" start.x="0" start.y="0" goal.x="3" goal.y="2" goal.heading="-1"/>
<agent id="c" start.x="0" start.y="0" goal.x="3" goal.y="2" goal.heading="45" start.heading="270"/>
)"));
    const AASippMInstance inst = readAASippM(s.files);
    ASSERT_EQ(inst.agents.size(), 3u);
    EXPECT_FALSE(inst.agents[0].goalHeading.has_value());
    EXPECT_FALSE(inst.agents[1].goalHeading.has_value());
    ASSERT_TRUE(inst.agents[2].goalHeading.has_value());
    EXPECT_DOUBLE_EQ(*inst.agents[2].goalHeading, kPi / 4);
    EXPECT_DOUBLE_EQ(inst.agents[2].startHeading, -kPi / 2);
    // AA-SIPP-m's defaults without <defaultparameters> or a config file.
    EXPECT_DOUBLE_EQ(inst.agents[0].radius, 0.5);
    EXPECT_DOUBLE_EQ(inst.agents[0].moveSpeed, 1.0);
    EXPECT_DOUBLE_EQ(inst.agents[0].rotationSpeed, kPi);
    EXPECT_DOUBLE_EQ(inst.agents[0].startHeading, 0.0);
    EXPECT_TRUE(inst.settings.anyAngle);
    EXPECT_FALSE(inst.settings.planForTurns);
    EXPECT_EQ(inst.settings.connectedness, 2);
}

TEST(AASippMReaderTest, CellSizeScalesPositionsSpeedsSizesAndInflation)
{
    TempDir dir;
    const std::string path = dir.write("all.xml", R"(<?xml version="1.0" ?>
<root>
  <agents><agent id="0" start.x="0" start.y="0" goal.x="1" goal.y="1" size="0.4" movespeed="2" rotationspeed="0.5"/></agents>
  <map><grid width="2" height="2" cellsize="0.5"><row>0 0</row><row>0 0</row></grid></map>
  <algorithm><inflatecollisionintervals>0.2</inflatecollisionintervals><somefutureoption>x</somefutureoption></algorithm>
  <dynamicobstacles>
    <obstacle id="o" size="0.25"><section start.x="1" start.y="0" goal.x="0.5" goal.y="1" duration="2"/></obstacle>
  </dynamicobstacles>
</root>
)");
    const AASippMInstance inst = readAASippM(path);
    EXPECT_DOUBLE_EQ(inst.grid.cellSize(), 0.5);
    EXPECT_DOUBLE_EQ(inst.agents[0].radius, 0.2);
    EXPECT_DOUBLE_EQ(inst.agents[0].moveSpeed, 1.0);
    EXPECT_DOUBLE_EQ(inst.agents[0].rotationSpeed, 0.5 * kPi);
    EXPECT_DOUBLE_EQ(inst.settings.inflate, 0.1);
    const DynamicObstacle &o = inst.obstacles[0];
    EXPECT_DOUBLE_EQ(o.radius, 0.125);
    ASSERT_EQ(o.waypoints.size(), 2u);
    EXPECT_DOUBLE_EQ(o.waypoints[0].x, 0.75);
    EXPECT_DOUBLE_EQ(o.waypoints[0].y, 0.75);
    EXPECT_DOUBLE_EQ(o.waypoints[1].x, 0.5);
    EXPECT_DOUBLE_EQ(o.waypoints[1].y, 0.25);
    EXPECT_DOUBLE_EQ(o.waypoints[1].t, 2.0);
    EXPECT_DOUBLE_EQ(o.waypoints[0].yaw, std::atan2(-1.0, -0.5));
}

TEST(AASippMReaderTest, StartHeadingThatDiffersFromThePreviousYawIsAnInstantTurn)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    s.files.obstacles = s.dir.write("obstacles.xml", obstacles(R"(<obstacle id="7">
<section start.x="0" start.y="2" goal.x="2" goal.y="2" goal.heading="0" duration="2"/>
<section start.x="2" start.y="2" start.heading="90" goal.x="2" goal.y="0" duration="2"/>
</obstacle>
)"));
    const std::vector<TimedPose> w = readAASippM(s.files).obstacles[0].waypoints;
    ASSERT_EQ(w.size(), 4u);
    EXPECT_EQ(w[1].t, 2.0);
    EXPECT_EQ(w[1].yaw, 0.0);
    EXPECT_EQ(w[2].t, 2.0);
    EXPECT_DOUBLE_EQ(w[2].yaw, kPi / 2);
    EXPECT_DOUBLE_EQ(w[3].yaw, kPi / 2);
}

TEST(AASippMScenarioTest, AgentPlansAmongObstaclesAndEarlierLoggedAgents)
{
    const AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    const Scenario alone = scenarioForAgent(inst, 3);
    EXPECT_EQ(alone.name, "all_in_one_example_log agent 3");
    EXPECT_EQ(alone.obstacles.size(), 3u);
    EXPECT_EQ(alone.robot.start, (Cell{28, 1}));
    EXPECT_DOUBLE_EQ(alone.robot.moveSpeed, 3.0);
    EXPECT_NO_THROW(alone.validate());

    const Scenario replayed = scenarioForAgent(inst, 3, true);
    ASSERT_EQ(replayed.obstacles.size(), 6u);
    EXPECT_EQ(replayed.obstacles[3].id, "agent 0");
    EXPECT_EQ(replayed.obstacles[5].id, "agent 2");
    EXPECT_DOUBLE_EQ(replayed.obstacles[5].endTime(), 225.23294615);
    EXPECT_NO_THROW(replayed.validate());
    EXPECT_EQ(scenarioForAgent(inst, 0, true).obstacles.size(), 3u);
}

TEST(AASippMScenarioTest, OutOfRangeAgentAndMissingLogAreErrors)
{
    const AASippMInstance inst = readAASippM(exampleFiles());
    try
    {
        scenarioForAgent(inst, 7);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_STREQ(e.what(), "agent index 7 is out of range: the instance has 7 agents");
    }
    try
    {
        scenarioForAgent(inst, 1, true);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_STREQ(e.what(), "cannot replay agent '0' before agent '1': the instance has no logged path for it");
    }
}

TEST(AASippMWriterTest, AllInOneAndSplitFilesReadBackAsTheScenario)
{
    const AASippMInstance source = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    Scenario s = scenarioForAgent(source, 2, true);
    s.settings.inflate = 0.25;
    s.settings.anyAngle = false;
    s.settings.connectedness = 4;
    TempDir dir;
    const std::string all = dir.path("all.xml");
    writeAASippM(all, s);
    AASippMFiles split;
    split.map = dir.path("map.xml");
    split.task = dir.path("task.xml");
    split.config = dir.path("config.xml");
    split.obstacles = dir.path("obstacles.xml");
    writeAASippM(split, s);

    for (const AASippMInstance &back : {readAASippM(all), readAASippM(split)})
    {
        ASSERT_EQ(back.agents.size(), 1u);
        const RobotSpec r = toRobotSpec(back.agents[0]);
        EXPECT_EQ(r.start, s.robot.start);
        EXPECT_EQ(r.goal, s.robot.goal);
        EXPECT_NEAR(r.radius, s.robot.radius, 1e-12);
        EXPECT_NEAR(r.moveSpeed, s.robot.moveSpeed, 1e-12);
        EXPECT_NEAR(r.rotationSpeed, s.robot.rotationSpeed, 1e-12);
        EXPECT_NEAR(angularDistance(r.startHeading, s.robot.startHeading), 0.0, 1e-12);
        EXPECT_NEAR(angularDistance(*r.goalHeading, *s.robot.goalHeading), 0.0, 1e-12);
        EXPECT_FALSE(back.settings.anyAngle);
        EXPECT_TRUE(back.settings.planForTurns);
        EXPECT_EQ(back.settings.connectedness, 4);
        EXPECT_DOUBLE_EQ(back.settings.inflate, 0.25);
        EXPECT_EQ(back.grid.numBlocked(), s.grid.numBlocked());
        ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
        for (std::size_t i = 0; i < s.obstacles.size(); ++i)
        {
            EXPECT_EQ(back.obstacles[i].id, s.obstacles[i].id);
            EXPECT_DOUBLE_EQ(back.obstacles[i].radius, s.obstacles[i].radius);
            expectSameTrajectory(back.obstacles[i].waypoints, s.obstacles[i].waypoints, 1e-9);
        }
    }
}

TEST(AASippMWriterTest, SharedObstaclesGiveTheFileOfEachScenario)
{
    // The example's obstacles, one resting at a single waypoint and one without any, or none
    // at all; scenarios that differ in all but the grid's height and cell size: each text is
    // writeAASippM's file, byte for byte.
    const AASippMInstance source = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    Scenario full = scenarioForAgent(source, 2, true);
    full.obstacles.push_back(DynamicObstacle{"parked", 0.3, {TimedPose{0.0, 2.5, 3.5, 0.25}}});
    full.obstacles.push_back(DynamicObstacle{"", 0.5, {}});
    ASSERT_GT(full.obstacles.size(), 3u);
    TempDir dir;
    const auto fileText = [](const std::string &path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    for (const std::vector<DynamicObstacle> &obstacles : {full.obstacles, std::vector<DynamicObstacle>{}})
    {
        const SharedObstaclesXml shared(full.grid, obstacles);
        for (const bool other : {false, true})
        {
            Scenario s = full;
            if (other)
            {
                s.name = "another task";
                s.grid = Grid(full.grid.width() + 3, full.grid.height(), full.grid.cellSize());
                s.robot.start = {1, 1};
                s.robot.goalHeading.reset();
                s.settings.inflate = 0.2;
                s.settings.anyAngle = false;
            }
            s.obstacles = obstacles;
            writeAASippM(dir.path("expected.xml"), s);
            s.obstacles.clear();
            EXPECT_EQ(shared.toXml(s), fileText(dir.path("expected.xml")))
                << (other ? "other scenario" : "example scenario") << ", " << obstacles.size() << " obstacles";
            shared.write(dir.path("shared.xml"), s);
            EXPECT_EQ(fileText(dir.path("shared.xml")), fileText(dir.path("expected.xml")));
        }
    }
}

TEST(AASippMWriterTest, SharedObstaclesRefuseAScenarioWithItsOwnOrAnotherGrid)
{
    const AASippMInstance source = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    Scenario s = scenarioForAgent(source, 2, true);
    s.name = "task 7";
    const SharedObstaclesXml shared(s.grid, s.obstacles);
    const auto refused = [&](const Scenario &scenario) {
        try
        {
            shared.toXml(scenario);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(refused(s), "SharedObstaclesXml::toXml: scenario \"task 7\" has " + std::to_string(s.obstacles.size()) +
                              " obstacles of its own; it is written with the shared ones only");
    s.obstacles.clear();
    Scenario taller = s;
    taller.grid = Grid(s.grid.width(), s.grid.height() + 1, s.grid.cellSize());
    EXPECT_EQ(refused(taller), "SharedObstaclesXml::toXml: scenario \"task 7\" has a grid " + std::to_string(s.grid.height() + 1) +
                                   " cells high with cells of 1 m; the shared obstacles were written for " +
                                   std::to_string(s.grid.height()) + " cells of 1 m");
    Scenario finer = s;
    finer.grid = Grid(s.grid.width(), s.grid.height(), 0.5);
    EXPECT_EQ(refused(finer), "SharedObstaclesXml::toXml: scenario \"task 7\" has a grid " + std::to_string(s.grid.height()) +
                                  " cells high with cells of 0.5 m; the shared obstacles were written for " +
                                  std::to_string(s.grid.height()) + " cells of 1 m");
    EXPECT_EQ(refused(s), "accepted");
}

TEST(AASippMWriterTest, LogOfPlansReadsBackAsTheSamePaths)
{
    const AASippMInstance source = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    std::vector<AASippMAgent> agents;
    std::vector<Plan> plans;
    std::vector<PlanMetadata> meta;
    for (const LoggedPath &p : source.log)
    {
        agents.push_back(p.agent);
        plans.push_back(Plan{p.trajectory.waypoints});
        meta.push_back(PlanMetadata{});
        meta.back().planningTime = p.runtime;
    }
    plans[6].waypoints.clear();  // as if agent 6 had failed
    TempDir dir;
    const std::string path = dir.path("log.xml");
    writeAASippMLog(path, source.grid, agents, plans, meta);

    const std::vector<LoggedPath> back = readAASippMLog(path, source.grid);
    ASSERT_EQ(back.size(), 7u);
    for (std::size_t i = 0; i < 6; ++i)
    {
        EXPECT_TRUE(back[i].pathFound);
        EXPECT_EQ(back[i].agent.id, agents[i].id);
        EXPECT_DOUBLE_EQ(back[i].agent.radius, agents[i].radius);
        EXPECT_DOUBLE_EQ(back[i].duration, plans[i].cost());
        EXPECT_EQ(back[i].runtime, source.log[i].runtime);
        expectSameTrajectory(back[i].trajectory.waypoints, plans[i].waypoints, 1e-9);
    }
    EXPECT_FALSE(back[6].pathFound);
    EXPECT_TRUE(back[6].trajectory.waypoints.empty());
}

TEST(AASippMErrorTest, TruncatedXml)
{
    TempDir dir;
    const std::string path = dir.write("task.xml", "<?xml version=\"1.0\" ?>\n<root>\n<agents>\n<agent id=\"0\"");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":4: malformed XML (XML_ERROR_PARSING_ELEMENT)");
}

TEST(AASippMErrorTest, MissingFile)
{
    TempDir dir;
    const std::string path = dir.path("nothing.xml");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(path); }), path + ": cannot open file");
}

TEST(AASippMErrorTest, TopElementIsNotRoot)
{
    TempDir dir;
    const std::string path = dir.write("map.xml", "<?xml version=\"1.0\" ?>\n<map/>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":2: the top element is <map>, expected <root>");
}

TEST(AASippMErrorTest, NonNumericAttribute)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="2"/>
<agent id="2" start.x="0" start.y="0" goal.x="abc" goal.y="2"/>
)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":5: agent 2: attribute 'goal.x' = 'abc' is not a number");
}

TEST(AASippMErrorTest, FractionalCellAndInfiniteSpeed)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="0" start.x="0.5" start.y="0" goal.x="3" goal.y="2"/>)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: agent 0: attribute 'start.x' = '0.5' is not an integer");
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="2" movespeed="inf"/>)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: agent 0: attribute 'movespeed' = 'inf' is not a finite number");
}

TEST(AASippMErrorTest, BadDefaultParameterNamesDefaultParameters)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<defaultparameters movespeed="fast"/>
<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="2"/>
)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: <defaultparameters>: attribute 'movespeed' = 'fast' is not a number");
}

TEST(AASippMErrorTest, MissingAttribute)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="1" start.x="0" goal.x="3" goal.y="2"/>)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: agent 1: missing required attribute 'start.y'");
}

TEST(AASippMErrorTest, NonPositiveSizeAndCellOutsideTheGrid)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="1" start.x="0" start.y="0" goal.x="3" goal.y="2" size="0"/>)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: agent 1: attribute 'size' = '0' must be positive");
    s.files.task = s.dir.write("task.xml", task(R"(<agent id="1" start.x="0" start.y="0" goal.x="4" goal.y="2"/>)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.task + ":4: agent 1: goal (4, 2) is outside the 4x3 grid");
}

TEST(AASippMErrorTest, AgentCountDisagreesWithNumber)
{
    TempDir dir;
    AASippMFiles files;
    files.map = dir.write("map.xml", kSmallMap);
    files.task = dir.write("task.xml", "<root>\n<agents number=\"2\">\n<agent start.x=\"0\" start.y=\"0\" goal.x=\"1\" goal.y=\"0\"/>\n</agents>\n</root>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(files); }),
              files.task + ":2: <agents>: attribute 'number' = '2' but there are 1 <agent> elements");
}

TEST(AASippMErrorTest, SectionsThatDoNotChain)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    s.files.obstacles = s.dir.write("obstacles.xml", obstacles(R"(<obstacle id="1">
<section id="0" start.x="0" start.y="2" goal.x="2" goal.y="2" duration="2"/>
<section id="1" start.x="2" start.y="1.5" goal.x="3" goal.y="0" duration="2"/>
</obstacle>
)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.obstacles + ":6: obstacle 1 section 1: starts at (2, 1.5) but section 0 ended at (2, 2)");
}

TEST(AASippMErrorTest, NegativeDuration)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    s.files.obstacles = s.dir.write("obstacles.xml", obstacles(R"(<obstacle id="4">
<section id="0" start.x="0" start.y="2" goal.x="2" goal.y="2" duration="-1.5"/>
</obstacle>
)"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.obstacles + ":5: obstacle 4 section 0: attribute 'duration' = '-1.5' is negative");
}

TEST(AASippMErrorTest, ObstacleWithoutSections)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    s.files.obstacles = s.dir.write("obstacles.xml", obstacles("<obstacle id=\"4\"/>\n"));
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }), s.files.obstacles + ":4: obstacle 4: has no <section>");
}

TEST(AASippMErrorTest, BadAlgorithmValues)
{
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    const auto config = [&](const std::string &body) {
        return s.dir.write("config.xml", "<root>\n<algorithm>\n" + body + "\n</algorithm>\n</root>\n");
    };
    s.files.config = config("<connectedness>6</connectedness>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.config + ":3: <connectedness> = '6' is not one of 2, 3, 4, 5");
    s.files.config = config("<planforturns>yes</planforturns>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.config + ":3: <planforturns> = 'yes' is not a boolean (true or false)");
    s.files.config = config("<prioritization>lifo</prioritization>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.config + ":3: <prioritization> = 'lifo' is not one of fifo, shortest_first, longest_first, random");
    s.files.config = config("<timelimit>soon</timelimit>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }), s.files.config + ":3: <timelimit> = 'soon' is not a number");
    s.files.config = config("<inflatecollisionintervals>-1</inflatecollisionintervals>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.config + ":3: <inflatecollisionintervals> = '-1' is negative");
    s.files.config = s.dir.write("config.xml", "<root>\n<options/>\n</root>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }), s.files.config + ":1: <root> has no <algorithm> element");
}

TEST(AASippMErrorTest, EveryOrderAndReschedulingThePlannerKnowsIsReadAndNoOther)
{
    // The reader checks <prioritization> and <rescheduling> against the names the prioritized
    // options map (one list), so whatever a file may say, prioritizedOptions() can plan.
    SmallInstance s;
    s.files.task = s.dir.write("task.xml", task(R"(<agent start.x="0" start.y="0" goal.x="3" goal.y="2"/>)"));
    const auto config = [&](const std::string &body) {
        return s.dir.write("config.xml", "<root>\n<algorithm>\n" + body + "\n</algorithm>\n</root>\n");
    };
    ASSERT_EQ(prioritizationNames().size(), 4u);
    for (const std::string &name : prioritizationNames())
    {
        s.files.config = config("<prioritization>" + name + "</prioritization>");
        const AASippMInstance inst = readAASippM(s.files);
        EXPECT_EQ(inst.searchOptions.prioritization, name);
        EXPECT_EQ(prioritizedOptions(inst).order, prioritizationOrder(name)) << name;
    }
    ASSERT_EQ(reschedulingNames(), (std::vector<std::string>{"no", "rules", "random"}));
    for (const std::string &name : reschedulingNames())
    {
        s.files.config = config("<rescheduling>" + name + "</rescheduling>");
        const AASippMInstance inst = readAASippM(s.files);
        EXPECT_EQ(inst.searchOptions.rescheduling, name);
        EXPECT_EQ(prioritizedOptions(inst).reorderOnFailure, name != "no") << name;
    }
    s.files.config = config("<rescheduling>always</rescheduling>");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(s.files); }),
              s.files.config + ":3: <rescheduling> = 'always' is not one of no, rules, random");
}

TEST(AASippMErrorTest, BadGrids)
{
    TempDir dir;
    const auto map = [&](const std::string &rows) {
        return dir.write("map.xml", "<root>\n<map>\n<grid width=\"3\" height=\"2\">\n" + rows + "</grid>\n</map>\n</root>\n");
    };
    std::string path = map("<row>0 0 0</row>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":3: <grid> has 1 <row> elements, expected height = 2");
    path = map("<row>0 0 0</row>\n<row>0 0</row>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":5: row 1 has 2 cells, expected width = 3");
    path = map("<row>0 0 0</row>\n<row>0 2 0</row>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":5: row 1, column 1: '2' is neither 0 nor 1");
    path = map("<row>0 0 0</row>\n<row>0 0 0</row>\n<row>0 0 0</row>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":6: <grid> has more <row> elements than height = 2");
    path = dir.write("map.xml", "<root>\n<map>\n<grid width=\"3\" height=\"two\"/>\n</map>\n</root>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":3: <grid>: attribute 'height' = 'two' is not a number");
    path = dir.write("map.xml", "<root>\n<map>\n<grid width=\"3\" height=\"2\"/>\n<grid width=\"3\" height=\"2\"/>\n</map>\n</root>\n");
    EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), path + ":4: <grid> appears more than once in <map>");
}

TEST(AASippMErrorTest, LoggedPathWithoutPathfound)
{
    TempDir dir;
    const Grid grid = readAASippMMap(dir.write("map.xml", kSmallMap));
    const std::string path = dir.write("log.xml", R"(<root>
<log>
<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="2">
<path duration="3"/>
</agent>
</log>
</root>
)");
    EXPECT_EQ(formatErrorOf([&] { readAASippMLog(path, grid); }),
              path + ":4: logged agent 0 path: missing required attribute 'pathfound'");
}

TEST(AASippMReaderTest, LoggedAgentWithAnyGoalHeadingWrittenAsWhatever)
{
    // AA-SIPP-m restates an agent with any goal heading as goal.heading="whatever" in its log.
    TempDir dir;
    const Grid grid = readAASippMMap(dir.write("map.xml", kSmallMap));
    const std::string path = dir.write("log.xml", R"(<root>
<log>
<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="0" goal.heading="whatever">
<path pathfound="true" duration="3">
<section id="0" start.x="0" start.y="0" goal.x="3" goal.y="0" duration="3"/>
</path>
</agent>
</log>
</root>
)");
    const std::vector<LoggedPath> log = readAASippMLog(path, grid);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_FALSE(log[0].agent.goalHeading.has_value());
    ASSERT_EQ(log[0].trajectory.waypoints.size(), 2u);
    EXPECT_DOUBLE_EQ(log[0].trajectory.waypoints.back().t, 3.0);
    // Any other word is still refused.
    const std::string bad = dir.write("bad.xml", R"(<root>
<log>
<agent id="0" start.x="0" start.y="0" goal.x="3" goal.y="0" goal.heading="any">
<path pathfound="false" duration="0"/>
</agent>
</log>
</root>
)");
    EXPECT_EQ(formatErrorOf([&] { readAASippMLog(bad, grid); }), bad + ":3: agent 0: attribute 'goal.heading' = 'any' is not a number");
}
