// Splitting a runner's grid of work over N independent processes (--shard I/N), and the files a
// shard leaves beside its outputs so that a merge (--merge DIR...) can rebuild exactly what one
// unsharded run writes (docs/cluster.md).
#ifndef OMPL_AATSIPP_BENCHMARKS_SHARD_H
#define OMPL_AATSIPP_BENCHMARKS_SHARD_H

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_aatsipp::bench
{
    /** @brief Shard `index` of `count`: it owns the grid units u with u % count == index. */
    struct Shard
    {
        std::size_t index = 0, count = 1;

        bool owns(std::size_t unit) const { return unit % count == index; }
        /** @brief "I/N". */
        std::string text() const;
    };

    /**
     * @brief Parses "I/N" (two non-negative integers, I < N). Throws std::invalid_argument
     * naming the option and the value: "--shard: '4/4': I must be below N".
     */
    Shard parseShard(const std::string &text);

    /** @brief The record file of a shard, in its output folder. */
    inline constexpr const char *kShardRecords = "shard-records.tsv";

    /**
     * @brief Writes `records` (what the merge needs, one tab-separated record a line) to
     * DIR/shard-records.tsv (DIR made when missing) after a header naming the runner, the shard and `gridKey`, the
     * options that define the grid. Atomic; throws io::WriteError naming the file.
     */
    void writeShardRecords(const std::string &dir, const std::string &runner, const Shard &shard, const std::string &gridKey,
                           const std::string &records);

    /** @brief One record line of one shard, split at tabs; `where` is "FILE:LINE" for error messages. */
    struct ShardRecord
    {
        std::vector<std::string> fields;
        std::string where;
        std::string dir;  ///< the shard's folder
    };

    /**
     * @brief Reads the records of the shards in `dirs`. Throws std::invalid_argument naming the
     * folder or file unless they are shards 0 .. N-1 of one N, each once, written by `runner`
     * with the same `gridKey`. Records come shard after shard, in the order of their index.
     */
    std::vector<ShardRecord> readShardRecords(const std::vector<std::string> &dirs, const std::string &runner,
                                              const std::string &gridKey);

    /** @brief A double that reads back to the same value ("%.17g"). */
    std::string exact(double v);
    /** @brief The field as a double / unsigned integer; throws std::invalid_argument naming r.where. */
    double toDouble(const ShardRecord &r, std::size_t field);
    std::size_t toSize(const ShardRecord &r, std::size_t field);
    /** @brief Throws std::invalid_argument naming r.where unless the record has `n` fields. */
    void requireFields(const ShardRecord &r, std::size_t n);

    /** @brief Tabs, newlines and backslashes escaped, so that text fits in one field. */
    std::string escapeField(const std::string &text);
    std::string unescapeField(const std::string &text);
}

#endif
