// The planner's cache map (detail::FlatKeyMap) answers as std::unordered_map does, through
// growth, clear() and keys that share their hash's high bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <unordered_map>

#include "ompl_aatsipp/detail/FlatKeyMap.h"

using ompl_aatsipp::detail::FlatKeyMap;

TEST(FlatKeyMap, AgreesWithUnorderedMapThroughGrowthAndClears)
{
    std::mt19937_64 rng(7);
    FlatKeyMap<std::uint32_t> map;
    std::unordered_map<std::uint64_t, std::uint32_t> oracle;
    std::size_t clears = 0, hits = 0, largest = 0;
    for (std::uint32_t op = 0; op < 200000; ++op)
    {
        // Keys from a few thousand, as (cell, cell) pairs with small indices (like the planner's),
        // and now and then one differing from another only in its high half.
        std::uint64_t key = (rng() % 64) << 32 | (rng() % 64);
        if (rng() % 8 == 0)
            key ^= std::uint64_t{1} << (32 + rng() % 32);
        bool inserted = false;
        std::uint32_t &value = map.findOrInsert(key, op, inserted);
        const auto it = oracle.find(key);
        ASSERT_EQ(inserted, it == oracle.end()) << "op " << op << " key " << key;
        if (inserted)
            oracle.emplace(key, op);
        else
        {
            ASSERT_EQ(value, it->second) << "op " << op << " key " << key;
            ++hits;
        }
        if (rng() % 3 == 0)  // writes through the returned reference stay
        {
            value = op + 1000000u;
            oracle[key] = value;
        }
        ASSERT_EQ(map.size(), oracle.size());
        largest = std::max(largest, oracle.size());
        if (rng() % 5000 == 0)
        {
            map.clear();
            oracle.clear();
            ++clears;
            ASSERT_EQ(map.size(), 0u);
        }
    }
    EXPECT_GT(clears, 10u);
    EXPECT_GT(hits, 50000u);
    EXPECT_GT(largest, 1000u);  // grown well past the first 256 slots between clears
}
