#include "ompl_aatsipp/SafeIntervals.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kMinLength = 1e-12;  // shorter unsafe or safe intervals are touches, not overlaps
        constexpr std::size_t kMaxCachedMoves = std::size_t{1} << 20;  // moves whose examined span is kept

        using detail::dot;
        using detail::pointSegmentDistance2;

        inline Point2 add(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
        inline Point2 scale(Point2 a, double k) { return {a.x * k, a.y * k}; }

        // Parameters x where |d0 + x e| = sqrt(R2), the line entering and leaving the open disk:
        // false when it misses or only grazes it (a touch, allowed for open disks). Computed from
        // the perpendicular offset, which does not suffer the cancellation of b^2 - ac.
        bool crossing(Point2 d0, Point2 e, double R2, double &x1, double &x2)
        {
            const double ee = dot(e, e);
            if (ee == 0.0)
                return false;
            const double x0 = -dot(d0, e) / ee;
            const Point2 perp = add(d0, scale(e, x0));
            const double h2 = R2 - dot(perp, perp);
            if (h2 <= 1e-12)
                return false;
            const double w = std::sqrt(h2 / ee);
            x1 = x0 - w;
            x2 = x0 + w;
            return true;
        }
        // Squared distance between the closed segments [a, b] and [c, d].
        double segmentDistance2(Point2 a, Point2 b, Point2 c, Point2 d)
        {
            const Point2 r = detail::sub(b, a), s = detail::sub(d, c), w = detail::sub(c, a);
            const double denom = r.x * s.y - r.y * s.x;
            if (denom != 0.0)
            {
                const double t = (w.x * s.y - w.y * s.x) / denom, u = (w.x * r.y - w.y * r.x) / denom;
                if (t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0)
                    return 0.0;  // they cross
            }
            return std::min({pointSegmentDistance2(a, c, d), pointSegmentDistance2(b, c, d), pointSegmentDistance2(c, a, b),
                             pointSegmentDistance2(d, a, b)});
        }
    }

    inline Point2 SafeIntervalTable::sectionEnd(const Section &s)
    {
        return s.v.x == 0.0 && s.v.y == 0.0 ? s.a : add(s.a, scale(s.v, s.t1 - s.t0));
    }

    std::shared_ptr<const SafeIntervalTable::Patterns> SafeIntervalTable::touchPatterns(double cellSize)
    {
        // Cells touched by the segment between the centres of cell (0, 0) and cell (dc, dr), in
        // cell units with rows as y (a reflection of the metric frame, which keeps distances);
        // the same for every table of a cell size, so made once per size and shared.
        static std::mutex mutex;
        static std::map<double, std::shared_ptr<const Patterns>> made;
        const std::lock_guard<std::mutex> lock(mutex);
        std::shared_ptr<const Patterns> &known = made[cellSize];
        if (known)
            return known;
        const int n = 2 * kPatternReach + 1;
        auto patterns = std::make_shared<Patterns>(static_cast<std::size_t>(n * n));
        for (int dc = -kPatternReach; dc <= kPatternReach; ++dc)
            for (int dr = -kPatternReach; dr <= kPatternReach; ++dr)
            {
                auto &cells = (*patterns)[static_cast<std::size_t>((dc + kPatternReach) * n + dr + kPatternReach)];
                const Point2 a{0.5, 0.5}, b{0.5 + dc, 0.5 + dr};
                for (int c = std::min(0, dc) - 1; c <= std::max(0, dc) + 1; ++c)
                    for (int r = std::min(0, dr) - 1; r <= std::max(0, dr) + 1; ++r)
                        if (detail::segmentBoxDistance2(a, b, {double(c), double(r)}, {c + 1.0, r + 1.0}) <=
                            1e-18 / (cellSize * cellSize))
                            cells.emplace_back(c, r);
            }
        known = patterns;
        return known;
    }

    SafeIntervalTable::SafeIntervalTable(const Scenario &scenario, double robotRadius, double moveSpeed, double inflate)
      : SafeIntervalTable(scenario, robotRadius, MotionTiming{moveSpeed, 1.0, 0.0}, inflate)
    {
    }

    SafeIntervalTable::SafeIntervalTable(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate)
      : grid_(scenario.grid), radius_(robotRadius), timing_(timing), inflate_(inflate)
    {
        if (!(robotRadius > 0.0) || !std::isfinite(robotRadius))
            throw ScenarioError("SafeIntervalTable: robot radius must be positive and finite, got " + std::to_string(robotRadius));
        if (!(timing.moveSpeed > 0.0) || !std::isfinite(timing.moveSpeed))
            throw ScenarioError("SafeIntervalTable: move speed must be positive and finite, got " + std::to_string(timing.moveSpeed));
        if (!(timing.acceleration >= 0.0) || !std::isfinite(timing.acceleration))
            throw ScenarioError("SafeIntervalTable: acceleration must be non-negative and finite (0 = instantaneous), got " +
                                std::to_string(timing.acceleration));
        if (!(inflate >= 0.0) || !std::isfinite(inflate))
            throw ScenarioError("SafeIntervalTable: inflate must be non-negative and finite, got " + std::to_string(inflate));

        patterns_ = touchPatterns(grid_.cellSize());
        cellList_.assign(grid_.numCells(), nullptr);
        cellCached_.assign(grid_.numCells(), 0);
        // The scenario's obstacles are indexed in one go, by blocks of cells (below), each chunk's
        // extent gathered as its sections are made; obstacles added later go to per-cell lists.
        std::size_t pieces = 0;
        for (const DynamicObstacle &o : scenario.obstacles)
            pieces += o.waypoints.size() + 1;
        sections_.reserve(pieces);
        restingForever_.reserve(scenario.obstacles.size());
        std::vector<ChunkBounds> bounds;
        bounds.reserve((pieces + kChunk - 1) / kChunk);
        for (const DynamicObstacle &o : scenario.obstacles)
            forEachSectionOf(o, [&](const Section &sec, Point2 end) {
                if (sections_.size() % kChunk == 0)
                    bounds.emplace_back();
                bounds.back().add(sec.a, end, sec.Rplain + inflate_);
                pushSection(sec);
            });
        stamp_.assign(sections_.size(), 0);
        // Each chunk of sections goes to the regions its box meets: counted, then placed in one
        // array by region, in chunk order; the regions' own lists of sections are made on demand.
        blockCols_ = (grid_.width() + kBlock - 1) / kBlock;
        regionCols_ = (grid_.width() + kRegion - 1) / kRegion;
        const int regionRows = (grid_.height() + kRegion - 1) / kRegion;
        const std::size_t regions = static_cast<std::size_t>(regionCols_) * static_cast<std::size_t>(regionRows);
        scenarioSections_ = static_cast<std::uint32_t>(sections_.size());
        const auto chunks = static_cast<std::uint32_t>(bounds.size());
        std::vector<CellBox> chunkBoxes(chunks);
        std::vector<std::uint32_t> count(regions + 1, 0);
        for (std::uint32_t c = 0; c < chunks; ++c)
        {
            chunkBoxes[c] = chunkBox(bounds[c]);
            forEachRegion(chunkBoxes[c], [&](std::size_t r) { ++count[r + 1]; });
        }
        for (std::size_t i = 1; i < count.size(); ++i)
            count[i] += count[i - 1];
        regionChunkStart_ = count;
        regionChunks_.resize(count.back());
        for (std::uint32_t c = 0; c < chunks; ++c)
            forEachRegion(chunkBoxes[c], [&](std::size_t r) { regionChunks_[count[r]++] = c; });
        boxes_.resize(scenarioSections_);
        boxKnown_.assign(scenarioSections_, 0);
        regionBegin_.assign(regions, kUnbuilt);
        regionEnd_.assign(regions, 0);
        cellFirst_.assign(grid_.numCells(), nullptr);
        cellCount_.assign(grid_.numCells(), kUnbuilt);
        cellLong_.assign(grid_.numCells(), 0);
    }

    template <typename F>
    void SafeIntervalTable::forEachRegion(CellBox box, F &&f) const
    {
        if (box.c0 > box.c1 || box.r0 > box.r1)
            return;
        const auto cols = static_cast<unsigned>(regionCols_);
        const unsigned rc0 = static_cast<unsigned>(box.c0) / kRegion, rc1 = static_cast<unsigned>(box.c1) / kRegion;
        const unsigned rr1 = static_cast<unsigned>(box.r1) / kRegion;
        for (unsigned rr = static_cast<unsigned>(box.r0) / kRegion; rr <= rr1; ++rr)
            for (unsigned rc = rc0; rc <= rc1; ++rc)
                f(static_cast<std::size_t>(rr * cols + rc));
    }

    void SafeIntervalTable::ChunkBounds::add(Point2 a, Point2 e, double r)
    {
        xmin = std::min(xmin, std::min(a.x, e.x));
        xmax = std::max(xmax, std::max(a.x, e.x));
        ymin = std::min(ymin, std::min(a.y, e.y));
        ymax = std::max(ymax, std::max(a.y, e.y));
        range = std::max(range, r);
    }

    SafeIntervalTable::CellBox SafeIntervalTable::chunkBox(const ChunkBounds &b) const
    {
        // The bounding box of the chunk's paths, widened by the largest band distance and one
        // more cell against the rounding of the bands' own arithmetic (which divides the same
        // coordinates by the cell size), clamped to the grid.
        const double cs = grid_.cellSize(), W = grid_.width(), H = grid_.height();
        const int c0 = detail::floorIndex((b.xmin - b.range) / cs, -2.0, W + 1.0) - 1;
        const int c1 = detail::floorIndex((b.xmax + b.range) / cs, -2.0, W + 1.0) + 1;
        // y = (H - row - 1) * cs .. (H - row) * cs: the top row from the largest y.
        const int r0 = static_cast<int>(H) - 1 - detail::floorIndex((b.ymax + b.range) / cs, -2.0, H + 1.0) - 1;
        const int r1 = static_cast<int>(H) - 1 - detail::floorIndex((b.ymin - b.range) / cs, -2.0, H + 1.0) + 1;
        return {std::max(c0, 0), std::min(c1, grid_.width() - 1), std::max(r0, 0), std::min(r1, grid_.height() - 1)};
    }

    void SafeIntervalTable::buildRegion(std::size_t region) const
    {
        const int colLo = static_cast<int>(region % static_cast<std::size_t>(regionCols_)) * kRegion;
        const int rowLo = static_cast<int>(region / static_cast<std::size_t>(regionCols_)) * kRegion;
        const int colHi = colLo + kRegion - 1, rowHi = rowLo + kRegion - 1;
        regionBegin_[region] = static_cast<std::uint32_t>(regionSections_.size());
        for (std::uint32_t k = regionChunkStart_[region]; k < regionChunkStart_[region + 1]; ++k)
        {
            const auto [first, last] = chunkSections(regionChunks_[k]);
            for (std::uint32_t id = first; id < last; ++id)
            {
                if (!boxKnown_[id])
                {
                    boxes_[id] = bandBox(sections_[id]);
                    boxKnown_[id] = 1;
                }
                if (boxes_[id].meets(colLo, colHi, rowLo, rowHi))
                    regionSections_.push_back(id);
            }
        }
        regionEnd_[region] = static_cast<std::uint32_t>(regionSections_.size());
    }

    SafeIntervalTable::CellBox SafeIntervalTable::bandBox(const Section &s) const
    {
        // The band's columns (as CellBand makes them) and the rows of all of them together,
        // clamped to the grid. Over the whole span of columns the band's rows come from the
        // path's two ends, computed as CellBand::rows computes them (y = a.y + u dy for u = 0
        // and 1: the span reaches a full `range` beyond the ends, unless clamped to the grid,
        // where these rows hold its own), and every column's rows from points between them:
        // rounding is monotone, so they lie within.
        const Point2 e = sectionEnd(s);
        const double range = s.Rplain + inflate_, cs = grid_.cellSize(), W = grid_.width(), H = grid_.height();
        const int c0 = detail::floorIndex((std::min(s.a.x, e.x) - range) / cs, -1.0, W + 1.0);
        const int c1 = detail::floorIndex((std::max(s.a.x, e.x) + range) / cs, -2.0, W);
        const double yb = s.a.y + (e.y - s.a.y);
        const double ylo = std::min(s.a.y, yb) - range, yhi = std::max(s.a.y, yb) + range;
        const int top = static_cast<int>(H) - 1 - detail::floorIndex(yhi / cs, -2.0, H);
        const int bottom = static_cast<int>(H) - 1 - detail::floorIndex(ylo / cs, -1.0, H + 1.0);
        return {std::max(c0, 0), std::min(c1, grid_.width() - 1), std::max(top, 0), std::min(bottom, grid_.height() - 1)};
    }

    void SafeIntervalTable::buildBlockBuckets(std::size_t block) const
    {
        // The cells of the block, and for each section of its region whose box meets it the
        // band's rows in each of the block's columns: the sections forEachCellNear's walk would
        // give these cells, in section order. Placed by cell (count, then fill) after
        // cellEntries_, each with its window for the cell, then each cell's list arranged (long
        // entries, then short ones by time).
        const int colLo = static_cast<int>(block % static_cast<std::size_t>(blockCols_)) * kBlock;
        const int rowLo = static_cast<int>(block / static_cast<std::size_t>(blockCols_)) * kBlock;
        const int colHi = std::min(colLo + kBlock, grid_.width()) - 1, rowHi = std::min(rowLo + kBlock, grid_.height()) - 1;
        const std::size_t region = static_cast<std::size_t>(rowLo / kRegion) * static_cast<std::size_t>(regionCols_) +
                                   static_cast<std::size_t>(colLo / kRegion);
        std::uint32_t count[kBlock * kBlock + 1] = {};
        blockScratch_.clear();
        blockEntries_.clear();
        if (regionBegin_[region] == kUnbuilt)
            buildRegion(region);
        for (std::uint32_t k = regionBegin_[region]; k < regionEnd_[region]; ++k)
        {
            const std::uint32_t id = regionSections_[k];
            if (!boxes_[id].meets(colLo, colHi, rowLo, rowHi))
                continue;
            const Section &sec = sections_[id];
            const detail::CellBand band(grid_, sec.a, sectionEnd(sec), sec.Rplain + inflate_);
            const auto entry = static_cast<std::uint32_t>(blockEntries_.size());
            const std::size_t before = blockScratch_.size();
            for (int col = std::max(colLo, band.c0); col <= std::min(colHi, band.c1); ++col)
            {
                int rTop, rBot;
                if (!band.rows(col, rTop, rBot))
                    continue;
                for (int row = std::max(rTop, rowLo); row <= std::min(rBot, rowHi); ++row)
                {
                    const auto local = static_cast<std::uint32_t>((row - rowLo) * kBlock + (col - colLo));
                    ++count[local + 1];
                    blockScratch_.emplace_back(local, entry);
                }
            }
            if (blockScratch_.size() != before)
                blockEntries_.push_back(BucketEntry::of(sec, id));
        }
        for (int i = 1; i <= kBlock * kBlock; ++i)
            count[i] += count[i - 1];
        const std::size_t n = blockScratch_.size();
        if (chunkSize_ - chunkUsed_ < n)
        {
            chunkSize_ = std::max(kEntryChunk, n);
            entryChunks_.emplace_back(new BucketEntry[chunkSize_]);
            chunkUsed_ = 0;
        }
        BucketEntry *const base = n == 0 ? nullptr : entryChunks_.back().get() + chunkUsed_;
        chunkUsed_ += n;
        for (int row = rowLo; row <= rowHi; ++row)
            for (int col = colLo; col <= colHi; ++col)
            {
                const std::size_t local = static_cast<std::size_t>((row - rowLo) * kBlock + (col - colLo));
                const std::size_t idx = grid_.index(Cell{col, row});
                cellFirst_[idx] = base + count[local];
                cellCount_[idx] = count[local + 1] - count[local];
            }
        for (const auto &[local, k] : blockScratch_)
            base[count[local]++] = blockEntries_[k];
        // Lists long enough to be sorted get each section's window for their cell; short ones
        // are read whole, where the narrower windows would save less than they cost.
        for (int row = rowLo; row <= rowHi; ++row)
            for (int col = colLo; col <= colHi; ++col)
            {
                const std::size_t local = static_cast<std::size_t>((row - rowLo) * kBlock + (col - colLo));
                const std::size_t idx = grid_.index(Cell{col, row});
                // The fill above moved count[local] to the end of the cell's list.
                BucketEntry *const last = base + count[local], *const first = last - cellCount_[idx];
                if (last - first > kUnsortedList)
                    for (BucketEntry *e = first; e < last; ++e)
                        *e = cellEntry(*e, idx);
                cellLong_[idx] = arrange(first, last);
            }
    }

    bool SafeIntervalTable::startsBefore(const BucketEntry &x, const BucketEntry &y) { return x.t0 < y.t0; }

    bool SafeIntervalTable::endsAfter(const BucketEntry &x, const BucketEntry &y) { return x.t1 > y.t1; }

    bool SafeIntervalTable::isLong(const BucketEntry &e)
    {
        return !(static_cast<double>(e.t1) - static_cast<double>(e.t0) <= kShortSpan);
    }

    std::uint32_t SafeIntervalTable::arrange(BucketEntry *begin, BucketEntry *end)
    {
        // A short list is read whole (all "long"): sorting it would cost more than it saves.
        if (end - begin <= kUnsortedList)
            return static_cast<std::uint32_t>(end - begin);
        BucketEntry *shortBegin = std::partition(begin, end, isLong);
        std::sort(begin, shortBegin, endsAfter);
        std::sort(shortBegin, end, startsBefore);
        return static_cast<std::uint32_t>(shortBegin - begin);
    }

    template <typename F>
    bool SafeIntervalTable::visitMeeting(const BucketEntry *begin, std::uint32_t longs, std::uint32_t count, double A, double B, F &&f)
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
    void SafeIntervalTable::forEachSectionOf(const DynamicObstacle &o, F &&f)
    {
        if (o.waypoints.empty())
            return;
        const double R = radius_ + o.radius + inflate_, Rplain = radius_ + o.radius;
        const std::uint32_t id = obstacleCount_++;
        // Resting at the first waypoint before it: an obstacle already in contact at t = 0
        // must make t = 0 itself unsafe, not the open end of an interval.
        const TimedPose &first = o.waypoints.front();
        f(Section{{first.x, first.y}, {0.0, 0.0}, -kInf, first.t, R, Rplain, id}, Point2{first.x, first.y});
        for (std::size_t k = 0; k < o.waypoints.size(); ++k)
        {
            const TimedPose &w = o.waypoints[k];
            if (k + 1 == o.waypoints.size())
            {
                f(Section{{w.x, w.y}, {0.0, 0.0}, w.t, kInf, R, Rplain, id}, Point2{w.x, w.y});
                break;
            }
            const TimedPose &n = o.waypoints[k + 1];
            const double dt = n.t - w.t;
            if (dt <= 0.0)
                continue;  // an instantaneous change of heading
            const Section s{{w.x, w.y}, {(n.x - w.x) / dt, (n.y - w.y) / dt}, w.t, n.t, R, Rplain, id};
            f(s, sectionEnd(s));
        }
    }

    void SafeIntervalTable::addObstacle(const DynamicObstacle &o)
    {
        forEachSectionOf(o, [&](const Section &s, Point2) { addSection(s); });
    }

    void SafeIntervalTable::addReservation(Point2 p, double radius, double t0, double t1)
    {
        addSection({p, {0.0, 0.0}, t0, t1, radius_ + radius + inflate_, radius_ + radius, obstacleCount_++});
    }

    void SafeIntervalTable::waiveInflation(const std::vector<std::size_t> &obstacles)
    {
        std::vector<std::uint8_t> waived(obstacleCount_, 0);
        for (std::size_t i : obstacles)
            if (i < waived.size())
                waived[i] = 1;
        for (Section &s : sections_)
            s.R = waived[s.obstacle] ? s.Rplain : s.Rplain + inflate_;
        std::fill(cellCached_.begin(), cellCached_.end(), 0);
        clearWindows();
        for (auto &c : cellLists_)
            c.clear();
    }

    void SafeIntervalTable::capsuleUnsafe(const Section &s, Point2 A, Point2 B, double off0, double off1, std::vector<Interval> &out)
    {
        // Times the obstacle is within R of the stretch [A, B], then the departures whose window
        // [tau + off0, tau + off1] meets them. The capsule is convex, so the union of the times
        // inside its two end disks and its rectangle is one interval.
        const double R2 = s.R * s.R;
        double b = kInf, e = -kInf;
        if (s.v.x == 0.0 && s.v.y == 0.0)
        {
            if (pointSegmentDistance2(s.a, A, B) < R2 - 1e-12)
            {
                b = s.t0;
                e = s.t1;
            }
        }
        else
        {
            const auto take = [&](double x1, double x2) {
                b = std::min(b, x1);
                e = std::max(e, x2);
            };
            double x1, x2;
            if (crossing(detail::sub(s.a, A), s.v, R2, x1, x2))
                take(x1, x2);
            if (crossing(detail::sub(s.a, B), s.v, R2, x1, x2))
                take(x1, x2);
            const Point2 ab = detail::sub(B, A);
            const double len = detail::norm(ab);
            if (len > 0.0)
            {
                const Point2 ax{ab.x / len, ab.y / len}, nx{-ax.y, ax.x};
                const Point2 w = detail::sub(s.a, A);
                // along in (0, len) and |across| < R, both linear in time since the section start
                double lo = -kInf, hi = kInf;
                const auto slab = [&](double c0, double c1, double min, double max) {
                    if (c1 == 0.0)
                    {
                        if (c0 <= min || c0 >= max)
                            lo = kInf;
                        return;
                    }
                    double ta = (min - c0) / c1, tb = (max - c0) / c1;
                    if (ta > tb)
                        std::swap(ta, tb);
                    lo = std::max(lo, ta);
                    hi = std::min(hi, tb);
                };
                slab(dot(w, ax), dot(s.v, ax), 0.0, len);
                slab(dot(w, nx), dot(s.v, nx), -s.R, s.R);
                if (hi - lo > kMinLength)
                    take(lo, hi);
            }
            b = std::max(s.t0 + b, s.t0);
            e = std::min(s.t0 + e, s.t1);
        }
        if (e - b > kMinLength)
            out.push_back({b - off1, e - off0});
    }

    SafeIntervalTable::BucketEntry SafeIntervalTable::cellEntry(const BucketEntry &whole, std::size_t idx) const
    {
        const std::uint32_t id = whole.section;
        const Section &s = sections_[id];
        if ((s.v.x == 0.0 && s.v.y == 0.0) || !std::isfinite(s.t0) || !std::isfinite(s.t1))
            return whole;
        // Along the path a -> end as a fraction u of the section (well scaled whatever the
        // speed), the stretch within the band's distance of the cell (the full inflation,
        // whatever waiveInflation does), a little wider for rounding; a path that never comes
        // that near keeps an empty window. A path no longer than the reach's diameter passes
        // no cell much faster than the section lasts: it keeps its own window (most moves of
        // planned robots, a cell or two).
        const Point2 path = scale(s.v, s.t1 - s.t0);
        const double reach = s.Rplain + inflate_ + 0.5 * std::sqrt(2.0) * grid_.cellSize() + 1e-6;
        if (dot(path, path) <= 4.0 * reach * reach)
            return whole;
        double u1, u2;
        if (!crossing(detail::sub(s.a, grid_.center(grid_.cellOf(idx))), path, reach * reach, u1, u2) || u2 <= 0.0 ||
            u1 >= 1.0)
            return BucketEntry::of(kInf, -kInf, id);
        const double T = s.t1 - s.t0;
        const double b = u1 <= 0.0 ? s.t0 : s.t0 + u1 * T, e = u2 >= 1.0 ? s.t1 : s.t0 + u2 * T;
        // Widened by more than a float's rounding (2^-24 relative) and the arithmetic's, so the
        // plain conversions round outward; BucketEntry::of near the float range's ends.
        const double margin = 1e-6 * (1.0 + std::abs(b) + std::abs(e));
        if (!(margin < 1e30))
            return BucketEntry::of(b - margin, e + margin, id);
        return {static_cast<float>(b - margin), static_cast<float>(e + margin), id};
    }

    SafeIntervalTable::BucketEntry SafeIntervalTable::BucketEntry::of(double t0in, double t1in, std::uint32_t id)
    {
        // Outside the float range (a conversion there is undefined) the bounds go to the
        // largest float or to infinity, on the outer side.
        constexpr double kMax = std::numeric_limits<float>::max();
        constexpr float kInfF = std::numeric_limits<float>::infinity();
        float t0 = t0in > kMax ? static_cast<float>(kMax) : t0in < -kMax ? -kInfF : static_cast<float>(t0in);
        float t1 = t1in > kMax ? kInfF : t1in < -kMax ? -static_cast<float>(kMax) : static_cast<float>(t1in);
        if (static_cast<double>(t0) > t0in)
            t0 = std::nextafter(t0, -kInfF);
        if (static_cast<double>(t1) < t1in)
            t1 = std::nextafter(t1, kInfF);
        return {t0, t1, id};
    }

    template <typename F>
    void SafeIntervalTable::forEachBucketOf(const Section &s, F &&f) const
    {
        // The cells of the band forEachCellNear walks around the section's path, with the full
        // inflation whatever waiveInflation does later: a conservative candidate list (the
        // section tests themselves are exact), and narrow around long diagonal moves.
        detail::forEachCellNear(grid_, s.a, sectionEnd(s), s.Rplain + inflate_, [&](Cell c) {
            if (grid_.contains(c))
                f(grid_.index(c));
            return false;
        });
    }

    template <typename F>
    void SafeIntervalTable::forEachEntry(std::size_t idx, F &&f) const
    {
        if (cellCount_[idx] == kUnbuilt)
            buildBlockBuckets(blockOf(grid_.cellOf(idx)));
        for (const BucketEntry *e = cellFirst_[idx], *end = e + cellCount_[idx]; e < end; ++e)
            f(*e);
        if (!extra_.empty())
            for (const BucketEntry &e : extra_[idx].entries)
                f(e);
    }

    template <typename F>
    bool SafeIntervalTable::forEachEntryMeeting(std::size_t idx, double A, double B, F &&f) const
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

    void SafeIntervalTable::addSection(const Section &s)
    {
        coveredValid_ = false;
        if (windowIndex_.size() > 0)
            clearWindows();
        const auto id = static_cast<std::uint32_t>(sections_.size());
        pushSection(s);
        stamp_.push_back(0);
        if (extra_.empty())
            extra_.resize(grid_.numCells());  // first addition after construction
        const BucketEntry whole = BucketEntry::of(s, id);
        forEachBucketOf(s, [&](std::size_t idx) {
            const BucketEntry entry = cellEntry(whole, idx);
            ExtraList &x = extra_[idx];
            if (isLong(entry))
            {
                const auto longsEnd = x.entries.begin() + x.longs;
                x.entries.insert(std::upper_bound(x.entries.begin(), longsEnd, entry, endsAfter), entry);
                ++x.longs;
            }
            else
                x.entries.insert(std::upper_bound(x.entries.begin() + x.longs, x.entries.end(), entry, startsBefore), entry);
            if (cellCached_[idx])
            {
                cellCached_[idx] = 0;
                cellList_[idx]->clear();
            }
        });
    }

    const std::vector<std::pair<std::uint32_t, double>> &SafeIntervalTable::permanentlyCoveredCells() const
    {
        if (coveredValid_)
            return covered_;
        covered_.clear();
        // Only the obstacles' last rests (and reservations without end) stay for ever: a list
        // of them, not a pass over every section.
        for (const std::uint32_t id : restingForever_)
        {
            const Section &s = sections_[id];
            // The box is convex: it lies inside the open disk when its farthest corner does. A cell
            // k cells away (in columns or rows) from the one holding the centre has its farthest
            // corner at least k cells away, so only k < R / cell size can be covered.
            const double r2 = (s.Rplain - 1e-9) * (s.Rplain - 1e-9);
            const Cell own = grid_.cellAt(s.a);
            const int reach = static_cast<int>(std::ceil(s.Rplain / grid_.cellSize())) - 1;
            for (int dr = -reach; dr <= reach; ++dr)
                for (int dc = -reach; dc <= reach; ++dc)
                {
                    const Cell c{own.col + dc, own.row + dr};
                    if (!grid_.contains(c))
                        continue;
                    const Point2 lo = grid_.cellMin(c), hi = detail::cellMax(grid_, c);
                    const double dx = std::max(std::abs(lo.x - s.a.x), std::abs(hi.x - s.a.x));
                    const double dy = std::max(std::abs(lo.y - s.a.y), std::abs(hi.y - s.a.y));
                    if (dx * dx + dy * dy < r2)
                        covered_.emplace_back(static_cast<std::uint32_t>(grid_.index(c)), s.t0);
                }
        }
        // One entry per cell, with the earliest time.
        std::sort(covered_.begin(), covered_.end());
        covered_.erase(std::unique(covered_.begin(), covered_.end(),
                                   [](const auto &x, const auto &y) { return x.first == y.first; }),
                       covered_.end());
        coveredValid_ = true;
        return covered_;
    }

    void SafeIntervalTable::nextStamp() const
    {
        if (++stampValue_ == 0)
        {
            std::fill(stamp_.begin(), stamp_.end(), 0);
            stampValue_ = 1;
        }
    }

    template <typename F>
    void SafeIntervalTable::forEachTouchedCell(Point2 a, Point2 b, F &&f) const
    {
        // Any point of the robot's path lies in a cell the segment touches; a section that comes
        // within R of that point is registered in that cell.
        detail::forEachCellNear(grid_, a, b, 0.0, [&](Cell c) {
            return grid_.contains(c) &&
                   detail::segmentBoxDistance2(a, b, grid_.cellMin(c), detail::cellMax(grid_, c)) <= 1e-18 &&
                   stops(f, grid_.index(c));
        });
    }

    template <typename F>
    void SafeIntervalTable::forEachTouchedCell(Cell from, Cell to, F &&f) const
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

    void SafeIntervalTable::sectionsNear(Point2 a, Point2 b, std::vector<std::uint32_t> &out) const
    {
        out.clear();
        nextStamp();
        forEachTouchedCell(a, b, [&](std::size_t idx) {
            forEachEntry(idx, [&](const BucketEntry &e) {
                if (stamp_[e.section] != stampValue_)
                {
                    stamp_[e.section] = stampValue_;
                    out.push_back(e.section);
                }
            });
        });
    }

    void SafeIntervalTable::restUnsafe(const Section &s, Point2 p, std::vector<Interval> &out)
    {
        const Point2 w = detail::sub(s.a, p);
        if (s.v.x == 0.0 && s.v.y == 0.0)
        {
            if (dot(w, w) < s.R * s.R - 1e-12)
                out.push_back({s.t0, s.t1});
            return;
        }
        double x1, x2;
        if (!crossing(w, s.v, s.R * s.R, x1, x2))
            return;
        const double b = s.t0 + std::max(x1, 0.0), e = std::min(s.t0 + x2, s.t1);
        if (e - b > kMinLength)
            out.push_back({b, e});
    }

    void SafeIntervalTable::moveUnsafe(const Section &s, Point2 p, Point2 u, double D, std::vector<Interval> &out)
    {
        // Departure sigma (relative to s.t0) and elapsed time e in [0, D]: the centre offset is
        // d = c + v sigma + B e with B = v - u, over the window 0 <= sigma + e <= T.
        const Point2 c = detail::sub(s.a, p);
        const Point2 B = detail::sub(s.v, u);
        const double R2 = s.R * s.R;
        const double T = s.t1 - s.t0;

        // Cheap rejection: if the two paths never come within R in space, they never do in time.
        const bool rests = s.v.x == 0.0 && s.v.y == 0.0;
        const Point2 q = add(p, scale(u, D));
        const Point2 sEnd = sectionEnd(s);
        // Bounding boxes R or more apart on an axis: the segments are at least R apart.
        if (std::min(p.x, q.x) - std::max(s.a.x, sEnd.x) >= s.R || std::min(s.a.x, sEnd.x) - std::max(p.x, q.x) >= s.R ||
            std::min(p.y, q.y) - std::max(s.a.y, sEnd.y) >= s.R || std::min(s.a.y, sEnd.y) - std::max(p.y, q.y) >= s.R)
            return;

        if (rests)
        {
            // Resting obstacle: elapsed times in contact form one open interval (e1, e2) (empty
            // when the path never comes within R, so no distance test first).
            double e1, e2;
            if (!crossing(c, B, R2, e1, e2))
                return;
            const double lo = std::max(e1, 0.0), hi = std::min(e2, D);
            if (hi - lo <= kMinLength)
                return;
            out.push_back({std::isfinite(s.t0) ? s.t0 - hi : -kInf, std::isfinite(s.t1) ? s.t1 - lo : kInf});
            return;
        }
        if (segmentDistance2(p, q, s.a, sEnd) >= R2)
            return;

        auto offset = [&](double sigma, double e) { return add(add(c, scale(s.v, sigma)), scale(B, e)); };
        double lo = kInf, hi = -kInf;
        auto take = [&](double sigma) {
            lo = std::min(lo, sigma);
            hi = std::max(hi, sigma);
        };

        const double vs[4][2] = {{0.0, 0.0}, {T, 0.0}, {T - D, D}, {-D, D}};
        const Point2 at[4] = {offset(vs[0][0], vs[0][1]), offset(vs[1][0], vs[1][1]), offset(vs[2][0], vs[2][1]),
                              offset(vs[3][0], vs[3][1])};
        for (int k = 0; k < 4; ++k)
        {
            const double *P = vs[k], *Q = vs[(k + 1) % 4];
            const Point2 dP = at[k];
            if (dot(dP, dP) < R2 - 1e-12)
                take(P[0]);
            double l1, l2;
            if (!crossing(dP, detail::sub(at[(k + 1) % 4], dP), R2, l1, l2))
                continue;
            // A root at a vertex may land a rounding error outside the edge; the vertex is then an extreme.
            for (double l : {l1, l2})
                if (l >= -1e-9 && l <= 1.0 + 1e-9)
                    take(P[0] + std::clamp(l, 0.0, 1.0) * (Q[0] - P[0]));
        }

        // Extremes of the collision ellipse along sigma, where it is bounded (v and B independent).
        const double BB = dot(B, B);
        const double cross = s.v.x * B.y - s.v.y * B.x;
        if (BB > 0.0 && std::abs(cross) > 1e-12 * std::sqrt(dot(s.v, s.v) * BB))
        {
            const Point2 cp = detail::sub(c, scale(B, dot(B, c) / BB));
            const Point2 vp = detail::sub(s.v, scale(B, dot(B, s.v) / BB));
            double x1, x2;
            if (crossing(cp, vp, R2, x1, x2))
                for (double sigma : {x1, x2})
                {
                    const double e = -dot(B, add(c, scale(s.v, sigma))) / BB;
                    if (e >= -1e-9 && e <= D + 1e-9 && sigma + e >= -1e-9 && sigma + e <= T + 1e-9)
                        take(sigma);
                }
        }

        if (hi - lo > kMinLength)
            out.push_back({s.t0 + lo, s.t0 + hi});
    }

    void SafeIntervalTable::mergeIntervals(std::vector<Interval> &v)
    {
        std::sort(v.begin(), v.end(), [](const Interval &a, const Interval &b) { return a.begin < b.begin; });
        std::size_t n = 0;
        for (const Interval &i : v)
        {
            if (i.end <= i.begin)
                continue;
            if (n > 0 && i.begin <= v[n - 1].end)
                v[n - 1].end = std::max(v[n - 1].end, i.end);
            else
                v[n++] = i;
        }
        v.resize(n);
    }

    std::vector<Interval> SafeIntervalTable::unsafeAtRest(Point2 p) const
    {
        std::vector<Interval> out;
        unsafeAtRest(p, out);
        return out;
    }

    void SafeIntervalTable::unsafeAtRest(Point2 p, std::vector<Interval> &out) const
    {
        std::vector<std::uint32_t> &near = scratch_;
        sectionsNear(p, p, near);
        out.clear();
        out.reserve(near.size());
        for (std::uint32_t i : near)
            restUnsafe(sections_[i], p, out);
        mergeIntervals(out);
    }

    SafeIntervalTable::Move SafeIntervalTable::makeMove(Point2 a, Point2 b) const
    {
        Move m;
        m.a = a;
        m.b = b;
        m.length = detail::norm(detail::sub(b, a));
        m.dir = m.length > 0.0 ? Point2{(b.x - a.x) / m.length, (b.y - a.y) / m.length} : Point2{0.0, 0.0};
        m.phases = timing_.phases(m.length);
        m.duration = timing_.moveDuration(m.length);
        return m;
    }

    void SafeIntervalTable::sectionDepartures(const Section &s, const Move &m, std::vector<Interval> &out) const
    {
        const MotionTiming::Phases &ph = m.phases;
        if (ph.rampTime == 0.0)
        {
            moveUnsafe(s, m.a, scale(m.dir, timing_.moveSpeed), m.length / timing_.moveSpeed, out);
            return;
        }
        const Point2 p1 = add(m.a, scale(m.dir, ph.rampDistance)), p2 = detail::sub(m.b, scale(m.dir, ph.rampDistance));
        const double D = 2.0 * ph.rampTime + ph.cruiseTime;
        capsuleUnsafe(s, m.a, p1, 0.0, ph.rampTime, out);
        capsuleUnsafe(s, p2, m.b, ph.rampTime + ph.cruiseTime, D, out);
        if (ph.cruiseTime > 0.0)
        {
            tmp_.clear();
            moveUnsafe(s, p1, scale(m.dir, ph.peakSpeed), ph.cruiseTime, tmp_);
            for (const Interval &c : tmp_)
                out.push_back({c.begin - ph.rampTime, c.end - ph.rampTime});
        }
    }

    std::vector<Interval> SafeIntervalTable::unsafeDepartures(Point2 a, Point2 b) const
    {
        if (a.x == b.x && a.y == b.y)
            return unsafeAtRest(a);
        const Move m = makeMove(a, b);
        std::vector<std::uint32_t> near;
        sectionsNear(a, b, near);
        std::vector<Interval> out;
        for (std::uint32_t i : near)
            sectionDepartures(sections_[i], m, out);
        mergeIntervals(out);
        return out;
    }

    std::vector<Interval> SafeIntervalTable::edgeUnsafeDepartures(Cell from, Cell to) const
    {
        return unsafeDepartures(grid_.center(from), grid_.center(to));
    }

    double SafeIntervalTable::earliestSafeDeparture(Cell from, Cell to, double lo, double hi)
    {
        if (!(lo <= hi))
            return kInf;
        const Point2 a = grid_.center(from), b = grid_.center(to);
        if (from == to)
            return earliestSafeDeparture(unsafeAtRest(a), lo, hi);
        const Move m = makeMove(a, b);
        // Many departures the search asks about are safe at lo itself: one that keeps every
        // obstacle clearly beyond its distance is the answer, found from the closest approach of
        // each section active during the move, without a window (departsClear).
        // The move's unsafe departures are kept per move, exact for every departure tau whose
        // whole motion [tau, tau + D] lies in the examined span [A, B] of time: the sections
        // active at some time of the span are all in.
        if (windowIndex_.size() > kMaxCachedMoves)
            clearWindows();  // bounded across many queries
        EdgeWindow &w = window(static_cast<std::uint64_t>(grid_.index(from)) << 32 | grid_.index(to));
        if (!(w.A <= lo && lo + m.duration <= w.B) && m.phases.rampTime == 0.0 && worthTryingClear())
        {
            const bool clear = departsClear(from, to, m, lo);
            clearHits_ += clear;
            if (clear)
                return lo;
        }
        const auto extend = [&](double A, double B) {
            // Grows the span to cover [A, B] (and any gap to the old span): adds the sections
            // active in the new span that were not active in the old one.
            if (B < w.A || A > w.B)
            {
                // Disjoint from the old span: start afresh rather than examine the gap.
                w.unsafe.clear();
                w.A = 1.0;
                w.B = 0.0;
            }
            const bool had = w.A <= w.B;
            if (had)
            {
                A = std::min(A, w.A);
                B = std::max(B, w.B);
            }
            nextStamp();
            const std::size_t before = w.unsafe.size();
            forEachTouchedCell(from, to, [&](std::size_t idx) {
                forEachEntryMeeting(idx, A, B, [&](const BucketEntry &e) {
                    if (stamp_[e.section] == stampValue_)
                        return;
                    stamp_[e.section] = stampValue_;
                    if (!had || e.t1 < w.A || e.t0 > w.B)
                        sectionDepartures(sections_[e.section], m, w.unsafe);
                });
            });
            if (w.unsafe.size() != before)
                mergeIntervals(w.unsafe);
            w.A = A;
            w.B = B;
        };
        double t = lo;
        if (!(w.A <= lo && lo + m.duration <= w.B))
            extend(lo, lo + m.duration + std::max(m.duration, 1.0));
        for (;;)
        {
            t = earliestSafeDeparture(w.unsafe, t, hi);
            if (!(t <= hi))
                return kInf;
            if (t + m.duration <= w.B)
                return t;
            extend(w.A, std::max(w.B, t + m.duration) + (w.B - w.A));
        }
    }

    bool SafeIntervalTable::departsClear(Cell from, Cell to, const Move &m, double tau) const
    {
        // The closest approach of each section to the robot during [tau, tau + D], against its
        // distance plus a margin: a departure that clears every section by the margin lies
        // outside each section's unsafe departures (open intervals found to within rounding,
        // far below the margin), so it is what the window would return. Sections near the
        // margin leave the answer to the window. The margin is 5e-7 m plus what 1e-9 s moves
        // the two disks apart at their relative speed: within kLatest of 0 a time's rounding is
        // under 1e-10 s. Motions further from 0 are left to the window, which works relative to
        // each section's start (a move of 1 s does not change a time of 1e299 s).
        constexpr double kLatest = 1e6;  // s
        const double D = m.length / timing_.moveSpeed, end = tau + D;
        if (!(tau > -kLatest && end < kLatest))
            return false;
        const Point2 u = scale(m.dir, timing_.moveSpeed);
        bool clear = true;
        nextStamp();
        forEachTouchedCell(from, to, [&](std::size_t idx) {
            return forEachEntryMeeting(idx, tau, end, [&](const BucketEntry &e) {
                if (stamp_[e.section] == stampValue_)
                    return false;
                stamp_[e.section] = stampValue_;
                const Section &s = sections_[e.section];
                const double T0 = std::max(s.t0, tau), T1 = std::min(s.t1, end);
                if (T0 > T1)
                    return false;
                const bool rests = s.v.x == 0.0 && s.v.y == 0.0;  // t0 may be -inf then
                const Point2 at = rests ? s.a : add(s.a, scale(s.v, T0 - s.t0));
                const Point2 d = detail::sub(at, add(m.a, scale(u, T0 - tau)));
                const Point2 w = detail::sub(s.v, u);
                const double ww = dot(w, w);
                const double k = ww > 0.0 ? std::clamp(-dot(d, w) / ww, 0.0, T1 - T0) : 0.0;
                const Point2 c = add(d, scale(w, k));
                const double margin = 5e-7 + 1e-9 * (std::abs(w.x) + std::abs(w.y));
                clear = dot(c, c) > (s.R + margin) * (s.R + margin);
                return !clear;
            });
        });
        return clear;
    }

    bool SafeIntervalTable::worthTryingClear()
    {
        // A failed try costs its sections again in the window: tried while at least a quarter of
        // the recent tries answered (one in 16 is tried anyway, to notice a change), the counts
        // halved every 1,024 tries. Only the cost depends on it, never an answer.
        if (++clearCalls_ == 1024)
        {
            clearCalls_ /= 2;
            clearTries_ /= 2;
            clearHits_ /= 2;
        }
        if (4 * clearHits_ < clearTries_ && clearCalls_ % 16 != 0)
            return false;
        ++clearTries_;
        return true;
    }

    void SafeIntervalTable::clearWindows() { windowIndex_.clear(); }

    SafeIntervalTable::EdgeWindow &SafeIntervalTable::window(std::uint64_t key)
    {
        bool inserted;
        const std::uint32_t k = windowIndex_.findOrInsert(key, static_cast<std::uint32_t>(windowIndex_.size()), inserted);
        if (!inserted)
            return windowPool_[k];
        if (windowPool_.size() <= k)
            windowPool_.emplace_back();
        EdgeWindow &w = windowPool_[k];
        w.A = 1.0;
        w.B = 0.0;
        w.unsafe.clear();
        return w;
    }

    const std::vector<Interval> &SafeIntervalTable::cellIntervals(Cell c)
    {
        const std::size_t idx = grid_.index(c);
        if (cellCached_[idx])
            return *cellList_[idx];
        if (cellList_[idx] == nullptr)
            cellList_[idx] = &cellLists_.emplace_back();  // a deque: no list moves
        std::vector<Interval> &safe = *cellList_[idx];
        unsafeAtRest(grid_.center(c), restScratch_);
        safe.reserve(restScratch_.size() + 1);
        double cur = 0.0;
        for (const Interval &u : restScratch_)
        {
            if (u.begin - cur > kMinLength)
                safe.push_back({cur, u.begin});
            cur = std::max(cur, u.end);
        }
        if (std::isfinite(cur))
            safe.push_back({cur, kInf});
        cellCached_[idx] = 1;
        return safe;
    }

    double SafeIntervalTable::earliestSafeDeparture(const std::vector<Interval> &unsafe, double lo, double hi)
    {
        double t = lo;
        // Unsafe intervals are sorted and disjoint; their ends are safe (touching).
        auto it = std::upper_bound(unsafe.begin(), unsafe.end(), t,
                                   [](double x, const Interval &i) { return x < i.end; });
        for (; it != unsafe.end() && it->begin < t; ++it)
            t = it->end;
        return t <= hi ? t : kInf;
    }
}
