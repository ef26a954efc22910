#ifndef OMPL_AATSIPP_SRC_MOVE_CACHE_H
#define OMPL_AATSIPP_SRC_MOVE_CACHE_H

// Private to the library (not installed): the search's query for a move between two cells, the
// earliest safe departure, answered from a window of time kept per move.

#include <cstdint>
#include <vector>

#include "CollisionRoots.h"
#include "ObstacleIndex.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/detail/FlatKeyMap.h"

namespace ompl_aatsipp::detail
{
    /**
     * Per move between two cells, the unsafe departures found in an examined span of time,
     * grown as queries need (SafeIntervalTable::earliestSafeDeparture(Cell, Cell, lo, hi)).
     * Keeps a reference to the index, whose additions must be followed by clear().
     */
    class MoveCache
    {
    public:
        explicit MoveCache(const ObstacleIndex &index) : index_(index) {}

        /** Earliest safe departure in [lo, hi] from the centre of `from` to that of `to`; +inf if none. */
        double earliestSafeDeparture(Cell from, Cell to, double lo, double hi);
        /** Forgets every move's span (the obstacles changed). */
        void clear() { windowIndex_.clear(); }
        bool empty() const { return windowIndex_.size() == 0; }

    private:
        struct EdgeWindow
        {
            double A = 1.0, B = 0.0;  // examined span of time (empty while A > B)
            std::vector<Interval> unsafe;
        };
        /**
         * earliestSafeDeparture's spans, per move: the move's index in a pool of windows whose
         * lists keep their capacity, emptied at once (an addition clears it, once per robot in a
         * prioritized run).
         */
        EdgeWindow &window(std::uint64_t key);
        /** True when departing at tau on move m clears every obstacle by a margin (uniform motion within 1e6 s of time 0 only). */
        bool departsClear(Cell from, Cell to, const RobotMove &m, double tau) const;
        /** Whether departsClear has answered often enough lately to be tried first. */
        bool worthTryingClear();

        const ObstacleIndex &index_;
        std::uint32_t clearCalls_ = 0, clearTries_ = 0, clearHits_ = 0;
        FlatKeyMap<std::uint32_t> windowIndex_;
        std::vector<EdgeWindow> windowPool_;
    };
}

#endif
