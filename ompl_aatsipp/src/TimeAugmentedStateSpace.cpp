#include "ompl_aatsipp/TimeAugmentedStateSpace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include <ompl/util/Exception.h>

#include "ompl_aatsipp/ParamParsing.h"

namespace ompl_aatsipp
{
    namespace
    {
        // Same slack as TimeAugmentedMotionValidator, so that every motion it accepts has a finite distance.
        constexpr double kRelativeSpeedTolerance = 1e-9;
        constexpr double kAbsoluteDistanceTolerance = 1e-9;

        std::string str(double v)
        {
            std::ostringstream s;
            s.precision(10);
            s << v;
            return s.str();
        }
    }

    TimeAugmentedStateSpace::TimeAugmentedStateSpace(double vMax, double timeWeight) : vMax_(1.0)
    {
        if (!(timeWeight >= 0.0 && timeWeight <= 1.0))
            throw ompl::Exception("TimeAugmentedStateSpace: time weight must be in [0, 1], got " + str(timeWeight));
        setVMax(vMax);
        setName("TimeAugmented");
        addSubspace(std::make_shared<ompl::base::SE2StateSpace>(), 1.0 - timeWeight);
        addSubspace(std::make_shared<ompl::base::TimeStateSpace>(), timeWeight);
        lock();
        // Settable by name from OMPL apps and benchmarks; the setter still refuses bad values.
        declareStrictParam<double>(
            params(), "TimeAugmentedStateSpace", "v_max", [this](double v) { setVMax(v); }, [this] { return getVMax(); },
            "0.01:0.01:100.");
    }

    void TimeAugmentedStateSpace::setSpaceBounds(const ompl::base::RealVectorBounds &bounds)
    {
        as<ompl::base::SE2StateSpace>(0)->setBounds(bounds);
    }

    const ompl::base::RealVectorBounds &TimeAugmentedStateSpace::getSpaceBounds() const
    {
        return getSE2Component().getBounds();
    }

    void TimeAugmentedStateSpace::setTimeBounds(double lb, double ub)
    {
        if (!std::isfinite(lb) || !std::isfinite(ub) || lb > ub)
            throw ompl::Exception("TimeAugmentedStateSpace: time bounds must be finite with lb <= ub, got [" + str(lb) +
                                  ", " + str(ub) + "]");
        as<ompl::base::TimeStateSpace>(1)->setBounds(lb, ub);
    }

    bool TimeAugmentedStateSpace::isTimeBounded() const
    {
        return getTimeComponent().isBounded();
    }

    void TimeAugmentedStateSpace::setVMax(double vMax)
    {
        if (!std::isfinite(vMax) || vMax <= 0.0)
            throw ompl::Exception("TimeAugmentedStateSpace: vMax must be a positive finite speed, got " + str(vMax));
        vMax_ = vMax;
    }

    double TimeAugmentedStateSpace::distanceSpace(const ompl::base::State *a, const ompl::base::State *b) const
    {
        const auto *sa = a->as<StateType>();
        const auto *sb = b->as<StateType>();
        return std::hypot(sb->getX() - sa->getX(), sb->getY() - sa->getY());
    }

    double TimeAugmentedStateSpace::distanceTime(const ompl::base::State *a, const ompl::base::State *b)
    {
        return std::abs(getStateTime(b) - getStateTime(a));
    }

    double TimeAugmentedStateSpace::timeToCoverDistance(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return distanceSpace(a, b) / vMax_;
    }

    double TimeAugmentedStateSpace::distance(const ompl::base::State *a, const ompl::base::State *b) const
    {
        const double extent = getMaximumExtent();
        const double ds = distanceSpace(a, b);
        const double dt = distanceTime(a, b);
        if (ds > vMax_ * dt * (1.0 + kRelativeSpeedTolerance) + kAbsoluteDistanceTolerance)
            return extent;
        // The SE2 part includes the heading, so a turn in place is not at distance zero.
        const auto *ca = a->as<StateType>();
        const auto *cb = b->as<StateType>();
        return std::min(extent, weights_[0] * components_[0]->distance(ca->components[0], cb->components[0]) + weights_[1] * dt);
    }

    double TimeAugmentedStateSpace::getMaximumExtent() const
    {
        // An unbounded TimeStateSpace reports an extent of 1, which keeps OMPL's segment lengths finite.
        return CompoundStateSpace::getMaximumExtent();
    }

    ompl::base::State *TimeAugmentedStateSpace::allocState() const
    {
        auto *state = new StateType();
        allocStateComponents(state);
        return state;
    }

    void TimeAugmentedStateSpace::freeState(ompl::base::State *state) const
    {
        CompoundStateSpace::freeState(state);
    }

    const ompl::base::SE2StateSpace &TimeAugmentedStateSpace::getSE2Component() const
    {
        return *as<ompl::base::SE2StateSpace>(0);
    }

    const ompl::base::TimeStateSpace &TimeAugmentedStateSpace::getTimeComponent() const
    {
        return *as<ompl::base::TimeStateSpace>(1);
    }
}
