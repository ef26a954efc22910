// --shard I/N parsing and the shard record files a merge reads (benchmarks/Shard.h).
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "Shard.h"

using namespace ompl_aatsipp::bench;

namespace
{
    std::string refusal(const std::string &text)
    {
        try
        {
            parseShard(text);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }

    std::filesystem::path freshDir(const std::string &name)
    {
        const auto dir = std::filesystem::temp_directory_path() / ("ompl_aatsipp_test_shard_" + name + "_" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir;
    }
}

TEST(Shard, ParsesIOfN)
{
    const Shard s = parseShard("2/5");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 5u);
    EXPECT_EQ(s.text(), "2/5");
    EXPECT_TRUE(parseShard("0/1").owns(7));
}

TEST(Shard, RefusesBadValuesNamingThem)
{
    EXPECT_NE(refusal("4/4").find("'4/4': I must be below N"), std::string::npos);
    EXPECT_NE(refusal("0/0").find("N must be at least 1"), std::string::npos);
    for (const char *bad : {"x", "1/", "/2", "-1/2", "1/-2", "1.5/2", "1/2/3", " 1/2", "", "1/9999999999"})
        EXPECT_NE(refusal(bad).find("is not I/N"), std::string::npos) << bad;
    EXPECT_EQ(refusal("3"), "--shard: '3' is not I/N (two whole numbers, shard I of N, 0 <= I < N)");
}

TEST(Shard, EveryUnitHasExactlyOneShard)
{
    for (std::size_t n = 1; n <= 7; ++n)
        for (std::size_t unit = 0; unit < 50; ++unit)
        {
            int owners = 0;
            for (std::size_t i = 0; i < n; ++i)
                owners += Shard{i, n}.owns(unit);
            EXPECT_EQ(owners, 1) << unit << " of " << n;
        }
}

TEST(Shard, RecordsReadBackInShardOrderAndExactly)
{
    const auto dir = freshDir("roundtrip");
    const double third = 1.0 / 3.0;
    writeShardRecords((dir / "b").string(), "runner", {1, 2}, "k=1", "x\t" + exact(third) + "\t" + escapeField("a\tb\\c\nd") + "\n");
    writeShardRecords((dir / "a").string(), "runner", {0, 2}, "k=1", "y\t7\n");
    const auto records = readShardRecords({(dir / "b").string(), (dir / "a").string()}, "runner", "k=1");
    ASSERT_EQ(records.size(), 2u);
    EXPECT_EQ(records[0].fields[0], "y");
    EXPECT_EQ(toSize(records[0], 1), 7u);
    EXPECT_EQ(records[1].fields[0], "x");
    EXPECT_EQ(toDouble(records[1], 1), third);
    EXPECT_EQ(unescapeField(records[1].fields[2]), "a\tb\\c\nd");
    EXPECT_EQ(records[1].dir, (dir / "b").string());
    EXPECT_THROW(toSize(records[1], 1), std::invalid_argument);
    EXPECT_THROW(requireFields(records[1], 4), std::invalid_argument);
    std::filesystem::remove_all(dir);
}

TEST(Shard, MergeRefusesIncompleteForeignAndRepeatedShards)
{
    const auto dir = freshDir("refusals");
    const auto message = [&](const std::vector<std::string> &dirs, const std::string &runner, const std::string &key) {
        try
        {
            readShardRecords(dirs, runner, key);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string s0 = (dir / "0").string(), s1 = (dir / "1").string(), s2 = (dir / "2").string(), other = (dir / "o").string();
    writeShardRecords(s0, "runner", {0, 3}, "k=1", "");
    writeShardRecords(s1, "runner", {1, 3}, "k=1", "");
    writeShardRecords(s2, "runner", {2, 3}, "k=2", "");
    writeShardRecords(other, "runner", {1, 2}, "k=1", "");
    EXPECT_NE(message({s0, s1}, "runner", "k=1").find("shards 2 of 3 are missing"), std::string::npos);
    EXPECT_NE(message({s0, s0}, "runner", "k=1").find("given twice"), std::string::npos);
    EXPECT_NE(message({s0, s1, s2}, "runner", "k=1").find("shard of another experiment"), std::string::npos);
    EXPECT_NE(message({s0, other}, "runner", "k=1").find("the others are of 3"), std::string::npos);
    EXPECT_NE(message({s0}, "another", "k=1").find("not another"), std::string::npos);
    EXPECT_NE(message({(dir / "none").string()}, "runner", "k=1").find("cannot read"), std::string::npos);
    EXPECT_NE(message({}, "runner", "k=1").find("no shard folders"), std::string::npos);
    std::filesystem::create_directories(dir / "bad");
    std::ofstream((dir / "bad" / kShardRecords).string()) << "not a record file\n";
    EXPECT_NE(message({(dir / "bad").string()}, "runner", "k=1").find("not a shard record file"), std::string::npos);
    std::filesystem::remove_all(dir);
}
