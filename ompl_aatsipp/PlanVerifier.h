#ifndef OMPL_AATSIPP_PLAN_VERIFIER_H
#define OMPL_AATSIPP_PLAN_VERIFIER_H

#include <optional>
#include <string>
#include <vector>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp
{
    /** @brief What the verifier checks beyond collisions. */
    struct VerifierOptions
    {
        double inflate = 0.0;            ///< m, extra clearance required from dynamic obstacles
        bool instantaneousTurns = false; ///< true: turns may take no time (AA-SIPP plans)
        /// m/s^2; > 0: translations follow the trapezoidal rest-to-rest profile of this acceleration
        /// and turns the cubic yaw profile (MotionTiming), as acceleration-aware plans do; 0 = uniform motion
        double acceleration = 0.0;
        double timeTolerance = 1e-6;     ///< s, slack on durations versus speeds
        double distanceTolerance = 1e-6; ///< m, slack on positions and clearances
        double headingTolerance = 1e-6;  ///< rad, slack on headings (start, goal, along a translation)
        /// m; set: the plan starts at this point instead of the start cell's centre (a robot that
        /// came to rest off the grid); every other check is the same
        std::optional<Point2> startPoint;
    };

    /** @brief Verdict on a plan, with every violation found and the tightest clearance. */
    struct VerificationReport
    {
        bool valid = false;
        std::vector<std::string> violations;  ///< human-readable, each naming the waypoint/segment and obstacle
        double minStaticClearance = 0.0;      ///< m, distance of the disk's boundary to the nearest blocked cell
        double minDynamicClearance = 0.0;     ///< m, centre distance minus the sum of radii (minus inflate), minimum over time
        double minDynamicClearanceTime = 0.0; ///< s, when it occurs
        std::string minDynamicClearanceObstacle;  ///< id of that obstacle
    };

    /**
     * @brief Checks a plan against a scenario in continuous time, by its own code path (not the
     * planner's interval code): starts at the start pose at t = 0 and ends at the goal (heading
     * included when one is required), each motion is a wait, a turn in place or a translation
     * along the heading within the speed limits, no static collision, and no dynamic collision
     * at any time (exact minimum of the distance between linear motions), including while the
     * robot rests at its last waypoint forever after the plan ends.
     *
     * Throws ScenarioError when the scenario fails Scenario::validate() or an option is negative
     * or not finite. A clearance stays +infinity when there is nothing to measure it against.
     */
    VerificationReport verifyPlan(const Scenario &scenario, const Plan &plan, const VerifierOptions &options = {});
}

#endif
