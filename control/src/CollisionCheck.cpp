#include "control/CollisionCheck.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "Require.h"

namespace ompl_aatsipp::control
{
    void CollisionCheckParams::validate() const
    {
        detail::requireAbove("CollisionCheckParams.depthTolerance", depthTolerance, 0.0);
        detail::requireAtLeast("CollisionCheckParams.clearanceRange", clearanceRange, 0.0);
    }

    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr int kMaxBisections = 64;
        // Evaluations one sample interval may spend on bisection. Resolving a contact's entry and
        // exit to depthTolerance takes a few dozen; where the clearance is rounding noise (a robot
        // at 1e20 m, whose positions are spaced 1e4 m apart) no bound on the depth alone keeps the
        // bisection tree from growing to 2^64 leaves.
        constexpr int kMaxRefinements = 1 << 12;
        constexpr int kGoldenIterations = 48;
        // Where the Hermite curve between two samples is within this fraction of depthTolerance
        // of its chord, the robot is taken to move on the chord, and a stretch is checked against
        // an obstacle's linear sections in closed form.
        constexpr double kChordFraction = 0.25;
        // Contact is entered and left where the clearance crosses -kEntryDepth depthTolerance:
        // inside the contact threshold, so the entry and exit times are themselves in contact.
        constexpr double kEntryDepth = 1.5;

        // Robot centre between two samples: the cubic Hermite curve of their positions and velocities.
        struct Hermite
        {
            double ta = 0.0;
            double h = 0.0;
            Eigen::Vector2d p0, v0, p1, v1;

            Hermite(const TrajectorySample &a, const TrajectorySample &b)
              : ta(a.t)
              , h(b.t - a.t)
              , p0(a.executed.position.head<2>())
              , v0(a.executed.velocity.head<2>())
              , p1(b.executed.position.head<2>())
              , v1(b.executed.velocity.head<2>())
            {
            }

            Eigen::Vector2d at(double t) const
            {
                const double s = (t - ta) / h;
                const double r = 1.0 - s;
                return (1.0 + 2.0 * s) * r * r * p0 + s * r * r * h * v0 + s * s * (3.0 - 2.0 * s) * p1 -
                       s * s * r * h * v1;
            }

            // The derivative is a quadratic Bezier curve with control points v0, 3 (p1 - p0) / h - v0 - v1,
            // v1; it lies in their convex hull.
            double speedBound() const
            {
                return std::max({v0.norm(), (3.0 * (p1 - p0) / h - v0 - v1).norm(), v1.norm()});
            }

            // Largest distance from the chord p0 -> p1: the curve minus the chord is
            // h (s (1 - s)^2 (v0 - c) - s^2 (1 - s) (v1 - c)) with c = (p1 - p0) / h, and both
            // weights are at most 4 / 27.
            double chordDeviationBound() const
            {
                const Eigen::Vector2d c = (p1 - p0) / h;
                return 4.0 / 27.0 * h * ((v0 - c).norm() + (v1 - c).norm());
            }
        };

        // One thing the robot may touch: an obstacle, or the static geometry.
        struct Channel
        {
            CollisionKind kind = CollisionKind::Dynamic;
            std::size_t index = 0;
            double otherSpeed = 0.0;  // speed bound of the other body
            bool hasSections = false;  // the obstacle's motion over the samples' span as linear sections
            std::vector<ObstacleSection> sections;
            std::size_t section = 0;  // first section that ends after the current sample

            std::size_t lastSample = std::numeric_limits<std::size_t>::max();  // sample of the last evaluation
            double lastTime = 0.0;
            double lastClearance = 0.0;
            bool started = false;
            double slack = -kInf;  // lower bound on the clearance at the current sample

            bool inContact = false;
            CollisionRecord episode;
            double deepestBefore = 0.0;  // evaluated times around the deepest point
            double deepestAfter = 0.0;
            bool deepestOpen = false;  // deepestAfter still to be set

            double minClearance = kInf;
            double minTime = 0.0;
            double minBefore = 0.0;
            double minAfter = 0.0;
            bool minOpen = false;
        };

        struct Evaluation
        {
            double clearance;
            Eigen::Vector2d robot;
            Eigen::Vector2d other;
        };

        class Checker
        {
        public:
            Checker(const std::vector<TrajectorySample> &samples, const Workspace &workspace,
                    const CollisionCheckParams &params)
              : samples_(samples), workspace_(workspace), params_(params)
            {
                params.validate();
                radius_ = workspace.robotRadius();
                detail::requireAtLeast("Workspace::robotRadius()", radius_, 0.0);
                const double obstacleSpeed = workspace.maxObstacleSpeed();
                detail::requireAtLeast("Workspace::maxObstacleSpeed()", obstacleSpeed, 0.0);
                for (std::size_t i = 1; i < samples.size(); ++i)
                    if (samples[i].t < samples[i - 1].t)
                        throw std::invalid_argument("checkCollisions: samples[" + std::to_string(i) +
                                                    "].t is earlier than the sample before it");
                speedBounds_.resize(samples.size());
                for (std::size_t k = 0; k + 1 < samples.size(); ++k)
                    if (samples[k + 1].t > samples[k].t)
                        speedBounds_[k] = Hermite(samples[k], samples[k + 1]).speedBound();
                channels_.resize(workspace.numObstacles() + 1);
                channels_[0].kind = CollisionKind::Static;
                for (std::size_t i = 0; i < workspace.numObstacles(); ++i)
                {
                    Channel &channel = channels_[i + 1];
                    channel.index = i;
                    channel.otherSpeed = obstacleSpeed;
                    if (samples.size() > 1 && samples.back().t > samples.front().t)
                    {
                        channel.hasSections =
                            workspace.obstacleSections(i, samples.front().t, samples.back().t, channel.sections);
                        if (channel.hasSections)
                            checkSections(channel, samples.front().t, samples.back().t);
                        else
                            channel.sections.clear();
                    }
                }
            }

            CollisionReport run()
            {
                if (samples_.empty())
                    return {};
                for (Channel &channel : channels_)
                    sweep(channel);
                return finish();
            }

        private:
            double staticRange(double reach) const { return radius_ + 2.0 * params_.clearanceRange + reach; }

            void checkSections(const Channel &channel, double t0, double t1) const
            {
                const std::string name = "Workspace::obstacleSections(" + std::to_string(channel.index) + ")";
                const std::vector<ObstacleSection> &sections = channel.sections;
                if (sections.empty() || sections.front().t0 != t0 || sections.back().t1 != t1)
                    throw std::invalid_argument(name + " does not cover [" + detail::formatNumber(t0) + ", " +
                                                detail::formatNumber(t1) + "] s");
                for (std::size_t k = 0; k < sections.size(); ++k)
                {
                    const ObstacleSection &c = sections[k];
                    for (double v : {c.t0, c.t1, c.x0, c.y0, c.x1, c.y1, c.radius})
                        if (!std::isfinite(v))
                            throw std::invalid_argument(name + ": section " + std::to_string(k) + " has a non-finite value");
                    if (!(c.t1 >= c.t0) || !(c.radius >= 0.0) || (k > 0 && c.t0 != sections[k - 1].t1))
                        throw std::invalid_argument(name + ": section " + std::to_string(k) +
                                                    " does not start where the one before ends, ends before it starts "
                                                    "or has a negative radius");
                }
            }

            // Largest speed of the channel's sections over [ta, tb]; advances its cursor to ta.
            double sectionSpeed(Channel &channel, double ta, double tb) const
            {
                const std::vector<ObstacleSection> &sections = channel.sections;
                while (channel.section + 1 < sections.size() && sections[channel.section].t1 <= ta)
                    ++channel.section;
                double speed = 0.0;
                for (std::size_t k = channel.section; k < sections.size() && sections[k].t0 < tb; ++k)
                {
                    const ObstacleSection &c = sections[k];
                    if (c.t1 > c.t0)
                        speed = std::max(speed, std::hypot(c.x1 - c.x0, c.y1 - c.y0) / (c.t1 - c.t0));
                }
                return speed;
            }

            // The robot on the chord of `curve` against each of the channel's sections over the
            // interval: the relative motion is linear, so the closest approach and the times where
            // the clearance crosses -kEntryDepth depthTolerance are solved for, and fed with the
            // interval's ends and the sections' boundaries in time order.
            void sweepSections(Channel &channel, const Hermite &curve, std::size_t k)
            {
                const double ta = curve.ta;
                const double tb = ta + curve.h;
                const Eigen::Vector2d robotVelocity = (curve.p1 - curve.p0) / curve.h;
                auto robot = [&](double t) -> Eigen::Vector2d {
                    return t >= tb ? curve.p1 : curve.p0 + robotVelocity * (t - ta);
                };
                if (channel.lastSample != k)
                    feed(channel, ta, evaluate(channel, ta, curve.p0, 0.0));
                const std::vector<ObstacleSection> &sections = channel.sections;
                for (std::size_t j = channel.section; j < sections.size() && sections[j].t0 < tb; ++j)
                {
                    const ObstacleSection &c = sections[j];
                    const double s0 = std::max(ta, c.t0);
                    const double s1 = std::min(tb, c.t1);
                    if (!(s1 > s0))
                        continue;
                    const Eigen::Vector2d c0(c.x0, c.y0);
                    const Eigen::Vector2d velocity = Eigen::Vector2d(c.x1 - c.x0, c.y1 - c.y0) / (c.t1 - c.t0);
                    auto centre = [&](double t) -> Eigen::Vector2d {
                        return t >= c.t1 ? Eigen::Vector2d(c.x1, c.y1) : c0 + velocity * (t - c.t0);
                    };
                    const double reach = radius_ + c.radius;
                    auto at = [&](double t) -> Evaluation {
                        const Eigen::Vector2d p = robot(t), o = centre(t);
                        return {(p - o).norm() - reach, p, o};
                    };
                    const Eigen::Vector2d d0 = robot(s0) - centre(s0);
                    const Eigen::Vector2d w = robotVelocity - velocity;
                    const double w2 = w.squaredNorm();
                    std::array<double, 4> times{};
                    std::size_t count = 0;
                    if (w2 > 0.0)
                    {
                        const double closest = -d0.dot(w) / w2;  // from s0
                        times[count++] = s0 + std::clamp(closest, 0.0, s1 - s0);
                        // Computed from the perpendicular offset, which does not suffer the cancellation of b^2 - ac.
                        const double offset = std::abs(d0.x() * w.y() - d0.y() * w.x()) / std::sqrt(w2);
                        const double level = reach - kEntryDepth * params_.depthTolerance;
                        if (level > offset)
                        {
                            const double half = std::sqrt((level - offset) * (level + offset) / w2);
                            times[count++] = s0 + closest - half;
                            times[count++] = s0 + closest + half;
                        }
                    }
                    times[count++] = s1;
                    std::sort(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(count));
                    for (std::size_t m = 0; m < count; ++m)
                        if (times[m] > channel.lastTime && times[m] > s0 && times[m] <= s1)
                            feed(channel, times[m], at(times[m]));
                }
                channel.lastSample = k + 1;
                channel.slack = channel.lastClearance;
            }

            Evaluation evaluate(const Channel &channel, double t, const Eigen::Vector2d &robot, double range) const
            {
                if (channel.kind == CollisionKind::Static)
                {
                    const double distance = workspace_.staticDistance(robot.x(), robot.y(), range);
                    if (std::isnan(distance))
                        throw std::invalid_argument("Workspace::staticDistance returned nan at t = " +
                                                    detail::formatNumber(t));
                    return {distance - radius_, robot, robot};
                }
                const ObstacleDisk disk = workspace_.obstacleAt(channel.index, t);
                if (!std::isfinite(disk.x) || !std::isfinite(disk.y) || !(disk.radius >= 0.0) || !std::isfinite(disk.radius))
                    throw std::invalid_argument("Workspace::obstacleAt(" + std::to_string(channel.index) +
                                                ") gave a non-finite disk or negative radius at t = " +
                                                detail::formatNumber(t));
                const Eigen::Vector2d centre(disk.x, disk.y);
                return {(robot - centre).norm() - (radius_ + disk.radius), robot, centre};
            }

            // Robot centre at any time of the samples' span.
            Eigen::Vector2d robotAt(double t) const
            {
                auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                              [](double value, const TrajectorySample &s) { return value < s.t; });
                if (after == samples_.begin())
                    return samples_.front().executed.position.head<2>();
                if (after == samples_.end())
                    return samples_.back().executed.position.head<2>();
                const TrajectorySample &a = *(after - 1);
                if (!(after->t > a.t))
                    return a.executed.position.head<2>();
                return Hermite(a, *after).at(t);
            }

            void sweep(Channel &channel)
            {
                const double tolerance = params_.depthTolerance;
                if (samples_.size() == 1)
                {
                    const TrajectorySample &s = samples_.front();
                    feed(channel, s.t, evaluate(channel, s.t, s.executed.position.head<2>(), staticRange(0.0)));
                }
                for (std::size_t k = 0; k + 1 < samples_.size(); ++k)
                {
                    const TrajectorySample &a = samples_[k];
                    const TrajectorySample &b = samples_[k + 1];
                    if (!(b.t > a.t))
                        continue;
                    const double otherSpeed =
                        channel.hasSections ? sectionSpeed(channel, a.t, b.t) : channel.otherSpeed;
                    const double reach = (speedBounds_[k] + otherSpeed) * (b.t - a.t);
                    // Conservative advancement: while the clearance cannot fall below clearanceRange
                    // in this interval, nothing here needs looking at.
                    if (!channel.inContact && channel.slack - reach > params_.clearanceRange)
                    {
                        channel.slack -= reach;
                        continue;
                    }
                    const Hermite curve(a, b);
                    if (channel.hasSections && curve.chordDeviationBound() <= kChordFraction * tolerance)
                    {
                        sweepSections(channel, curve, k);
                        continue;
                    }
                    const double range = staticRange(reach);
                    if (channel.lastSample != k)
                        feed(channel, a.t, evaluate(channel, a.t, curve.p0, range));
                    const double ca = channel.lastClearance;
                    const Evaluation eb = evaluate(channel, b.t, curve.p1, range);
                    refinementsLeft_ = kMaxRefinements;
                    refine(channel, curve, reach / curve.h, range, tolerance, a.t, ca, b.t, eb.clearance, 0);
                    feed(channel, b.t, eb);
                    channel.lastSample = k + 1;
                    channel.slack = eb.clearance;
                }
                if (channel.inContact)
                    closeEpisode(channel);
            }

            // Bisects [ta, tb] (both ends evaluated) where the speed bound cannot rule out a contact
            // deeper than 2 tolerance, or an exit from one; feeds the new points in time order.
            void refine(Channel &channel, const Hermite &curve, double speed, double range, double tolerance, double ta,
                        double ca, double tb, double cb, int depth)
            {
                const double h = tb - ta;
                if (speed * h <= tolerance || depth >= kMaxBisections || refinementsLeft_ <= 0)
                    return;
                const bool contactA = ca < -tolerance;
                const bool contactB = cb < -tolerance;
                if (!contactA && !contactB && 0.5 * (ca + cb - speed * h) >= -2.0 * tolerance)
                    return;
                if (contactA && contactB && 0.5 * (ca + cb + speed * h) < 0.0)
                    return;
                const double tm = ta + 0.5 * h;
                --refinementsLeft_;
                const Evaluation em = evaluate(channel, tm, curve.at(tm), range);
                refine(channel, curve, speed, range, tolerance, ta, ca, tm, em.clearance, depth + 1);
                feed(channel, tm, em);
                refine(channel, curve, speed, range, tolerance, tm, em.clearance, tb, cb, depth + 1);
            }

            void feed(Channel &channel, double t, const Evaluation &e)
            {
                const double before = channel.started ? channel.lastTime : t;
                if (e.clearance < channel.minClearance)
                {
                    channel.minClearance = e.clearance;
                    channel.minTime = t;
                    channel.minBefore = before;
                    channel.minAfter = t;
                    channel.minOpen = true;
                }
                else if (channel.minOpen)
                {
                    channel.minAfter = t;
                    channel.minOpen = false;
                }

                const bool contact = e.clearance < -params_.depthTolerance;
                if (contact && !channel.inContact)
                {
                    channel.inContact = true;
                    CollisionRecord &record = channel.episode;
                    record = CollisionRecord();
                    record.kind = channel.kind;
                    record.obstacleIndex = channel.index;
                    record.obstacleId =
                        channel.kind == CollisionKind::Static ? "static" : workspace_.obstacleId(channel.index);
                    record.startTime = t;
                    record.depth = -kInf;
                }
                if (channel.inContact)
                {
                    CollisionRecord &record = channel.episode;
                    if (contact)
                        record.endTime = t;
                    if (contact && -e.clearance > record.depth)
                    {
                        record.depth = -e.clearance;
                        record.deepestTime = t;
                        record.robotPosition = e.robot;
                        record.obstaclePosition = e.other;
                        channel.deepestBefore = before;
                        channel.deepestAfter = t;
                        channel.deepestOpen = true;
                    }
                    else if (channel.deepestOpen)
                    {
                        channel.deepestAfter = t;
                        channel.deepestOpen = false;
                    }
                    if (!contact)
                        closeEpisode(channel);
                }
                channel.started = true;
                channel.lastTime = t;
                channel.lastClearance = e.clearance;
            }

            // Golden-section search for the smallest clearance in [a, b]; only ever improves on `best`.
            void minimize(const Channel &channel, double a, double b, double &bestTime, double &best,
                          Evaluation *bestEvaluation) const
            {
                if (!(b > a))
                    return;
                const double range = staticRange(0.0);
                auto clearanceAt = [&](double t) { return evaluate(channel, t, robotAt(t), range); };
                const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
                double x1 = b - ratio * (b - a);
                double x2 = a + ratio * (b - a);
                Evaluation e1 = clearanceAt(x1);
                Evaluation e2 = clearanceAt(x2);
                auto consider = [&](double t, const Evaluation &e) {
                    if (e.clearance < best)
                    {
                        best = e.clearance;
                        bestTime = t;
                        if (bestEvaluation)
                            *bestEvaluation = e;
                    }
                };
                consider(x1, e1);
                consider(x2, e2);
                for (int i = 0; i < kGoldenIterations; ++i)
                {
                    if (e1.clearance < e2.clearance)
                    {
                        b = x2;
                        x2 = x1;
                        e2 = e1;
                        x1 = b - ratio * (b - a);
                        e1 = clearanceAt(x1);
                        consider(x1, e1);
                    }
                    else
                    {
                        a = x1;
                        x1 = x2;
                        e1 = e2;
                        x2 = a + ratio * (b - a);
                        e2 = clearanceAt(x2);
                        consider(x2, e2);
                    }
                }
            }

            void closeEpisode(Channel &channel)
            {
                CollisionRecord &record = channel.episode;
                double clearance = -record.depth;
                Evaluation deepest{clearance, record.robotPosition, record.obstaclePosition};
                minimize(channel, channel.deepestBefore, channel.deepestAfter, record.deepestTime, clearance, &deepest);
                record.depth = -clearance;
                record.robotPosition = deepest.robot;
                record.obstaclePosition = deepest.other;
                collisions_.push_back(record);
                channel.inContact = false;
                channel.deepestOpen = false;
            }

            CollisionReport finish()
            {
                CollisionReport report;
                report.collisions = std::move(collisions_);
                std::stable_sort(report.collisions.begin(), report.collisions.end(),
                                 [](const CollisionRecord &a, const CollisionRecord &b) { return a.startTime < b.startTime; });
                const Channel *closest = nullptr;
                for (std::size_t i = 1; i < channels_.size(); ++i)
                    if (!closest || channels_[i].minClearance < closest->minClearance)
                        closest = &channels_[i];
                if (closest && closest->started)
                {
                    report.minDynamicClearance = closest->minClearance;
                    report.minDynamicClearanceTime = closest->minTime;
                    minimize(*closest, closest->minBefore, closest->minAfter, report.minDynamicClearanceTime,
                             report.minDynamicClearance, nullptr);
                    report.closestObstacleId = workspace_.obstacleId(closest->index);
                }
                const Channel &fixed = channels_[0];
                report.minStaticClearance = fixed.minClearance;
                report.minStaticClearanceTime = fixed.minTime;
                minimize(fixed, fixed.minBefore, fixed.minAfter, report.minStaticClearanceTime,
                         report.minStaticClearance, nullptr);
                return report;
            }

            const std::vector<TrajectorySample> &samples_;
            const Workspace &workspace_;
            const CollisionCheckParams &params_;
            int refinementsLeft_ = 0;  // of the sample interval being refined
            double radius_ = 0.0;
            std::vector<double> speedBounds_;  // robot speed bound per sample interval
            std::vector<Channel> channels_;
            std::vector<CollisionRecord> collisions_;
        };
    }

    CollisionReport checkCollisions(const std::vector<TrajectorySample> &samples, const Workspace &workspace,
                                    const CollisionCheckParams &params)
    {
        return Checker(samples, workspace, params).run();
    }
}
