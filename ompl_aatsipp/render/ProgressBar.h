#ifndef OMPL_AATSIPP_RENDER_PROGRESS_BAR_H
#define OMPL_AATSIPP_RENDER_PROGRESS_BAR_H

#include <chrono>
#include <cstddef>
#include <functional>
#include <ostream>
#include <string>

namespace ompl_aatsipp::render
{
    /**
     * @brief A one-line progress bar with counts, percentage, elapsed time and ETA for long runs
     * (benchmark sweeps, obstacle generation):
     *
     *     obstacles [##############................]  61/128  47%  0:12 elapsed  ETA 0:13
     *
     * It redraws in place with a carriage return, at most every `minInterval`, and ends its line
     * on finish() (or destruction). In Mode::Auto it draws only when the stream is std::cerr or
     * std::cout and that descriptor is a terminal whose TERM is not "dumb"; otherwise it stays
     * silent, so logs and CI output get no control characters.
     */
    class ProgressBar
    {
    public:
        /** @brief When to draw. */
        enum class Mode
        {
            Auto,    ///< only on a terminal (see the class description)
            Always,  ///< whatever the stream is (tests, forced output)
            Never,   ///< never
        };

        /** @brief A bar for `total` steps (0 = unknown total: counts and rate, no bar or ETA). */
        ProgressBar(std::size_t total, std::string label, std::ostream &out, Mode mode = Mode::Auto);
        /** @brief A bar on std::cerr. */
        ProgressBar(std::size_t total, std::string label, Mode mode = Mode::Auto);
        ~ProgressBar();
        ProgressBar(const ProgressBar &) = delete;
        ProgressBar &operator=(const ProgressBar &) = delete;

        /** @brief Advances by `steps` and redraws when due. */
        void tick(std::size_t steps = 1);
        /** @brief Sets the count of completed steps (clamped to the total when there is one). */
        void set(std::size_t done);
        /** @brief Draws the final state and ends the line; later calls do nothing. */
        void finish();

        bool enabled() const { return enabled_; }
        std::size_t done() const { return done_; }
        std::size_t total() const { return total_; }
        /** @brief Shortest time between two redraws (finish() always draws). */
        void setMinInterval(std::chrono::milliseconds interval) { minInterval_ = interval; }
        /** @brief Width of the bar itself in characters (the line is about 45 characters longer). */
        void setBarWidth(std::size_t width) { barWidth_ = width; }

        /** @brief A callback `(done, total)` that sets this bar, for APIs that report progress that way. */
        std::function<void(std::size_t, std::size_t)> callback();

        /**
         * @brief The line for a state, without the carriage return: what the bar draws. ETA is
         * elapsed / done * (total - done) and shows "--:--" before the first step.
         */
        static std::string format(const std::string &label, std::size_t done, std::size_t total, double elapsedSeconds,
                                  std::size_t barWidth = 30);
        /** @brief "m:ss", or "h:mm:ss" from an hour on. */
        static std::string formatDuration(double seconds);
        /** @brief Whether Mode::Auto draws on `out`. */
        static bool isTerminal(const std::ostream &out);

    private:
        void draw(bool force);

        std::ostream &out_;
        std::string label_;
        std::size_t total_;
        std::size_t done_ = 0;
        bool enabled_;
        bool finished_ = false;
        std::size_t barWidth_ = 30;
        std::size_t lastLength_ = 0;
        std::chrono::milliseconds minInterval_{100};
        std::chrono::steady_clock::time_point start_;
        std::chrono::steady_clock::time_point lastDraw_;
    };
}

#endif
