#include "ompl_aatsipp/render/Figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "Svg.h"

namespace ompl_aatsipp::render
{
    namespace
    {
        using detail::escapeXml;
        using detail::num;

        void requirePositive(double v, const char *field)
        {
            if (!(v > 0.0) || !std::isfinite(v))
                throw std::invalid_argument(std::string(field) + " must be > 0, got " + std::to_string(v));
        }

        std::string cross(double x, double y, double s)
        {
            return "<line x1=\"" + num(x - s) + "\" y1=\"" + num(y - s) + "\" x2=\"" + num(x + s) + "\" y2=\"" + num(y + s) +
                   "\"/><line x1=\"" + num(x - s) + "\" y1=\"" + num(y + s) + "\" x2=\"" + num(x + s) + "\" y2=\"" + num(y - s) +
                   "\"/>";
        }

        std::string legendItem(double x, double y, const std::string &swatch, const std::string &label)
        {
            return "<g transform=\"translate(" + num(x) + " " + num(y) + ")\">" + swatch + "<text x=\"26\" y=\"4\">" +
                   escapeXml(label) + "</text></g>\n";
        }

        const char *kPathStyle = R"CSS(
text { font-family: sans-serif; font-size: 13px; fill: #222; }
.title { font-size: 15px; font-weight: bold; }
.free { fill: #fff; } .blocked { fill: #222; }
.border { fill: none; stroke: #000; stroke-width: 0.08; }
.trajectory { fill: none; stroke: #777; stroke-width: 0.04; stroke-dasharray: 0.2 0.15; opacity: 0.7; }
.obstacle { fill: #111; }
.robot { fill: #aaa; stroke: #555; stroke-width: 0.04; }
.goal { fill: none; stroke: #2a9d3a; stroke-width: 0.1; }
.planned { fill: none; stroke: #7fb2ef; stroke-width: 0.22; stroke-linejoin: round; }
.waypoint { fill: #1f6fd1; }
.executed { fill: none; stroke: #17692a; stroke-width: 0.07; }
.collision line { stroke: #e11; stroke-width: 0.14; }
)CSS";

        const char *kTrackingStyle = R"CSS(
text { font-family: sans-serif; font-size: 12px; fill: #222; }
.title { font-size: 15px; font-weight: bold; }
.axis { stroke: #222; stroke-width: 1; fill: none; }
.gridline { stroke: #ddd; stroke-width: 1; }
.executed { fill: none; stroke: #1f4f91; stroke-width: 3; stroke-linejoin: round; }
.reference { fill: none; stroke: #e07b00; stroke-width: 1.6; stroke-dasharray: 1.5 3; stroke-linecap: round; }
.planned { fill: none; stroke: #555; stroke-width: 1.2; stroke-dasharray: 7 4; }
.boundary { fill: none; stroke: #111; stroke-width: 1.2; }
)CSS";
    }

    std::string pathFigureSvg(const Scenario &scenario, const Plan *plan, const control::ExecutionReport *execution,
                              const PathFigureOptions &options)
    {
        requirePositive(options.pixelsPerMetre, "PathFigureOptions::pixelsPerMetre");
        const Grid &grid = scenario.grid;
        const double w = grid.width() * grid.cellSize(), h = grid.height() * grid.cellSize();
        const double ppm = options.pixelsPerMetre, pad = 10.0, top = 34.0;
        const double pxW = w * ppm, pxH = h * ppm;
        const double totalW = std::max(pxW + 2 * pad, 420.0);
        const std::string title = options.title.empty() ? (scenario.name.empty() ? "scenario" : scenario.name) : options.title;
        auto sy = [&](double y) { return detail::sceneY(grid, y); };

        std::string svg = "<text class=\"title\" x=\"" + num(pad) + "\" y=\"22\">" + escapeXml(title) + "</text>\n";
        svg += "<svg x=\"" + num(pad) + "\" y=\"" + num(top) + "\" width=\"" + num(pxW) + "\" height=\"" + num(pxH) + "\" viewBox=\"0 0 " +
               num(w) + " " + num(h) + "\">\n";
        svg += detail::gridSvg(grid);
        if (options.obstacleTrajectories)
        {
            svg += "<g class=\"obstacles\">\n";
            for (const DynamicObstacle &o : scenario.obstacles)
            {
                std::vector<Point2> pts;
                for (const TimedPose &p : o.waypoints)
                    pts.push_back({p.x, p.y});
                if (pts.size() > 1)
                    svg += "<polyline class=\"trajectory\" points=\"" + detail::points(grid, pts) + "\"/>\n";
                const TimedPose p = o.at(0.0);
                svg += "<circle class=\"obstacle\" cx=\"" + num(p.x) + "\" cy=\"" + num(sy(p.y)) + "\" r=\"" + num(o.radius) + "\"/>\n";
            }
            svg += "</g>\n";
        }
        svg += "<rect class=\"border\" x=\"0\" y=\"0\" width=\"" + num(w) + "\" height=\"" + num(h) + "\"/>\n";
        const Point2 start = scenario.startPoint(), goal = scenario.goalPoint();
        const double rr = scenario.robot.radius;
        svg += "<circle class=\"goal\" cx=\"" + num(goal.x) + "\" cy=\"" + num(sy(goal.y)) + "\" r=\"" + num(rr) + "\"/>\n";
        if (plan && !plan->waypoints.empty())
        {
            std::vector<Point2> pts;
            for (const TimedPose &p : plan->waypoints)
                pts.push_back({p.x, p.y});
            svg += "<polyline class=\"planned\" points=\"" + detail::points(grid, pts) + "\"/>\n";
            for (const Point2 &p : pts)
                svg += "<circle class=\"waypoint\" cx=\"" + num(p.x) + "\" cy=\"" + num(sy(p.y)) + "\" r=\"0.12\"/>\n";
        }
        if (execution && !execution->samples.empty())
        {
            std::vector<Point2> pts;
            const std::size_t n = execution->samples.size(), stride = std::max<std::size_t>(1, n / 1500);
            for (std::size_t i = 0; i < n; i += stride)
                pts.push_back({execution->samples[i].executed.position.x(), execution->samples[i].executed.position.y()});
            pts.push_back({execution->samples.back().executed.position.x(), execution->samples.back().executed.position.y()});
            svg += "<polyline class=\"executed\" points=\"" + detail::points(grid, pts) + "\"/>\n";
            if (execution->collision)
                for (const control::CollisionRecord &c : execution->collision->collisions)
                    svg += "<g class=\"collision\"><title>" + escapeXml(c.obstacleId) + " at t = " + num(c.deepestTime, 2) + " s</title>" +
                           cross(c.robotPosition.x(), sy(c.robotPosition.y()), 0.45) + "</g>\n";
        }
        svg += "<circle class=\"robot\" cx=\"" + num(start.x) + "\" cy=\"" + num(sy(start.y)) + "\" r=\"" + num(rr) + "\"/>\n";
        svg += "</svg>\n";

        // Legend in pixels, wrapped to the figure's width.
        double x = pad, legendY = top + pxH + 20.0;
        const auto item = [&](const std::string &swatch, const std::string &label) {
            const double itemW = 40.0 + 7.0 * static_cast<double>(label.size());
            if (x > pad && x + itemW > totalW - pad)
                x = pad, legendY += 20.0;
            svg += legendItem(x, legendY, swatch, label);
            x += itemW;
        };
        item("<rect x=\"0\" y=\"-5\" width=\"20\" height=\"10\" fill=\"#222\"/>", "blocked");
        if (options.obstacleTrajectories)
            item("<circle cx=\"10\" cy=\"0\" r=\"6\" fill=\"#111\"/><line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#777\" stroke-dasharray=\"3 2\"/>",
                 "obstacle at t = 0, its path");
        item("<circle cx=\"10\" cy=\"0\" r=\"6\" fill=\"#aaa\" stroke=\"#555\"/>", "robot at start");
        if (plan)
            item("<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#7fb2ef\" stroke-width=\"4\"/><circle cx=\"10\" cy=\"0\" r=\"2\" fill=\"#1f6fd1\"/>",
                 "planned, with waypoints");
        if (execution)
            item("<line x1=\"0\" y1=\"0\" x2=\"20\" y2=\"0\" stroke=\"#17692a\" stroke-width=\"1.5\"/>", "executed");
        if (execution && execution->collision && !execution->collision->collisions.empty())
            item("<g stroke=\"#e11\" stroke-width=\"2\">" + cross(10, 0, 5) + "</g>", "collision");
        const double totalH = legendY + 16.0;
        return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(totalW, 0) + "\" height=\"" + num(totalH, 0) + "\" viewBox=\"0 0 " +
               num(totalW, 0) + " " + num(totalH, 0) + "\">\n<style>" + kPathStyle + "</style>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n" +
               svg + "</svg>\n";
    }

    std::string trackingFigureSvg(const control::ExecutionReport &execution, const TrackingFigureOptions &options)
    {
        requirePositive(options.width, "TrackingFigureOptions::width");
        requirePositive(options.panelHeight, "TrackingFigureOptions::panelHeight");
        if (options.maxPoints < 2)
            throw std::invalid_argument("TrackingFigureOptions::maxPoints must be >= 2, got " + std::to_string(options.maxPoints));
        if (execution.samples.empty())
            throw std::invalid_argument("trackingFigureSvg: the execution report has no samples");

        const double from = options.from.value_or(execution.samples.front().t);
        const double to = options.to.value_or(execution.samples.back().t);
        std::vector<const control::TrajectorySample *> window;
        for (const control::TrajectorySample &s : execution.samples)
            if (s.t >= from - 1e-9 && s.t <= to + 1e-9)
                window.push_back(&s);
        if (window.size() < 2 || !(to > from))
            throw std::invalid_argument("trackingFigureSvg: the window [" + std::to_string(from) + ", " + std::to_string(to) +
                                        "] s holds fewer than two samples");
        const std::size_t stride = (window.size() + options.maxPoints - 2) / (options.maxPoints - 1);

        const int panels = options.yaw ? 3 : 2;
        const double left = 64.0, right = 18.0, head = 52.0, panelGap = 14.0, bottom = 40.0;
        const double plotW = options.width - left - right, plotH = options.panelHeight - 30.0;
        const double totalH = head + panels * options.panelHeight + (panels - 1) * panelGap + bottom - 30.0;
        if (!(plotW > 0.0) || !(plotH > 0.0))
            throw std::invalid_argument("trackingFigureSvg: width or panelHeight too small for the axes");

        std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(options.width, 0) + "\" height=\"" +
                          num(totalH, 0) + "\" viewBox=\"0 0 " + num(options.width, 0) + " " + num(totalH, 0) + "\">\n<style>" +
                          kTrackingStyle + "</style>\n<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
        svg += "<text class=\"title\" x=\"" + num(left) + "\" y=\"20\">" + escapeXml(options.title) + "</text>\n";
        double lx = left;
        const auto legend = [&](const std::string &cls, const std::string &label, double width) {
            svg += "<line class=\"" + cls + "\" x1=\"" + num(lx) + "\" y1=\"36\" x2=\"" + num(lx + 28) + "\" y2=\"36\"/><text x=\"" +
                   num(lx + 34) + "\" y=\"40\">" + escapeXml(label) + "</text>\n";
            lx += width;
        };
        legend("executed", "executed x(t)", 130);
        legend("reference", "reference x*(t)", 140);
        legend("planned", "planned x(t)", 125);
        svg += "<rect class=\"boundary\" x=\"" + num(lx + 10) + "\" y=\"32\" width=\"8\" height=\"8\"/><text x=\"" + num(lx + 24) +
               "\" y=\"40\">segment boundary</text>\n";

        const char *labels[3] = {"x, m", "y, m", "yaw, rad"};
        const std::vector<double> tTicks = detail::niceTicks(from, to, 10);
        for (int axis = 0; axis < panels; ++axis)
        {
            const double y0 = head + axis * (options.panelHeight + panelGap);
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const control::TrajectorySample *s : window)
                for (double v : {s->executed.position[axis], s->reference.position[axis], s->planned[axis]})
                    lo = std::min(lo, v), hi = std::max(hi, v);
            if (hi - lo < 1e-6)
                lo -= 0.5, hi += 0.5;
            const double padV = 0.06 * (hi - lo);
            lo -= padV, hi += padV;
            const auto X = [&](double t) { return left + (t - from) / (to - from) * plotW; };
            const auto Y = [&](double v) { return y0 + (hi - v) / (hi - lo) * plotH; };

            for (double v : detail::niceTicks(lo, hi, 5))
                if (v >= lo && v <= hi)
                    svg += "<line class=\"gridline\" x1=\"" + num(left) + "\" y1=\"" + num(Y(v), 2) + "\" x2=\"" + num(left + plotW) +
                           "\" y2=\"" + num(Y(v), 2) + "\"/><text x=\"" + num(left - 6) + "\" y=\"" + num(Y(v) + 4, 2) +
                           "\" text-anchor=\"end\">" + num(v, 3) + "</text>\n";
            for (double t : tTicks)
                if (t >= from && t <= to)
                    svg += "<line class=\"gridline\" x1=\"" + num(X(t), 2) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(X(t), 2) +
                           "\" y2=\"" + num(y0 + plotH) + "\"/><text x=\"" + num(X(t), 2) + "\" y=\"" + num(y0 + plotH + 15) +
                           "\" text-anchor=\"middle\">" + num(t, 3) + "</text>\n";
            svg += "<rect class=\"axis\" x=\"" + num(left) + "\" y=\"" + num(y0) + "\" width=\"" + num(plotW) + "\" height=\"" +
                   num(plotH) + "\"/>\n";
            svg += "<text x=\"14\" y=\"" + num(y0 + plotH / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " +
                   num(y0 + plotH / 2) + ")\">" + labels[axis] + "</text>\n";

            const auto curve = [&](const char *cls, auto value) {
                std::string d;
                std::size_t i = 0;
                for (; i < window.size(); i += stride)
                    d += (d.empty() ? "M" : " L") + num(X(window[i]->t), 2) + " " + num(Y(value(*window[i])), 2);
                if (i - stride != window.size() - 1)
                    d += " L" + num(X(window.back()->t), 2) + " " + num(Y(value(*window.back())), 2);
                svg += "<path class=\"" + std::string(cls) + "\" d=\"" + d + "\"/>\n";
            };
            svg += "<svg x=\"" + num(left) + "\" y=\"" + num(y0) + "\" width=\"" + num(plotW) + "\" height=\"" + num(plotH) +
                   "\" viewBox=\"" + num(left) + " " + num(y0) + " " + num(plotW) + " " + num(plotH) + "\" overflow=\"hidden\">\n";
            curve("planned", [axis](const control::TrajectorySample &s) { return s.planned[axis]; });
            curve("executed", [axis](const control::TrajectorySample &s) { return s.executed.position[axis]; });
            curve("reference", [axis](const control::TrajectorySample &s) { return s.reference.position[axis]; });
            for (const control::SegmentSummary &seg : execution.segments)
                if (seg.tf >= from - 1e-9 && seg.tf <= to + 1e-9)
                    svg += "<rect class=\"boundary\" x=\"" + num(X(seg.tf) - 4, 2) + "\" y=\"" + num(Y(seg.goal[axis]) - 4, 2) +
                           "\" width=\"8\" height=\"8\"/>\n";
            svg += "</svg>\n";
        }
        svg += "<text x=\"" + num(left + plotW / 2) + "\" y=\"" + num(totalH - 8) + "\" text-anchor=\"middle\">t, s</text>\n</svg>\n";
        return svg;
    }
}
