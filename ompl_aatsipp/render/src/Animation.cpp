#include "ompl_aatsipp/render/Animation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Svg.h"

namespace ompl_aatsipp::render
{
    namespace
    {
        using detail::escapeXml;
        using detail::jsonString;
        using detail::num;

        void check(const AnimationOptions &o)
        {
            if (!(o.timeStep > 0.0) || !std::isfinite(o.timeStep))
                throw std::invalid_argument("AnimationOptions::timeStep must be > 0 s, got " + std::to_string(o.timeStep));
            if (!(o.endMargin >= 0.0) || !std::isfinite(o.endMargin))
                throw std::invalid_argument("AnimationOptions::endMargin must be >= 0 s, got " + std::to_string(o.endMargin));
            if (o.maxExecutedSamples < 2)
                throw std::invalid_argument("AnimationOptions::maxExecutedSamples must be >= 2, got " +
                                            std::to_string(o.maxExecutedSamples));
            if (!(o.pixelsPerMetre > 0.0) || !std::isfinite(o.pixelsPerMetre))
                throw std::invalid_argument("AnimationOptions::pixelsPerMetre must be > 0, got " + std::to_string(o.pixelsPerMetre));
        }

        // Flat [t, x, y(, yaw), ...] in scene coordinates, the layout the page's script reads.
        void append(std::string &out, const Grid &grid, double t, double x, double y, const double *yaw)
        {
            if (out.size() > 1)
                out += ',';
            out += num(t, 4) + ',' + num(x, 4) + ',' + num(detail::sceneY(grid, y), 4);
            if (yaw)
                out += ',' + num(*yaw, 4);
        }

        std::string track(const Grid &grid, const std::vector<TimedPose> &waypoints)
        {
            std::string out = "[";
            for (const TimedPose &w : waypoints)
                append(out, grid, w.t, w.x, w.y, nullptr);
            return out + "]";
        }

        std::string obstacleTrack(const Grid &grid, const DynamicObstacle &o) { return track(grid, o.waypoints); }

        // m: a true trajectory sampled densely (an executed obstacle's, every 0.02 s) is drawn
        // through fewer of its samples, none of the left-out ones further than this from the line.
        constexpr double kThinTolerance = 1e-3;
        constexpr std::size_t kThinRun = 256;  // samples one drawn section may stand for, to bound the work

        /** The waypoints whose leaving-out would move the obstacle by more than kThinTolerance at some waypoint's time. */
        std::vector<TimedPose> thinned(const std::vector<TimedPose> &w)
        {
            if (w.size() < 3)
                return w;
            auto within = [&](std::size_t a, std::size_t b) {
                const double dt = w[b].t - w[a].t;
                for (std::size_t i = a + 1; i < b; ++i)
                {
                    const double u = dt > 0.0 ? (w[i].t - w[a].t) / dt : 1.0;
                    if (std::hypot(w[a].x + u * (w[b].x - w[a].x) - w[i].x, w[a].y + u * (w[b].y - w[a].y) - w[i].y) > kThinTolerance)
                        return false;
                }
                return true;
            };
            std::vector<TimedPose> out{w.front()};
            std::size_t a = 0;
            for (std::size_t b = 2; b < w.size(); ++b)
                if (b - a > kThinRun || !within(a, b))
                {
                    a = b - 1;
                    out.push_back(w[a]);
                }
            out.push_back(w.back());
            return out;
        }

        /** Trajectory o while it is in force, from `from` to `to` (s): its poses there and its waypoints between. */
        std::vector<TimedPose> clipped(const DynamicObstacle &o, double from, double to)
        {
            if (o.waypoints.empty())
                return {};
            std::vector<TimedPose> out{o.at(from)};
            for (const TimedPose &w : o.waypoints)
                if (w.t > from && w.t < to)
                    out.push_back(w);
            out.push_back(o.at(to));
            return out;
        }

        void check(const Scenario &scenario, const OnlineOverlay &online)
        {
            const std::size_t n = scenario.obstacles.size();
            if (online.trueObstacles.size() != n)
                throw std::invalid_argument("OnlineOverlay::trueObstacles holds " + std::to_string(online.trueObstacles.size()) +
                                            " trajectories, the scenario " + std::to_string(n) + " obstacles");
            for (std::size_t k = 0; k < online.replans.size(); ++k)
            {
                const ReplanMark &m = online.replans[k];
                const std::string which = "OnlineOverlay::replans[" + std::to_string(k) + "]";
                if (!std::isfinite(m.time) || m.time < 0.0 || (k > 0 && m.time < online.replans[k - 1].time))
                    throw std::invalid_argument(which + ".time must be finite, >= 0 and not before the previous call's, got " +
                                                std::to_string(m.time));
                if (!m.predicted.empty() && m.predicted.size() != n)
                    throw std::invalid_argument(which + ".predicted holds " + std::to_string(m.predicted.size()) +
                                                " trajectories, the scenario " + std::to_string(n) + " obstacles");
            }
        }

        std::string planTrack(const Grid &grid, const Plan &plan)
        {
            std::string out = "[";
            for (const TimedPose &w : plan.waypoints)
                append(out, grid, w.t, w.x, w.y, &w.yaw);
            return out + "]";
        }

        std::string executedTrack(const Grid &grid, const control::ExecutionReport &r, std::size_t maxSamples)
        {
            std::string out = "[";
            const std::size_t n = r.samples.size();
            const std::size_t stride = n > maxSamples ? (n + maxSamples - 2) / (maxSamples - 1) : 1;
            std::size_t i = 0;
            for (; i < n; i += stride)
            {
                const auto &p = r.samples[i].executed.position;
                append(out, grid, r.samples[i].t, p.x(), p.y(), &p.z());
            }
            if (n > 0 && i - stride != n - 1)
            {
                const auto &p = r.samples[n - 1].executed.position;
                append(out, grid, r.samples[n - 1].t, p.x(), p.y(), &p.z());
            }
            return out + "]";
        }

        std::string robotGlyph(const char *id, double x, double y, double radius)
        {
            return "<g id=\"" + std::string(id) + "\" transform=\"translate(" + num(x) + " " + num(y) + ")\"><circle r=\"" +
                   num(radius) + "\"/><line x1=\"0\" y1=\"0\" x2=\"" + num(radius) + "\" y2=\"0\"/></g>\n";
        }

        const char *kStyle = R"CSS(
body { font-family: sans-serif; margin: 16px; color: #222; }
h1 { font-size: 1.3em; margin: 0 0 4px 0; }
#summary { color: #555; margin-bottom: 8px; }
#controls { display: flex; align-items: center; gap: 10px; margin-bottom: 4px; }
#time { flex: 1; }
#clock { font-family: monospace; min-width: 13em; }
#status { color: #c00; font-weight: bold; min-height: 1.2em; }
#timeline { width: 100%; height: 10px; display: block; margin-bottom: 8px; background: #eee; }
#timeline .span { fill: #e11; }
#timeline #cursor { fill: #222; }
#timeline .replan { fill: #7b3fb5; }
#in-force { color: #7b3fb5; min-height: 1.2em; }
#scene { border: 1px solid #888; background: #fff; max-width: 100%; height: auto; }
.grid .free { fill: #fff; }
.grid .blocked { fill: #333; }
.border { fill: none; stroke: #000; stroke-width: 0.08; }
.obstacle { fill: #6b6b6b; stroke: #111; stroke-width: 0.04; }
.obstacle.hit { fill: #e11; stroke: #700; }
.obstacle-predicted { fill: none; stroke: #d9730d; stroke-width: 0.08; stroke-dasharray: 0.2 0.12; }
.replan path { fill: #7b3fb5; stroke: #fff; stroke-width: 0.04; }
.replan.current path { fill: #d9730d; stroke: #000; }
.path-planned { fill: none; stroke: #7fb2ef; stroke-width: 0.2; stroke-linejoin: round; }
.path-executed { fill: none; stroke: #17692a; stroke-width: 0.06; }
.waypoint { fill: #1f6fd1; }
#robot-planned circle { fill: none; stroke: #1f6fd1; stroke-width: 0.07; stroke-dasharray: 0.16 0.1; }
#robot-planned line { stroke: #1f6fd1; stroke-width: 0.07; }
#robot-executed circle { fill: #9cc4f2; fill-opacity: 0.85; stroke: #1f4f91; stroke-width: 0.05; }
#robot-executed line { stroke: #1f4f91; stroke-width: 0.08; }
#robot-executed.hit circle { fill: #ff6b6b; stroke: #900; }
.start { fill: #2a9d3a; }
.goal { fill: none; stroke: #2a9d3a; stroke-width: 0.1; }
.collision-mark { stroke: #e11; stroke-width: 0.12; }
#legend span { margin-right: 14px; white-space: nowrap; }
#legend i { display: inline-block; width: 14px; height: 10px; margin-right: 4px; vertical-align: middle; }
)CSS";

        // Interpolation matches DynamicObstacle::at (linear, yaw the short way round).
        const char *kScript = R"JS(
(function () {
  const data = JSON.parse(document.getElementById('scene-data').textContent);
  const slider = document.getElementById('time'), clock = document.getElementById('clock');
  const play = document.getElementById('play'), speed = document.getElementById('speed');
  const status = document.getElementById('status'), cursor = document.getElementById('cursor');
  const obstacles = data.obstacles.map((o, i) => document.getElementById('obstacle-' + i));
  const planned = document.getElementById('robot-planned'), executed = document.getElementById('robot-executed');
  const online = data.online, inForce = document.getElementById('in-force');
  const predicted = online ? data.obstacles.map((o, i) => document.getElementById('predicted-' + i)) : [];
  const marks = online ? online.replans.map((r, k) => document.getElementById('replan-' + k)) : [];
  function at(track, stride, t) {
    const n = track.length / stride;
    let lo = 0, hi = n - 1;
    if (t <= track[0]) hi = 0;
    else if (t >= track[(n - 1) * stride]) lo = n - 1;
    else while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (track[mid * stride] <= t) lo = mid; else hi = mid; }
    const a = lo * stride, b = hi * stride, dt = track[b] - track[a];
    const s = lo === hi ? 0 : (dt > 0 ? (t - track[a]) / dt : 1);
    let yaw = 0;
    if (stride > 3) { const d = track[b + 3] - track[a + 3]; yaw = track[a + 3] + s * Math.atan2(Math.sin(d), Math.cos(d)); }
    return [track[a + 1] + s * (track[b + 1] - track[a + 1]), track[a + 2] + s * (track[b + 2] - track[a + 2]), yaw];
  }
  function place(glyph, track, t) {
    if (!glyph || !track) return;
    const p = at(track, 4, t);
    glyph.setAttribute('transform', 'translate(' + p[0].toFixed(4) + ' ' + p[1].toFixed(4) + ') rotate(' + (-p[2] * 180 / Math.PI).toFixed(3) + ')');
  }
  function show(t) {
    data.obstacles.forEach((o, i) => {
      const p = at(o.track, 3, t);
      obstacles[i].setAttribute('cx', p[0].toFixed(4));
      obstacles[i].setAttribute('cy', p[1].toFixed(4));
      obstacles[i].classList.remove('hit');
    });
    if (online && online.replans.length > 0) {
      // The prediction in force: the last planner call's at or before t (the first's before it).
      let k = 0;
      online.replans.forEach((r, j) => { if (r.time <= t) k = j; });
      const tracks = online.predictions[k];
      predicted.forEach((c, i) => {
        if (!tracks || tracks[i].length === 0) { c.setAttribute('visibility', 'hidden'); return; }
        const p = at(tracks[i], 3, t);
        c.setAttribute('cx', p[0].toFixed(4));
        c.setAttribute('cy', p[1].toFixed(4));
        c.removeAttribute('visibility');
      });
      marks.forEach((m, j) => m.classList.toggle('current', j === k));
      const r = online.replans[k];
      inForce.textContent = 'prediction of planner call ' + (k + 1) + ' of ' + online.replans.length + ' (' + r.reason +
        ' at ' + r.time.toFixed(2) + ' s, ' + r.latency.toFixed(1) + ' ms' + (r.solved ? '' : ', no plan') + ')';
    }
    place(planned, data.planned, t);
    place(executed, data.executed, t);
    const hits = data.collisions.filter(c => t >= c.start - data.step && t <= c.end + data.step);
    hits.forEach(c => { if (c.obstacle >= 0) obstacles[c.obstacle].classList.add('hit'); });
    if (executed) executed.classList.toggle('hit', hits.length > 0);
    status.textContent = hits.map(c => c.obstacle >= 0 ? 'collision with obstacle ' + c.id : 'collision with a blocked cell').join(', ');
    clock.textContent = 't = ' + t.toFixed(2) + ' s / ' + data.tEnd.toFixed(2) + ' s';
    cursor.setAttribute('x', (100 * t / data.tEnd).toFixed(3) + '%');
  }
  let timer = null, last = 0;
  function stop() { clearInterval(timer); timer = null; play.textContent = 'Play'; }
  function step() {
    const now = performance.now();
    let t = +slider.value + (now - last) / 1000 * +speed.value;
    last = now;
    if (t >= data.tEnd) { t = data.tEnd; stop(); }
    slider.value = t;
    show(t);
  }
  play.addEventListener('click', () => {
    if (timer !== null) { stop(); return; }
    if (+slider.value >= data.tEnd) slider.value = 0;
    last = performance.now();
    timer = setInterval(step, 30);
    play.textContent = 'Pause';
  });
  slider.addEventListener('input', () => show(+slider.value));
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.has('t')) slider.value = hash.get('t');
  slider.dispatchEvent(new Event('input'));
  if (hash.has('play')) play.click();
})();
)JS";
    }

    namespace
    {
        std::string page(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                         const OnlineOverlay *online, const AnimationOptions &options)
        {
            check(options);
            if (online)
                check(scenario, *online);
            const Grid &grid = scenario.grid;
            const double width = grid.width() * grid.cellSize(), height = grid.height() * grid.cellSize();
            const bool hasPlan = plan && !plan->waypoints.empty();
            const bool hasExecution = execution && !execution->samples.empty();

            double robotEnd = 0.0;
            if (hasPlan)
                robotEnd = std::max(robotEnd, plan->cost());
            if (hasExecution)
                robotEnd = std::max(robotEnd, execution->samples.back().t);
            double tEnd = robotEnd;
            if (!hasPlan && !hasExecution)
                for (const DynamicObstacle &o : scenario.obstacles)
                    tEnd = std::max(tEnd, o.endTime());
            tEnd += options.endMargin;
            if (!(tEnd > 0.0))
                tEnd = 1.0;

            const std::string title = options.title.empty() ? (scenario.name.empty() ? "scenario" : scenario.name) : options.title;
            const std::vector<control::CollisionRecord> noCollisions;
            const std::vector<control::CollisionRecord> &collisions =
                hasExecution && execution->collision ? execution->collision->collisions : noCollisions;

            // Inline data for the script.
            std::string data = "{\"width\":" + num(width) + ",\"height\":" + num(height) + ",\"tEnd\":" + num(tEnd, 4) +
                               ",\"step\":" + num(options.timeStep, 4) + ",\"obstacles\":[";
            // With an overlay the disks show where the obstacles really were.
            const std::vector<DynamicObstacle> &shown = online ? online->trueObstacles : scenario.obstacles;
            for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
            {
                const DynamicObstacle &o = scenario.obstacles[i];
                const std::string t = online ? track(grid, thinned(shown[i].waypoints)) : obstacleTrack(grid, o);
                data += std::string(i ? "," : "") + "{\"id\":" + jsonString(o.id) + ",\"r\":" + num(o.radius, 4) + ",\"track\":" + t + "}";
            }
            data += "],\"planned\":" + (hasPlan ? planTrack(grid, *plan) : std::string("null"));
            data += ",\"executed\":" + (hasExecution ? executedTrack(grid, *execution, options.maxExecutedSamples) : std::string("null"));
            data += ",\"collisions\":[";
            for (std::size_t i = 0; i < collisions.size(); ++i)
            {
                const control::CollisionRecord &c = collisions[i];
                const bool dynamic = c.kind == control::CollisionKind::Dynamic;
                data += std::string(i ? "," : "") + "{\"obstacle\":" + (dynamic ? std::to_string(c.obstacleIndex) : "-1") +
                        ",\"id\":" + jsonString(c.obstacleId) + ",\"start\":" + num(c.startTime, 4) + ",\"end\":" +
                        num(c.endTime, 4) + ",\"depth\":" + num(c.depth, 4) + "}";
            }
            data += "]";
            if (online)
            {
                // Each call's prediction only while it is in force: the data grows with the run, not with the calls.
                const std::vector<ReplanMark> &calls = online->replans;
                data += ",\"online\":{\"replans\":[";
                for (std::size_t k = 0; k < calls.size(); ++k)
                {
                    const ReplanMark &m = calls[k];
                    data += std::string(k ? "," : "") + "{\"time\":" + num(m.time, 4) + ",\"x\":" + num(m.robot.x, 4) + ",\"y\":" +
                            num(detail::sceneY(grid, m.robot.y), 4) + ",\"reason\":" + jsonString(m.reason) + ",\"latency\":" +
                            num(1e3 * m.latency, 3) + ",\"solved\":" + (m.solved ? "true" : "false") + "}";
                }
                data += "],\"predictions\":[";
                for (std::size_t k = 0; k < calls.size(); ++k)
                {
                    data += k ? "," : "";
                    if (calls[k].predicted.empty())
                    {
                        data += "null";
                        continue;
                    }
                    const double from = k == 0 ? 0.0 : calls[k].time;
                    const double to = k + 1 < calls.size() ? calls[k + 1].time : std::max(from, tEnd);
                    data += "[";
                    for (std::size_t i = 0; i < calls[k].predicted.size(); ++i)
                        data += std::string(i ? "," : "") + track(grid, clipped(calls[k].predicted[i], from, to));
                    data += "]";
                }
                data += "]}";
            }
            data += "}";

            std::string summary = std::to_string(grid.width()) + "&#215;" + std::to_string(grid.height()) + " grid, " +
                                  std::to_string(scenario.obstacles.size()) + " dynamic obstacles";
            if (hasPlan)
                summary += " &#183; planned arrival " + num(plan->cost(), 2) + " s";
            if (hasExecution)
                summary += " &#183; executed RMSE1 " + num(execution->rmse1, 4) + " m, RMSE2 " + num(execution->rmse2, 4) + " m &#183; " +
                           std::to_string(collisions.size()) + (collisions.size() == 1 ? " collision" : " collisions");
            if (online)
            {
                const std::size_t calls = online->replans.size(), replans = calls > 0 ? calls - 1 : 0;
                summary += " &#183; " + std::to_string(calls) + (calls == 1 ? " planner call" : " planner calls") +
                           " (the initial plan and " + std::to_string(replans) + (replans == 1 ? " replan)" : " replans)");
            }

            std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escapeXml(title) +
                               "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
            html += "<h1>" + escapeXml(title) + "</h1>\n<div id=\"summary\">" + summary + "</div>\n";
            html += "<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
                    "<input id=\"time\" type=\"range\" min=\"0\" max=\"" + num(tEnd, 4) + "\" step=\"" + num(options.timeStep, 4) +
                    "\" value=\"0\" aria-label=\"time, s\"><span id=\"clock\"></span>"
                    "<label>speed <select id=\"speed\"><option value=\"0.5\">0.5&#215;</option><option value=\"1\" selected>1&#215;</option>"
                    "<option value=\"2\">2&#215;</option><option value=\"5\">5&#215;</option><option value=\"10\">10&#215;</option>"
                    "</select></label></div>\n";
            html += "<div id=\"status\"></div>\n";
            if (online)
                html += "<div id=\"in-force\"></div>\n";
            html += "<svg id=\"timeline\" preserveAspectRatio=\"none\">";
            for (const control::CollisionRecord &c : collisions)
            {
                const double x0 = 100.0 * c.startTime / tEnd, x1 = 100.0 * c.endTime / tEnd;
                html += "<rect class=\"span\" x=\"" + num(x0) + "%\" y=\"0\" width=\"" + num(std::max(0.4, x1 - x0)) + "%\" height=\"100%\"/>";
            }
            // A replan's data attributes and its tooltip, the same on the timeline and on the map.
            auto replanAttributes = [&](std::size_t k) {
                const ReplanMark &m = online->replans[k];
                return " data-time=\"" + num(m.time, 4) + "\" data-reason=\"" + escapeXml(m.reason) + "\" data-latency=\"" +
                       num(1e3 * m.latency, 3) + "\"";
            };
            auto replanTitle = [&](std::size_t k) {
                const ReplanMark &m = online->replans[k];
                return "<title>planner call " + std::to_string(k + 1) + ": " + escapeXml(m.reason) + " at t = " + num(m.time, 2) +
                       " s, " + num(1e3 * m.latency, 1) + " ms" + (m.solved ? "" : ", no plan") + "</title>";
            };
            if (online)
                for (std::size_t k = 0; k < online->replans.size(); ++k)
                    html += "<rect class=\"replan\" id=\"replan-tick-" + std::to_string(k) + "\"" + replanAttributes(k) + " x=\"" +
                            num(100.0 * online->replans[k].time / tEnd) + "%\" y=\"0\" width=\"3\" height=\"100%\">" + replanTitle(k) +
                            "</rect>";
            html += "<rect id=\"cursor\" x=\"0\" y=\"0\" width=\"2\" height=\"100%\"/></svg>\n";

            html += "<svg id=\"scene\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(width) + " " + num(height) +
                    "\" width=\"" + num(width * options.pixelsPerMetre, 0) + "\" height=\"" + num(height * options.pixelsPerMetre, 0) +
                    "\">\n";
            html += detail::gridSvg(grid);
            html += "<rect class=\"border\" x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) + "\"/>\n";
            const double rr = scenario.robot.radius;
            const Point2 start = scenario.startPoint(), goal = scenario.goalPoint();
            html += "<rect class=\"start\" x=\"" + num(start.x - 0.3 * rr) + "\" y=\"" + num(detail::sceneY(grid, start.y) - 0.3 * rr) +
                    "\" width=\"" + num(0.6 * rr) + "\" height=\"" + num(0.6 * rr) + "\"/>\n";
            html += "<circle class=\"goal\" cx=\"" + num(goal.x) + "\" cy=\"" + num(detail::sceneY(grid, goal.y)) + "\" r=\"" +
                    num(0.6 * rr) + "\"/>\n";
            if (hasPlan)
            {
                std::vector<Point2> pts;
                for (const TimedPose &w : plan->waypoints)
                    pts.push_back({w.x, w.y});
                html += "<polyline class=\"path-planned\" points=\"" + detail::points(grid, pts) + "\"/>\n";
            }
            if (hasExecution)
            {
                std::vector<Point2> pts;
                const std::size_t n = execution->samples.size();
                const std::size_t stride = std::max<std::size_t>(1, n / 1500);
                for (std::size_t i = 0; i < n; i += stride)
                    pts.push_back({execution->samples[i].executed.position.x(), execution->samples[i].executed.position.y()});
                pts.push_back({execution->samples.back().executed.position.x(), execution->samples.back().executed.position.y()});
                html += "<polyline class=\"path-executed\" points=\"" + detail::points(grid, pts) + "\"/>\n";
            }
            html += "<g id=\"collision-marks\">\n";
            for (const control::CollisionRecord &c : collisions)
            {
                const double x = c.robotPosition.x(), y = detail::sceneY(grid, c.robotPosition.y()), s = 0.35;
                html += "<g class=\"collision-mark\"><title>" + escapeXml(c.obstacleId) + " at t = " + num(c.deepestTime, 2) +
                        " s</title><line x1=\"" + num(x - s) + "\" y1=\"" + num(y - s) + "\" x2=\"" + num(x + s) + "\" y2=\"" +
                        num(y + s) + "\"/><line x1=\"" + num(x - s) + "\" y1=\"" + num(y + s) + "\" x2=\"" + num(x + s) + "\" y2=\"" +
                        num(y - s) + "\"/></g>\n";
            }
            html += "</g>\n";
            if (online)
            {
                html += "<g id=\"replan-marks\">\n";
                for (std::size_t k = 0; k < online->replans.size(); ++k)
                {
                    const Point2 &r = online->replans[k].robot;
                    html += "<g class=\"replan\" id=\"replan-" + std::to_string(k) + "\"" + replanAttributes(k) + " transform=\"translate(" +
                            num(r.x, 4) + " " + num(detail::sceneY(grid, r.y), 4) + ")\">" + replanTitle(k) +
                            "<path d=\"M0 -0.3 L0.3 0 L0 0.3 L-0.3 0 Z\"/></g>\n";
                }
                html += "</g>\n";
            }
            html += "<g id=\"obstacles\">\n";
            for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
            {
                const DynamicObstacle &o = scenario.obstacles[i];
                const TimedPose p = (online ? online->trueObstacles[i] : o).at(0.0);
                html += "<circle class=\"obstacle\" id=\"obstacle-" + std::to_string(i) + "\" data-id=\"" + escapeXml(o.id) +
                        "\" cx=\"" + num(p.x, 4) + "\" cy=\"" + num(detail::sceneY(grid, p.y), 4) + "\" r=\"" + num(o.radius, 4) +
                        "\"><title>obstacle " + escapeXml(o.id) + (online ? ", true position" : "") + "</title></circle>\n";
            }
            html += "</g>\n";
            if (online)
            {
                // Drawn over the true disks, so that the dashed outline stays visible where they overlap.
                const std::vector<DynamicObstacle> *first = online->replans.empty() ? nullptr : &online->replans.front().predicted;
                const bool has = first && !first->empty();
                html += "<g id=\"predicted-obstacles\">\n";
                for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
                {
                    const DynamicObstacle &o = scenario.obstacles[i];
                    const TimedPose p = has ? (*first)[i].at(0.0) : o.at(0.0);
                    html += "<circle class=\"obstacle-predicted\" id=\"predicted-" + std::to_string(i) + "\" data-id=\"" +
                            escapeXml(o.id) + "\" cx=\"" + num(p.x, 4) + "\" cy=\"" + num(detail::sceneY(grid, p.y), 4) + "\" r=\"" +
                            num(o.radius, 4) + "\"" + (has ? "" : " visibility=\"hidden\"") + "><title>obstacle " + escapeXml(o.id) +
                            ", predicted position</title></circle>\n";
                }
                html += "</g>\n";
            }
            if (hasPlan)
                html += robotGlyph("robot-planned", plan->waypoints.front().x, detail::sceneY(grid, plan->waypoints.front().y), rr);
            if (hasExecution)
            {
                const auto &p = execution->samples.front().executed.position;
                html += robotGlyph("robot-executed", p.x(), detail::sceneY(grid, p.y()), rr);
            }
            html += "</svg>\n<div id=\"legend\">"
                    "<span><i style=\"background:#333\"></i>blocked cell</span>";
            if (online)
                html += "<span><i style=\"background:#6b6b6b;border-radius:50%\"></i>obstacle, true position</span>"
                        "<span><i style=\"border:2px dashed #d9730d;border-radius:50%\"></i>obstacle, as predicted at the last planner call</span>"
                        "<span><i style=\"background:#7b3fb5;transform:rotate(45deg);width:8px;height:8px\"></i>planner call (replan)</span>";
            else
                html += "<span><i style=\"background:#6b6b6b;border-radius:50%\"></i>dynamic obstacle</span>";
            html += "<span><i style=\"border:2px dashed #1f6fd1;border-radius:50%\"></i>planned robot</span>"
                    "<span><i style=\"background:#7fb2ef;height:4px\"></i>planned path</span>"
                    "<span><i style=\"background:#9cc4f2;border:1px solid #1f4f91;border-radius:50%\"></i>executed robot</span>"
                    "<span><i style=\"background:#17692a;height:2px\"></i>executed path</span>"
                    "<span><i style=\"background:#e11\"></i>collision</span></div>\n";
            html += "<script type=\"application/json\" id=\"scene-data\">" + data + "</script>\n<script>" + kScript +
                    "</script>\n</body>\n</html>\n";
            return html;
        }
    }

    std::string animationHtml(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const AnimationOptions &options)
    {
        return page(scenario, plan, execution, nullptr, options);
    }

    std::string animationHtml(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const OnlineOverlay &online, const AnimationOptions &options)
    {
        return page(scenario, plan, execution, &online, options);
    }
}
