#include "ObstacleIndex.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace ompl_aatsipp::detail
{
    std::shared_ptr<const ObstacleIndex::Patterns> ObstacleIndex::touchPatterns(double cellSize)
    {
        // Cells touched by the segment between the centres of cell (0, 0) and cell (dc, dr), in
        // cell units with rows as y (a reflection of the metric frame, which keeps distances);
        // the same for every index of a cell size, so made once per size and shared.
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
                        if (segmentBoxDistance2(a, b, {double(c), double(r)}, {c + 1.0, r + 1.0}) <=
                            1e-18 / (cellSize * cellSize))
                            cells.emplace_back(c, r);
            }
        known = patterns;
        return known;
    }

    ObstacleIndex::ObstacleIndex(const Scenario &scenario, double robotRadius, const MotionTiming &timing, double inflate)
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
            forEachSectionOf(o, [&](const ObstacleSection &sec, Point2 end) {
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
    void ObstacleIndex::forEachRegion(CellBox box, F &&f) const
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

    void ObstacleIndex::ChunkBounds::add(Point2 a, Point2 e, double r)
    {
        xmin = std::min(xmin, std::min(a.x, e.x));
        xmax = std::max(xmax, std::max(a.x, e.x));
        ymin = std::min(ymin, std::min(a.y, e.y));
        ymax = std::max(ymax, std::max(a.y, e.y));
        range = std::max(range, r);
    }

    ObstacleIndex::CellBox ObstacleIndex::chunkBox(const ChunkBounds &b) const
    {
        // The bounding box of the chunk's paths, widened by the largest band distance and one
        // more cell against the rounding of the bands' own arithmetic (which divides the same
        // coordinates by the cell size), clamped to the grid.
        const double cs = grid_.cellSize(), W = grid_.width(), H = grid_.height();
        const int c0 = floorIndex((b.xmin - b.range) / cs, -2.0, W + 1.0) - 1;
        const int c1 = floorIndex((b.xmax + b.range) / cs, -2.0, W + 1.0) + 1;
        // y = (H - row - 1) * cs .. (H - row) * cs: the top row from the largest y.
        const int r0 = static_cast<int>(H) - 1 - floorIndex((b.ymax + b.range) / cs, -2.0, H + 1.0) - 1;
        const int r1 = static_cast<int>(H) - 1 - floorIndex((b.ymin - b.range) / cs, -2.0, H + 1.0) + 1;
        return {std::max(c0, 0), std::min(c1, grid_.width() - 1), std::max(r0, 0), std::min(r1, grid_.height() - 1)};
    }

    void ObstacleIndex::buildRegion(std::size_t region) const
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

    ObstacleIndex::CellBox ObstacleIndex::bandBox(const ObstacleSection &s) const
    {
        // The band's columns (as CellBand makes them) and the rows of all of them together,
        // clamped to the grid. Over the whole span of columns the band's rows come from the
        // path's two ends, computed as CellBand::rows computes them (y = a.y + u dy for u = 0
        // and 1: the span reaches a full `range` beyond the ends, unless clamped to the grid,
        // where these rows hold its own), and every column's rows from points between them:
        // rounding is monotone, so they lie within.
        const Point2 e = sectionEnd(s);
        const double range = s.Rplain + inflate_, cs = grid_.cellSize(), W = grid_.width(), H = grid_.height();
        const int c0 = floorIndex((std::min(s.a.x, e.x) - range) / cs, -1.0, W + 1.0);
        const int c1 = floorIndex((std::max(s.a.x, e.x) + range) / cs, -2.0, W);
        const double yb = s.a.y + (e.y - s.a.y);
        const double ylo = std::min(s.a.y, yb) - range, yhi = std::max(s.a.y, yb) + range;
        const int top = static_cast<int>(H) - 1 - floorIndex(yhi / cs, -2.0, H);
        const int bottom = static_cast<int>(H) - 1 - floorIndex(ylo / cs, -1.0, H + 1.0);
        return {std::max(c0, 0), std::min(c1, grid_.width() - 1), std::max(top, 0), std::min(bottom, grid_.height() - 1)};
    }

    void ObstacleIndex::buildBlockBuckets(std::size_t block) const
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
            const ObstacleSection &sec = sections_[id];
            const CellBand band(grid_, sec.a, sectionEnd(sec), sec.Rplain + inflate_);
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

    bool ObstacleIndex::startsBefore(const BucketEntry &x, const BucketEntry &y) { return x.t0 < y.t0; }

    bool ObstacleIndex::endsAfter(const BucketEntry &x, const BucketEntry &y) { return x.t1 > y.t1; }

    bool ObstacleIndex::isLong(const BucketEntry &e)
    {
        return !(static_cast<double>(e.t1) - static_cast<double>(e.t0) <= kShortSpan);
    }

    std::uint32_t ObstacleIndex::arrange(BucketEntry *begin, BucketEntry *end)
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
    void ObstacleIndex::forEachSectionOf(const DynamicObstacle &o, F &&f)
    {
        if (o.waypoints.empty())
            return;
        const double R = radius_ + o.radius + inflate_, Rplain = radius_ + o.radius;
        const std::uint32_t id = obstacleCount_++;
        // Resting at the first waypoint before it: an obstacle already in contact at t = 0
        // must make t = 0 itself unsafe, not the open end of an interval.
        const TimedPose &first = o.waypoints.front();
        f(ObstacleSection{{first.x, first.y}, {0.0, 0.0}, -kInf, first.t, R, Rplain, id}, Point2{first.x, first.y});
        for (std::size_t k = 0; k < o.waypoints.size(); ++k)
        {
            const TimedPose &w = o.waypoints[k];
            if (k + 1 == o.waypoints.size())
            {
                f(ObstacleSection{{w.x, w.y}, {0.0, 0.0}, w.t, kInf, R, Rplain, id}, Point2{w.x, w.y});
                break;
            }
            const TimedPose &n = o.waypoints[k + 1];
            const double dt = n.t - w.t;
            if (dt <= 0.0)
                continue;  // an instantaneous change of heading
            const ObstacleSection s{{w.x, w.y}, {(n.x - w.x) / dt, (n.y - w.y) / dt}, w.t, n.t, R, Rplain, id};
            f(s, sectionEnd(s));
        }
    }

    void ObstacleIndex::addObstacle(const DynamicObstacle &o, std::vector<std::size_t> &cells)
    {
        forEachSectionOf(o, [&](const ObstacleSection &s, Point2) { addSection(s, cells); });
    }

    void ObstacleIndex::addReservation(Point2 p, double radius, double t0, double t1, std::vector<std::size_t> &cells)
    {
        addSection({p, {0.0, 0.0}, t0, t1, radius_ + radius + inflate_, radius_ + radius, obstacleCount_++}, cells);
    }

    void ObstacleIndex::replaceObstacle(std::size_t i, const DynamicObstacle &o, std::vector<std::size_t> &cells)
    {
        if (i >= obstacleCount_)
            throw std::out_of_range("ObstacleIndex::replaceObstacle: obstacle " + std::to_string(i) + " of " +
                                    std::to_string(obstacleCount_));
        // Its waiver: on every section, on its final rest only (waiveInflation), or none.
        bool restWaived = false, otherInflated = false;
        for (ObstacleSection &s : sections_)
            if (s.obstacle == i && s.Rplain > 0.0)
            {
                const bool plain = s.R == s.Rplain && inflate_ > 0.0;
                if (restsForEver(s))
                    restWaived = plain;
                else
                    otherInflated = otherInflated || !plain;
                forEachBucketOf(s, [&](std::size_t idx) { cells.push_back(idx); });
                s.R = s.Rplain = 0.0;  // retired
            }
        // forEachSectionOf numbers the sections as the next obstacle: as obstacle i here.
        const std::uint32_t count = obstacleCount_;
        obstacleCount_ = static_cast<std::uint32_t>(i);
        forEachSectionOf(o, [&](ObstacleSection s, Point2) {
            if (restWaived && (restsForEver(s) || !otherInflated))
                s.R = s.Rplain;
            addSection(s, cells);
        });
        obstacleCount_ = count;
        dropRetiredRests();
    }

    void ObstacleIndex::waiveInflation(const std::vector<std::size_t> &obstacles, const std::vector<std::size_t> &finalRestOnly,
                                       const std::vector<double> &until)
    {
        std::vector<std::uint8_t> waived(obstacleCount_, 0);  // 1: sections before its end, 2: the rest after the last waypoint
        std::vector<double> ends(obstacleCount_, kInf);
        for (std::size_t i : finalRestOnly)
            if (i < waived.size())
                waived[i] = 2;
        for (std::size_t k = 0; k < obstacles.size(); ++k)
            if (obstacles[k] < waived.size())
            {
                waived[obstacles[k]] = 1;
                ends[obstacles[k]] = k < until.size() ? until[k] : kInf;
            }
        // A waiver that ends: the section across its end is retired and added again as two, so
        // that the waiver holds on whole sections.
        std::vector<std::size_t> cells;
        bool retired = false;
        for (std::uint32_t id = 0, n = static_cast<std::uint32_t>(sections_.size()); id < n; ++id)
        {
            const ObstacleSection s = sections_[id];  // a copy: addSection grows the list
            const double u = s.Rplain > 0.0 && waived[s.obstacle] == 1 ? ends[s.obstacle] : kInf;
            if (!(s.t0 < u && u < s.t1))
                continue;
            ObstacleSection before = s, after = s;
            before.t1 = after.t0 = u;
            if (s.v.x != 0.0 || s.v.y != 0.0)
                after.a = add(s.a, scale(s.v, u - s.t0));
            sections_[id].R = sections_[id].Rplain = 0.0;
            retired = true;
            addSection(before, cells);
            addSection(after, cells);
        }
        if (retired)
            dropRetiredRests();
        for (ObstacleSection &s : sections_)
            if (s.Rplain > 0.0)  // retired sections stay out of reach
            {
                const std::uint8_t w = waived[s.obstacle];
                const bool plain = (w == 1 && s.t1 <= ends[s.obstacle]) || (w == 2 && restsForEver(s));
                s.R = plain ? s.Rplain : s.Rplain + inflate_;
            }
    }

    void ObstacleIndex::dropRetiredRests()
    {
        restingForever_.erase(std::remove_if(restingForever_.begin(), restingForever_.end(),
                                             [&](std::uint32_t k) { return sections_[k].Rplain == 0.0; }),
                              restingForever_.end());
    }

    BucketEntry ObstacleIndex::cellEntry(const BucketEntry &whole, std::size_t idx) const
    {
        const std::uint32_t id = whole.section;
        const ObstacleSection &s = sections_[id];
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
        if (!crossing(sub(s.a, grid_.center(grid_.cellOf(idx))), path, reach * reach, u1, u2) || u2 <= 0.0 ||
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

    BucketEntry BucketEntry::of(double t0in, double t1in, std::uint32_t id)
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
    void ObstacleIndex::forEachBucketOf(const ObstacleSection &s, F &&f) const
    {
        // The cells of the band forEachCellNear walks around the section's path, with the full
        // inflation whatever waiveInflation does later: a conservative candidate list (the
        // section tests themselves are exact), and narrow around long diagonal moves.
        forEachCellNear(grid_, s.a, sectionEnd(s), s.Rplain + inflate_, [&](Cell c) {
            if (grid_.contains(c))
                f(grid_.index(c));
            return false;
        });
    }

    template <typename F>
    void ObstacleIndex::forEachEntry(std::size_t idx, F &&f) const
    {
        if (cellCount_[idx] == kUnbuilt)
            buildBlockBuckets(blockOf(grid_.cellOf(idx)));
        for (const BucketEntry *e = cellFirst_[idx], *end = e + cellCount_[idx]; e < end; ++e)
            f(*e);
        if (!extra_.empty())
            for (const BucketEntry &e : extra_[idx].entries)
                f(e);
    }

    void ObstacleIndex::addSection(const ObstacleSection &s, std::vector<std::size_t> &cells)
    {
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
            cells.push_back(idx);
        });
    }

    void ObstacleIndex::nextStamp() const
    {
        if (++stampValue_ == 0)
        {
            std::fill(stamp_.begin(), stamp_.end(), 0);
            stampValue_ = 1;
        }
    }

    void ObstacleIndex::sectionsNear(Point2 a, Point2 b, std::vector<std::uint32_t> &out) const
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

    std::vector<Interval> ObstacleIndex::unsafeAtRest(Point2 p) const
    {
        std::vector<Interval> out;
        unsafeAtRest(p, out);
        return out;
    }

    void ObstacleIndex::unsafeAtRest(Point2 p, std::vector<Interval> &out, bool inflated) const
    {
        std::vector<std::uint32_t> &near = scratch_;
        sectionsNear(p, p, near);
        out.clear();
        out.reserve(near.size());
        for (std::uint32_t i : near)
        {
            if (inflated)
                restUnsafe(sections_[i], p, out);
            else
            {
                ObstacleSection contact = sections_[i];
                contact.R = contact.Rplain;
                restUnsafe(contact, p, out);
            }
        }
        mergeIntervals(out);
    }

    bool ObstacleIndex::overlapsAt(Point2 p, double t, bool inflated) const
    {
        std::vector<std::uint32_t> &near = scratch_;
        sectionsNear(p, p, near);
        for (std::uint32_t i : near)
        {
            const ObstacleSection &s = sections_[i];
            if (t < s.t0 || t > s.t1)
                continue;
            const double R = inflated ? s.R : s.Rplain;
            const Point2 w = sub(add(s.a, scale(s.v, t - s.t0)), p);
            if (dot(w, w) < R * R - 1e-12)
                return true;
        }
        return false;
    }

    std::vector<Interval> ObstacleIndex::unsafeDepartures(Point2 a, Point2 b) const
    {
        if (a.x == b.x && a.y == b.y)
            return unsafeAtRest(a);
        const RobotMove m = makeMove(a, b, timing_);
        std::vector<std::uint32_t> near;
        sectionsNear(a, b, near);
        std::vector<Interval> out;
        for (std::uint32_t i : near)
            sectionDepartures(sections_[i], m, out);
        mergeIntervals(out);
        return out;
    }
}
