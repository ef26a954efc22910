#include <gtest/gtest.h>

#include "TempDir.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MovingAi.h"

using namespace ompl_aatsipp;
using namespace ompl_aatsipp::io;

TEST(MovingAiTest, ReadsEveryTerrainCharacter)
{
    TempDir dir;
    const std::string path = dir.write("small.map", "type octile\nheight 2\nwidth 7\nmap\n.GS@OTW\n@......\n");
    const Grid g = readMovingAiMap(path, 0.5);
    EXPECT_EQ(g.width(), 7);
    EXPECT_EQ(g.height(), 2);
    EXPECT_EQ(g.cellSize(), 0.5);
    EXPECT_EQ(g.numBlocked(), 5u);
    for (int c = 0; c < 3; ++c)
        EXPECT_FALSE(g.isBlocked({c, 0})) << c;
    for (int c = 3; c < 7; ++c)
        EXPECT_TRUE(g.isBlocked({c, 0})) << c;
    EXPECT_TRUE(g.isBlocked({0, 1}));
}

TEST(MovingAiTest, AcceptsWidthBeforeHeightCrLfAndTrailingBlankLines)
{
    TempDir dir;
    const std::string path = dir.write("crlf.map", "type octile\r\nwidth 3\r\nheight 1\r\nmap\r\n.@.\r\n\r\n");
    const Grid g = readMovingAiMap(path);
    EXPECT_EQ(g.width(), 3);
    EXPECT_EQ(g.height(), 1);
    EXPECT_TRUE(g.isBlocked({1, 0}));
}

TEST(MovingAiTest, WarehouseRoundTrip)
{
    const Grid warehouse = readAASippMMap(dataPath("warehouse-70x46.xml"));
    TempDir dir;
    const std::string path = dir.path("warehouse.map");
    writeMovingAiMap(path, warehouse);
    const Grid back = readMovingAiMap(path);
    ASSERT_EQ(back.width(), 70);
    ASSERT_EQ(back.height(), 46);
    EXPECT_EQ(back.numBlocked(), 400u);
    for (std::size_t i = 0; i < warehouse.numCells(); ++i)
        EXPECT_EQ(back.isBlocked(back.cellOf(i)), warehouse.isBlocked(warehouse.cellOf(i)));
}

TEST(MovingAiErrorTest, BadCharacterNamesLineAndColumn)
{
    TempDir dir;
    const std::string path = dir.write("bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }),
              path + ":6:2: character 'x' is not a MovingAI terrain ('.', 'G', 'S' free; '@', 'O', 'T', 'W' blocked)");
}

TEST(MovingAiErrorTest, WrongRowCount)
{
    TempDir dir;
    std::string path = dir.write("short.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":2: height = 3 but 2 map rows follow");
    path = dir.write("long.map", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":6: more map rows than height = 1");
}

TEST(MovingAiErrorTest, WrongRowLength)
{
    TempDir dir;
    const std::string path = dir.write("ragged.map", "type octile\nheight 2\nwidth 3\nmap\n...\n....\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":6: row 1 has 4 characters, expected width = 3");
}

TEST(MovingAiErrorTest, BadHeader)
{
    TempDir dir;
    std::string path = dir.write("a.map", "type square\nheight 1\nwidth 1\nmap\n.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":1: expected 'type octile', got 'type square'");
    path = dir.write("b.map", "type octile\nheight -4\nwidth 1\nmap\n.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":2: 'height' = '-4' is not a positive integer");
    path = dir.write("c.map", "type octile\nheight 1\ndepth 1\nmap\n.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }),
              path + ":3: expected 'height <rows>', 'width <columns>' or 'map', got 'depth 1'");
    path = dir.write("d.map", "type octile\nheight 1\nwidth 1\n.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }),
              path + ":4: expected 'height <rows>', 'width <columns>' or 'map', got '.'");
    path = dir.write("e.map", "type octile\nheight 1\nwidth 1\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }),
              path + ":3: no 'map' line: the header must end with 'map' before the rows");
    path = dir.write("f.map", "type octile\nheight 1\nmap\n.\n");
    EXPECT_EQ(formatErrorOf([&] { readMovingAiMap(path); }), path + ":3: the header has no 'width' line");
}
