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

    /** Every <circle class="obstacle..."> of a dumped DOM, by index. */
    std::map<int, Disk> obstacles(const std::string &dom)
    {
        std::map<int, Disk> out;
        const std::regex tag("<circle class=\"(obstacle[^\"]*)\" id=\"obstacle-([0-9]+)\"[^>]*>");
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

        std::string dumpAt(const std::string &fragment, const std::string &extraFlags = "")
        {
            return chromium(*exe_, "--dump-dom " + extraFlags, "file://" + (pages() / "animation.html").string() + "#" + fragment);
        }

        std::optional<std::string> exe_;
    };

    void expectObstaclesAt(const std::map<int, Disk> &seen, const Scenario &s, double t, double tolerance = 2e-4)
    {
        ASSERT_EQ(seen.size(), s.obstacles.size());
        for (const auto &[i, disk] : seen)
        {
            const TimedPose p = s.obstacles[i].at(t);
            EXPECT_NEAR(disk.cx, p.x, tolerance) << "obstacle " << i << " at t = " << t;
            EXPECT_NEAR(disk.cy, test::sceneY(s, p.y), tolerance) << "obstacle " << i << " at t = " << t;
        }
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
    for (const char *page : {"animation.html", "path.svg", "tracking.svg"})
        fs::copy_file(pages() / page, kArtifacts / page, fs::copy_options::overwrite_existing);
    const std::map<std::string, std::string> shots = {{"animation.png", "animation.html#t=20"},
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
