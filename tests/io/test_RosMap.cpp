#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "TempDir.h"
#include "ompl_aatsipp/PlanScenario.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/LoadScenario.h"
#include "ompl_aatsipp/io/MapFile.h"
#include "ompl_aatsipp/io/RosMap.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

namespace
{
    /** An 8-bit P5 image of the given rows (row 0 at the top). */
    std::string p5(const std::vector<std::vector<int>> &rows)
    {
        std::string s = "P5\n" + std::to_string(rows[0].size()) + " " + std::to_string(rows.size()) + "\n255\n";
        for (const auto &row : rows)
            for (int v : row)
                s += static_cast<char>(static_cast<unsigned char>(v));
        return s;
    }

    std::string yaml(const std::string &image, const std::string &extra = "", double resolution = 1.0,
                     const std::string &origin = "[0.0, 0.0, 0.0]")
    {
        return "image: " + image + "\nresolution: " + std::to_string(resolution) + "\norigin: " + origin +
               "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
    }

    /** The grid as rows of '.' and '@'. */
    std::vector<std::string> rowsOf(const Grid &g)
    {
        std::vector<std::string> rows;
        for (int r = 0; r < g.height(); ++r)
        {
            std::string row;
            for (int c = 0; c < g.width(); ++c)
                row += g.isBlocked({c, r}) ? '@' : '.';
            rows.push_back(row);
        }
        return rows;
    }

    std::string messageOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const FormatError &e)
        {
            return e.what();
        }
        return "(accepted)";
    }

    using Rows = std::vector<std::string>;
}

TEST(RosMapTest, TrinaryModeBlocksOccupiedAndUnknownPixels)
{
    TempDir dir;
    // 0: occupied (p = 1); 254: free (p = 0.004); 205: unknown (p = 0.196078 is not below 0.196).
    dir.write("m.pgm", p5({{254, 0, 205}, {254, 254, 0}}));
    const RosMap map = readRosMap(dir.write("m.yaml", yaml("m.pgm")));
    EXPECT_EQ(map.grid.width(), 3);
    EXPECT_EQ(map.grid.height(), 2);
    EXPECT_EQ(map.grid.cellSize(), 1.0);
    EXPECT_EQ(rowsOf(map.grid), (Rows{".@@", "..@"}));  // image row 0 is the grid's row 0, the top (max y)
    EXPECT_EQ(map.yaml.mode, RosMapMode::Trinary);
    EXPECT_EQ(map.pixelsPerCell, 1);
}

TEST(RosMapTest, ThresholdsDecideBetweenFreeAndUnknown)
{
    TempDir dir;
    // p = (255 - 200) / 255 = 0.2157: free below a free_thresh of 0.25, unknown above 0.196.
    dir.write("m.pgm", p5({{200, 254}}));
    EXPECT_EQ(rowsOf(readRosMap(dir.write("a.yaml", yaml("m.pgm"))).grid), (Rows{"@."}));
    const std::string loose = "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.9\nfree_thresh: 0.25\n";
    EXPECT_EQ(rowsOf(readRosMap(dir.write("b.yaml", loose)).grid), (Rows{".."}));
    // p = 0.2157 exceeds an occupied_thresh of 0.2: occupied, still blocked.
    const std::string tight = "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.1\n";
    EXPECT_EQ(rowsOf(readRosMap(dir.write("c.yaml", tight)).grid), (Rows{"@."}));
}

TEST(RosMapTest, NegateMakesBlackFreeAndWhiteOccupied)
{
    TempDir dir;
    dir.write("m.pgm", p5({{0, 255, 10}}));
    const std::string text = "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    const RosMap map = readRosMap(dir.write("m.yaml", text));
    EXPECT_TRUE(map.yaml.negate);
    EXPECT_EQ(rowsOf(map.grid), (Rows{".@."}));
    EXPECT_EQ(rowsOf(readRosMap(dir.write("plain.yaml", yaml("m.pgm"))).grid), (Rows{"@.@"}));
    const std::string asBool = "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: true\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    EXPECT_EQ(rowsOf(readRosMap(dir.write("bool.yaml", asBool)).grid), (Rows{".@."}));
}

TEST(RosMapTest, ScaleModeIsFreeWhereMapServerPublishesZero)
{
    TempDir dir;
    // 204: p = 0.2, 99 * (0.2 - 0.196) / (0.65 - 0.196) = 0.87 -> 0, free in scale mode but
    // unknown in trinary mode. 150: p = 0.41 -> 46, blocked. 254 free, 0 occupied.
    dir.write("m.pgm", p5({{204, 150, 254, 0}}));
    const RosMap scale = readRosMap(dir.write("s.yaml", yaml("m.pgm", "mode: scale\n")));
    EXPECT_EQ(scale.yaml.mode, RosMapMode::Scale);
    EXPECT_EQ(rowsOf(scale.grid), (Rows{".@.@"}));
    EXPECT_EQ(rowsOf(readRosMap(dir.write("t.yaml", yaml("m.pgm", "mode: trinary\n"))).grid), (Rows{"@@.@"}));
}

TEST(RosMapTest, RawModeIsFreeOnlyForZero)
{
    TempDir dir;
    // Raw values: 0 free, 1..100 a probability, 255 unknown (-1 as a signed byte).
    dir.write("m.pgm", p5({{0, 1, 100, 255}}));
    const RosMap raw = readRosMap(dir.write("r.yaml", yaml("m.pgm", "mode: raw\n")));
    EXPECT_EQ(raw.yaml.mode, RosMapMode::Raw);
    EXPECT_EQ(rowsOf(raw.grid), (Rows{".@@@"}));
    // map_server negates before the raw value is taken: 255 becomes 0.
    const std::string negated = "image: m.pgm\nmode: raw\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    EXPECT_EQ(rowsOf(readRosMap(dir.write("n.yaml", negated)).grid), (Rows{"@@@."}));
}

TEST(RosMapTest, ReadsAsciiPgmWithCommentsAndOtherMaxvals)
{
    TempDir dir;
    // maxval 15: samples scale to 0..255 (15 -> 255 free, 0 occupied, 12 -> 204 unknown).
    dir.write("a.pgm", "P2\n# written by hand\n3 2\n# maxval\n15\n15 0 12\n15 15\n15\n");
    EXPECT_EQ(rowsOf(readRosMap(dir.write("a.yaml", yaml("a.pgm"))).grid), (Rows{".@@", "..."}));
    // 16-bit P5, big-endian samples.
    dir.write("b.pgm", std::string("P5 2 1 65535\n") + std::string("\xff\xff\x00\x00", 4));
    EXPECT_EQ(rowsOf(readRosMap(dir.write("b.yaml", yaml("b.pgm"))).grid), (Rows{".@"}));
}

TEST(RosMapTest, KeepsTheOriginAndTheImagePathRelativeToTheYamlFolder)
{
    TempDir dir;
    std::filesystem::create_directories(dir.path("maps/img"));
    dir.write("maps/img/m.pgm", p5({{254, 0}}));
    const RosMap map = readRosMap(dir.write("maps/m.yaml", yaml("img/m.pgm", "", 1.0, "[-12.5, 3.25, 0.0]")));
    EXPECT_EQ(map.yaml.origin.x, -12.5);
    EXPECT_EQ(map.yaml.origin.y, 3.25);
    EXPECT_EQ(map.yaml.image, "img/m.pgm");
    EXPECT_EQ(rowsOf(map.grid), (Rows{".@"}));
    // An absolute image path is taken as it is.
    EXPECT_EQ(rowsOf(readRosMap(dir.write("abs.yaml", yaml(dir.path("maps/img/m.pgm")))).grid), (Rows{".@"}));
}

TEST(RosMapTest, AFinerResolutionIsResampledConservatively)
{
    TempDir dir;
    // 8 x 5 pixels of 0.25 m: 2 x 2 cells of 1 m counted from the lower-left pixel. The top row
    // of cells covers only one pixel row of the image: the rest is not known free.
    std::vector<std::vector<int>> px(5, std::vector<int>(8, 254));
    px[3][5] = 0;  // one occupied pixel blocks the lower-right cell
    dir.write("m.pgm", p5(px));
    const RosMap map = readRosMap(dir.write("m.yaml", yaml("m.pgm", "", 0.25)));
    EXPECT_EQ(map.pixelsPerCell, 4);
    EXPECT_EQ(map.imageWidth, 8);
    EXPECT_EQ(map.imageHeight, 5);
    EXPECT_EQ(rowsOf(map.grid), (Rows{"@@", ".@"}));
    // The same image with 2 m cells: one cell, blocked; with 0.5 m cells: 4 x 3 cells.
    EXPECT_EQ(rowsOf(readRosMap(dir.path("m.yaml"), 2.0).grid), (Rows{"@"}));
    EXPECT_EQ(rowsOf(readRosMap(dir.path("m.yaml"), 0.5).grid), (Rows{"@@@@", "....", "..@."}));
    // 0.05 m, the usual resolution of a ROS map, is 20 pixels per metre despite its binary rounding.
    std::vector<std::vector<int>> fine(40, std::vector<int>(20, 254));
    dir.write("fine.pgm", p5(fine));
    const RosMap f = readRosMap(dir.write("fine.yaml", yaml("fine.pgm", "", 0.05)));
    EXPECT_EQ(f.pixelsPerCell, 20);
    EXPECT_EQ(rowsOf(f.grid), (Rows{".", "."}));
}

TEST(RosMapTest, RefusesAResolutionThatDoesNotFitTheCells)
{
    TempDir dir;
    dir.write("m.pgm", p5({{254}}));
    const std::string coarse = dir.write("coarse.yaml", yaml("m.pgm", "", 2.0));
    EXPECT_EQ(messageOf([&] { readRosMap(coarse); }),
              coarse + ":2: 'resolution' = 2 m does not fit the grid's 1 m cells: it must be 1 or 1/k for a whole k "
                       "(each cell then covers k x k pixels); a coarser image would have to invent cells");
    const std::string odd = dir.write("odd.yaml", yaml("m.pgm", "", 0.3));
    EXPECT_EQ(messageOf([&] { readRosMap(odd); }),
              odd + ":2: 'resolution' = 0.3 m does not fit the grid's 1 m cells: it must be 1 or 1/k for a whole k "
                    "(each cell then covers k x k pixels); resample the image first");
}

TEST(RosMapTest, RefusesNotANumberAndInfinity)
{
    TempDir dir;
    dir.write("m.pgm", p5({{254}}));
    const std::string nan = dir.write("nan.yaml", "image: m.pgm\nresolution: nan\norigin: [0, 0, 0]\nnegate: 0\n"
                                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_EQ(messageOf([&] { readRosMap(nan); }), nan + ":2: 'resolution' = 'nan' is not a finite number");
    const std::string yamlNan = dir.write("ynan.yaml", "image: m.pgm\nresolution: 1\norigin: [.nan, 0, 0]\nnegate: 0\n"
                                                       "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_EQ(messageOf([&] { readRosMap(yamlNan); }), yamlNan + ":3: 'origin.x' = '.nan' is not a finite number");
}

TEST(RosMapTest, WarehouseRoundTripGivesTheSameGridAndTheSamePlan)
{
    TempDir dir;
    const Scenario original = loadScenario(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-demo.json");
    const Grid warehouse = readAASippMMap(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml");
    EXPECT_EQ(rowsOf(warehouse), rowsOf(original.grid));

    const std::string path = dir.path("warehouse.yaml");
    writeRosMap(path, warehouse, {-3.5, 2.0});
    EXPECT_TRUE(std::filesystem::exists(dir.path("warehouse.pgm")));
    const RosMap back = readRosMap(path);
    EXPECT_EQ(back.grid.width(), 70);
    EXPECT_EQ(back.grid.height(), 46);
    EXPECT_EQ(back.grid.cellSize(), warehouse.cellSize());
    EXPECT_EQ(rowsOf(back.grid), rowsOf(warehouse));
    EXPECT_EQ(back.yaml.origin.x, -3.5);
    EXPECT_EQ(back.yaml.origin.y, 2.0);
    EXPECT_EQ(back.grid.numBlocked(), warehouse.numBlocked());

    // The warehouse is symmetric top to bottom and left to right: a marked corner shows that
    // neither the writer nor the reader mirrors it.
    Grid marked = warehouse;
    marked.setBlocked({0, 0}, true);
    marked.setBlocked({69, 44}, true);
    writeRosMap(dir.path("marked.yaml"), marked);
    EXPECT_EQ(rowsOf(readRosMap(dir.path("marked.yaml")).grid), rowsOf(marked));

    // The same query on the round-tripped map plans the same path at the same times.
    auto onOriginal = std::make_shared<Scenario>(original);
    auto onRoundTrip = std::make_shared<Scenario>(original);
    onRoundTrip->grid = readMapFile(path);
    const PlanOutcome a = planScenario(onOriginal);
    const PlanOutcome b = planScenario(onRoundTrip);
    ASSERT_TRUE(a.plan.has_value());
    ASSERT_TRUE(b.plan.has_value());
    ASSERT_EQ(a.plan->waypoints.size(), b.plan->waypoints.size());
    for (std::size_t i = 0; i < a.plan->waypoints.size(); ++i)
    {
        EXPECT_EQ(a.plan->waypoints[i].t, b.plan->waypoints[i].t) << i;
        EXPECT_EQ(a.plan->waypoints[i].x, b.plan->waypoints[i].x) << i;
        EXPECT_EQ(a.plan->waypoints[i].y, b.plan->waypoints[i].y) << i;
        EXPECT_EQ(a.plan->waypoints[i].yaw, b.plan->waypoints[i].yaw) << i;
    }
    EXPECT_EQ(a.expansions, b.expansions);
}

// tests/io/rosmap/warehouse.yaml: the warehouse drawn at 0.5 m per pixel, as a user's saved map
// would be; the command-line tests plan on it.
TEST(RosMapTest, TheBundledHalfMetreWarehouseIsTheWarehouse)
{
    const RosMap map = readRosMap(std::string(OMPL_AATSIPP_ROS_MAP_DIR) + "/warehouse.yaml");
    EXPECT_EQ(map.pixelsPerCell, 2);
    EXPECT_EQ(map.imageWidth, 140);
    EXPECT_EQ(map.imageHeight, 92);
    EXPECT_EQ(map.yaml.origin.x, -35.0);
    EXPECT_EQ(map.yaml.origin.y, -23.0);
    EXPECT_EQ(rowsOf(map.grid), rowsOf(readAASippMMap(std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml")));
}

TEST(RosMapTest, TheWriterWritesMapSaversLayout)
{
    TempDir dir;
    Grid g(3, 2, 0.5);
    g.setBlocked({1, 0}, true);
    writeRosMap(dir.path("out.yaml"), g);
    std::ifstream in(dir.path("out.yaml"));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "image: out.pgm\nmode: trinary\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    std::ifstream img(dir.path("out.pgm"), std::ios::binary);
    const std::string pgm((std::istreambuf_iterator<char>(img)), std::istreambuf_iterator<char>());
    EXPECT_EQ(pgm, std::string("P5\n3 2\n255\n\xfe\x00\xfe\xfe\xfe\xfe", 17));
    EXPECT_EQ(rowsOf(readRosMap(dir.path("out.yaml"), 0.5).grid), (Rows{".@.", "..."}));
}

TEST(RosMapTest, AScenarioAndASplitInstanceTakeARosMap)
{
    TempDir dir;
    dir.write("m.pgm", p5({{254, 254, 254, 254}, {254, 0, 0, 254}, {254, 254, 254, 254}}));
    dir.write("m.yaml", yaml("m.pgm"));
    const std::string json = dir.write(
        "s.json", R"({"format": "ompl_aatsipp.scenario", "version": 1, "grid": {"map": "m.yaml"},
                      "robot": {"radius": 0.3, "moveSpeed": 1, "rotationSpeed": 3.14, "start": {"col": 0, "row": 0},
                                "goal": {"col": 3, "row": 2}, "startHeading": 0}})");
    const Scenario s = loadScenario(json);
    EXPECT_EQ(rowsOf(s.grid), (Rows{"....", ".@@.", "...."}));
    EXPECT_EQ(s.grid.cellSize(), 1.0);

    // "cellSize" chooses the grid's cells: the 1 m pixels do not fit 0.5 m cells.
    const std::string half = dir.write("half.json", R"({"format": "ompl_aatsipp.scenario", "version": 1,
        "grid": {"map": "m.yaml", "cellSize": 0.5},
        "robot": {"radius": 0.2, "moveSpeed": 1, "rotationSpeed": 3.14, "start": {"col": 0, "row": 0},
                  "goal": {"col": 3, "row": 2}, "startHeading": 0}})");
    EXPECT_EQ(messageOf([&] { loadScenario(half); }),
              dir.path("m.yaml") + ":2: 'resolution' = 1 m does not fit the grid's 0.5 m cells: it must be 0.5 or 0.5/k "
                                   "for a whole k (each cell then covers k x k pixels); a coarser image would have to invent cells");

    const std::string task = dir.write("task.xml", R"(<?xml version="1.0"?>
<root><agents><agent start.x="0" start.y="0" goal.x="3" goal.y="2"/></agents></root>
)");
    const AASippMInstance inst = readAASippM(AASippMFiles{dir.path("m.yaml"), task, "", "", ""});
    EXPECT_EQ(rowsOf(inst.grid), (Rows{"....", ".@@.", "...."}));

    EXPECT_EQ(messageOf([&] { loadScenario(dir.path("m.yaml")); }),
              dir.path("m.yaml") + ": a ROS map_server map holds no robot or task; reference it from a JSON scenario's "
                                   "\"grid\": {\"map\": ...} or give it as --map with --task");
}
