// The animation page as a person sees it: opened in headless Chromium (Debian's chromium), the
// DOM read back after the page's own script ran. Skips only when no Chromium is installed.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "RenderFixtures.h"
#include "ompl_aatsipp/render/Animation.h"
#include "ompl_aatsipp/render/Figures.h"

namespace fs = std::filesystem;
using namespace ompl_aatsipp;

namespace
{
    std::optional<std::string> findChromium()
    {
        if (const char *env = std::getenv("OMPL_AATSIPP_CHROMIUM"))
            return std::string(env);
        const char *path = std::getenv("PATH");
        std::istringstream dirs(path ? path : "/usr/bin:/bin");
        for (std::string dir; std::getline(dirs, dir, ':');)
            for (const char *name : {"chromium", "chromium-browser", "google-chrome", "google-chrome-stable"})
            {
                const fs::path candidate = fs::path(dir) / name;
                if (::access(candidate.c_str(), X_OK) == 0)
                    return candidate.string();
            }
        return std::nullopt;
    }

    std::string quote(const std::string &s) { return "'" + std::regex_replace(s, std::regex("'"), "'\\''") + "'"; }

    const fs::path kArtifacts = OMPL_AATSIPP_ARTIFACT_DIR;

    /** Runs headless Chromium on `url` with extra flags; returns its standard output (the DOM for --dump-dom). */
    std::string chromium(const std::string &exe, const std::string &flags, const std::string &url)
    {
        static int run = 0;
        const fs::path profile = kArtifacts / ("chromium-profile-" + std::to_string(::getpid()) + "-" + std::to_string(run++));
        fs::remove_all(profile);
        // The machine's network is closed: nothing may try to reach out, or start-up waits.
        const std::string cmd = "timeout 120 " + quote(exe) +
                                " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                                " --disable-background-networking --disable-component-update --disable-sync"
                                " --disable-dev-shm-usage --user-data-dir=" + quote(profile.string()) + " " + flags + " " + quote(url) +
                                " 2>>" + quote((kArtifacts / "chromium.log").string());
        std::string out;
        FILE *pipe = ::popen(cmd.c_str(), "r");
        if (!pipe)
            throw std::runtime_error("cannot run " + cmd);
        std::array<char, 65536> buf;
        for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0;)
            out.append(buf.data(), n);
        const int status = ::pclose(pipe);
        fs::remove_all(profile);
        if (status != 0)
            throw std::runtime_error("chromium exited with status " + std::to_string(status) + ": " + cmd);
        return out;
    }

    struct Disk
    {
        std::string classes;
        double cx = 0.0, cy = 0.0;
    };

    /** Every <circle class="CLASS..." id="PREFIX<index>"> of a dumped DOM, by index (the obstacles' disks by default). */
    std::map<int, Disk> obstacles(const std::string &dom, const std::string &cls = "obstacle", const std::string &prefix = "obstacle-")
    {
        std::map<int, Disk> out;
        const std::regex tag("<circle class=\"(" + cls + "[^\"]*)\" id=\"" + prefix + "([0-9]+)\"[^>]*>");
        const std::regex cx(" cx=\"([-0-9.e]+)\""), cy(" cy=\"([-0-9.e]+)\"");
        for (auto it = std::sregex_iterator(dom.begin(), dom.end(), tag); it != std::sregex_iterator(); ++it)
        {
            const std::string t = (*it)[0];
            std::smatch mx, my;
            if (!std::regex_search(t, mx, cx) || !std::regex_search(t, my, cy))
                continue;
            out[std::stoi((*it)[2])] = {(*it)[1], std::stod(mx[1]), std::stod(my[1])};
        }
        return out;
    }

    std::string between(const std::string &dom, const std::string &open, const std::string &close)
    {
        const std::size_t b = dom.find(open);
        if (b == std::string::npos)
            return {};
        const std::size_t e = dom.find(close, b + open.size());
        return dom.substr(b + open.size(), e - b - open.size());
    }

    class RenderBrowser : public ::testing::Test
    {
    protected:
        // ctest runs each test in a process of its own, in parallel: each writes the pages to a folder of its own.
        static fs::path pages() { return kArtifacts / ("pages-" + std::to_string(::getpid())); }

        static void SetUpTestSuite()
        {
            fs::create_directories(pages());
            const test::Recorded &r = test::warehouseDemo();
            test::writeFile((pages() / "animation.html").string(), render::animationHtml(*r.scenario, &r.plan, &r.execution));
            test::writeFile((pages() / "online.html").string(),
                            render::animationHtml(*r.scenario, &r.plan, &r.execution, test::delayedOverlay(r)));
            test::writeFile((pages() / "path.svg").string(), render::pathFigureSvg(*r.scenario, &r.plan, &r.execution));
            render::TrackingFigureOptions window;
            window.from = 8.0;
            window.to = 18.0;
            test::writeFile((pages() / "tracking.svg").string(), render::trackingFigureSvg(r.execution, window));
        }

        static void TearDownTestSuite() { fs::remove_all(pages()); }

        void SetUp() override
        {
            exe_ = findChromium();
            if (!exe_)
                GTEST_SKIP() << "Chromium is not installed (Debian's chromium package; scripts/setup.sh installs it)";
        }

        std::string dumpAt(const std::string &fragment, const std::string &extraFlags = "", const std::string &page = "animation.html")
        {
            return chromium(*exe_, "--dump-dom " + extraFlags, "file://" + (pages() / page).string() + "#" + fragment);
        }

        std::optional<std::string> exe_;
    };

    void expectDisksAt(const std::map<int, Disk> &seen, const Scenario &s, const std::vector<DynamicObstacle> &trajectories, double t,
                       double tolerance = 2e-4)
    {
        ASSERT_EQ(seen.size(), trajectories.size());
        for (const auto &[i, disk] : seen)
        {
            const TimedPose p = trajectories[i].at(t);
            EXPECT_NEAR(disk.cx, p.x, tolerance) << "obstacle " << i << " at t = " << t;
            EXPECT_NEAR(disk.cy, test::sceneY(s, p.y), tolerance) << "obstacle " << i << " at t = " << t;
        }
    }

    void expectObstaclesAt(const std::map<int, Disk> &seen, const Scenario &s, double t, double tolerance = 2e-4)
    {
        expectDisksAt(seen, s, s.obstacles, t, tolerance);
    }

    struct Mark
    {
        std::string classes, reason;
        double time = 0.0;
    };

    /** The replan marks of a dumped DOM: <TAG class="replan..." id="PREFIX<k>" data-time=... data-reason=...>, by k. */
    std::map<int, Mark> marks(const std::string &dom, const std::string &tag, const std::string &prefix)
    {
        std::map<int, Mark> out;
        const std::regex re("<" + tag + " class=\"(replan[^\"]*)\" id=\"" + prefix + "([0-9]+)\" data-time=\"([-0-9.e]+)\" data-reason=\"([a-z_]+)\"");
        for (auto it = std::sregex_iterator(dom.begin(), dom.end(), re); it != std::sregex_iterator(); ++it)
            out[std::stoi((*it)[2])] = {(*it)[1], (*it)[4], std::stod((*it)[3])};
        return out;
    }
}

TEST_F(RenderBrowser, RendersEveryObstacleAndTheSliderMovesThem)
{
    const Scenario &s = *test::warehouseDemo().scenario;
    const std::string at0 = dumpAt("t=0");
    const std::string at20 = dumpAt("t=20");
    EXPECT_NE(at20.find("t = 20.00 s"), std::string::npos) << "the slider's time is shown";

    const std::map<int, Disk> before = obstacles(at0), after = obstacles(at20);
    EXPECT_EQ(before.size(), 128u);
    expectObstaclesAt(before, s, 0.0);
    expectObstaclesAt(after, s, 20.0);

    std::size_t moved = 0, expectedMoved = 0;
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    {
        const TimedPose a = s.obstacles[i].at(0.0), b = s.obstacles[i].at(20.0);
        expectedMoved += std::hypot(a.x - b.x, a.y - b.y) > 1e-3;
        moved += std::hypot(before.at(i).cx - after.at(i).cx, before.at(i).cy - after.at(i).cy) > 1e-3;
    }
    EXPECT_GT(expectedMoved, 50u);
    EXPECT_EQ(moved, expectedMoved);
}

TEST_F(RenderBrowser, MarksCollisionsWhileTheyLast)
{
    const test::Recorded &r = test::warehouseDemo();
    const control::CollisionRecord *hit = nullptr;
    for (const control::CollisionRecord &c : r.execution.collision->collisions)
        if (c.kind == control::CollisionKind::Dynamic)
            hit = &c;
    ASSERT_NE(hit, nullptr) << "the demo's execution hits a dynamic obstacle";
    const double t = 0.5 * (hit->startTime + hit->endTime);
    char fragment[32];
    std::snprintf(fragment, sizeof fragment, "t=%.2f", t);
    const std::string dom = dumpAt(fragment);

    const std::map<int, Disk> disks = obstacles(dom);
    ASSERT_EQ(disks.size(), r.scenario->obstacles.size());
    std::size_t marked = 0;
    for (const auto &[i, d] : disks)
        if (d.classes == "obstacle hit")
        {
            ++marked;
            EXPECT_EQ(static_cast<std::size_t>(i), hit->obstacleIndex);
        }
    EXPECT_EQ(marked, 1u);
    EXPECT_NE(between(dom, "<g id=\"robot-executed\"", ">").find("class=\"hit\""), std::string::npos);
    EXPECT_EQ(between(dom, "<div id=\"status\">", "</div>"), "collision with obstacle " + hit->obstacleId);

    // Away from every collision nothing is marked.
    const std::string calm = dumpAt("t=3");
    EXPECT_EQ(calm.find("obstacle hit"), std::string::npos);
    EXPECT_EQ(between(calm, "<div id=\"status\">", "</div>"), "");
}

TEST_F(RenderBrowser, OnlinePageShowsTheTrueAndThePredictedObstaclesAndMarksEveryReplan)
{
    const test::Recorded &r = test::warehouseDemo();
    const Scenario &s = *r.scenario;
    const render::OnlineOverlay overlay = test::delayedOverlay(r);
    // After the replan at 6 s, whose prediction (0.5 s late) is still 0.5 s behind the truth (1 s late).
    const double t = 8.0;
    const std::string dom = dumpAt("t=8", "", "online.html");
    EXPECT_NE(dom.find("t = 8.00 s"), std::string::npos);

    const std::map<int, Disk> truth = obstacles(dom), predicted = obstacles(dom, "obstacle-predicted", "predicted-");
    EXPECT_EQ(predicted.size(), s.obstacles.size());
    expectDisksAt(truth, s, overlay.trueObstacles, t);
    expectDisksAt(predicted, s, overlay.replans[1].predicted, t);
    std::size_t apart = 0;
    for (const auto &[i, d] : predicted)
        apart += std::hypot(d.cx - truth.at(i).cx, d.cy - truth.at(i).cy) > 0.1;
    EXPECT_GT(apart, 20u) << "the fixture's prediction and truth differ for the obstacles on the move";
    EXPECT_EQ(between(dom, "<div id=\"in-force\">", "</div>"), "prediction of planner call 2 of 3 (conflict_ahead at 6.00 s, 20.0 ms)");

    // Every planner call is marked on the map and on the timeline, with its time and reason; the one in force is current.
    const std::map<int, Mark> onMap = marks(dom, "g", "replan-"), onTimeline = marks(dom, "rect", "replan-tick-");
    ASSERT_EQ(onMap.size(), overlay.replans.size());
    ASSERT_EQ(onTimeline.size(), overlay.replans.size());
    for (std::size_t k = 0; k < overlay.replans.size(); ++k)
    {
        EXPECT_NEAR(onMap.at(k).time, overlay.replans[k].time, 1e-9);
        EXPECT_NEAR(onTimeline.at(k).time, overlay.replans[k].time, 1e-9);
        EXPECT_EQ(onMap.at(k).reason, overlay.replans[k].reason);
        EXPECT_EQ(onTimeline.at(k).reason, overlay.replans[k].reason);
        EXPECT_EQ(onMap.at(k).classes, k == 1 ? "replan current" : "replan") << k;
    }

    // Before the first replan the initial plan's prediction, the known schedule, is in force.
    const std::string early = dumpAt("t=3", "", "online.html");
    expectDisksAt(obstacles(early, "obstacle-predicted", "predicted-"), s, s.obstacles, 3.0);
    expectDisksAt(obstacles(early), s, overlay.trueObstacles, 3.0);
    // After the last one the prediction is the truth.
    const std::string late = dumpAt("t=20", "", "online.html");
    expectDisksAt(obstacles(late, "obstacle-predicted", "predicted-"), s, overlay.trueObstacles, 20.0);
}

TEST_F(RenderBrowser, PlayAdvancesTheClock)
{
    // Virtual time: up to 5 s of page time pass without waiting for them (a loaded machine may
    // let fewer pass before the budget ends, hence the loose bounds below).
    const std::string dom = dumpAt("play", "--virtual-time-budget=5000");
    EXPECT_NE(dom.find("<button id=\"play\" type=\"button\">Pause</button>"), std::string::npos);
    std::smatch m;
    const std::string clock = between(dom, "<span id=\"clock\">", "</span>");
    ASSERT_TRUE(std::regex_search(clock, m, std::regex("t = ([0-9.]+) s")));
    const double t = std::stod(m[1]);
    // How far it gets within the budget depends on the machine's load; that it moves does not.
    EXPECT_GT(t, 0.0);
    EXPECT_LE(t, 56.95);  // the demo plan's end
    // The clock shows the time to 0.01 s; obstacles move at most 1 m/s.
    expectObstaclesAt(obstacles(dom), *test::warehouseDemo().scenario, t, 0.011);
}

TEST_F(RenderBrowser, ScreenshotsAreSavedAsArtifacts)
{
    // The pages beside their pictures, for whoever looks at the artifacts.
    for (const char *page : {"animation.html", "online.html", "path.svg", "tracking.svg"})
        fs::copy_file(pages() / page, kArtifacts / page, fs::copy_options::overwrite_existing);
    const std::map<std::string, std::string> shots = {{"animation.png", "animation.html#t=20"},
                                                      {"online.png", "online.html#t=8"},
                                                      {"path.png", "path.svg"},
                                                      {"tracking.png", "tracking.svg"}};
    for (const auto &[png, page] : shots)
    {
        const fs::path file = kArtifacts / png;
        fs::remove(file);
        chromium(*exe_, "--window-size=1100,900 --hide-scrollbars --screenshot=" + quote(file.string()),
                 "file://" + (kArtifacts / page).string());
        ASSERT_TRUE(fs::exists(file)) << file;
        EXPECT_GT(fs::file_size(file), 20000u) << file;
        std::ifstream in(file, std::ios::binary);
        std::array<char, 8> magic{};
        in.read(magic.data(), magic.size());
        EXPECT_EQ(std::string(magic.data(), 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
        std::printf("artifact: %s\n", file.c_str());
    }
}
