#include "online/Predictor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ompl_aatsipp::online
{
    namespace
    {
        void require(bool ok, const std::string &field, const std::string &what, double value)
        {
            if (!ok)
                throw std::invalid_argument("PredictorOptions." + field + " must be " + what + ", got " + std::to_string(value));
        }

        constexpr double kMinRate = 0.2, kMaxRate = 5.0;  // s of schedule per s: a fit outside is clamped
        constexpr double kSlack = 1e-9;                   // s, m: rounding

        /** A stretch of schedule times where the path passes near a reading; `rest`: the obstacle stands still there. */
        struct Place
        {
            double lo, hi;
            bool rest;
        };

        /**
         * The known path timed by a piecewise-affine progress: (t, progress) corners, then a ray of
         * slope `rate` from the last one. The first corner is at t = 0.
         */
        DynamicObstacle retime(const DynamicObstacle &known, const std::vector<std::pair<double, double>> &corners, double rate)
        {
            DynamicObstacle out;
            out.id = known.id;
            out.radius = known.radius;
            const std::vector<TimedPose> &w = known.waypoints;
            const double end = known.endTime();
            auto add = [&out](double t, const TimedPose &p) {
                if (!out.waypoints.empty() && t < out.waypoints.back().t)
                    t = out.waypoints.back().t;
                out.waypoints.push_back({t, p.x, p.y, p.yaw});
            };
            // Known waypoints strictly inside the progress span (p0, p1), mapped to their times.
            auto inner = [&](double t0, double p0, double slope, double p1) {
                auto it = std::upper_bound(w.begin(), w.end(), p0, [](double p, const TimedPose &q) { return p < q.t; });
                for (; it != w.end() && it->t < p1; ++it)
                    add(t0 + (it->t - p0) / slope, *it);
            };
            for (std::size_t k = 0; k + 1 < corners.size(); ++k)
            {
                const auto [t0, p0] = corners[k];
                const auto [t1, p1] = corners[k + 1];
                add(t0, known.at(p0));
                if (p1 > p0 && t1 > t0)
                    inner(t0, p0, (p1 - p0) / (t1 - t0), p1);
            }
            const auto [tn, pn] = corners.back();
            add(tn, known.at(pn));
            if (pn < end)
            {
                inner(tn, pn, rate, end);
                add(tn + (end - pn) / rate, w.back());
            }
            return out;
        }
    }

    void PredictorOptions::validate() const
    {
        require(positionTolerance >= 0.0 && std::isfinite(positionTolerance), "positionTolerance", "finite and >= 0 m",
                positionTolerance);
        require(rateUncertainty >= 0.0 && std::isfinite(rateUncertainty), "rateUncertainty", "finite and >= 0", rateUncertainty);
        require(horizon > 0.0 && std::isfinite(horizon), "horizon", "finite and > 0 s", horizon);
        require(holdTime >= 0.0 && std::isfinite(holdTime), "holdTime", "finite and >= 0 s", holdTime);
        require(fitWindow > 0.0 && std::isfinite(fitWindow), "fitWindow", "finite and > 0 s", fitWindow);
        require(minFitSpan > 0.0 && std::isfinite(minFitSpan), "minFitSpan", "finite and > 0 s", minFitSpan);
        require(rateDeadband >= 0.0 && std::isfinite(rateDeadband), "rateDeadband", "finite and >= 0", rateDeadband);
        require(searchWindow > 0.0 && std::isfinite(searchWindow), "searchWindow", "finite and > 0 s", searchWindow);
    }

    PredictorOptions PredictorOptions::exact()
    {
        PredictorOptions o;
        o.positionTolerance = 0.0;
        o.rateUncertainty = 0.0;
        return o;
    }

    Predictor::Predictor(std::vector<DynamicObstacle> known, const PredictorOptions &options)
      : known_(std::move(known)), options_(options)
    {
        options_.validate();
        speeds_.assign(known_.size(), 0.0);
        for (std::size_t i = 0; i < known_.size(); ++i)
        {
            const std::vector<TimedPose> &w = known_[i].waypoints;
            if (w.empty())
                throw std::invalid_argument("Predictor: obstacle " + std::to_string(i) + " has no trajectory");
            for (std::size_t k = 1; k < w.size(); ++k)
                if (w[k].t > w[k - 1].t)
                    speeds_[i] = std::max(speeds_[i], std::hypot(w[k].x - w[k - 1].x, w[k].y - w[k - 1].y) / (w[k].t - w[k - 1].t));
        }
        beliefs_.assign(known_.size(), ObstacleBelief{});
        tracks_.assign(known_.size(), Track{});
    }

    void Predictor::Track::add(double t, double p, double window)
    {
        if (n == 0.0)
            first = t;
        last = t;
        const double u = t - first;
        n += 1.0;
        st += u;
        sp += p;
        stt += u * u;
        stp += u * p;
        recent.emplace_back(t, p);
        const auto old = std::find_if(recent.begin(), recent.end(), [&](const auto &f) { return f.first >= t - window; });
        recent.erase(recent.begin(), old);
    }

    double Predictor::Track::slope() const
    {
        return (n * stp - st * sp) / (n * stt - st * st);
    }

    double Predictor::estimatedDelay(std::size_t i) const
    {
        const ObstacleBelief &b = beliefs_.at(i);
        return b.time - b.progress / b.rate;
    }


    void Predictor::update(const std::vector<Observation> &readings)
    {
        changed_.clear();
        for (const Observation &o : readings)
        {
            if (o.obstacle >= known_.size())
                throw std::out_of_range("Predictor::update: obstacle " + std::to_string(o.obstacle) + " of " +
                                        std::to_string(known_.size()));
            const std::size_t before = corrections_;
            take(o);
            if ((corrections_ != before || beliefs_[o.obstacle].held) &&
                (changed_.empty() || changed_.back() != o.obstacle))
                changed_.push_back(o.obstacle);
        }
        std::sort(changed_.begin(), changed_.end());
        changed_.erase(std::unique(changed_.begin(), changed_.end()), changed_.end());
    }

    void Predictor::take(const Observation &o)
    {
        const DynamicObstacle &known = known_[o.obstacle];
        const std::vector<TimedPose> &w = known.waypoints;
        ObstacleBelief &b = beliefs_[o.obstacle];
        Track &track = tracks_[o.obstacle];
        const double tol = options_.positionTolerance;
        const double end = known.endTime();
        // Beyond its end the schedule rests there for ever.
        const double centre = std::min(end, b.held ? b.progress : b.progress + b.rate * (o.t - b.time));
        const double lo = std::clamp(centre - options_.searchWindow, 0.0, end);
        const double hi = std::clamp(centre + options_.searchWindow, 0.0, end);

        // Where along the schedule, within [lo, hi], the path passes within tol of the reading.
        std::vector<Place> places;
        double bestDistance = std::numeric_limits<double>::infinity();
        Place closest{lo, lo, true};
        auto consider = [&](double s0, double s1, const TimedPose &a, double ux, double uy) {
            // Positions a + (s - s0) u for s in [s0, s1].
            const double dx = a.x - o.position.x, dy = a.y - o.position.y;
            const double uu = ux * ux + uy * uy;
            const bool rest = uu == 0.0;
            const double sc = rest ? 0.0 : std::clamp(-(dx * ux + dy * uy) / uu, 0.0, s1 - s0);
            const double d = std::hypot(dx + sc * ux, dy + sc * uy);
            if (d < bestDistance)
            {
                bestDistance = d;
                closest = rest ? Place{s0, s1, true} : Place{s0 + sc, s0 + sc, false};
            }
            if (rest)
            {
                if (d <= tol)
                    places.push_back({s0, s1, true});
                return;
            }
            const double bq = dx * ux + dy * uy, cq = dx * dx + dy * dy - tol * tol;
            const double disc = bq * bq - uu * cq;
            if (disc < 0.0)
                return;
            const double r = std::sqrt(disc);
            const double a0 = std::max(0.0, (-bq - r) / uu), a1 = std::min(s1 - s0, (-bq + r) / uu);
            if (a0 <= a1)
                places.push_back({s0 + a0, s0 + a1, false});
        };
        auto scan = [&](double from, double to) {
            if (w.size() == 1 || from >= end)
            {
                consider(end, end, w.back(), 0.0, 0.0);
                return;
            }
            auto first = std::upper_bound(w.begin(), w.end(), from, [](double p, const TimedPose &q) { return p < q.t; });
            std::size_t k = first == w.begin() ? 0 : static_cast<std::size_t>(first - w.begin()) - 1;
            for (; k + 1 < w.size() && w[k].t <= to; ++k)
            {
                const TimedPose &a = w[k], &c = w[k + 1];
                const double dt = c.t - a.t;
                if (!(dt > 0.0))
                    continue;
                const double s0 = std::max(a.t, from), s1 = std::min(c.t, to);
                if (s0 > s1)
                    continue;
                const double ux = (c.x - a.x) / dt, uy = (c.y - a.y) / dt;
                const TimedPose at0{s0, a.x + (s0 - a.t) * ux, a.y + (s0 - a.t) * uy, a.yaw};
                consider(s0, s1, at0, ux, uy);
            }
        };
        // Near the belief first; the whole schedule when the reading is nowhere near it there.
        scan(lo, hi);
        const bool jumped = places.empty();
        if (jumped)
        {
            bestDistance = std::numeric_limits<double>::infinity();
            scan(0.0, end);
        }
        // The ends of the schedule are rests: before the start and after the end the obstacle stands still.
        for (Place &p : places)
            p.rest = p.rest || p.lo <= kSlack || p.hi >= end - kSlack;
        closest.rest = closest.rest || closest.lo <= kSlack || closest.hi >= end - kSlack;
        std::sort(places.begin(), places.end(), [](const Place &x, const Place &y) { return x.lo < y.lo; });
        std::vector<Place> merged;
        for (const Place &p : places)
            if (!merged.empty() && p.lo <= merged.back().hi + kSlack)
            {
                merged.back().hi = std::max(merged.back().hi, p.hi);
                merged.back().rest = merged.back().rest || p.rest;
            }
            else
                merged.push_back(p);
        Place place = closest;
        double gap = std::numeric_limits<double>::infinity();
        for (const Place &p : merged)
        {
            const double g = centre < p.lo ? p.lo - centre : centre > p.hi ? centre - p.hi : 0.0;
            if (g < gap)
            {
                gap = g;
                place = p;
            }
        }

        if (jumped)
            track = Track{};  // the belief was lost: the fixes before describe another timing
        if (!place.rest)
            track.add(o.t, 0.5 * (place.lo + place.hi), options_.fitWindow);
        if (centre >= place.lo - kSlack && centre <= place.hi + kSlack)
            return;  // the reading agrees with the belief

        ++corrections_;
        b.corrected = true;
        b.time = o.t;
        if (!place.rest)
        {
            b.held = false;
            b.progress = track.recent.back().second;
            if (track.span() >= options_.minFitSpan)
            {
                b.rate = std::clamp(track.slope(), kMinRate, kMaxRate);
                // A rate is believed once the drift from the schedule it implies over the fixes
                // exceeds the position tolerance: a lag within it (a tracked robot that catches up
                // at its stops) keeps the schedule's rate.
                const double drift = std::abs(b.rate - 1.0) * track.span() * speeds_[o.obstacle];
                if (std::abs(b.rate - 1.0) <= options_.rateDeadband || drift <= tol)
                    b.rate = 1.0;
                // The rate from every fix since the belief was last lost, the progress from the recent ones.
                double offset = 0.0;
                for (const auto &[t, p] : track.recent)
                    offset += p - b.rate * t;
                b.progress = offset / static_cast<double>(track.recent.size()) + b.rate * o.t;
            }
            return;
        }
        track.recent.clear();  // a rest resets a lag: the progress starts afresh from the next fixes
        if (centre > place.hi)
        {
            b.progress = place.hi;  // waiting behind the schedule
            b.held = true;
        }
        else
        {
            b.progress = place.lo;  // reached a rest ahead of the schedule
            b.held = false;
        }
    }

    Prediction Predictor::predict(double now) const
    {
        std::vector<DynamicObstacle> predicted;
        predicted.reserve(known_.size());
        const double holdUntil = now + options_.holdTime;
        for (std::size_t i = 0; i < known_.size(); ++i)
        {
            const ObstacleBelief &b = beliefs_[i];
            if (!b.corrected)
            {
                predicted.push_back(known_[i]);
                continue;
            }
            const double p = b.progressAt(now, holdUntil);
            std::vector<std::pair<double, double>> corners;
            // Before `now` only the start matters: at the known start at t = 0 (where the scenario's
            // obstacles are apart), then on to the belief.
            if (now > 0.0)
                corners.emplace_back(0.0, std::min(0.0, p - b.rate * now));
            corners.emplace_back(now, p);
            if (b.held && options_.holdTime > 0.0)
                corners.emplace_back(holdUntil, p);
            predicted.push_back(retime(known_[i], corners, b.rate));
        }
        double fastest = 0.0;
        for (double v : speeds_)
            fastest = std::max(fastest, v);
        return Prediction(now, std::move(predicted), beliefs_, options_.positionTolerance, options_.rateUncertainty * fastest,
                          options_.horizon);
    }
}
