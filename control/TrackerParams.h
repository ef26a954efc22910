#ifndef OMPL_AATSIPP_CONTROL_TRACKERPARAMS_H
#define OMPL_AATSIPP_CONTROL_TRACKERPARAMS_H

namespace ompl_aatsipp::control
{
    /**
     * @brief What the reference does on a segment whose displacement cannot be covered within its
     * duration at the acceleration limit (the paper's D_x < 0).
     */
    enum class InfeasibleSegmentPolicy
    {
        /// Triangular profile with the smallest peak acceleration that still meets the boundary
        /// conditions (4 |dx| / T^2 > a_max): the limit is exceeded, by as little as possible.
        MinimumPeakAcceleration,
        /// The paper as written: cruise at v_max, ramp time v_max / a_max, and let the cubic
        /// deceleration absorb the rest (it exceeds both limits). Falls back to
        /// MinimumPeakAcceleration when the two ramps do not fit in the segment (2 t_r > T).
        PaperMaxVelocity,
    };

    /** @brief Controller and reference parameters (paper, section 3.2 and the experiment). */
    struct TrackerParams
    {
        double aMax = 5.0;     ///< m/s^2, spatial acceleration limit a_max used to build the reference; finite, > 0
        double vMax = 1.0;     ///< m/s, spatial speed limit v_max (reported against; used by PaperMaxVelocity); finite, > 0
        double lambda1 = -4.0; ///< 1/s, first closed-loop pole of the error dynamics; finite, < 0
        double lambda2 = -5.0; ///< 1/s, second closed-loop pole; finite, < 0
        bool feedForward = false; ///< add the reference acceleration x*'' to the paper's law (not in the paper)
        InfeasibleSegmentPolicy infeasiblePolicy = InfeasibleSegmentPolicy::MinimumPeakAcceleration;

        /** @brief Throws std::invalid_argument naming the first field that is out of range and its limit. */
        void validate() const;
    };
}

#endif
