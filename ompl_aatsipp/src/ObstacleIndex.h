#ifndef OMPL_AATSIPP_SRC_OBSTACLE_INDEX_H
#define OMPL_AATSIPP_SRC_OBSTACLE_INDEX_H

// Private to the library (not installed): the space-time index of the obstacles' sections,
// bucketed by the cells they come near, and the whole-timeline queries it answers.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "CollisionRoots.h"
#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp::detail
{
    /** f(x), and whether it asks to stop: an f that returns bool stops a visit by returning true. */
    template <typename F, typename T>
    bool stops(F &f, const T &x)
    {
        if constexpr (std::is_void_v<decltype(f(x))>)
        {
            f(x);
            return false;
        }
        else
            return f(x);
    }

    /**
     * A section's entry in a cell's bucket, with its time window inline for the time filter,
     * widened to floats (t0 rounded down, t1 up): a filter that keeps every section active
     * in a span, and 12 bytes instead of 24.
     */
    struct BucketEntry
    {
        float t0, t1;
        std::uint32_t section;
        static BucketEntry of(const ObstacleSection &s, std::uint32_t id) { return of(s.t0, s.t1, id); }
        static BucketEntry of(double t0, double t1, std::uint32_t id);
    };

    /**
     * One visit of the sections in which each is reported once: mark(section) is true the first
     * time (ObstacleIndex::startVisit). A local value, so a query's inner loop reaches the
     * stamps in one step rather than through the index; valid until the next visit or addition.
     */
    class SectionMarks
    {
    public:
        bool mark(std::uint32_t section) const
        {
            if (stamp_[section] == value_)
                return false;
            stamp_[section] = value_;
            return true;
        }

    private:
        friend class ObstacleIndex;
        SectionMarks(std::uint32_t *stamp, std::uint32_t value) : stamp_(stamp), value_(value) {}
        std::uint32_t *stamp_;
        std::uint32_t value_;
    };

    /**
     * The obstacles' sections (the linear pieces of their motions, with the collision distances
     * of a robot of the given radius and inflate), bucketed by the cells they come near, so a
     * query only looks at sections that can matter. The scenario's sections are sorted into
     * regions of cells when the index is built and listed per region, then per cell, the first
     * time a block of cells is asked about; sections added later go to per-cell lists. Not
     * thread-safe, not even its const queries (the lists are built and the stamps kept in them).
     */
    class ObstacleIndex
    {
    public:
        /**
         * Keeps a reference to `scenario.grid`, which must outlive it (the obstacles are copied).
         * Throws ScenarioError for a radius, speed, acceleration or inflate out of range.
         */
        ObstacleIndex(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate);

        const Grid &grid() const { return grid_; }
        const MotionTiming &timing() const { return timing_; }
        std::size_t numObstacles() const { return obstacleCount_; }
        std::size_t numSections() const { return sections_.size(); }
        const ObstacleSection &section(std::uint32_t id) const { return sections_[id]; }
        /** The sections at rest from their t0 for ever, in order. */
        const std::vector<std::uint32_t> &restingForever() const { return restingForever_; }

        /** Adds an obstacle's sections; appends to `cells` the index of every cell whose list grew. */
        void addObstacle(const DynamicObstacle &obstacle, std::vector<std::size_t> &cells);
        /** Adds a disk resting at p during [t0, t1] only; appends the cells whose list grew. */
        void addReservation(Point2 p, double radius, double t0, double t1, std::vector<std::size_t> &cells);
        /**
         * Replaces obstacle i's motion: its sections are retired (collision distances 0, so never
         * unsafe; they stay in their lists) and `obstacle`'s added as obstacle i's, as additions
         * are, with i's inflation or waiver; appends every cell whose list held a retired section
         * or grew. Throws std::out_of_range for i >= numObstacles().
         */
        void replaceObstacle(std::size_t i, const DynamicObstacle &obstacle, std::vector<std::size_t> &cells);
        /**
         * Checks the given obstacles without the inflation margin (obstacles[k] until until[k]
         * when given: its section across that time is retired and added again as two), and those
         * of `finalRestOnly` without it only where they rest after their last waypoint; empty
         * lists restore all.
         */
        void waiveInflation(const std::vector<std::size_t> &obstacles, const std::vector<std::size_t> &finalRestOnly = {},
                            const std::vector<double> &until = {});

        /** Unsafe times (open intervals, sorted, disjoint) of a robot resting at point p. */
        std::vector<Interval> unsafeAtRest(Point2 p) const;
        /** The same into `out` (its capacity reused); `inflated` false: with contact distances (Rplain). */
        void unsafeAtRest(Point2 p, std::vector<Interval> &out, bool inflated = true) const;
        /** Whether an obstacle overlaps a robot resting at p at time t (touching is no overlap). */
        bool overlapsAt(Point2 p, double t, bool inflated = true) const;
        /** Unsafe departure times (sorted, disjoint, open) from a to b (arbitrary points), over the whole timeline. */
        std::vector<Interval> unsafeDepartures(Point2 a, Point2 b) const;

        /**
         * Calls f(entry) for exactly the entries of a cell's bucket whose time window meets [A, B];
         * an f that returns bool stops the visit by returning true (then so does this).
         */
        template <typename F>
        bool forEachEntryMeeting(std::size_t idx, double A, double B, F &&f) const;
        /** Calls f(cell index) for every grid cell the closed segment [a, b] touches (until an f returning bool says true). */
        template <typename F>
        void forEachTouchedCell(Point2 a, Point2 b, F &&f) const;
        /** The same for the segment between two cell centres, from the precomputed patterns when short. */
        template <typename F>
        void forEachTouchedCell(Cell from, Cell to, F &&f) const;

        /** Starts a visit in which each section is reported once. */
        SectionMarks startVisit() const
        {
            nextStamp();
            return {stamp_.data(), stampValue_};
        }

    private:
        void nextStamp() const;
        /**
         * The entry of a section (`whole`: with the section's own window) in cell idx's list:
         * for a long move, its window cut to the times the obstacle's centre is within the
         * band's distance of the cell (of its centre, plus half the cell's diagonal), the only
         * times a robot anywhere in the cell could be touched. A long straight move passes each
         * cell in a few seconds, and time queries skip it the rest of the time.
         */
        BucketEntry cellEntry(const BucketEntry &whole, std::size_t idx) const;
        void addSection(const ObstacleSection &s, std::vector<std::size_t> &cells);
        /** Takes the retired sections (collision distances 0) out of restingForever_. */
        void dropRetiredRests();
        /** Calls f(cell index) for every cell whose bucket holds the section. */
        template <typename F>
        void forEachBucketOf(const ObstacleSection &s, F &&f) const;
        /** Calls f(entry) for every entry of a cell's bucket. */
        template <typename F>
        void forEachEntry(std::size_t idx, F &&f) const;
        /** Lists, for every cell of a block, the scenario's sections whose band holds it. */
        void buildBlockBuckets(std::size_t block) const;
        std::size_t blockOf(Cell c) const
        {
            return static_cast<std::size_t>(c.row / kBlock) * static_cast<std::size_t>(blockCols_) +
                   static_cast<std::size_t>(c.col / kBlock);
        }
        void sectionsNear(Point2 a, Point2 b, std::vector<std::uint32_t> &out) const;

        const Grid &grid_;
        double radius_;
        MotionTiming timing_;
        double inflate_;
        std::uint32_t obstacleCount_ = 0;
        std::vector<ObstacleSection> sections_;
        // Per cell, the sections whose band (forEachCellNear around the path) holds it. When the
        // index is built, the scenario's sections are only sorted, by chunks of kChunk
        // consecutive sections, into regions of kRegion x kRegion cells by a box of cells that
        // holds every band of the chunk (regionChunks_: region i's chunks at [regionChunkStart_[i],
        // regionChunkStart_[i + 1]), in order). A region's own list of sections, those whose
        // band's box (boxes_: a superset of the band, computed once, on first need) meets it, in
        // section order, is made the first time one of its blocks is built (regionSections_ from
        // regionBegin_[i] to regionEnd_[i]). The cells' own lists are made by blocks of kBlock x
        // kBlock cells, the first time one of a block's cells is asked about: the band of each
        // section of the block's region whose box meets the block is walked over the block, into
        // one of entryChunks_ (cell i's: cellCount_[i] entries from cellFirst_[i], kUnbuilt
        // before, the first cellLong_[i] of them long; a block's lists lie in one chunk, and
        // chunks never move, so no list is copied as more blocks are built). A query touches a
        // few hundred of the cells, in a few dozen blocks of a fraction of the regions. Later
        // additions go to extra_.
        static constexpr int kBlock = 4;
        static constexpr int kRegion = 8;
        static_assert(kRegion % kBlock == 0, "a block lies in one region");
        static constexpr std::uint32_t kChunk = 4;
        static constexpr std::uint32_t kUnbuilt = 0xffffffffu;
        /** Cells [c0, c1] x [r0, r1] of the grid (empty when c0 > c1 or r0 > r1). */
        struct CellBox
        {
            int c0, c1, r0, r1;
            /** True when the box is not empty and shares a cell with [col0, col1] x [row0, row1]. */
            bool meets(int col0, int col1, int row0, int row1) const
            {
                return c0 <= c1 && r0 <= r1 && c1 >= col0 && c0 <= col1 && r1 >= row0 && r0 <= row1;
            }
        };
        /** The grid cells of the box around a section's band: every cell CellBand gives it is in. */
        CellBox bandBox(const ObstacleSection &s) const;
        /** Sections [first, last) of chunk `chunk`. */
        std::pair<std::uint32_t, std::uint32_t> chunkSections(std::uint32_t chunk) const
        {
            const std::uint32_t first = chunk * kChunk;
            return {first, std::min(first + kChunk, scenarioSections_)};
        }
        /** Calls f(region index) for every region the box meets. */
        template <typename F>
        void forEachRegion(CellBox box, F &&f) const;
        /** The extent of a chunk's paths (both ends of each section) and its largest band distance. */
        struct ChunkBounds
        {
            double xmin = std::numeric_limits<double>::infinity(), xmax = -std::numeric_limits<double>::infinity();
            double ymin = std::numeric_limits<double>::infinity(), ymax = -std::numeric_limits<double>::infinity();
            double range = 0.0;
            void add(Point2 a, Point2 e, double r);
        };
        /** The grid cells of a box around the bands of a chunk's sections (each band's box is in it). */
        CellBox chunkBox(const ChunkBounds &b) const;
        /** Calls f(section, its end point) for each section of an obstacle's timeline, numbered as the next obstacle. */
        template <typename F>
        void forEachSectionOf(const DynamicObstacle &o, F &&f);
        /** Lists the sections of region `region` (once): those of its chunks whose box meets it. */
        void buildRegion(std::size_t region) const;
        int blockCols_ = 0, regionCols_ = 0;
        std::uint32_t scenarioSections_ = 0;  // sections [0, scenarioSections_) are the scenario's
        std::vector<std::uint32_t> regionChunkStart_, regionChunks_;
        mutable std::vector<CellBox> boxes_;       // of the scenario's sections, by section, valid where boxKnown_
        mutable std::vector<std::uint8_t> boxKnown_;
        mutable std::vector<std::uint32_t> regionBegin_, regionEnd_, regionSections_;  // regionBegin_ = kUnbuilt before
        mutable std::vector<const BucketEntry *> cellFirst_;
        mutable std::vector<std::uint32_t> cellCount_;
        mutable std::vector<std::pair<std::uint32_t, std::uint32_t>> blockScratch_;  // (cell in block, entry in blockEntries_)
        mutable std::vector<BucketEntry> blockEntries_;                              // the block's sections, whole
        static constexpr std::size_t kEntryChunk = 4096;  // entries (48 KB); a larger block gets a chunk of its own
        mutable std::vector<std::unique_ptr<BucketEntry[]>> entryChunks_;
        mutable std::size_t chunkUsed_ = 0, chunkSize_ = 0;  // of the last chunk
        mutable std::vector<std::uint32_t> cellLong_;
        // Every cell list holds its long entries (time windows longer than kShortSpan: long
        // rests, parked obstacles) first, by decreasing end, then the short ones sorted
        // by t0, so a query for a span of time [A, B] reads the long entries until the first that
        // ends before A, binary-searches the first short entry that
        // can still be active at A (t0 >= A - kShortSpan) and stops at the first one beginning
        // after B: a few entries instead of every section that ever passes the cell. Lists of
        // the scenario's sections up to kUnsortedList entries are left in section order and read
        // whole, as if all long.
        static constexpr double kShortSpan = 4.0;  // s
        static constexpr std::ptrdiff_t kUnsortedList = 64;
        static bool isLong(const BucketEntry &e);
        static bool startsBefore(const BucketEntry &x, const BucketEntry &y);  // the order of the short entries
        static bool endsAfter(const BucketEntry &x, const BucketEntry &y);     // the order of the long ones
        /** Sorts a cell list as described above; returns its number of long entries. */
        static std::uint32_t arrange(BucketEntry *begin, BucketEntry *end);
        template <typename F>
        static bool visitMeeting(const BucketEntry *begin, std::uint32_t longs, std::uint32_t count, double A, double B, F &&f);
        struct ExtraList
        {
            std::vector<BucketEntry> entries;  // arranged as the cell lists
            std::uint32_t longs = 0;
        };
        std::vector<ExtraList> extra_;
        // Cells a move between two cell centres touches, as (dcol, drow) offsets from its start,
        // for every offset up to kPatternReach in each axis (the neighbourhoods and short shortcuts).
        static constexpr int kPatternReach = 3;
        using Patterns = std::vector<std::vector<std::pair<int, int>>>;
        static std::shared_ptr<const Patterns> touchPatterns(double cellSize);
        std::shared_ptr<const Patterns> patterns_;
        mutable std::vector<std::uint32_t> stamp_;
        mutable std::vector<std::uint32_t> scratch_;  // sections near the query, reused to avoid allocations
        mutable std::uint32_t stampValue_ = 0;
        std::vector<std::uint32_t> restingForever_;
        /** Appends a section (bulk or not): the one place sections_ grows. */
        void pushSection(const ObstacleSection &s)
        {
            if (restsForEver(s))
                restingForever_.push_back(static_cast<std::uint32_t>(sections_.size()));
            sections_.push_back(s);
        }
    };

    template <typename F>
    bool ObstacleIndex::visitMeeting(const BucketEntry *begin, std::uint32_t longs, std::uint32_t count, double A, double B, F &&f)
    {
        // The long entries of a list with short ones end in decreasing order (arrange): they stop
        // at the first that ends before A. A list of long entries only is read whole: those of
        // up to kUnsortedList entries are in no order.
        if (longs == count)
        {
            for (const BucketEntry *e = begin, *end = begin + count; e < end; ++e)
                if (!(e->t1 < A || e->t0 > B) && stops(f, *e))
                    return true;
            return false;
        }
        for (const BucketEntry *e = begin, *end = begin + longs; e < end && !(e->t1 < A); ++e)
            if (!(e->t0 > B) && stops(f, *e))
                return true;
        // A short entry beginning before A - kShortSpan has ended before A (the margin covers
        // the rounding of the span's difference).
        const BucketEntry *end = begin + count;
        const double from = A - (kShortSpan + 1e-3);
        // The first short entry with t0 >= from, by a binary search without branches on the
        // entries (a conditional move each step): the lists are long and the steps unpredictable.
        const BucketEntry *e = begin + longs;
        std::uint32_t n = count - longs;
        while (n > 1)
        {
            const std::uint32_t half = n / 2;
            e = static_cast<double>(e[half].t0) < from ? e + half : e;
            n -= half;
        }
        if (n == 1 && static_cast<double>(e->t0) < from)
            ++e;
        for (; e < end && !(e->t0 > B); ++e)
            if (!(e->t1 < A) && stops(f, *e))
                return true;
        return false;
    }

    template <typename F>
    bool ObstacleIndex::forEachEntryMeeting(std::size_t idx, double A, double B, F &&f) const
    {
        if (cellCount_[idx] == kUnbuilt)
            buildBlockBuckets(blockOf(grid_.cellOf(idx)));
        if (visitMeeting(cellFirst_[idx], cellLong_[idx], cellCount_[idx], A, B, f))
            return true;
        if (extra_.empty())
            return false;
        const ExtraList &x = extra_[idx];
        return visitMeeting(x.entries.data(), x.longs, static_cast<std::uint32_t>(x.entries.size()), A, B, f);
    }

    template <typename F>
    void ObstacleIndex::forEachTouchedCell(Point2 a, Point2 b, F &&f) const
    {
        // Any point of the robot's path lies in a cell the segment touches; a section that comes
        // within R of that point is registered in that cell.
        forEachCellNear(grid_, a, b, 0.0, [&](Cell c) {
            return grid_.contains(c) && segmentBoxDistance2(a, b, grid_.cellMin(c), cellMax(grid_, c)) <= 1e-18 &&
                   stops(f, grid_.index(c));
        });
    }

    template <typename F>
    void ObstacleIndex::forEachTouchedCell(Cell from, Cell to, F &&f) const
    {
        const int dc = to.col - from.col, dr = to.row - from.row;
        if (std::abs(dc) > kPatternReach || std::abs(dr) > kPatternReach)
            return forEachTouchedCell(grid_.center(from), grid_.center(to), f);
        const int n = 2 * kPatternReach + 1;
        for (const auto &[oc, orow] : (*patterns_)[static_cast<std::size_t>((dc + kPatternReach) * n + dr + kPatternReach)])
        {
            const Cell c{from.col + oc, from.row + orow};
            if (grid_.contains(c) && stops(f, grid_.index(c)))
                return;
        }
    }
}

#endif
