#ifndef OMPL_AATSIPP_SAFE_INTERVALS_H
#define OMPL_AATSIPP_SAFE_INTERVALS_H

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/Scenario.h"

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
     * Obstacle sections are bucketed by the cells they come near, so a query only looks at
     * sections that can matter. Results are cached; the table is not thread-safe.
     */
    class SafeIntervalTable
    {
    public:
        /**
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
         * centre of `from` to the centre of `to` at the move speed.
         */
        const std::vector<Interval> &edgeUnsafeDepartures(Cell from, Cell to);

        /** @brief Earliest departure in [lo, hi] that is not inside an unsafe interval; +inf if none. */
        static double earliestSafeDeparture(const std::vector<Interval> &unsafe, double lo, double hi);

        /** @brief Unsafe times (open intervals) of a robot resting at point p; uncached, used by tests. */
        std::vector<Interval> unsafeAtRest(Point2 p) const;
        /** @brief Unsafe departure times from a to b (arbitrary points); uncached, used by tests. */
        std::vector<Interval> unsafeDepartures(Point2 a, Point2 b) const;

        /**
         * @brief The unsafe departures of the move from `from` to `to` restricted to departures in
         * [lo, hi]: only obstacle sections active during [lo, hi + duration] are examined, so a
         * query within a short window costs a fraction of the whole timeline. Exact within the
         * window (intervals outside it may be missing). Uncached; the result lives until the next call.
         */
        const std::vector<Interval> &edgeUnsafeDeparturesWithin(Cell from, Cell to, double lo, double hi);

        std::size_t numSections() const { return sections_.size(); }
        std::size_t numCachedEdges() const { return edges_.size(); }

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

        void addSection(const Section &s);
        void sectionsNear(Point2 a, Point2 b, std::vector<std::uint32_t> &out) const;
        static void restUnsafe(const Section &s, Point2 p, std::vector<Interval> &out);
        static void moveUnsafe(const Section &s, Point2 p, Point2 u, double duration, std::vector<Interval> &out);
        static void capsuleUnsafe(const Section &s, Point2 A, Point2 B, double off0, double off1, std::vector<Interval> &out);
        static void mergeIntervals(std::vector<Interval> &v);
        void departures(Point2 a, Point2 b, double tmin, double tmax, std::vector<Interval> &out) const;

        const Grid &grid_;
        double radius_;
        MotionTiming timing_;
        double inflate_;
        std::uint32_t obstacleCount_ = 0;
        std::vector<Section> sections_;
        std::vector<std::vector<std::uint32_t>> buckets_;  // per cell: sections whose swept disk reaches it
        mutable std::vector<std::uint32_t> stamp_;
        mutable std::vector<std::uint32_t> scratch_;  // sections near the query, reused to avoid allocations
        mutable std::uint32_t stampValue_ = 0;
        std::vector<std::vector<Interval>> cellCache_;
        std::vector<std::uint8_t> cellCached_;
        std::unordered_map<std::uint64_t, std::vector<Interval>> edges_;
        std::vector<Interval> window_;  // result of edgeUnsafeDeparturesWithin
    };
}

#endif
