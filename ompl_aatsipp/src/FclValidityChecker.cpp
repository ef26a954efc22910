#include "ompl_aatsipp/FclValidityChecker.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/Geometry.h"

#include "FclBroadphase.h"

namespace ompl_aatsipp
{
    namespace
    {
        // Open disks: touching is allowed, only overlap deeper than this counts as collision.
        constexpr double kTouchTolerance = 1e-9;

        std::string str(double v)
        {
            std::ostringstream s;
            s.precision(10);
            s << v;
            return s.str();
        }
    }

    struct FclValidityChecker::Impl
    {
        double radius = 0.0;
        double gridWidth = 0.0;   // m
        double gridHeight = 0.0;  // m
        std::vector<detail::AxisBox> boxes;
        double thickness = 0.0;  // m, of the boxes in z

        Grid grid;  // a copy: checkers of other scenarios with the same grid share this

        Impl(const Grid &cells, double robotRadius)
          : radius(robotRadius), gridWidth(cells.width() * cells.cellSize()), gridHeight(cells.height() * cells.cellSize()),
            grid(cells)
        {
            const double cs = grid.cellSize();
            // Thick enough in z that FCL never takes a z face as the nearest one for a centre inside a box.
            thickness = 4.0 * cs + 2.0 * robotRadius;
            // Horizontal runs of blocked cells become one box each: fewer objects, same union.
            for (int row = 0; row < grid.height(); ++row)
            {
                const double y0 = (grid.height() - row - 1) * cs;
                for (int col = 0; col < grid.width();)
                {
                    if (!grid.isBlocked({col, row}))
                    {
                        ++col;
                        continue;
                    }
                    const int start = col;
                    while (col < grid.width() && grid.isBlocked({col, row}))
                        ++col;
                    boxes.push_back({start * cs, y0, col * cs, y0 + cs});
                }
            }
            // The one-cell ring just outside the grid: its border is a wall.
            boxes.push_back({-cs, gridHeight, gridWidth + cs, gridHeight + cs});
            boxes.push_back({-cs, -cs, gridWidth + cs, 0.0});
            boxes.push_back({-cs, 0.0, 0.0, gridHeight});
            boxes.push_back({gridWidth, 0.0, gridWidth + cs, gridHeight});
        }

        bool insideGrid(double x, double y) const { return x >= 0.0 && y >= 0.0 && x <= gridWidth && y <= gridHeight; }

        /** FCL's broadphase over the boxes, made on the first static query (src/FclBroadphase.h). */
        const detail::BlockedCellsBroadphase &cells() const
        {
            std::call_once(built, [&] {
                try
                {
                    broadphase = detail::makeBlockedCellsBroadphase(boxes, thickness);
                }
                catch (const std::runtime_error &e)
                {
                    throw ompl::Exception(std::string("FclValidityChecker: ") + e.what());
                }
            });
            return *broadphase;
        }

        bool staticCollision(double x, double y) const
        {
            // Shrinking by the tolerance makes touching legal; the floor keeps microscopic robots a sphere.
            const double r = std::max(radius - kTouchTolerance, 0.5 * radius);
            return !clearOfBlockedCells(x, y, r) && cells().overlaps(x, y, r);
        }

        /**
         * The grid is its own broadphase: a disk whose bounding box lies in the grid and meets no
         * blocked cell (closed cells, so that a touch of a border counts) overlaps no box, and FCL
         * is not asked. A robot at a free cell's centre, half a cell wide, is answered this way.
         */
        bool clearOfBlockedCells(double x, double y, double r) const
        {
            // The cells of the disk's box, widened by far less than the touch tolerance so that a
            // cell it touches is among them; cells outside the grid count as blocked.
            constexpr double kWiden = 1e-10;
            return !detail::forEachCellNear(grid, {x, y}, {x, y}, r + kWiden * grid.cellSize(),
                                            [&](Cell c) { return grid.isBlocked(c); });
        }

        // Distance of the disk's boundary to the blocked cells; negative (minus the deepest
        // penetration) when they overlap.
        double staticClearance(double x, double y) const
        {
            if (!insideGrid(x, y))
                return -(radius + detail::pointBoxDistance({x, y}, {0.0, 0.0}, {gridWidth, gridHeight}));
            return cells().clearance(x, y, radius);
        }

    private:
        mutable std::once_flag built;  // a throwing build leaves it unset: the next query tries again
        mutable std::unique_ptr<const detail::BlockedCellsBroadphase> broadphase;
    };

    FclValidityChecker::FclValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                           std::shared_ptr<const Scenario> scenario, double inflate)
      : ompl::base::StateValidityChecker(si), scenario_(std::move(scenario)), inflate_(0.0)
    {
        if (!si || !dynamic_cast<const TimeAugmentedStateSpace *>(si->getStateSpace().get()))
            throw ompl::Exception("FclValidityChecker: the space information must use a TimeAugmentedStateSpace");
        if (!scenario_)
            throw ompl::Exception("FclValidityChecker: the scenario is null");
        const double r = scenario_->robot.radius;
        if (!std::isfinite(r) || r <= 0.0)
            throw ompl::Exception("FclValidityChecker: robot radius must be a positive finite number, got " + str(r));
        if (scenario_->grid.width() <= 0 || scenario_->grid.height() <= 0)
            throw ompl::Exception("FclValidityChecker: the scenario's grid is empty");
        setInflate(inflate);
        impl_ = std::make_shared<const Impl>(scenario_->grid, r);
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    FclValidityChecker::FclValidityChecker(const ompl::base::SpaceInformationPtr &si, const FclValidityChecker &other,
                                           std::shared_ptr<const Scenario> scenario, double inflate)
      : ompl::base::StateValidityChecker(si), scenario_(std::move(scenario)), inflate_(0.0), impl_(other.impl_)
    {
        if (!si || !dynamic_cast<const TimeAugmentedStateSpace *>(si->getStateSpace().get()))
            throw ompl::Exception("FclValidityChecker: the space information must use a TimeAugmentedStateSpace");
        if (!scenario_)
            throw ompl::Exception("FclValidityChecker: the scenario is null");
        const Grid &a = scenario_->grid, &b = other.scenario().grid;
        bool sameGrid = a.width() == b.width() && a.height() == b.height() && a.cellSize() == b.cellSize();
        for (int row = 0; sameGrid && row < a.height(); ++row)
            for (int col = 0; sameGrid && col < a.width(); ++col)
                sameGrid = a.isBlocked({col, row}) == b.isBlocked({col, row});
        if (!sameGrid || scenario_->robot.radius != other.scenario().robot.radius)
            throw ompl::Exception("FclValidityChecker: sharing a checker's cells needs its grid and robot radius");
        setInflate(inflate);
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    FclValidityChecker::~FclValidityChecker() = default;

    void FclValidityChecker::setInflate(double inflate)
    {
        if (!std::isfinite(inflate) || inflate < 0.0)
            throw ompl::Exception("FclValidityChecker: inflate must be a non-negative finite distance (m), got " +
                                  str(inflate));
        inflate_ = inflate;
    }

    void FclValidityChecker::setWaivedObstacles(const std::vector<std::size_t> &waived)
    {
        std::vector<bool> flags(scenario_->obstacles.size(), false);
        for (std::size_t i : waived)
        {
            if (i >= flags.size())
                throw ompl::Exception("FclValidityChecker: waived obstacle " + std::to_string(i) + " of " +
                                      std::to_string(flags.size()));
            flags[i] = true;
        }
        waived_ = std::move(flags);
        waivedList_ = waived;
    }

    bool FclValidityChecker::isValid(const ompl::base::State *state) const
    {
        const auto *s = state->as<TimeAugmentedStateSpace::StateType>();
        const double x = s->getX(), y = s->getY(), t = s->getTime();
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(t))
            return false;
        // Cells outside the grid are blocked, however far out the centre is.
        if (!impl_->insideGrid(x, y) || impl_->staticCollision(x, y))
            return false;
        const double r = scenario_->robot.radius;
        for (std::size_t i = 0; i < scenario_->obstacles.size(); ++i)
        {
            const DynamicObstacle &o = scenario_->obstacles[i];
            const TimedPose p = o.at(t);
            if (std::hypot(x - p.x, y - p.y) < r + o.radius + inflateFor(i, false) - kTouchTolerance)
                return false;
        }
        return true;
    }

    double FclValidityChecker::clearance(const ompl::base::State *state) const
    {
        const auto *s = state->as<TimeAugmentedStateSpace::StateType>();
        const double x = s->getX(), y = s->getY(), t = s->getTime();
        double c = impl_->staticClearance(x, y);
        const double r = scenario_->robot.radius;
        for (std::size_t i = 0; i < scenario_->obstacles.size(); ++i)
        {
            const DynamicObstacle &o = scenario_->obstacles[i];
            const TimedPose p = o.at(t);
            c = std::min(c, std::hypot(x - p.x, y - p.y) - r - o.radius - inflateFor(i, false));
        }
        return c;
    }
}
