#ifndef OMPL_AATSIPP_SAFE_INTERVALS_H
#define OMPL_AATSIPP_SAFE_INTERVALS_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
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

    /** @brief Where the inflation (the extra clearance from dynamic obstacles) applies. */
    enum class InflationScope
    {
        /// The paper's delta: at rest in a cell (the cells' safe intervals, and so the waits) and while moving.
        WaitsAndMoves,
        /// AA-SIPP-m's inflatecollisionintervals: in move checks only; the cells' safe intervals,
        /// and so the waits, keep contact as their only limit.
        MovesOnly,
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
        SafeIntervalTable(SafeIntervalTable &&) noexcept;
        SafeIntervalTable(const SafeIntervalTable &) = delete;
        SafeIntervalTable &operator=(const SafeIntervalTable &) = delete;
        ~SafeIntervalTable();

        /**
         * @brief Checks the given obstacles (indices into the scenario's list, in order of
         * addition) without the inflation margin, e.g. those already closer than the inflated
         * distance at the start, which no plan could keep away; those of `finalRestOnly` only where
         * they rest after their last waypoint (e.g. parked beside the goal: the robot may come to
         * rest touching them there, but keeps the margin from them while they move); empty lists
         * restore all. `until[k]`, when given, ends the waiver of obstacles[k] at that time (e.g.
         * when the obstacle has left the start's reach): from then on its margin is kept.
         */
        void waiveInflation(const std::vector<std::size_t> &obstacles, const std::vector<std::size_t> &finalRestOnly = {},
                            const std::vector<double> &until = {});
        /** @brief Where the inflation applies (default WaitsAndMoves); a change clears the cells' intervals. */
        void setInflationScope(InflationScope scope);
        InflationScope inflationScope() const;
        std::size_t numObstacles() const;
        const MotionTiming &timing() const;

        /** @brief Adds an obstacle (its collision distance uses this table's robot radius and inflate); clears caches it affects. */
        void addObstacle(const DynamicObstacle &obstacle);
        /**
         * @brief Replaces obstacle i's trajectory (e.g. with a new prediction of it), keeping its
         * radius rules and its waiver: clears only the cell intervals its old or new motion comes
         * near, and the moves' spans, instead of rebuilding the table. The old motion's sections
         * stay listed (inert), so a table that is replaced into many times grows; rebuild it then.
         * Throws std::out_of_range for i >= numObstacles().
         */
        void replaceObstacle(std::size_t i, const DynamicObstacle &obstacle);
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

        /**
         * @brief Cells that an obstacle resting for ever covers entirely (a robot anywhere in the
         * cell would touch it, even without inflation), each with the time from which it does:
         * (cell index, time). The search's heuristic treats them as walls from then on.
         */
        const std::vector<std::pair<std::uint32_t, double>> &permanentlyCoveredCells() const;

        std::size_t numSections() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}

#endif
