// The module libompl_aatsipp_fcl.so: FCL's broadphase over the blocked cells (FclBroadphase.h).
// Only its two C entry points are exported.

#include "FclBroadphase.h"

#include <algorithm>
#include <exception>
#include <memory>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

namespace
{
    using ompl_aatsipp::detail::AxisBox;

    class FclBoxes final : public ompl_aatsipp::detail::BlockedCellsBroadphase
    {
    public:
        FclBoxes(const AxisBox *boxes, std::size_t count, double thickness)
        {
            for (std::size_t i = 0; i < count; ++i)
            {
                const AxisBox &b = boxes[i];
                auto box = std::make_shared<fcl::Boxd>(b.x1 - b.x0, b.y1 - b.y0, thickness);
                fcl::Transform3d tf = fcl::Transform3d::Identity();
                tf.translation() = fcl::Vector3d(0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1), 0.0);
                boxes_.push_back(std::make_unique<fcl::CollisionObjectd>(box, tf));
            }
            std::vector<fcl::CollisionObjectd *> objects;
            for (const auto &b : boxes_)
                objects.push_back(b.get());
            manager_.registerObjects(objects);
            manager_.setup();
        }

        bool overlaps(double x, double y, double r) const override
        {
            auto robot = sphereAt(r, x, y);
            fcl::DefaultCollisionData<double> data;
            manager_.collide(&robot, &data, fcl::DefaultCollisionFunction<double>);
            return data.result.isCollision();
        }

        double clearance(double x, double y, double r) const override
        {
            auto robot = sphereAt(r, x, y);
            fcl::DefaultDistanceData<double> dist;
            manager_.distance(&robot, &dist, fcl::DefaultDistanceFunction<double>);
            if (dist.result.min_distance > 0.0)
                return dist.result.min_distance;
            fcl::DefaultCollisionData<double> col;
            col.request.num_max_contacts = boxes_.size();
            col.request.enable_contact = true;
            manager_.collide(&robot, &col, fcl::DefaultCollisionFunction<double>);
            double depth = 0.0;
            for (std::size_t i = 0; i < col.result.numContacts(); ++i)
                depth = std::max(depth, col.result.getContact(i).penetration_depth);
            return -depth;
        }

    private:
        // A fresh object per query: FCL's CollisionObject constructor writes to its geometry, so
        // sharing one between threads would race.
        static fcl::CollisionObjectd sphereAt(double r, double x, double y)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() = fcl::Vector3d(x, y, 0.0);
            return fcl::CollisionObjectd(std::make_shared<fcl::Sphered>(r), tf);
        }

        std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes_;
        fcl::DynamicAABBTreeCollisionManagerd manager_;
    };
}

extern "C" __attribute__((visibility("default"))) int ompl_aatsipp_fcl_abi()
{
    return ompl_aatsipp::detail::kFclModuleAbi;
}

extern "C" __attribute__((visibility("default"))) ompl_aatsipp::detail::BlockedCellsBroadphase *
ompl_aatsipp_fcl_broadphase(const AxisBox *boxes, std::size_t count, double thickness, std::string *error)
{
    try
    {
        return new FclBoxes(boxes, count, thickness);
    }
    catch (const std::exception &e)
    {
        if (error)
            *error = e.what();
        return nullptr;
    }
}
