#ifndef OMPL_AATSIPP_TESTS_CONTROL_TESTWORKSPACE_H
#define OMPL_AATSIPP_TESTS_CONTROL_TESTWORKSPACE_H

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "control/Workspace.h"

namespace ompl_aatsipp::control::test
{
    /** @brief A disk moving along (t, x, y) keyframes, resting before the first and after the last. */
    struct MovingDisk
    {
        struct Key
        {
            double t, x, y;
        };
        std::string id;
        double radius = 0.5;
        std::vector<Key> keys;
    };

    /** @brief Moving disks and an optional wall, the half-plane x >= wallX. */
    class TestWorkspace : public Workspace
    {
    public:
        double radius = 0.5;
        std::vector<MovingDisk> disks;
        bool hasWall = false;
        double wallX = 0.0;
        mutable std::size_t staticQueries = 0;

        double robotRadius() const override { return radius; }

        double staticDistance(double x, double, double range) const override
        {
            ++staticQueries;
            if (!hasWall)
                return range;
            return std::min(range, std::max(0.0, wallX - x));
        }

        std::size_t numObstacles() const override { return disks.size(); }
        std::string obstacleId(std::size_t i) const override { return disks[i].id; }

        ObstacleDisk obstacleAt(std::size_t i, double t) const override
        {
            const MovingDisk &d = disks[i];
            if (t <= d.keys.front().t)
                return {d.keys.front().x, d.keys.front().y, d.radius};
            for (std::size_t k = 1; k < d.keys.size(); ++k)
                if (t <= d.keys[k].t)
                {
                    const MovingDisk::Key &a = d.keys[k - 1];
                    const MovingDisk::Key &b = d.keys[k];
                    const double w = (t - a.t) / (b.t - a.t);
                    return {a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), d.radius};
                }
            return {d.keys.back().x, d.keys.back().y, d.radius};
        }

        /// false: the check bounds the disks' motion by maxObstacleSpeed() alone
        bool withSections = true;

        bool obstacleSections(std::size_t i, double t0, double t1, std::vector<ObstacleSection> &sections) const override
        {
            sections.clear();
            if (!withSections)
                return false;
            const MovingDisk &d = disks[i];
            double t = t0;
            ObstacleDisk from = obstacleAt(i, t0);
            for (const MovingDisk::Key &k : d.keys)
                if (k.t > t && k.t < t1)
                {
                    sections.push_back({t, k.t, from.x, from.y, k.x, k.y, d.radius});
                    t = k.t;
                    from = {k.x, k.y, d.radius};
                }
            const ObstacleDisk to = obstacleAt(i, t1);
            sections.push_back({t, t1, from.x, from.y, to.x, to.y, d.radius});
            return true;
        }

        double maxObstacleSpeed() const override
        {
            double speed = 0.0;
            for (const MovingDisk &d : disks)
                for (std::size_t k = 1; k < d.keys.size(); ++k)
                {
                    const MovingDisk::Key &a = d.keys[k - 1];
                    const MovingDisk::Key &b = d.keys[k];
                    speed = std::max(speed, std::hypot(b.x - a.x, b.y - a.y) / (b.t - a.t));
                }
            return speed;
        }
    };
}

#endif
