#ifndef OMPL_AATSIPP_TIME_AUGMENTED_STATE_SPACE_H
#define OMPL_AATSIPP_TIME_AUGMENTED_STATE_SPACE_H

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/TimeStateSpace.h>

namespace ompl_aatsipp
{
    /**
     * @brief (x, y, yaw, t): a compound of SE2 and time, the role OMPL 1.6's SpaceTimeStateSpace plays.
     *
     * Time is unbounded by default (setTimeBounds() bounds it). distance() never exceeds
     * getMaximumExtent(), and it is the maximum extent, the farthest two states can be, when the
     * spatial distance cannot be covered at speed vMax within |t_b - t_a|: nearest-neighbour
     * queries pair such states last, and the space passes OMPL's sanityChecks() (which
     * SpaceInformation::printProperties() and so ompl::tools::Benchmark run) where OMPL 1.6's
     * infinite distance does not. It stays symmetric, as OMPL's nearest-neighbour structures
     * expect; the direction of time and the speed limits are enforced by
     * TimeAugmentedMotionValidator, which refuses motions backwards in time or too fast.
     */
    class TimeAugmentedStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        class StateType : public ompl::base::CompoundStateSpace::StateType
        {
        public:
            double getX() const { return as<ompl::base::SE2StateSpace::StateType>(0)->getX(); }
            double getY() const { return as<ompl::base::SE2StateSpace::StateType>(0)->getY(); }
            double getYaw() const { return as<ompl::base::SE2StateSpace::StateType>(0)->getYaw(); }
            double getTime() const { return as<ompl::base::TimeStateSpace::StateType>(1)->position; }
            void setXY(double x, double y) { as<ompl::base::SE2StateSpace::StateType>(0)->setXY(x, y); }
            void setYaw(double yaw) { as<ompl::base::SE2StateSpace::StateType>(0)->setYaw(yaw); }
            void setTime(double t) { as<ompl::base::TimeStateSpace::StateType>(1)->position = t; }
            void set(double x, double y, double yaw, double t)
            {
                setXY(x, y);
                setYaw(yaw);
                setTime(t);
            }
        };

        /**
         * @param vMax largest speed (m/s) that distance() treats as reachable
         * @param timeWeight weight of time in distance(), in [0, 1]; space gets 1 - timeWeight
         * Throws ompl::Exception on a bad vMax or timeWeight.
         */
        explicit TimeAugmentedStateSpace(double vMax = 1.0, double timeWeight = 0.5);

        /** @brief Bounds of the (x, y) part, metres. */
        void setSpaceBounds(const ompl::base::RealVectorBounds &bounds);
        const ompl::base::RealVectorBounds &getSpaceBounds() const;
        /** @brief Bounds time to [lb, ub] seconds; unbounded until called. */
        void setTimeBounds(double lb, double ub);
        bool isTimeBounded() const;

        double getVMax() const { return vMax_; }
        /** @brief Throws ompl::Exception unless vMax is positive and finite. */
        void setVMax(double vMax);

        static double getStateTime(const ompl::base::State *state) { return state->as<StateType>()->getTime(); }
        /** @brief Euclidean distance of the (x, y) parts. */
        double distanceSpace(const ompl::base::State *a, const ompl::base::State *b) const;
        /** @brief |t_b - t_a|. */
        static double distanceTime(const ompl::base::State *a, const ompl::base::State *b);
        /** @brief Time to cover the spatial distance at vMax. */
        double timeToCoverDistance(const ompl::base::State *a, const ompl::base::State *b) const;

        /**
         * @brief (1 - timeWeight) * SE2 distance + timeWeight * |t_b - t_a|, at most
         * getMaximumExtent(); getMaximumExtent() when the (x, y) distance exceeds vMax * |t_b - t_a|
         * (relative tolerance 1e-9 plus 1e-9 m), i.e. when no motion can join the states.
         */
        double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
        bool isMetricSpace() const override { return false; }
        double getMaximumExtent() const override;
        ompl::base::State *allocState() const override;
        void freeState(ompl::base::State *state) const override;

        const ompl::base::SE2StateSpace &getSE2Component() const;
        const ompl::base::TimeStateSpace &getTimeComponent() const;

    private:
        double vMax_;
    };
}

#endif
