#ifndef OMPL_AATSIPP_SAFE_INTERVALS_H
#define OMPL_AATSIPP_SAFE_INTERVALS_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/Scenario.h"
#include "ompl_aatsipp/detail/FlatKeyMap.h"

namespace ompl_aatsipp
{
    /** @brief A time interval [begin, end] in seconds; end may be +infinity. */
    struct Interval
    {
        double begin = 0.0;
        double end = std::numeric_limits<double>::infinity();
    };

    /**
     * @brief Exact safe intervals of a disk robot among the scenario's dynamic obstacles.
     *
     * The robot and obstacle i collide when their centres are closer than
     * robotRadius + radius_i + inflate (open disks: touching is safe). Obstacles move linearly
     * between waypoints, so every unsafe set is found in closed form from quadratic roots:
     * - at rest in a cell, the unsafe times are open intervals, their complement is the list of
     *   closed safe intervals of the cell (SIPP's states);
     * - for a translation from cell a to cell b at constant speed, the unsafe *departure* times
     *   are open intervals: the projection on the departure axis of the intersection of two
     *   convex sets (the obstacle section's time window and the collision ellipse) in
     *   (departure, elapsed) coordinates, whose extremes are among a few closed-form candidates.
     * Obstacle sections are bucketed by the cells they come near (sorted into regions of cells,
     * by chunks, when the table is built; listed per region, then per cell, the first time a
     * block of cells is asked about), so a query only looks at sections that can matter. Cell
     * intervals and each move's examined span are cached; the table is not thread-safe, not
     * even its const queries.
     */
    class SafeIntervalTable
    {
    public:
        /**
         * The table keeps a reference to `scenario.grid`, which must outlive it (the obstacles
         * are copied).
         * @param robotRadius m; @param moveSpeed translation speed, m/s;
         * @param inflate extra clearance (m) demanded from dynamic obstacles, the paper's delta
         */
        SafeIntervalTable(const Scenario &scenario, double robotRadius, double moveSpeed, double inflate);
        /**
         * @brief With a timing whose acceleration is > 0, translations follow the trapezoidal
         * profile: the cruise is checked exactly, each ramp conservatively as the robot being
         * anywhere on the ramp's stretch (rampDistance = v^2 / 2a long) for the ramp's duration.
         */
        SafeIntervalTable(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate);
        /** @brief Movable, not copyable: the references cellIntervals() returned stay valid across a move. */
        SafeIntervalTable(SafeIntervalTable &&) = default;
        SafeIntervalTable(const SafeIntervalTable &) = delete;
        SafeIntervalTable &operator=(const SafeIntervalTable &) = delete;

        /**
         * @brief Checks the given obstacles (indices into the scenario's list, in order of
         * addition) without the inflation margin, e.g. those already closer than the inflated
         * distance at the start, which no plan could keep away; an empty list restores all.
         */
        void waiveInflation(const std::vector<std::size_t> &obstacles);
        std::size_t numObstacles() const { return obstacleCount_; }
        const MotionTiming &timing() const { return timing_; }

        /** @brief Adds an obstacle (its collision distance uses this table's robot radius and inflate); clears caches it affects. */
        void addObstacle(const DynamicObstacle &obstacle);
        /** @brief Adds a disk resting at p during [t0, t1] only (a reservation, e.g. a robot's start before it is planned). */
        void addReservation(Point2 p, double radius, double t0, double t1);

        /** @brief Safe intervals of a cell for a robot at rest at its centre, sorted, disjoint. */
        const std::vector<Interval> &cellIntervals(Cell c);

        /**
         * @brief Unsafe departure times (sorted, disjoint, open) for a translation from the
         * centre of `from` to the centre of `to` at the move speed, over the whole timeline.
         */
        std::vector<Interval> edgeUnsafeDepartures(Cell from, Cell to) const;

        /** @brief Earliest departure in [lo, hi] that is not inside an unsafe interval; +inf if none. */
        static double earliestSafeDeparture(const std::vector<Interval> &unsafe, double lo, double hi);

        /**
         * @brief Earliest safe departure in [lo, hi] for the translation from the centre of `from`
         * to the centre of `to`; +inf if none. The search's query: only the obstacle sections
         * active in a span of time around `lo` are examined (the span grows until the departure
         * found and its arrival lie inside it), so a move that is free soon after `lo` costs a few
         * section tests whatever the length of the timeline; each move keeps its span and the
         * unsafe departures found in it for the next query (cleared when obstacles change).
         * Before a span is examined, a departure at `lo` itself is tried against each section's
         * closest approach during the move (uniform motion within 1e6 s of time 0): one that clears
         * every obstacle by a margin is returned at once. Equal to earliestSafeDeparture(edgeUnsafeDepartures(from, to), lo, hi).
         */
        double earliestSafeDeparture(Cell from, Cell to, double lo, double hi);

        /** @brief Unsafe times (open intervals) of a robot resting at point p; uncached, used by tests. */
        std::vector<Interval> unsafeAtRest(Point2 p) const;
        /** @brief Unsafe departure times from a to b (arbitrary points); uncached, used by tests. */
        std::vector<Interval> unsafeDepartures(Point2 a, Point2 b) const;

        /**
         * @brief Cells that an obstacle resting for ever covers entirely (a robot anywhere in the
         * cell would touch it, even without inflation), each with the time from which it does:
         * (cell index, time). The search's heuristic treats them as walls from then on.
         */
        const std::vector<std::pair<std::uint32_t, double>> &permanentlyCoveredCells() const;

        std::size_t numSections() const { return sections_.size(); }

    private:
        /** One linear piece of an obstacle's motion: position a + v (t - t0) for t in [t0, t1]. */
        struct Section
        {
            Point2 a, v;
            double t0, t1;  // t1 may be +inf (resting after the last waypoint)
            double R;       // collision distance: robotRadius + obstacle radius + inflate
            double Rplain;  // the same without inflate
            std::uint32_t obstacle;
        };
        /**
         * A section's entry in a cell's bucket, with its time window inline for the time filter,
         * widened to floats (t0 rounded down, t1 up): a filter that keeps every section active
         * in a span, and 12 bytes instead of 24.
         */
        struct BucketEntry
        {
            float t0, t1;
            std::uint32_t section;
            static BucketEntry of(const Section &s, std::uint32_t id) { return of(s.t0, s.t1, id); }
            static BucketEntry of(double t0, double t1, std::uint32_t id);
        };
        /**
         * The entry of a section (`whole`: with the section's own window) in cell idx's list:
         * for a long move, its window cut to the times the obstacle's centre is within the
         * band's distance of the cell (of its centre, plus half the cell's diagonal), the only
         * times a robot anywhere in the cell could be touched. A long straight move passes each
         * cell in a few seconds, and time queries skip it the rest of the time.
         */
        BucketEntry cellEntry(const BucketEntry &whole, std::size_t idx) const;
        /** A translation from a to b and its timing, shared by every section test of one query. */
        struct Move
        {
            Point2 a, b, dir;
            double length;
            MotionTiming::Phases phases;
            double duration;
        };

        void addSection(const Section &s);
        static Point2 sectionEnd(const Section &s);
        /** Calls f(cell index) for every cell whose bucket holds the section. */
        template <typename F>
        void forEachBucketOf(const Section &s, F &&f) const;
        /** Calls f(entry) for every entry of a cell's bucket. */
        template <typename F>
        void forEachEntry(std::size_t idx, F &&f) const;
        /**
         * Calls f(entry) for exactly the entries of a cell's bucket whose time window meets [A, B];
         * an f that returns bool stops the visit by returning true (then so does this).
         */
        template <typename F>
        bool forEachEntryMeeting(std::size_t idx, double A, double B, F &&f) const;
        /** Lists, for every cell of a block, the scenario's sections whose band holds it. */
        void buildBlockBuckets(std::size_t block) const;
        std::size_t blockOf(Cell c) const
        {
            return static_cast<std::size_t>(c.row / kBlock) * static_cast<std::size_t>(blockCols_) +
                   static_cast<std::size_t>(c.col / kBlock);
        }
        Move makeMove(Point2 a, Point2 b) const;
        /** Calls f(cell index) for every grid cell the closed segment [a, b] touches (until an f returning bool says true). */
        template <typename F>
        void forEachTouchedCell(Point2 a, Point2 b, F &&f) const;
        /** The same for the segment between two cell centres, from the precomputed patterns when short. */
        template <typename F>
        void forEachTouchedCell(Cell from, Cell to, F &&f) const;
        void nextStamp() const;
        void sectionsNear(Point2 a, Point2 b, std::vector<std::uint32_t> &out) const;
        static void restUnsafe(const Section &s, Point2 p, std::vector<Interval> &out);
        void unsafeAtRest(Point2 p, std::vector<Interval> &out) const;
        static void moveUnsafe(const Section &s, Point2 p, Point2 u, double duration, std::vector<Interval> &out);
        static void capsuleUnsafe(const Section &s, Point2 A, Point2 B, double off0, double off1, std::vector<Interval> &out);
        /** True when departing at tau on move m clears every obstacle by a margin (uniform motion within 1e6 s of time 0 only). */
        bool departsClear(Cell from, Cell to, const Move &m, double tau) const;
        /** Whether departsClear has answered often enough lately to be tried first. */
        bool worthTryingClear();
        std::uint32_t clearCalls_ = 0, clearTries_ = 0, clearHits_ = 0;
        /** Appends the unsafe departures of move m that section s causes. */
        void sectionDepartures(const Section &s, const Move &m, std::vector<Interval> &out) const;
        static void mergeIntervals(std::vector<Interval> &v);

        const Grid &grid_;
        double radius_;
        MotionTiming timing_;
        double inflate_;
        std::uint32_t obstacleCount_ = 0;
        std::vector<Section> sections_;
        // Per cell, the sections whose band (forEachCellNear around the path) holds it. When the
        // table is built, the scenario's sections are only sorted, by chunks of kChunk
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
        /** f(x), and whether it asks to stop: an f that returns bool stops a visit by returning true. */
        template <typename F, typename T>
        static bool stops(F &f, const T &x)
        {
            if constexpr (std::is_void_v<decltype(f(x))>)
            {
                f(x);
                return false;
            }
            else
                return f(x);
        }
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
        CellBox bandBox(const Section &s) const;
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
        // A cell's safe intervals, made on first use: *cellList_[i] (null before), an element of
        // cellLists_, valid while cellCached_[i]. A deque grows without moving its lists, so the
        // pointers and the references cellIntervals() returns stay valid, and a table pays only
        // for the cells its queries touched: in memory, when built and when destroyed.
        std::vector<std::vector<Interval> *> cellList_;
        std::deque<std::vector<Interval>> cellLists_;
        std::vector<std::uint8_t> cellCached_;
        std::vector<std::uint32_t> restingForever_;  // the sections at rest from their t0 for ever, in order
        /** Appends a section (bulk or not): the one place sections_ grows. */
        void pushSection(const Section &s)
        {
            if (!std::isfinite(s.t1) && s.v.x == 0.0 && s.v.y == 0.0)
                restingForever_.push_back(static_cast<std::uint32_t>(sections_.size()));
            sections_.push_back(s);
        }
        mutable std::vector<std::pair<std::uint32_t, double>> covered_;  // permanentlyCoveredCells, cached
        mutable bool coveredValid_ = false;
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
        void clearWindows();
        detail::FlatKeyMap<std::uint32_t> windowIndex_;
        std::vector<EdgeWindow> windowPool_;
        mutable std::vector<Interval> tmp_; // ramp queries: the cruise's intervals before shifting
        std::vector<Interval> restScratch_;  // cellIntervals: the unsafe times before the complement
    };
}

#endif
