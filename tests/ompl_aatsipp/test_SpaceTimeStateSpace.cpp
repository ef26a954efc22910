// Built only against OMPL 1.6 or later, which has ompl::base::SpaceTimeStateSpace: where the two
// spaces agree and where they differ (docs/ompl-versions.md).
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SpaceTimeStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/OmplCompat.h"

namespace ob = ompl::base;
using ompl_aatsipp::TimeAugmentedStateSpace;

namespace
{
    static_assert(ompl_aatsipp::detail::kOmplHasSpaceTimeStateSpace);

    struct Pair
    {
        Pair(double vMax, double timeWeight)
          : ours(std::make_shared<TimeAugmentedStateSpace>(vMax, timeWeight))
          , omplSpace(std::make_shared<ob::SpaceTimeStateSpace>(std::make_shared<ob::SE2StateSpace>(), vMax, timeWeight))
          , a(ours), b(ours), oa(omplSpace), ob_(omplSpace)
        {
        }

        void set(double xa, double ya, double yawa, double ta, double xb, double yb, double yawb, double tb)
        {
            a->set(xa, ya, yawa, ta);
            b->set(xb, yb, yawb, tb);
            setOmpl(oa.get(), xa, ya, yawa, ta);
            setOmpl(ob_.get(), xb, yb, yawb, tb);
        }

        static void setOmpl(ob::State *s, double x, double y, double yaw, double t)
        {
            auto *c = s->as<ob::CompoundState>();
            c->as<ob::SE2StateSpace::StateType>(0)->setXY(x, y);
            c->as<ob::SE2StateSpace::StateType>(0)->setYaw(yaw);
            c->as<ob::TimeStateSpace::StateType>(1)->position = t;
        }

        std::shared_ptr<TimeAugmentedStateSpace> ours;
        std::shared_ptr<ob::SpaceTimeStateSpace> omplSpace;
        ob::ScopedState<TimeAugmentedStateSpace> a, b;
        ob::ScopedState<> oa, ob_;
    };
}

TEST(SpaceTimeStateSpace, SameDistanceAndTimesAtOneHeading)
{
    ompl::RNG rng(7);
    for (const double vMax : {0.5, 1.0, 3.0})
        for (const double w : {0.0, 0.3, 0.5, 1.0})
        {
            Pair p(vMax, w);
            for (int i = 0; i < 500; ++i)
            {
                const double yaw = rng.uniformReal(-3.0, 3.0);
                p.set(rng.uniformReal(0, 10), rng.uniformReal(0, 10), yaw, rng.uniformReal(0, 20), rng.uniformReal(0, 10),
                      rng.uniformReal(0, 10), yaw, rng.uniformReal(0, 20));
                const double ds = p.ours->distanceSpace(p.a.get(), p.b.get());
                const double dt = TimeAugmentedStateSpace::distanceTime(p.a.get(), p.b.get());
                if (std::abs(ds - vMax * dt) < 1e-3)
                    continue;  // the two reachability tolerances differ at the boundary
                EXPECT_DOUBLE_EQ(ds, p.omplSpace->distanceSpace(p.oa.get(), p.ob_.get()));
                EXPECT_DOUBLE_EQ(dt, p.omplSpace->distanceTime(p.oa.get(), p.ob_.get()));
                EXPECT_DOUBLE_EQ(p.ours->timeToCoverDistance(p.a.get(), p.b.get()),
                                 p.omplSpace->timeToCoverDistance(p.oa.get(), p.ob_.get()));
                EXPECT_DOUBLE_EQ(TimeAugmentedStateSpace::getStateTime(p.b.get()), ob::SpaceTimeStateSpace::getStateTime(p.ob_.get()));
                // OMPL's distance (infinite when unreachable), capped at our maximum extent.
                const double expected = std::min(p.omplSpace->distance(p.oa.get(), p.ob_.get()), p.ours->getMaximumExtent());
                EXPECT_DOUBLE_EQ(p.ours->distance(p.a.get(), p.b.get()), expected) << "vMax " << vMax << " timeWeight " << w;
            }
        }
}

TEST(SpaceTimeStateSpace, HeadingCountsInOmplsReachabilityOnly)
{
    // A turn in place in 0.1 s at vMax 1: OMPL's space distance includes the heading and finds it
    // unreachable; ours checks (x, y) against vMax and leaves turning to the motion validator.
    Pair p(1.0, 0.5);
    p.set(1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 3.0, 0.1);
    EXPECT_EQ(p.ours->distanceSpace(p.a.get(), p.b.get()), 0.0);
    EXPECT_GT(p.omplSpace->distanceSpace(p.oa.get(), p.ob_.get()), 1.0);
    EXPECT_TRUE(std::isinf(p.omplSpace->distance(p.oa.get(), p.ob_.get())));
    EXPECT_LE(p.ours->distance(p.a.get(), p.b.get()), p.ours->getMaximumExtent());
}
