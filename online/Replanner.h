#ifndef OMPL_AATSIPP_ONLINE_REPLANNER_H
#define OMPL_AATSIPP_ONLINE_REPLANNER_H

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "online/Prediction.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::online
{
    /** @brief How the robot plans: AAt-SIPP, tracking-aware. */
    struct ReplannerOptions
    {
        double acceleration = 5.0;  ///< m/s^2, the controller's a_max: every action timed as it is commanded; > 0
        double trackingMargin = 0.001;  ///< m, the closed loop's error bound (+ rounding), kept beyond the prediction's margin; >= 0
        /// m planned beyond the prediction's largest margin, so that a prediction that moves by
        /// less does not make the plan fall below the margin the monitor holds it to; >= 0
        double hysteresis = 0.05;
        double timeLimit = 1.0;     ///< s of wall time per planner call; > 0, infinity for none
        /// one planner for the whole run: each call replaces only the predicted trajectories that
        /// changed in its safe-interval data (AATSIPP::replaceObstacle); false (default): a new
        /// planner and data for every call, which is faster on the warehouse study, where most
        /// predictions change between calls and replaced trajectories stay in the data (docs/online.md)
        bool incremental = false;
        /// the data is built afresh once this many times the number of obstacles have been
        /// replaced (replaced trajectories stay in it, inert); >= 0
        std::size_t rebuildAfter = 4;
        /// how AATSIPP searches (AATSIPP::setTuning); the relative arrival bound applies after 200
        /// expansions instead of 1000: most replans end several times sooner, arriving as early
        SearchTuning tuning = onlineTuning();
        /// planFrom(): true, every candidate centre whose lower bound on the arrival is earlier than
        /// the best verified plan's arrival is searched; false (default), the first candidate in the
        /// order of that bound whose plan verifies is taken: one search instead of up to four
        bool offGridEarliest = false;
        /// plan(): when predicted obstacles are within the inflation of the start at the start time
        /// (the planner would keep only contact with them until they have left it), the robot first waits
        /// until they are beyond it, if that is within the prediction's horizon, and the plan from
        /// then keeps the inflation from them; false: plan at once with the waiver
        bool waitOutStartWaiver = true;
        /// the margin ladder buys margin with arrival time up to this fraction of the remaining
        /// duration (or arrivalSlack, the larger): a plan keeping a smaller margin is taken when the
        /// larger one's plan arrives later than that beyond the reference (the plan in force) or
        /// beyond the earliest plan of the ladder; >= 0, infinity: the largest margin always
        double marginPrice = 0.03;
        /// when no plan keeps half of the margin, a quarter and an eighth of it are searched before
        /// the tracking margin alone (up to two more searches in such a call)
        bool finerLadder = true;
        double arrivalSlack = 0.25;  ///< s, see marginPrice; >= 0

        /**
         * @brief SearchTuning's defaults, relativeToleranceAfter 200 and dives over the whole
         * arrival bound (diveWindow infinite): on the online study the robot arrives earlier
         * than with the 1 s window (docs/online.md).
         */
        static SearchTuning onlineTuning()
        {
            SearchTuning t;
            t.relativeToleranceAfter = 200;
            t.diveWindow = std::numeric_limits<double>::infinity();
            return t;
        }
    };

    /** @brief One planner call's answer. */
    struct PlanAttempt
    {
        std::optional<Plan> plan;       ///< from the start pose at the start time to the goal
        double latency = 0.0;           ///< s of wall time: environment and search
        double cpuLatency = 0.0;        ///< s of the calling thread's CPU time for the same (wall time less waiting for a core)
        double verifyTime = 0.0;        ///< s of wall time in verifyPlan
        bool verified = false;
        std::string verification;       ///< first violation or why it could not be checked
        double inflate = 0.0;           ///< m the plan keeps from the predicted obstacles
        std::vector<std::size_t> waived;  ///< obstacles the planner could not keep the inflation from (see AATSIPP)
        std::string status;             ///< the planner's status
        bool timedOut = false;          ///< no plan within the time limit: another call with the same inputs may find one
    };

    /**
     * @brief Plans for the robot against a Prediction with AATSIPP through the OMPL API, from a pose
     * at rest at a cell centre at any time (or off the grid, through a nearby centre: planFrom()),
     * and verifies every plan against that prediction.
     * One planner serves every call (see ReplannerOptions::incremental); not thread-safe.
     *
     * The planner sees the predicted trajectories as the scenario's obstacles and keeps the
     * prediction's largest margin plus the hysteresis plus the tracking margin from them (its
     * inflation); when no plan keeps that, or its plan arrives later than ReplannerOptions::marginPrice
     * allows (the `reference` arrival given, usually the plan in force, or else the earliest plan of
     * the ladder), half of the margin (when no plan keeps half, a quarter and an eighth of it:
     * ReplannerOptions::finerLadder), then the tracking margin alone. The plan is
     * verified with verifyPlan() in the frame of its start (time shifted by the start time, the
     * predicted obstacles starting where they are predicted then), at its inflation, or at contact
     * with every obstacle when the planner waived the inflation of some; obstacles the prediction puts
     * on top of each other at that time (the true ones may collide among themselves) are checked
     * in separate groups, since a scenario's obstacles must start apart.
     */
    class Replanner
    {
    public:
        /** @brief `known`: the grid, the robot and its goal; its obstacles are not used. */
        Replanner(std::shared_ptr<const Scenario> known, const ReplannerOptions &options);

        ~Replanner();
        Replanner(Replanner &&) noexcept;

        const ReplannerOptions &options() const { return options_; }
        /**
         * @brief A plan from (start, heading) at rest at time t0 to the goal, against `prediction`
         * (whose obstacles must be the same, in the same order, from call to call). See
         * ReplannerOptions::waitOutStartWaiver for obstacles already near the start; such a plan
         * begins with a wait, verified with contact only for them.
         */
        PlanAttempt plan(const Prediction &prediction, Cell start, double heading, double t0,
                         std::optional<double> reference = std::nullopt) const;
        /**
         * @brief A plan from a point p off the cell centres, the robot at rest there with `heading`
         * at time t0: a turn in place, a straight rest-to-rest move to one of the free cell
         * centres nearest p, then plan() from that centre at its arrival time. The candidates are
         * tried in the order of a lower bound on their arrival; the answer is the first whose
         * plan verifies (ReplannerOptions::offGridEarliest: the earliest verified arrival), the
         * whole composed plan verified against `prediction`; no plan when none verifies (its
         * status says why).
         * Latencies are the sums over the candidates.
         */
        PlanAttempt planFrom(const Prediction &prediction, Point2 p, double heading, double t0,
                             std::optional<double> reference = std::nullopt) const;

    private:
        struct Session;
        /** Brings the planner's data up to `prediction` (incrementally, or a new planner). */
        void prepare(const std::shared_ptr<Scenario> &scenario, const Prediction &prediction) const;
        /**
         * The first violation of `plan` (from time t0) against `prediction` at `inflate`, none when it
         * is valid; `offGridStart`: the plan may start off its start cell's centre.
         */
        std::optional<std::string> verify(const Prediction &prediction, const Plan &plan, double t0, double inflate,
                                          bool offGridStart, const std::vector<std::size_t> &contactOnly = {}) const;
        /** One AAt-SIPP query from the centre of `start` at t0, with the margin ladder, verified. */
        PlanAttempt search(const Prediction &prediction, Cell start, double heading, double t0,
                           std::optional<double> reference) const;

        std::shared_ptr<const Scenario> known_;
        ReplannerOptions options_;
        mutable std::unique_ptr<Session> session_;  // the planner kept between calls
    };

    /**
     * @brief The prediction from time t0 on, as a scenario whose t = 0 is t0, for verifyPlan():
     * obstacles `which` of the prediction, each starting at its predicted position at t0.
     */
    Scenario predictionFrom(const Scenario &known, const Prediction &prediction, const std::vector<std::size_t> &which, double t0);
    /** @brief The plan with every time shifted by -t0. */
    Plan shiftPlan(const Plan &plan, double t0);
}

#endif
