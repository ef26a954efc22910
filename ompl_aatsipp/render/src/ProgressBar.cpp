#include "ompl_aatsipp/render/ProgressBar.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

namespace ompl_aatsipp::render
{
    ProgressBar::ProgressBar(std::size_t total, std::string label, std::ostream &out, Mode mode)
      : out_(out)
      , label_(std::move(label))
      , total_(total)
      , enabled_(mode == Mode::Always || (mode == Mode::Auto && isTerminal(out)))
      , start_(std::chrono::steady_clock::now())
      , lastDraw_(start_)
    {
        if (enabled_)
            draw(true);
    }

    ProgressBar::ProgressBar(std::size_t total, std::string label, Mode mode) : ProgressBar(total, std::move(label), std::cerr, mode) {}

    ProgressBar::~ProgressBar()
    {
        try
        {
            finish();
        }
        catch (...)  // a destructor must not throw; a failed write to the terminal is not worth it
        {
        }
    }

    void ProgressBar::tick(std::size_t steps) { set(done_ + steps); }

    void ProgressBar::set(std::size_t done)
    {
        done_ = total_ > 0 && done > total_ ? total_ : done;
        if (enabled_ && !finished_)
            draw(false);
    }

    void ProgressBar::finish()
    {
        if (finished_)
            return;
        finished_ = true;
        if (!enabled_)
            return;
        draw(true);
        out_ << '\n' << std::flush;
    }

    std::function<void(std::size_t, std::size_t)> ProgressBar::callback()
    {
        return [this](std::size_t done, std::size_t total) {
            if (total != 0)
                total_ = total;
            set(done);
        };
    }

    void ProgressBar::draw(bool force)
    {
        const auto now = std::chrono::steady_clock::now();
        if (!force && now - lastDraw_ < minInterval_ && !(total_ > 0 && done_ == total_))
            return;
        lastDraw_ = now;
        const std::string line = format(label_, done_, total_, std::chrono::duration<double>(now - start_).count(), barWidth_);
        // Pad over the previous, possibly longer, line.
        out_ << '\r' << line << std::string(lastLength_ > line.size() ? lastLength_ - line.size() : 0, ' ') << std::flush;
        lastLength_ = line.size();
    }

    std::string ProgressBar::formatDuration(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0.0)
            return "--:--";
        const long s = std::lround(seconds);
        char buf[32];
        if (s >= 3600)
            std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
        else
            std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
        return buf;
    }

    std::string ProgressBar::format(const std::string &label, std::size_t done, std::size_t total, double elapsedSeconds,
                                    std::size_t barWidth)
    {
        std::string line = label.empty() ? "" : label + " ";
        if (total == 0)
        {
            const double rate = elapsedSeconds > 0.0 ? static_cast<double>(done) / elapsedSeconds : 0.0;
            char buf[96];
            std::snprintf(buf, sizeof buf, "%zu done  %.1f/s  %s elapsed", done, rate, formatDuration(elapsedSeconds).c_str());
            return line + buf;
        }
        const double fraction = static_cast<double>(done) / static_cast<double>(total);
        const std::size_t filled = static_cast<std::size_t>(std::floor(fraction * static_cast<double>(barWidth)));
        line += "[" + std::string(filled, '#') + std::string(barWidth - filled, '.') + "]";
        const std::string eta = done == 0 ? "--:--" : formatDuration(elapsedSeconds / static_cast<double>(done) * static_cast<double>(total - done));
        const int digits = static_cast<int>(std::to_string(total).size());
        char buf[160];
        std::snprintf(buf, sizeof buf, " %*zu/%zu %3d%%  %s elapsed  ETA %s", digits, done, total,
                      static_cast<int>(std::floor(100.0 * fraction)), formatDuration(elapsedSeconds).c_str(), eta.c_str());
        return line + buf;
    }

    bool ProgressBar::isTerminal(const std::ostream &out)
    {
        int fd = -1;
        if (&out == &std::cerr || &out == &std::clog)
            fd = STDERR_FILENO;
        else if (&out == &std::cout)
            fd = STDOUT_FILENO;
        if (fd < 0 || ::isatty(fd) != 1)
            return false;
        const char *term = std::getenv("TERM");
        return !(term && std::string(term) == "dumb");
    }
}
