#include "ompl_aatsipp/SafeIntervals.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "CollisionRoots.h"
#include "CoveredCells.h"
#include "MoveCache.h"
#include "ObstacleIndex.h"

namespace ompl_aatsipp
{
    /**
     * The table's parts: the obstacle index (which also answers whole-timeline queries), the
     * per-move windows of earliestSafeDeparture, the per-cell safe intervals and the covered
     * cells of the heuristic, each cache cleared when an addition or a waiver affects it.
     */
    struct SafeIntervalTable::Impl
    {
        Impl(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate)
          : index(scenario, robotRadius, timing, inflate), moves(index)
        {
            cellList.assign(index.grid().numCells(), nullptr);
            cellCached.assign(index.grid().numCells(), 0);
        }
        /** After an addition of sections (none when the obstacle has no waypoint): clears what they affect. */
        void added(std::size_t sectionsBefore);

        detail::ObstacleIndex index;
        detail::MoveCache moves;
        // A cell's safe intervals, made on first use: *cellList[i] (null before), an element of
        // cellLists, valid while cellCached[i]. A deque grows without moving its lists, so the
        // pointers and the references cellIntervals() returns stay valid, and a table pays only
        // for the cells its queries touched: in memory, when built and when destroyed.
        std::vector<std::vector<Interval> *> cellList;
        std::deque<std::vector<Interval>> cellLists;
        std::vector<std::uint8_t> cellCached;
        std::vector<Interval> restScratch;  // cellIntervals: the unsafe times before the complement
        std::vector<std::size_t> touched;   // additions: the cells whose lists grew
        std::vector<std::pair<std::uint32_t, double>> covered;  // permanentlyCoveredCells, cached
        bool coveredValid = false;
        InflationScope scope = InflationScope::WaitsAndMoves;
    };

    void SafeIntervalTable::Impl::added(std::size_t sectionsBefore)
    {
        if (index.numSections() != sectionsBefore)
        {
            coveredValid = false;
            if (!moves.empty())
                moves.clear();
        }
        for (const std::size_t idx : touched)
            if (cellCached[idx])
            {
                cellCached[idx] = 0;
                cellList[idx]->clear();
            }
        touched.clear();
    }

    SafeIntervalTable::SafeIntervalTable(const Scenario &scenario, double robotRadius, double moveSpeed, double inflate)
      : SafeIntervalTable(scenario, robotRadius, MotionTiming{moveSpeed, 1.0, 0.0}, inflate)
    {
    }

    SafeIntervalTable::SafeIntervalTable(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate)
      : impl_(std::make_unique<Impl>(scenario, robotRadius, timing, inflate))
    {
    }

    SafeIntervalTable::SafeIntervalTable(SafeIntervalTable &&) noexcept = default;
    SafeIntervalTable::~SafeIntervalTable() = default;

    std::size_t SafeIntervalTable::numObstacles() const { return impl_->index.numObstacles(); }

    const MotionTiming &SafeIntervalTable::timing() const { return impl_->index.timing(); }

    std::size_t SafeIntervalTable::numSections() const { return impl_->index.numSections(); }

    void SafeIntervalTable::addObstacle(const DynamicObstacle &o)
    {
        const std::size_t before = impl_->index.numSections();
        impl_->index.addObstacle(o, impl_->touched);
        impl_->added(before);
    }

    void SafeIntervalTable::replaceObstacle(std::size_t i, const DynamicObstacle &o)
    {
        const std::size_t before = impl_->index.numSections();
        impl_->index.replaceObstacle(i, o, impl_->touched);
        impl_->added(before);
        impl_->coveredValid = false;
        if (!impl_->moves.empty())
            impl_->moves.clear();
    }

    void SafeIntervalTable::addReservation(Point2 p, double radius, double t0, double t1)
    {
        const std::size_t before = impl_->index.numSections();
        impl_->index.addReservation(p, radius, t0, t1, impl_->touched);
        impl_->added(before);
    }

    void SafeIntervalTable::waiveInflation(const std::vector<std::size_t> &obstacles, const std::vector<std::size_t> &finalRestOnly,
                                           const std::vector<double> &until)
    {
        Impl &m = *impl_;
        m.index.waiveInflation(obstacles, finalRestOnly, until);
        std::fill(m.cellCached.begin(), m.cellCached.end(), 0);
        m.moves.clear();
        for (auto &c : m.cellLists)
            c.clear();
    }

    void SafeIntervalTable::setInflationScope(InflationScope scope)
    {
        Impl &m = *impl_;
        if (scope == m.scope)
            return;
        m.scope = scope;
        std::fill(m.cellCached.begin(), m.cellCached.end(), 0);
        for (auto &c : m.cellLists)
            c.clear();
    }

    InflationScope SafeIntervalTable::inflationScope() const { return impl_->scope; }

    std::vector<Interval> SafeIntervalTable::edgeUnsafeDepartures(Cell from, Cell to) const
    {
        const Grid &grid = impl_->index.grid();
        return impl_->index.unsafeDepartures(grid.center(from), grid.center(to));
    }

    double SafeIntervalTable::earliestSafeDeparture(Cell from, Cell to, double lo, double hi)
    {
        return impl_->moves.earliestSafeDeparture(from, to, lo, hi);
    }

    const std::vector<Interval> &SafeIntervalTable::cellIntervals(Cell c)
    {
        Impl &m = *impl_;
        const std::size_t idx = m.index.grid().index(c);
        if (m.cellCached[idx])
            return *m.cellList[idx];
        if (m.cellList[idx] == nullptr)
            m.cellList[idx] = &m.cellLists.emplace_back();  // a deque: no list moves
        std::vector<Interval> &safe = *m.cellList[idx];
        const Point2 centre = m.index.grid().center(c);
        const bool inflated = m.scope == InflationScope::WaitsAndMoves;
        m.index.unsafeAtRest(centre, m.restScratch, inflated);
        safe.reserve(m.restScratch.size() + 1);
        double cur = 0.0;
        for (const Interval &u : m.restScratch)
        {
            // An obstacle that touches the cell's robot at time 0 and then closes in leaves the
            // instant [0, 0]: a robot starting there may still leave at once, ahead of it.
            const bool touchedAtZero = safe.empty() && cur == 0.0 && u.begin >= 0.0 && u.begin <= detail::kMinLength &&
                                       !m.index.overlapsAt(centre, 0.0, inflated);
            if (u.begin - cur > detail::kMinLength || touchedAtZero)
                safe.push_back({cur, std::max(cur, u.begin)});
            cur = std::max(cur, u.end);
        }
        if (std::isfinite(cur))
            safe.push_back({cur, detail::kInf});
        m.cellCached[idx] = 1;
        return safe;
    }

    double SafeIntervalTable::earliestSafeDeparture(const std::vector<Interval> &unsafe, double lo, double hi)
    {
        return detail::earliestOutside(unsafe, lo, hi);
    }

    const std::vector<std::pair<std::uint32_t, double>> &SafeIntervalTable::permanentlyCoveredCells() const
    {
        Impl &m = *impl_;
        if (!m.coveredValid)
        {
            detail::permanentlyCoveredCells(m.index, m.covered);
            m.coveredValid = true;
        }
        return m.covered;
    }
}
