#include <gtest/gtest.h>

#include "TempDir.h"
#include "ompl_aatsipp/io/LoadScenario.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

TEST(LoadScenarioTest, AllInOneXmlGivesAgentZeroByDefault)
{
    const Scenario s = loadScenario(dataPath("aa-sipp-m/all_in_one_example.xml"));
    EXPECT_EQ(s.robot.start, (Cell{7, 35}));
    EXPECT_EQ(s.obstacles.size(), 3u);
}

TEST(LoadScenarioTest, AgentIndexAndReplayOfLoggedAgents)
{
    const Scenario s = loadScenario(dataPath("aa-sipp-m/all_in_one_example_log.xml"), LoadOptions{5, true});
    EXPECT_EQ(s.robot.start, (Cell{37, 37}));
    EXPECT_EQ(s.obstacles.size(), 8u);
}

TEST(LoadScenarioTest, LogFileLoadsTheSplitFilesItNames)
{
    const Scenario s = loadScenario(dataPath("aa-sipp-m/task_example_log.xml"), LoadOptions{2, true});
    EXPECT_EQ(s.name, "task_example agent 2");
    EXPECT_EQ(s.robot.start, (Cell{13, 43}));
    EXPECT_EQ(s.obstacles.size(), 5u);
    EXPECT_TRUE(s.settings.planForTurns);
}

TEST(LoadScenarioTest, JsonScenario)
{
    TempDir dir;
    const Scenario original = loadScenario(dataPath("aa-sipp-m/all_in_one_example.xml"), LoadOptions{1, false});
    const std::string path = dir.path("s.JSON");
    writeScenarioJson(path, original);
    const Scenario s = loadScenario(path);
    EXPECT_EQ(s.robot.goal, original.robot.goal);
    EXPECT_EQ(s.obstacles.size(), 3u);
}

TEST(LoadScenarioErrorTest, MapAloneAndUnknownExtension)
{
    TempDir dir;
    const std::string map = dir.write("grid.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(map); }),
              map + ": a MovingAI map holds no robot or task; reference it from a JSON scenario's \"grid\": {\"map\": ...}");
    const std::string yaml = dir.write("s.yaml", "");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(yaml); }),
              yaml + ": a ROS map_server map holds no robot or task; reference it from a JSON scenario's \"grid\": "
                     "{\"map\": ...} or give it as --map with --task");
    const std::string text = dir.write("s.txt", "");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(text); }), text + ": unknown scenario file extension '.txt', expected .json or .xml");
}

TEST(LoadScenarioErrorTest, ValidationAndAgentIndexFailuresNameTheFile)
{
    const std::string path = dataPath("aa-sipp-m/all_in_one_example.xml");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(path, LoadOptions{9, false}); }),
              path + ": agent index 9 is out of range: the instance has 7 agents");
    TempDir dir;
    const std::string json = dir.write("blocked.json", R"({"format": "ompl_aatsipp.scenario", "version": 1,
"grid": {"rows": ["...", ".@."]},
"robot": {"radius": 0.3, "moveSpeed": 1, "rotationSpeed": 3, "start": {"col": 1, "row": 1},
          "goal": {"col": 2, "row": 1}, "startHeading": 0}})");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(json); }), json + ": robot.start (col 1, row 1) is a blocked cell");
}

TEST(LoadScenarioErrorTest, XmlWithoutMapOrLog)
{
    TempDir dir;
    const std::string path = dir.write("task.xml", "<root>\n<agents/>\n</root>\n");
    EXPECT_EQ(formatErrorOf([&] { loadScenario(path); }),
              path + ":1: <root> has neither <map> (an all-in-one AA-SIPP-m file) nor <log> (a log naming its task and map files)");
}
