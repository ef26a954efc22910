#include "ompl_aatsipp/FclValidityChecker.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/Geometry.h"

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
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;
        fcl::DynamicAABBTreeCollisionManagerd manager;

        Impl(const Grid &grid, double robotRadius)
          : radius(robotRadius), gridWidth(grid.width() * grid.cellSize()), gridHeight(grid.height() * grid.cellSize())
        {
            const double cs = grid.cellSize();
            // Thick enough in z that FCL never takes a z face as the nearest one for a centre inside a box.
            const double thickness = 4.0 * cs + 2.0 * robotRadius;
            const auto addBox = [&](double x0, double y0, double x1, double y1) {
                auto box = std::make_shared<fcl::Boxd>(x1 - x0, y1 - y0, thickness);
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = fcl::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0);
                boxes.push_back(std::make_unique<fcl::CollisionObjectd>(box, tf));
            };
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
                    addBox(start * cs, y0, col * cs, y0 + cs);
                }
            }
            // The one-cell ring just outside the grid: its border is a wall.
            addBox(-cs, gridHeight, gridWidth + cs, gridHeight + cs);
            addBox(-cs, -cs, gridWidth + cs, 0.0);
            addBox(-cs, 0.0, 0.0, gridHeight);
            addBox(gridWidth, 0.0, gridWidth + cs, gridHeight);

            std::vector<fcl::CollisionObjectd *> objects;
            for (const auto &b : boxes)
                objects.push_back(b.get());
            manager.registerObjects(objects);
            manager.setup();
        }

        bool insideGrid(double x, double y) const { return x >= 0.0 && y >= 0.0 && x <= gridWidth && y <= gridHeight; }

        // A fresh object per query: FCL's CollisionObject constructor writes to its geometry, so
        // sharing one between threads would race.
        static fcl::CollisionObjectd sphereAt(double r, double x, double y)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = fcl::Vector3d(x, y, 0.0);
            return fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(r), tf);
        }

        bool staticCollision(double x, double y) const
        {
            // Shrinking by the tolerance makes touching legal; the floor keeps microscopic robots a sphere.
            auto robot = sphereAt(std::max(radius - kTouchTolerance, 0.5 * radius), x, y);
            fcl::DefaultCollisionData<double> data;
            manager.collide(&robot, &data, fcl::DefaultCollisionFunction<double>);
            return data.result.isCollision();
        }

        // Distance of the disk's boundary to the blocked cells; negative (minus the deepest
        // penetration) when they overlap.
        double staticClearance(double x, double y) const
        {
            if (!insideGrid(x, y))
                return -(radius + detail::pointBoxDistance({x, y}, {0.0, 0.0}, {gridWidth, gridHeight}));
            auto robot = sphereAt(radius, x, y);
            fcl::DefaultDistanceData<double> dist;
            manager.distance(&robot, &dist, fcl::DefaultDistanceFunction<double>);
            if (dist.result.min_distance > 0.0)
                return dist.result.min_distance;
            fcl::DefaultCollisionData<double> col;
            col.request.num_max_contacts = boxes.size();
            col.request.enable_contact = true;
            manager.collide(&robot, &col, fcl::DefaultCollisionFunction<double>);
            double depth = 0.0;
            for (std::size_t i = 0; i < col.result.numContacts(); ++i)
                depth = std::max(depth, col.result.getContact(i).penetration_depth);
            return -depth;
        }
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
