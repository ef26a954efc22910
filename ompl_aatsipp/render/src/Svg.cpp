#include "Svg.h"

#include <cmath>
#include <cstdio>

namespace ompl_aatsipp::render::detail
{
    std::string num(double v, int decimals)
    {
        if (!std::isfinite(v))
            return "0";
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
        std::string s = buf;
        if (s.find('.') != std::string::npos)
        {
            while (!s.empty() && s.back() == '0')
                s.pop_back();
            if (!s.empty() && s.back() == '.')
                s.pop_back();
        }
        return s == "-0" ? "0" : s;
    }

    std::string escapeXml(const std::string &text)
    {
        std::string out;
        out.reserve(text.size());
        for (char c : text)
        {
            switch (c)
            {
                case '&': out += "&amp;"; break;
                case '<': out += "&lt;"; break;
                case '>': out += "&gt;"; break;
                case '"': out += "&quot;"; break;
                case '\'': out += "&#39;"; break;
                default: out += c;
            }
        }
        return out;
    }

    std::string jsonString(const std::string &text)
    {
        std::string out = "\"";
        for (unsigned char c : text)
        {
            if (c == '"' || c == '\\')
                out += '\\', out += static_cast<char>(c);
            else if (c == '<')
                out += "\\u003c";  // keeps "</script>" out of the inline data
            else if (c < 0x20)
            {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", c);
                out += buf;
            }
            else
                out += static_cast<char>(c);
        }
        return out + "\"";
    }

    std::string gridSvg(const Grid &grid)
    {
        const double cs = grid.cellSize();
        std::string out = "<g class=\"grid\">\n";
        out += "<rect class=\"free\" x=\"0\" y=\"0\" width=\"" + num(grid.width() * cs) + "\" height=\"" +
               num(grid.height() * cs) + "\"/>\n";
        for (int row = 0; row < grid.height(); ++row)
            for (int col = 0; col < grid.width();)
            {
                if (!grid.isBlocked({col, row}))
                {
                    ++col;
                    continue;
                }
                int end = col;
                while (end < grid.width() && grid.isBlocked({end, row}))
                    ++end;
                out += "<rect class=\"blocked\" x=\"" + num(col * cs) + "\" y=\"" + num(row * cs) + "\" width=\"" +
                       num((end - col) * cs) + "\" height=\"" + num(cs) + "\"/>\n";
                col = end;
            }
        out += "</g>\n";
        return out;
    }

    std::string points(const Grid &grid, const std::vector<Point2> &pts)
    {
        std::string out;
        for (const Point2 &p : pts)
        {
            if (!out.empty())
                out += ' ';
            out += num(p.x) + "," + num(sceneY(grid, p.y));
        }
        return out;
    }

    std::vector<double> niceTicks(double lo, double hi, int target)
    {
        if (!(hi > lo))
            hi = lo + 1.0;
        const double raw = (hi - lo) / std::max(1, target);
        const double mag = std::pow(10.0, std::floor(std::log10(raw)));
        double step = mag;
        for (double m : {1.0, 2.0, 5.0, 10.0})
            if (m * mag >= raw)
            {
                step = m * mag;
                break;
            }
        std::vector<double> ticks;
        for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step)
            ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
        return ticks;
    }
}
