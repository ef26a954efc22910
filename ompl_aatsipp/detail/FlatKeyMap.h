#ifndef OMPL_AATSIPP_DETAIL_FLAT_KEY_MAP_H
#define OMPL_AATSIPP_DETAIL_FLAT_KEY_MAP_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl_aatsipp::detail
{
    /**
     * A map from 64-bit keys to small values for the planner's caches (moves between two cells,
     * lines of sight): open addressing with linear probing over a power-of-two array kept at most
     * half full, Fibonacci hashing of both 32-bit halves, and a generation count, so that clear()
     * costs nothing whatever the size and the array keeps its capacity for the next use. Cheaper
     * than std::unordered_map, which allocates a node per key and divides by a prime per lookup.
     */
    template <typename Value>
    class FlatKeyMap
    {
    public:
        /** The value of `key`, inserted as `fresh` (and `inserted` set) if absent; valid until the next insertion. */
        Value &findOrInsert(std::uint64_t key, const Value &fresh, bool &inserted)
        {
            if (2 * (size_ + 1) > slots_.size())
                grow();
            const std::size_t mask = slots_.size() - 1;
            std::size_t i = slotOf(key);
            for (; slots_[i].generation == generation_; i = (i + 1) & mask)
                if (slots_[i].key == key)
                {
                    inserted = false;
                    return slots_[i].value;
                }
            slots_[i] = {key, generation_, fresh};
            ++size_;
            inserted = true;
            return slots_[i].value;
        }

        /** Empties the map (the slots of older generations count as free). */
        void clear()
        {
            size_ = 0;
            if (++generation_ == 0)
            {
                for (Slot &slot : slots_)
                    slot.generation = 0;
                generation_ = 1;
            }
        }

        std::size_t size() const { return size_; }

    private:
        struct Slot
        {
            std::uint64_t key = 0;
            std::uint32_t generation = 0;  // in use when equal to generation_
            Value value{};
        };

        std::size_t slotOf(std::uint64_t key) const
        {
            const int bits = __builtin_ctzll(slots_.size());
            return static_cast<std::size_t>(((key ^ (key >> 32)) * 0x9E3779B97F4A7C15ull) >> (64 - bits));
        }

        /** Doubles the array (256 slots at first) and re-places the live slots. */
        void grow()
        {
            std::vector<Slot> old(std::max<std::size_t>(256, 2 * slots_.size()));
            old.swap(slots_);
            const std::size_t mask = slots_.size() - 1;
            for (const Slot &slot : old)
                if (slot.generation == generation_)
                {
                    std::size_t i = slotOf(slot.key);
                    while (slots_[i].generation == generation_)
                        i = (i + 1) & mask;
                    slots_[i] = slot;
                }
        }

        std::vector<Slot> slots_;
        std::size_t size_ = 0;
        std::uint32_t generation_ = 1;
    };
}

#endif
