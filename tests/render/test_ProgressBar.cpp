#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "ompl_aatsipp/render/ProgressBar.h"

using ompl_aatsipp::render::ProgressBar;

TEST(ProgressBar, FormatsCountsPercentElapsedAndEta)
{
    EXPECT_EQ(ProgressBar::format("obstacles", 0, 128, 0.0, 10), "obstacles [..........]   0/128   0%  0:00 elapsed  ETA --:--");
    EXPECT_EQ(ProgressBar::format("obstacles", 64, 128, 12.0, 10), "obstacles [#####.....]  64/128  50%  0:12 elapsed  ETA 0:12");
    EXPECT_EQ(ProgressBar::format("", 128, 128, 75.0, 4), "[####] 128/128 100%  1:15 elapsed  ETA 0:00");
    EXPECT_EQ(ProgressBar::format("runs", 10, 0, 4.0), "runs 10 done  2.5/s  0:04 elapsed");
    EXPECT_EQ(ProgressBar::formatDuration(3725.0), "1:02:05");
    EXPECT_EQ(ProgressBar::formatDuration(-1.0), "--:--");
}

TEST(ProgressBar, AutoIsQuietWhenTheOutputIsNotATerminal)
{
    std::ostringstream out;
    {
        ProgressBar bar(10, "quiet", out);
        EXPECT_FALSE(bar.enabled());
        bar.tick(5);
        bar.finish();
    }
    EXPECT_EQ(out.str(), "");
    // Under ctest stderr is a pipe or a file, never a terminal.
    EXPECT_FALSE(ProgressBar::isTerminal(std::cerr));
    EXPECT_FALSE(ProgressBar::isTerminal(out));
    ProgressBar never(10, "never", ProgressBar::Mode::Never);
    EXPECT_FALSE(never.enabled());
}

TEST(ProgressBar, RedrawsInPlaceAndEndsItsLine)
{
    std::ostringstream out;
    {
        ProgressBar bar(4, "tasks", out, ProgressBar::Mode::Always);
        bar.setMinInterval(std::chrono::milliseconds(0));
        bar.setBarWidth(4);
        bar.tick();
        bar.tick(2);
        bar.set(10);  // clamped to the total
        EXPECT_EQ(bar.done(), 4u);
    }  // the destructor finishes
    const std::string s = out.str();
    EXPECT_EQ(s.front(), '\r');
    EXPECT_EQ(s.back(), '\n');
    EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 1);
    EXPECT_NE(s.find("\rtasks [#...] 1/4  25%"), std::string::npos) << s;
    EXPECT_NE(s.find("\rtasks [###.] 3/4  75%"), std::string::npos) << s;
    EXPECT_NE(s.find("\rtasks [####] 4/4 100%"), std::string::npos) << s;
}

TEST(ProgressBar, RateLimitsRedrawsButAlwaysDrawsTheEnd)
{
    std::ostringstream out;
    ProgressBar bar(1000, "sweep", out, ProgressBar::Mode::Always);
    bar.setMinInterval(std::chrono::hours(1));
    for (int i = 0; i < 999; ++i)
        bar.tick();
    const std::string before = out.str();
    EXPECT_EQ(std::count(before.begin(), before.end(), '\r'), 1);  // only the first draw
    bar.tick();
    bar.finish();
    bar.finish();
    const std::string after = out.str();
    EXPECT_NE(after.find("1000/1000 100%"), std::string::npos);
    EXPECT_EQ(std::count(after.begin(), after.end(), '\n'), 1);
}

TEST(ProgressBar, CallbackSetsCountAndTotal)
{
    std::ostringstream out;
    ProgressBar bar(0, "obstacles", out, ProgressBar::Mode::Always);
    const auto report = bar.callback();
    report(3, 128);
    EXPECT_EQ(bar.done(), 3u);
    EXPECT_EQ(bar.total(), 128u);
}
