#ifndef OMPL_AATSIPP_ONLINE_DISTURBANCE_H
#define OMPL_AATSIPP_ONLINE_DISTURBANCE_H

#include <string>
#include <vector>

namespace ompl_aatsipp::online
{
    /** @brief How the true world departs from the robot's knowledge (all seeded, see World). */
    enum class DisturbanceKind
    {
        None,      ///< the obstacles follow their known trajectories exactly
        Executed,  ///< each obstacle is tracked by the paper's controller (no feed-forward) along its trajectory
        Delay,     ///< each obstacle starts up to `value` seconds late (uniform in [0, value])
        Speed,     ///< each obstacle's progress along its path is scaled by a factor uniform in [1 - value, 1 + value]
        Noise,     ///< the robot's initial position and every sensor reading are off by up to `value` metres
    };

    /** @brief One disturbance of the closed-loop study: `none`, `executed`, `delay:S`, `speed:F` or `noise:M`. */
    struct Disturbance
    {
        DisturbanceKind kind = DisturbanceKind::None;
        double value = 0.0;  ///< s (delay), relative factor (speed, < 1), m (noise); 0 for none and executed

        /** @brief The spelling parseDisturbance() reads back ("delay:1", "executed"). */
        std::string str() const;
    };

    /**
     * @brief Reads `NAME[:VALUE]`. Throws std::invalid_argument naming the text and what is wrong:
     * an unknown name (listing the known ones), a value missing or given where none is taken, a
     * value that is not a number, not finite, negative, or (for speed) not below 1.
     */
    Disturbance parseDisturbance(const std::string &text);

    /** @brief The disturbance names, in the order of the study: none, executed, delay, speed, noise. */
    const std::vector<std::string> &disturbanceNames();
}

#endif
