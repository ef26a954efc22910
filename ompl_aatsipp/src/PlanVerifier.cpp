#include "ompl_aatsipp/PlanVerifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/detail/ContinuousCollision.h"
#include "ompl_aatsipp/detail/Geometry.h"

namespace ompl_aatsipp
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        std::string str(double v)
        {
            std::ostringstream s;
            s.precision(6);
            // Rounding residue such as 4e-16 m would only obscure a message.
            s << (std::abs(v) < 1e-12 ? 0.0 : v);
            return s.str();
        }

        std::string str(Point2 p) { return "(" + str(p.x) + ", " + str(p.y) + ") m"; }
        std::string str(Cell c) { return "(col " + std::to_string(c.col) + ", row " + std::to_string(c.row) + ")"; }

        std::string obstacleName(const DynamicObstacle &o, std::size_t index)
        {
            return o.id.empty() ? "#" + std::to_string(index) : "'" + o.id + "'";
        }

        void requireNonNegative(double v, const char *field)
        {
            if (!std::isfinite(v) || v < 0.0)
                throw ScenarioError(std::string("verifier option ") + field + " must be a non-negative finite number, got " +
                                    str(v));
        }

        // The verifier's own static test, by brute force over the cells near the segment (the
        // ring outside the grid included), so that it names the cell it hits.
        std::optional<Cell> blockedCellHit(const Grid &grid, Point2 a, Point2 b, double radius)
        {
            const double cs = grid.cellSize(), W = grid.width(), H = grid.height();
            const int c0 = detail::floorIndex((std::min(a.x, b.x) - radius) / cs, -1.0, W + 1.0);
            const int c1 = detail::floorIndex((std::max(a.x, b.x) + radius) / cs, -2.0, W);
            const int r0 = static_cast<int>(H) - 1 - detail::floorIndex((std::max(a.y, b.y) + radius) / cs, -1.0, H + 1.0);
            const int r1 = static_cast<int>(H) - 1 - detail::floorIndex((std::min(a.y, b.y) - radius) / cs, -1.0, H + 1.0);
            for (int row = std::max(-1, r0); row <= std::min(grid.height(), r1); ++row)
                for (int col = c0; col <= c1; ++col)
                {
                    const Cell c{col, row};
                    if (grid.isBlocked(c) && detail::segmentBoxDistance(a, b, grid.cellMin(c), detail::cellMax(grid, c)) < radius)
                        return c;
                }
            return std::nullopt;
        }

        // Distance from the segment to the nearest blocked cell, widening the search until one is found.
        double staticDistance(const Grid &grid, Point2 a, Point2 b)
        {
            const double extent = std::hypot(grid.width() + 2.0, grid.height() + 2.0) * grid.cellSize();
            for (double range = 2.0 * grid.cellSize();; range *= 2.0)
            {
                const double d = detail::clearanceToBlocked(grid, a, b, range);
                if (d < range || range > extent)
                    return d;
            }
        }

        class Verifier
        {
        public:
            Verifier(const Scenario &scenario, const Plan &plan, const VerifierOptions &options)
              : sc_(scenario), w_(plan.waypoints), opt_(options)
            {
                report_.minStaticClearance = kInf;
                report_.minDynamicClearance = kInf;
            }

            VerificationReport run()
            {
                if (w_.empty())
                {
                    fail("the plan is empty");
                    return finish();
                }
                if (!checkFinite())
                    return finish();
                checkEnds();
                for (std::size_t k = 0; k < w_.size(); ++k)
                    checkInsideGrid(k);
                if (w_.size() == 1)
                    checkStatic("waypoint 0 (t " + str(w_[0].t) + " s)", pos(0), pos(0));
                for (std::size_t i = 0; i + 1 < w_.size(); ++i)
                    checkSegment(i);
                checkAfterEnd();
                return finish();
            }

        private:
            Point2 pos(std::size_t k) const { return {w_[k].x, w_[k].y}; }
            void fail(std::string message) { report_.violations.push_back(std::move(message)); }

            VerificationReport finish()
            {
                report_.valid = report_.violations.empty();
                return report_;
            }

            bool checkFinite()
            {
                bool ok = true;
                for (std::size_t k = 0; k < w_.size(); ++k)
                {
                    const TimedPose &p = w_[k];
                    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
                    {
                        fail("waypoint " + std::to_string(k) + " has a non-finite value (t " + str(p.t) + " s, x " +
                             str(p.x) + " m, y " + str(p.y) + " m, yaw " + str(p.yaw) + " rad)");
                        ok = false;
                    }
                }
                return ok;
            }

            void checkPose(std::size_t k, Cell cell, const char *what, std::optional<double> heading,
                           std::optional<Point2> point = std::nullopt)
            {
                const Point2 want = point ? *point : sc_.grid.center(cell);
                const std::string name = "waypoint " + std::to_string(k) + " (t " + str(w_[k].t) + " s)";
                if (detail::norm(detail::sub(pos(k), want)) > opt_.distanceTolerance)
                    fail(name + ": at " + str(pos(k)) + ", not at the " + what +
                         (point ? " point " + str(want) : " cell " + str(cell) + " centre " + str(want)));
                if (heading && angularDistance(w_[k].yaw, *heading) > opt_.headingTolerance)
                    fail(name + ": heading " + str(w_[k].yaw) + " rad, the " + what + " heading is " + str(*heading) + " rad");
            }

            void checkEnds()
            {
                if (std::abs(w_[0].t) > opt_.timeTolerance)
                    fail("waypoint 0: starts at t = " + str(w_[0].t) + " s, the plan must start at t = 0");
                checkPose(0, sc_.robot.start, "start", sc_.robot.startHeading, opt_.startPoint);
                checkPose(w_.size() - 1, sc_.robot.goal, "goal", sc_.robot.goalHeading);
            }

            void checkInsideGrid(std::size_t k)
            {
                const double W = sc_.grid.width() * sc_.grid.cellSize(), H = sc_.grid.height() * sc_.grid.cellSize();
                const Point2 p = pos(k);
                if (p.x < 0.0 || p.y < 0.0 || p.x > W || p.y > H)
                    fail("waypoint " + std::to_string(k) + " (t " + str(w_[k].t) + " s): centre " + str(p) +
                         " is outside the grid [0, " + str(W) + "] x [0, " + str(H) + "] m");
            }

            void checkStatic(const std::string &name, Point2 a, Point2 b)
            {
                const double r = sc_.robot.radius;
                report_.minStaticClearance = std::min(report_.minStaticClearance, staticDistance(sc_.grid, a, b) - r);
                if (auto c = blockedCellHit(sc_.grid, a, b, r - opt_.distanceTolerance))
                    fail(name + ": the robot overlaps " +
                         (sc_.grid.contains(*c) ? "blocked cell " + str(*c) : "the grid border (outside cell " + str(*c) + ")"));
            }

            void checkKinematics(const std::string &name, std::size_t i)
            {
                const TimedPose &a = w_[i], &b = w_[i + 1];
                const double dt = b.t - a.t;
                const double ds = detail::norm(detail::sub(pos(i + 1), pos(i)));
                const double dyaw = angularDistance(a.yaw, b.yaw);
                const RobotSpec &robot = sc_.robot;
                const MotionTiming timing{robot.moveSpeed, robot.rotationSpeed, opt_.acceleration};
                if (ds <= opt_.distanceTolerance)
                {
                    const double needs = timing.turnDuration(dyaw);
                    if (dyaw > opt_.headingTolerance && !opt_.instantaneousTurns && dt + opt_.timeTolerance < needs)
                        fail(name + ": turns " + str(dyaw) + " rad in " + str(dt) + " s, faster than rotationSpeed " +
                             str(robot.rotationSpeed) + " rad/s (needs " + str(needs) + " s)");
                    return;
                }
                // Positions carry distanceTolerance of slack, so the direction of travel carries some too.
                const double tol = opt_.headingTolerance + 2.0 * opt_.distanceTolerance / ds;
                const double heading = std::atan2(b.y - a.y, b.x - a.x);
                if (angularDistance(a.yaw, heading) > tol || angularDistance(b.yaw, heading) > tol)
                    fail(name + ": not a wait, a turn in place or a translation along the heading: moves " + str(ds) +
                         " m towards " + str(heading) + " rad with heading " + str(a.yaw) + " rad at waypoint " +
                         std::to_string(i) + " and " + str(b.yaw) + " rad at waypoint " + std::to_string(i + 1));
                if (dt + opt_.timeTolerance < timing.moveDuration(ds))
                    fail(name + ": covers " + str(ds) + " m in " + str(dt) + " s, faster than moveSpeed " +
                         str(robot.moveSpeed) + " m/s" + (timing.uniform() ? "" : " with acceleration " + str(opt_.acceleration) + " m/s^2") +
                         " (needs " + str(timing.moveDuration(ds)) + " s)");
            }

            /**
             * Checks the motion against every obstacle. `apart`, when given, holds per obstacle a
             * lower bound of its centre distance from the motion: an obstacle whose bound can
             * neither fail the check nor lower the least clearance found so far is passed over,
             * which leaves the report as it would be.
             */
            void checkDynamic(const std::string &name, const detail::LinearMotion &motion, double slack = 0.0,
                              const std::vector<double> *apart = nullptr)
            {
                for (std::size_t j = 0; j < sc_.obstacles.size(); ++j)
                {
                    const DynamicObstacle &o = sc_.obstacles[j];
                    const double needed = sc_.robot.radius + o.radius + opt_.inflate;
                    if (apart)
                    {
                        const double atLeast = (*apart)[j] - needed;
                        if (atLeast >= report_.minDynamicClearance && atLeast >= -opt_.distanceTolerance - slack)
                            continue;
                    }
                    const detail::Approach ap = detail::closestApproach(motion, o);
                    const double clearance = ap.distance - needed;
                    if (clearance < report_.minDynamicClearance)
                    {
                        report_.minDynamicClearance = clearance;
                        report_.minDynamicClearanceTime = ap.time;
                        report_.minDynamicClearanceObstacle = o.id;
                    }
                    if (clearance < -opt_.distanceTolerance - slack)
                        fail(name + ": collides with obstacle " + obstacleName(o, j) + " at t = " + str(ap.time) +
                             " s (centre distance " + str(ap.distance) + " m < " + str(needed) + " m)");
                }
            }

            void checkSegment(std::size_t i)
            {
                const TimedPose &a = w_[i], &b = w_[i + 1];
                const std::string name = "segment " + std::to_string(i) + " (t " + str(a.t) + " .. " + str(b.t) + " s)";
                checkStatic(name, pos(i), pos(i + 1));
                if (b.t < a.t)
                {
                    fail(name + ": goes back in time from waypoint " + std::to_string(i) + " to waypoint " +
                         std::to_string(i + 1));
                    return;
                }
                checkKinematics(name, i);
                const double L = detail::norm(detail::sub(pos(i + 1), pos(i)));
                if (opt_.acceleration <= 0.0 || L <= opt_.distanceTolerance || b.t <= a.t)
                {
                    checkDynamic(name, {a.t, pos(i), b.t, pos(i + 1)});
                    return;
                }
                // The rest-to-rest profile that fills the segment's duration T: ramps at the
                // acceleration, cruise at v_c = (T a - sqrt(T^2 a^2 - 4 L a)) / 2 (the paper's v_x).
                // Ramps are checked as chords, each within acc h^2 / 8 of the true parabola.
                const double acc = opt_.acceleration, T = b.t - a.t;
                const double disc = std::max(0.0, T * T * acc * acc - 4.0 * L * acc);
                const double vc = 0.5 * (T * acc - std::sqrt(disc)), tr = vc / acc;
                const auto along = [&](double t) {
                    const double e = std::clamp(t - a.t, 0.0, T);
                    const double d = e <= tr ? 0.5 * acc * e * e
                                             : e <= T - tr ? 0.5 * acc * tr * tr + vc * (e - tr) : L - 0.5 * acc * (T - e) * (T - e);
                    const double u = std::clamp(d / L, 0.0, 1.0);
                    const Point2 p = pos(i), q = pos(i + 1);
                    return Point2{p.x + u * (q.x - p.x), p.y + u * (q.y - p.y)};
                };
                // Every chord lies on the segment within its span: an obstacle whose positions
                // during the span keep their box far from the segment is far from every chord
                // (less 1 nm, for the rounding of the two computations).
                std::vector<double> apart(sc_.obstacles.size());
                for (std::size_t j = 0; j < sc_.obstacles.size(); ++j)
                {
                    const detail::Box box = detail::positionBox(sc_.obstacles[j], a.t, b.t);
                    apart[j] = detail::segmentBoxDistance(pos(i), pos(i + 1), box.lo, box.hi) - 1e-9;
                }
                constexpr int kChords = 32;
                const double h = tr / kChords, chordError = acc * h * h / 8.0;
                std::vector<double> cuts;
                for (int k = 0; k <= kChords; ++k)
                    cuts.push_back(a.t + k * h);
                for (int k = 0; k <= kChords; ++k)
                    cuts.push_back(b.t - tr + k * h);
                for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
                    if (cuts[k + 1] > cuts[k])
                        checkDynamic(name, {cuts[k], along(cuts[k]), cuts[k + 1], along(cuts[k + 1])}, chordError, &apart);
            }

            void checkAfterEnd()
            {
                // The robot rests at its last waypoint forever; once every obstacle rests too, the
                // distances no longer change, so checking up to the latest obstacle end covers all time.
                const std::size_t last = w_.size() - 1;
                const double tEnd = w_[last].t;
                double horizon = tEnd;
                for (const DynamicObstacle &o : sc_.obstacles)
                    horizon = std::max(horizon, o.endTime());
                checkDynamic("after the plan ends (resting at waypoint " + std::to_string(last) + ", t >= " + str(tEnd) +
                                 " s)",
                             {tEnd, pos(last), horizon, pos(last)});
            }

            const Scenario &sc_;
            const std::vector<TimedPose> &w_;
            const VerifierOptions &opt_;
            VerificationReport report_;
        };
    }

    VerificationReport verifyPlan(const Scenario &scenario, const Plan &plan, const VerifierOptions &options)
    {
        scenario.validate();
        requireNonNegative(options.inflate, "inflate");
        requireNonNegative(options.timeTolerance, "timeTolerance");
        requireNonNegative(options.distanceTolerance, "distanceTolerance");
        requireNonNegative(options.headingTolerance, "headingTolerance");
        requireNonNegative(options.acceleration, "acceleration");
        return Verifier(scenario, plan, options).run();
    }
}
