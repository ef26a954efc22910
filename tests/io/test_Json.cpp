#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "TempDir.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MovingAi.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

namespace
{
    // Values with no short decimal form, to show that writing loses no bit.
    Scenario awkwardScenario()
    {
        Scenario s;
        s.name = "awkward \"quoted\" name";
        s.grid = Grid(5, 4, 0.1 + 0.2);
        s.grid.setBlocked({2, 1}, true);
        s.grid.setBlocked({4, 3}, true);
        s.robot.radius = 1.0 / 7.0;
        s.robot.moveSpeed = std::sqrt(2.0);
        s.robot.rotationSpeed = 3.14159265358979323846 / 3.0;
        s.robot.start = {0, 0};
        s.robot.goal = {4, 0};
        s.robot.startHeading = -2.0 / 3.0;
        s.robot.goalHeading = 1e-17;
        DynamicObstacle o;
        o.id = "walker/1";
        o.radius = 0.123456789012345678;
        o.waypoints = {{0.0, 0.45, 0.75, -0.0}, {1.0 / 3.0, 1.05, 0.75, 2.0 / 3.0}, {1e300, 1.05, 0.15, -3.1}};
        s.obstacles.push_back(o);
        s.obstacles.push_back(DynamicObstacle{"", 0.2, {{0.0, 0.15, 0.15, 0.0}}});
        s.settings.anyAngle = false;
        s.settings.planForTurns = true;
        s.settings.connectedness = 3;
        s.settings.inflate = 0.01;
        return s;
    }

    void expectIdentical(const Scenario &a, const Scenario &b)
    {
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.grid.width(), b.grid.width());
        EXPECT_EQ(a.grid.height(), b.grid.height());
        EXPECT_EQ(a.grid.cellSize(), b.grid.cellSize());
        for (std::size_t i = 0; i < std::min(a.grid.numCells(), b.grid.numCells()); ++i)
            EXPECT_EQ(a.grid.isBlocked(a.grid.cellOf(i)), b.grid.isBlocked(b.grid.cellOf(i))) << i;
        EXPECT_EQ(a.robot.radius, b.robot.radius);
        EXPECT_EQ(a.robot.moveSpeed, b.robot.moveSpeed);
        EXPECT_EQ(a.robot.rotationSpeed, b.robot.rotationSpeed);
        EXPECT_EQ(a.robot.start, b.robot.start);
        EXPECT_EQ(a.robot.goal, b.robot.goal);
        EXPECT_EQ(a.robot.startHeading, b.robot.startHeading);
        EXPECT_EQ(a.robot.goalHeading, b.robot.goalHeading);
        ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
        for (std::size_t i = 0; i < a.obstacles.size(); ++i)
        {
            EXPECT_EQ(a.obstacles[i].id, b.obstacles[i].id);
            EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
            ASSERT_EQ(a.obstacles[i].waypoints.size(), b.obstacles[i].waypoints.size());
            for (std::size_t k = 0; k < a.obstacles[i].waypoints.size(); ++k)
            {
                const TimedPose &p = a.obstacles[i].waypoints[k], &q = b.obstacles[i].waypoints[k];
                EXPECT_EQ(p.t, q.t);
                EXPECT_EQ(p.x, q.x);
                EXPECT_EQ(p.y, q.y);
                EXPECT_EQ(p.yaw, q.yaw);
                EXPECT_EQ(std::signbit(p.yaw), std::signbit(q.yaw));
            }
        }
        EXPECT_EQ(a.settings.anyAngle, b.settings.anyAngle);
        EXPECT_EQ(a.settings.planForTurns, b.settings.planForTurns);
        EXPECT_EQ(a.settings.connectedness, b.settings.connectedness);
        EXPECT_EQ(a.settings.inflate, b.settings.inflate);
    }

    std::string minimalScenario(const std::string &robotExtra = "", const std::string &top = "")
    {
        return R"({"format": "ompl_aatsipp.scenario", "version": 1,)" + top + R"(
"grid": {"rows": ["...", ".@."]},
"robot": {"radius": 0.3, "moveSpeed": 1, "rotationSpeed": 3, "start": {"col": 0, "row": 0},
          "goal": {"col": 2, "row": 1}, "startHeading": 0)" + robotExtra + R"(}
})";
    }
}

TEST(ScenarioJsonTest, RoundTripIsExact)
{
    const Scenario s = awkwardScenario();
    TempDir dir;
    const std::string path = dir.path("scenario.json");
    writeScenarioJson(path, s);
    const Scenario back = readScenarioJson(path);
    expectIdentical(s, back);
    EXPECT_EQ(scenarioToJson(back), scenarioToJson(s));
}

TEST(ScenarioJsonTest, SharedObstaclesGiveTheTextOfEachScenario)
{
    // Several obstacles, one of them without waypoints, none at all, and scenarios that differ
    // in all the rest: the spliced text is scenarioToJson's, byte for byte.
    Scenario full = awkwardScenario();
    full.obstacles.push_back(DynamicObstacle{"still", 0.5, {}});
    for (const std::vector<DynamicObstacle> &obstacles : {full.obstacles, std::vector<DynamicObstacle>{}})
    {
        const SharedObstaclesJson shared(obstacles);
        for (const bool other : {false, true})
        {
            Scenario s = full;
            if (other)
            {
                s.name = "line\nbreak \"obstacles\": null";
                s.grid = Grid(2, 3, 1.0);
                s.robot.goalHeading.reset();
                s.settings = PlannerSettings{};
            }
            s.obstacles = obstacles;
            const std::string expected = scenarioToJson(s);
            s.obstacles.clear();
            EXPECT_EQ(shared.toJson(s), expected) << (other ? "other scenario" : "awkward scenario") << ", "
                                                  << obstacles.size() << " obstacles";
        }
    }
    TempDir dir;
    const SharedObstaclesJson shared(full.obstacles);
    Scenario own = full;
    own.obstacles.clear();
    shared.write(dir.path("shared.json"), own);
    expectIdentical(full, readScenarioJson(dir.path("shared.json")));
}

TEST(ScenarioJsonTest, SharedObstaclesRefuseAScenarioWithItsOwn)
{
    const Scenario s = awkwardScenario();
    const SharedObstaclesJson shared(s.obstacles);
    try
    {
        shared.toJson(s);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "SharedObstaclesJson::toJson: scenario \"awkward \"quoted\" name\" has 2 obstacles of its own; "
                               "it is written with the shared ones only");
    }
    Scenario bad = s;
    bad.obstacles[1].radius = std::numeric_limits<double>::infinity();
    try
    {
        SharedObstaclesJson refused(bad.obstacles);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_STREQ(e.what(), "cannot write obstacles[1].radius = inf to JSON: not finite");
    }
}

TEST(ScenarioJsonTest, AnyGoalHeadingIsNull)
{
    Scenario s = awkwardScenario();
    s.robot.goalHeading.reset();
    const std::string text = scenarioToJson(s);
    EXPECT_NE(text.find("\"goalHeading\": null"), std::string::npos);
    EXPECT_FALSE(scenarioFromJson(text, "mem.json").robot.goalHeading.has_value());
}

TEST(ScenarioJsonTest, AASippMInstanceRoundTripIsExact)
{
    const AASippMInstance inst = readAASippM(dataPath("aa-sipp-m/all_in_one_example_log.xml"));
    const Scenario s = scenarioForAgent(inst, 4, true);
    expectIdentical(s, scenarioFromJson(scenarioToJson(s), "mem.json"));
}

TEST(ScenarioJsonTest, OptionalKeysTakeTheirDocumentedDefaults)
{
    const Scenario s = scenarioFromJson(minimalScenario(), "min.json");
    EXPECT_EQ(s.name, "");
    EXPECT_EQ(s.grid.width(), 3);
    EXPECT_EQ(s.grid.height(), 2);
    EXPECT_EQ(s.grid.cellSize(), 1.0);
    EXPECT_TRUE(s.grid.isBlocked({1, 1}));
    EXPECT_TRUE(s.obstacles.empty());
    EXPECT_FALSE(s.robot.goalHeading.has_value());
    const PlannerSettings defaults;
    EXPECT_EQ(s.settings.anyAngle, defaults.anyAngle);
    EXPECT_EQ(s.settings.planForTurns, defaults.planForTurns);
    EXPECT_EQ(s.settings.connectedness, defaults.connectedness);
    EXPECT_EQ(s.settings.inflate, defaults.inflate);
}

TEST(ScenarioJsonTest, GridMayReferenceAMapFileRelativeToTheScenario)
{
    TempDir dir;
    Grid g(3, 2);
    g.setBlocked({2, 0}, true);
    writeMovingAiMap(dir.path("grid.map"), g);
    const std::string text = R"({"format": "ompl_aatsipp.scenario", "version": 1,
"grid": {"map": "grid.map", "cellSize": 0.5},
"robot": {"radius": 0.2, "moveSpeed": 1, "rotationSpeed": 3, "start": {"col": 0, "row": 0},
          "goal": {"col": 1, "row": 1}, "startHeading": 0, "goalHeading": 1.5}})";
    const Scenario s = readScenarioJson(dir.write("s.json", text));
    EXPECT_EQ(s.grid.width(), 3);
    EXPECT_EQ(s.grid.cellSize(), 0.5);
    EXPECT_TRUE(s.grid.isBlocked({2, 0}));
    EXPECT_EQ(*s.robot.goalHeading, 1.5);

    const std::string xmlRef = R"({"format": "ompl_aatsipp.scenario", "version": 1,
"grid": {"map": ")" + dataPath("warehouse-70x46.xml") + R"("},
"robot": {"radius": 0.2, "moveSpeed": 1, "rotationSpeed": 3, "start": {"col": 0, "row": 0},
          "goal": {"col": 1, "row": 1}, "startHeading": 0}})";
    const Scenario w = readScenarioJson(dir.write("w.json", xmlRef));
    EXPECT_EQ(w.grid.width(), 70);
    EXPECT_EQ(w.grid.numBlocked(), 400u);
}

TEST(PlanJsonTest, RoundTripWithMetadataIsExact)
{
    Plan plan;
    plan.waypoints = {{0.0, 0.5, 0.5, 3.14159265358979323846}, {0.1 + 0.2, 0.5, 0.5, -1.0 / 3.0}, {7.0 / 3.0, 4.5, 2.5, -1.0 / 3.0}};
    PlanMetadata meta;
    meta.status = "Exact solution";
    meta.planner = "AATSIPP";
    meta.cost = 7.0 / 3.0;
    meta.expansions = std::numeric_limits<std::uint64_t>::max();
    meta.planningTime = 1.5e-4;
    TempDir dir;
    const std::string path = dir.path("plan.json");
    writePlanJson(path, plan, meta);
    const PlanRecord back = readPlanJson(path);
    EXPECT_EQ(back.metadata, meta);
    ASSERT_EQ(back.plan.waypoints.size(), plan.waypoints.size());
    for (std::size_t i = 0; i < plan.waypoints.size(); ++i)
    {
        EXPECT_EQ(back.plan.waypoints[i].t, plan.waypoints[i].t);
        EXPECT_EQ(back.plan.waypoints[i].x, plan.waypoints[i].x);
        EXPECT_EQ(back.plan.waypoints[i].y, plan.waypoints[i].y);
        EXPECT_EQ(back.plan.waypoints[i].yaw, plan.waypoints[i].yaw);
    }
}

TEST(PlanJsonTest, EmptyMetadataAndEmptyPlanRoundTrip)
{
    const PlanRecord back = planFromJson(planToJson(Plan{}), "mem.json");
    EXPECT_EQ(back.metadata, PlanMetadata{});
    EXPECT_TRUE(back.plan.waypoints.empty());
}

TEST(JsonWriterTest, NonFiniteValuesAreRefused)
{
    Scenario s = awkwardScenario();
    s.obstacles[0].waypoints[1].x = std::numeric_limits<double>::quiet_NaN();
    try
    {
        scenarioToJson(s);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_STREQ(e.what(), "cannot write obstacles[0].waypoints[1].x = nan to JSON: not finite");
    }
}

TEST(JsonErrorTest, UnknownFormat)
{
    const std::string text = R"({"format": "ompl_aatsipp.plan", "version": 1})";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(text, "s.json"); }),
              R"(s.json:/format: expected "ompl_aatsipp.scenario", got "ompl_aatsipp.plan")");
    EXPECT_EQ(formatErrorOf([&] { planFromJson(R"({"version": 1})", "p.json"); }), R"(p.json: missing required key "format")");
}

TEST(JsonErrorTest, UnsupportedVersion)
{
    EXPECT_EQ(formatErrorOf([&] { planFromJson(R"({"format": "ompl_aatsipp.plan", "version": 2, "waypoints": []})", "p.json"); }),
              "p.json:/version: unsupported version 2, this library reads version 1");
    EXPECT_EQ(formatErrorOf([&] { planFromJson(R"({"format": "ompl_aatsipp.plan", "version": "1"})", "p.json"); }),
              R"(p.json:/version: expected an integer, got string "1")");
}

TEST(JsonErrorTest, WrongType)
{
    const std::string text = minimalScenario(R"(, "goalHeading": "north")");
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(text, "s.json"); }),
              R"(s.json:/robot/goalHeading: expected a number, got string "north")");
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(minimalScenario("", R"("settings": {"connectedness": 2.5},)"), "s.json"); }),
              "s.json:/settings/connectedness: expected an integer, got number 2.5");
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(minimalScenario("", R"("obstacles": {},)"), "s.json"); }),
              "s.json:/obstacles: expected an array, got object {}");
    EXPECT_EQ(formatErrorOf([&] { planFromJson("[1, 2]", "p.json"); }), "p.json: expected an object, got array [1,2]");
}

TEST(JsonErrorTest, MissingAndUnknownKeys)
{
    const std::string noRadius = R"({"format": "ompl_aatsipp.scenario", "version": 1, "grid": {"rows": ["."]},
"robot": {"moveSpeed": 1}})";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(noRadius, "s.json"); }), R"(s.json:/robot: missing required key "radius")");
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(minimalScenario(R"(, "radious": 1)"), "s.json"); }),
              R"(s.json:/robot: unknown key "radious")");
}

TEST(JsonErrorTest, MalformedJson)
{
    EXPECT_EQ(formatErrorOf([&] { planFromJson("{\n\"format\": \"ompl_aatsipp.plan\",\n\"version\": 1,\n", "p.json"); }),
              "p.json:4: malformed JSON (syntax error while parsing object key - unexpected end of input; expected string literal)");
    TempDir dir;
    const std::string path = dir.path("missing.json");
    EXPECT_EQ(formatErrorOf([&] { readPlanJson(path); }), path + ": cannot open file");
}

TEST(JsonErrorTest, BadGridRows)
{
    const std::string bad = R"({"format": "ompl_aatsipp.scenario", "version": 1, "grid": {"rows": ["...", ".#."]}})";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(bad, "s.json"); }),
              "s.json:/grid/rows/1: character '#' at column 1 is neither '.' (free) nor '@' (blocked)");
    const std::string ragged = R"({"format": "ompl_aatsipp.scenario", "version": 1, "grid": {"rows": ["...", ".."]}})";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(ragged, "s.json"); }), "s.json:/grid/rows/1: row has 2 cells, expected 3 like row 0");
    const std::string both = R"({"format": "ompl_aatsipp.scenario", "version": 1, "grid": {"rows": ["."], "map": "x.map"}})";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(both, "s.json"); }), R"(s.json:/grid: give exactly one of "rows" and "map")");
}

TEST(JsonErrorTest, PlanTimesMustNotDecrease)
{
    const std::string text = R"({"format": "ompl_aatsipp.plan", "version": 1, "waypoints": [
{"t": 0, "x": 0, "y": 0, "yaw": 0}, {"t": 3, "x": 1, "y": 0, "yaw": 0}, {"t": 2.5, "x": 2, "y": 0, "yaw": 0}]})";
    EXPECT_EQ(formatErrorOf([&] { planFromJson(text, "p.json"); }),
              "p.json:/waypoints/2/t: time 2.5 is before the previous waypoint's 3");
}

// Nesting far beyond the bound (the size that overflowed the stack when a value was quoted)
// is refused at its line before anything is built or printed.
TEST(JsonErrorTest, DeepNestingIsRefusedWithoutRecursion)
{
    const std::size_t levels = 100000;
    const std::string deep = std::string(levels, '[') + std::string(levels, ']');
    const std::string text = "{\"format\": \"ompl_aatsipp.scenario\",\n\"version\": 1,\n\"name\": " + deep + "}";
    EXPECT_EQ(formatErrorOf([&] { scenarioFromJson(text, "s.json"); }), "s.json:3: JSON nested deeper than 100 levels");
    EXPECT_EQ(formatErrorOf([&] { planFromJson(text, "p.json"); }), "p.json:3: JSON nested deeper than 100 levels");
    // Brackets inside strings do not count.
    const std::string quoted = "{\"format\": \"" + std::string(200, '[') + "\"}";
    EXPECT_EQ(formatErrorOf([&] { planFromJson(quoted, "p.json"); }),
              "p.json:/format: expected \"ompl_aatsipp.plan\", got \"" + std::string(200, '[') + "\"");
}

TEST(JsonErrorTest, DuplicateKeysAreRefusedAtTheirPointer)
{
    const std::string text = R"({"format": "ompl_aatsipp.plan", "version": 1, "waypoints": [
        {"t": 0, "x": 0.5, "y": 0.5, "yaw": 0}, {"t": 1, "x": 1.5, "y": 0.5, "yaw": 0, "x": 2.5}]})";
    EXPECT_EQ(formatErrorOf([&] { planFromJson(text, "p.json"); }), R"(p.json:/waypoints/1/x: duplicate key "x")");
    EXPECT_EQ(formatErrorOf([&] { planFromJson(R"({"format": 1, "format": 2})", "p.json"); }),
              R"(p.json:/format: duplicate key "format")");
    // The same key in two objects is no duplicate.
    EXPECT_NO_THROW(planFromJson(R"({"format": "ompl_aatsipp.plan", "version": 1, "waypoints": [
        {"t": 0, "x": 0.5, "y": 0.5, "yaw": 0}, {"t": 1, "x": 1.5, "y": 0.5, "yaw": 0}]})", "p.json"));
}

// Every reader reads files through one door: directories, devices and files beyond the size
// cap are refused before reading.
TEST(FileReadingTest, DirectoriesDevicesAndHugeFilesAreRefusedBeforeReading)
{
    TempDir dir;
    const std::string folder = dir.path("folder.json");
    std::filesystem::create_directories(folder);
    EXPECT_EQ(formatErrorOf([&] { readScenarioJson(folder); }), folder + ": is a directory, not a file");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(folder); }), folder + ": is a directory, not a file");
    EXPECT_EQ(formatErrorOf([&] { readAASippM(folder); }), folder + ": is a directory, not a file");
    if (std::filesystem::exists("/dev/zero"))
    {
        EXPECT_EQ(formatErrorOf([] { readPlanJson("/dev/zero"); }),
                  "/dev/zero: is not a regular file (a device, a pipe or a socket)");
        EXPECT_EQ(formatErrorOf([] { readMovingAiMap("/dev/zero"); }),
                  "/dev/zero: is not a regular file (a device, a pipe or a socket)");
    }
    // A sparse file: its size is what counts, nothing is read.
    const std::string huge = dir.path("huge.json");
    std::ofstream(huge).close();
    std::filesystem::resize_file(huge, (std::uintmax_t{64} << 20) + 1);
    EXPECT_EQ(formatErrorOf([&] { readPlanJson(huge); }),
              huge + ": the file has 67108865 bytes, more than the 64 MiB the readers accept");
}

// A UTF-8 byte-order mark is skipped by every format; a UTF-16 one is refused by every format.
TEST(FileReadingTest, AByteOrderMarkIsHandledAlikeInEveryFormat)
{
    TempDir dir;
    const std::string bom = "\xEF\xBB\xBF";
    const std::string map = "type octile\nheight 1\nwidth 2\nmap\n.@\n";
    EXPECT_EQ(readMovingAiMap(dir.write("bom.map", bom + map)).numCells(), 2u);
    const std::string xml = "<?xml version=\"1.0\" ?>\n<root><map><grid width=\"2\" height=\"1\"><row>0 1</row></grid></map></root>\n";
    EXPECT_EQ(readAASippMMap(dir.write("bom.xml", bom + xml)).numCells(), 2u);
    const std::string plan = R"({"format": "ompl_aatsipp.plan", "version": 1, "waypoints": [{"t": 0, "x": 0.5, "y": 0.5, "yaw": 0}]})";
    EXPECT_EQ(readPlanJson(dir.write("bom.json", bom + plan)).plan.waypoints.size(), 1u);
    const std::string utf16 = "\xFF\xFE";
    for (const std::string name : {"utf16.map", "utf16.xml", "utf16.json"})
    {
        const std::string path = dir.write(name, utf16 + std::string("t\0y\0", 4));
        const std::string expected = path + ": the file starts with a UTF-16 or UTF-32 byte-order mark; save it as UTF-8";
        if (name == "utf16.map")
            EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), expected);
        else if (name == "utf16.xml")
            EXPECT_EQ(formatErrorOf([&] { readAASippMMap(path); }), expected);
        else
            EXPECT_EQ(formatErrorOf([&] { readPlanJson(path); }), expected);
    }
}
