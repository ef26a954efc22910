#ifndef OMPL_AATSIPP_TIME_AUGMENTED_MOTION_VALIDATOR_H
#define OMPL_AATSIPP_TIME_AUGMENTED_MOTION_VALIDATOR_H

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace ompl_aatsipp
{
    class FclValidityChecker;

    /**
     * @brief Exact continuous check of a motion between two (x, y, yaw, t) states of a
     * TimeAugmentedStateSpace, for the robot model of AAt-SIPP: wait, turn in place, or
     * translate along the heading.
     *
     * Time must increase (t2 == t1 only for an identical state, or for a turn when turns are
     * instantaneous), the translation speed may not exceed the robot's moveSpeed nor the turn
     * rate its rotationSpeed (relative tolerance 1e-9 plus 1e-9 absolute), and the yaw must equal
     * the direction of travel at both ends of a translation (1e-6 rad). Collisions are checked
     * exactly rather than by sampling: the swept disk against the blocked cells, and for every
     * dynamic obstacle the closed-form minimum centre distance on each span where both move
     * linearly. The scenario and the clearance (inflate, waived obstacles, whether the inflation
     * applies at rest) come from the SpaceInformation's FclValidityChecker.
     */
    class TimeAugmentedMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** @brief Outcome of diagnose(): Valid or the first reason the motion is refused. */
        enum class Result
        {
            Valid,
            BackwardsInTime,   ///< t2 < t1, or t2 == t1 for states that differ by more than a free turn
            TooFast,           ///< translation faster than moveSpeed
            TurnTooFast,       ///< turn faster than rotationSpeed
            NotAlongHeading,   ///< translation not along the heading, or translating while turning
            OutsideGrid,       ///< an end state's centre lies outside the grid
            StaticCollision,   ///< the swept disk overlaps a blocked cell or the grid border
            DynamicCollision   ///< the disk comes closer to an obstacle than the sum of radii plus inflate
        };

        /** @brief Throws ompl::Exception unless si's state space is a TimeAugmentedStateSpace. */
        explicit TimeAugmentedMotionValidator(const ompl::base::SpaceInformationPtr &si);
        explicit TimeAugmentedMotionValidator(ompl::base::SpaceInformation *si);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /** @brief On failure lastValid.second is the last valid fraction of the motion (exact for obstacles, to 1e-9 for cells). */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** @brief Why the motion s1 -> s2 is refused (Result::Valid if it is not); leaves the motion counters alone. */
        Result diagnose(const ompl::base::State *s1, const ompl::base::State *s2) const;
        /** @brief A short English name for a Result, e.g. "translation faster than moveSpeed". */
        static const char *toString(Result result);

        /** @brief Accept translations that turn at the same time (off by default: AAt-SIPP turns in place). */
        void setAllowCombinedMotion(bool allow) { allowCombinedMotion_ = allow; }
        bool getAllowCombinedMotion() const { return allowCombinedMotion_; }

        /** @brief Let turns take no time and ignore rotationSpeed (plans of AA-SIPP, which ignores turns). */
        void setInstantaneousTurns(bool instantaneous) { instantaneousTurns_ = instantaneous; }
        bool getInstantaneousTurns() const { return instantaneousTurns_; }

        /**
         * @brief Acceleration-aware timing (AATSIPP's `acceleration`), m/s^2: with a > 0 a
         * translation follows the rest-to-rest trapezoidal profile that fills its duration (checked
         * against the obstacles as 64 chords, each within a * h^2 / 8 of the parabola, as
         * verifyPlan does) and must last at least MotionTiming::moveDuration(), a turn at least
         * MotionTiming::turnDuration(); 0 (default) = uniform motion. lastValid fractions stay
         * those of uniform motion. Throws ompl::Exception for a negative or non-finite value.
         */
        void setAcceleration(double a);
        double getAcceleration() const { return acceleration_; }

    private:
        const FclValidityChecker &checker() const;
        Result checkKinematics(const ompl::base::State *s1, const ompl::base::State *s2) const;
        // Collisions on the first `fraction` of the motion (kinematics already accepted).
        Result checkCollisions(const ompl::base::State *s1, const ompl::base::State *s2, double fraction) const;
        double firstInvalidFraction(const ompl::base::State *s1, const ompl::base::State *s2) const;

        bool allowCombinedMotion_ = false;
        bool instantaneousTurns_ = false;
        double acceleration_ = 0.0;
    };
}

#endif
