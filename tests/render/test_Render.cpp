#include <cstdio>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include "RenderFixtures.h"
#include "ompl_aatsipp/render/Animation.h"
#include "ompl_aatsipp/render/Figures.h"

using namespace ompl_aatsipp;

namespace
{
    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size()))
            ++n;
        return n;
    }

    nlohmann::json sceneData(const std::string &html)
    {
        const std::string open = "<script type=\"application/json\" id=\"scene-data\">";
        const std::size_t begin = html.find(open);
        EXPECT_NE(begin, std::string::npos);
        const std::size_t end = html.find("</script>", begin);
        return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
    }

    /** The page's number format for the fixture's times (whole seconds print without a point). */
    std::string detailNum(double v)
    {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }

    /** Position at time t along a page track [t, x, y, ...] (linear, held before and after). */
    Point2 trackAt(const nlohmann::json &track, double t)
    {
        const std::size_t n = track.size() / 3;
        auto at = [&](std::size_t k, int field) { return track[3 * k + field].get<double>(); };
        if (t <= at(0, 0))
            return {at(0, 1), at(0, 2)};
        for (std::size_t k = 1; k < n; ++k)
            if (t <= at(k, 0))
            {
                const double dt = at(k, 0) - at(k - 1, 0), u = dt > 0.0 ? (t - at(k - 1, 0)) / dt : 1.0;
                return {at(k - 1, 1) + u * (at(k, 1) - at(k - 1, 1)), at(k - 1, 2) + u * (at(k, 2) - at(k - 1, 2))};
            }
        return {at(n - 1, 1), at(n - 1, 2)};
    }

    void expectWellFormedSvg(const std::string &svg)
    {
        tinyxml2::XMLDocument doc;
        ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
        ASSERT_NE(doc.RootElement(), nullptr);
        EXPECT_STREQ(doc.RootElement()->Name(), "svg");
        EXPECT_STREQ(doc.RootElement()->Attribute("xmlns"), "http://www.w3.org/2000/svg");
    }
}

TEST(Animation, HoldsEveryObstacleThePlanTheExecutionAndTheCollisions)
{
    const test::Recorded &r = test::warehouseDemo();
    const std::string html = render::animationHtml(*r.scenario, &r.plan, &r.execution);

    EXPECT_EQ(count(html, "<circle class=\"obstacle\""), r.scenario->obstacles.size());
    EXPECT_EQ(count(html, "id=\"robot-planned\""), 1u);
    EXPECT_EQ(count(html, "id=\"robot-executed\""), 1u);
    EXPECT_EQ(count(html, "<input id=\"time\" type=\"range\""), 1u);
    EXPECT_EQ(count(html, "<button id=\"play\""), 1u);
    EXPECT_EQ(count(html, "class=\"obstacle-predicted"), 0u);  // no closed-loop overlay
    EXPECT_EQ(count(html, "class=\"replan"), 0u);

    const nlohmann::json data = sceneData(html);
    ASSERT_EQ(data["obstacles"].size(), r.scenario->obstacles.size());
    for (std::size_t i = 0; i < r.scenario->obstacles.size(); ++i)
    {
        const DynamicObstacle &o = r.scenario->obstacles[i];
        EXPECT_EQ(data["obstacles"][i]["id"], o.id);
        EXPECT_EQ(data["obstacles"][i]["track"].size(), 3 * o.waypoints.size());
    }
    EXPECT_EQ(data["planned"].size(), 4 * r.plan.waypoints.size());
    EXPECT_LE(data["executed"].size(), 4u * 4000u);
    EXPECT_NEAR(data["executed"][data["executed"].size() - 4].get<double>(), r.execution.samples.back().t, 1e-4);
    EXPECT_NEAR(data["tEnd"].get<double>(), std::max(r.plan.cost(), r.execution.samples.back().t) + 1.0, 1e-3);

    ASSERT_TRUE(r.execution.collision);
    const auto &collisions = r.execution.collision->collisions;
    ASSERT_FALSE(collisions.empty()) << "the demo's execution at a_max = 5 collides; the page must show it";
    ASSERT_EQ(data["collisions"].size(), collisions.size());
    EXPECT_EQ(count(html, "<g class=\"collision-mark\">"), collisions.size());
    EXPECT_EQ(count(html, "<rect class=\"span\""), collisions.size());
    for (std::size_t i = 0; i < collisions.size(); ++i)
        EXPECT_EQ(data["collisions"][i]["obstacle"].get<int>(),
                  collisions[i].kind == control::CollisionKind::Dynamic ? static_cast<int>(collisions[i].obstacleIndex) : -1);
}

TEST(Animation, IsSelfContained)
{
    const test::Recorded &r = test::warehouseDemo();
    const std::string html = render::animationHtml(*r.scenario, &r.plan, &r.execution);
    // No network and no other file: the only URL is the SVG namespace name.
    EXPECT_EQ(count(html, "http://") + count(html, "https://"), 1u);
    EXPECT_EQ(count(html, "http://www.w3.org/2000/svg"), 1u);
    EXPECT_EQ(count(html, " src="), 0u);
    EXPECT_EQ(count(html, "<link"), 0u);
    EXPECT_EQ(count(html, "<script"), 2u);  // the data and the player
}

TEST(Animation, EscapesNamesAndDrawsAScenarioWithoutPlan)
{
    Scenario s = *test::warehouseDemo().scenario;
    s.name = "a <b> & \"c\"";
    s.obstacles.resize(2);
    s.obstacles[0].id = "</script><script>alert(1)</script>";
    const std::string html = render::animationHtml(s, nullptr, nullptr);
    EXPECT_NE(html.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>"), std::string::npos);
    EXPECT_EQ(count(html, "alert(1)</script>"), 0u);
    EXPECT_EQ(count(html, "id=\"robot-planned\""), 0u);
    EXPECT_EQ(count(html, "id=\"robot-executed\""), 0u);
    const nlohmann::json data = sceneData(html);
    EXPECT_EQ(data["obstacles"][0]["id"], s.obstacles[0].id);
    EXPECT_TRUE(data["planned"].is_null());
    // Without a robot the timeline spans the obstacles' motion.
    const double end = std::max(s.obstacles[0].endTime(), s.obstacles[1].endTime());
    EXPECT_NEAR(data["tEnd"].get<double>(), end + 1.0, 1e-3);
}

TEST(Animation, RefusesOptionsOutOfRange)
{
    const Scenario &s = *test::warehouseDemo().scenario;
    render::AnimationOptions o;
    o.timeStep = 0.0;
    EXPECT_THROW(render::animationHtml(s, nullptr, nullptr, o), std::invalid_argument);
    o = {};
    o.maxExecutedSamples = 1;
    EXPECT_THROW(render::animationHtml(s, nullptr, nullptr, o), std::invalid_argument);
    o = {};
    o.endMargin = -1.0;
    EXPECT_THROW(render::animationHtml(s, nullptr, nullptr, o), std::invalid_argument);
}

TEST(Animation, OnlineOverlayDrawsTheTrueAndThePredictedObstaclesAndEveryPlannerCall)
{
    const test::Recorded &r = test::warehouseDemo();
    const render::OnlineOverlay overlay = test::delayedOverlay(r);
    const std::string html = render::animationHtml(*r.scenario, &r.plan, &r.execution, overlay);
    const std::size_t n = r.scenario->obstacles.size(), calls = overlay.replans.size();

    EXPECT_EQ(count(html, "<circle class=\"obstacle\""), n);
    EXPECT_EQ(count(html, "<circle class=\"obstacle-predicted\" id=\"predicted-"), n);
    EXPECT_EQ(count(html, "<g class=\"replan\" id=\"replan-"), calls);       // on the map
    EXPECT_EQ(count(html, "<rect class=\"replan\" id=\"replan-tick-"), calls);  // on the timeline
    for (std::size_t k = 0; k < calls; ++k)
    {
        const std::string attributes = "data-time=\"" + detailNum(overlay.replans[k].time) + "\" data-reason=\"" +
                                       overlay.replans[k].reason + "\"";
        EXPECT_EQ(count(html, attributes), 2u) << attributes;
    }
    EXPECT_NE(html.find("id=\"in-force\""), std::string::npos);
    EXPECT_NE(html.find("obstacle, as predicted at the last planner call"), std::string::npos);
    EXPECT_NE(html.find("3 planner calls (the initial plan and 2 replans)"), std::string::npos);

    const nlohmann::json data = sceneData(html);
    // The disks follow the true trajectories (the known ones, 1 s late), through fewer waypoints where they keep a line.
    for (std::size_t i = 0; i < n; ++i)
    {
        const nlohmann::json &track = data["obstacles"][i]["track"];
        EXPECT_LE(track.size(), 3 * overlay.trueObstacles[i].waypoints.size()) << i;
        for (const TimedPose &w : overlay.trueObstacles[i].waypoints)
        {
            const Point2 p = trackAt(track, w.t);
            EXPECT_NEAR(p.x, w.x, 1e-3) << "obstacle " << i << " at t = " << w.t;
            EXPECT_NEAR(p.y, test::sceneY(*r.scenario, w.y), 1e-3) << "obstacle " << i << " at t = " << w.t;
        }
    }
    const nlohmann::json &online = data["online"];
    ASSERT_EQ(online["replans"].size(), calls);
    ASSERT_EQ(online["predictions"].size(), calls);
    for (std::size_t k = 0; k < calls; ++k)
    {
        EXPECT_EQ(online["replans"][k]["reason"], overlay.replans[k].reason);
        EXPECT_NEAR(online["replans"][k]["latency"].get<double>(), 1e3 * overlay.replans[k].latency, 1e-9);
        ASSERT_EQ(online["predictions"][k].size(), n);
        // Each prediction only while it is in force: from its call (the first from 0) to the next call (the last to the end).
        const nlohmann::json &track = online["predictions"][k][0];
        EXPECT_NEAR(track[0].get<double>(), overlay.replans[k].time, 1e-9);
        EXPECT_NEAR(track[track.size() - 3].get<double>(), k + 1 < calls ? overlay.replans[k + 1].time : data["tEnd"].get<double>(),
                    1e-4);
    }
}

TEST(Animation, OnlineOverlayThinsADenselySampledTrueTrajectory)
{
    Scenario s = *test::warehouseDemo().scenario;
    s.obstacles.resize(1);
    render::OnlineOverlay overlay;
    DynamicObstacle dense = s.obstacles[0];
    dense.waypoints.clear();
    // 0.02 s samples of a straight run at 1 m/s, then a rest: three corners.
    const TimedPose a = s.obstacles[0].waypoints.front();
    for (int k = 0; k <= 100; ++k)
        dense.waypoints.push_back({0.02 * k, a.x + 0.02 * k, a.y, 0.0});
    for (int k = 1; k <= 100; ++k)
        dense.waypoints.push_back({2.0 + 0.02 * k, a.x + 2.0, a.y, 0.0});
    overlay.trueObstacles = {dense};
    const nlohmann::json data = sceneData(render::animationHtml(s, nullptr, nullptr, overlay));
    EXPECT_EQ(data["obstacles"][0]["track"].size(), 3u * 3u);
    EXPECT_EQ(count(render::animationHtml(s, nullptr, nullptr, overlay), "class=\"replan\""), 0u);
}

TEST(Animation, RefusesAnOverlayThatDoesNotMatchTheScenario)
{
    const test::Recorded &r = test::warehouseDemo();
    render::OnlineOverlay o = test::delayedOverlay(r);
    o.trueObstacles.pop_back();
    EXPECT_THROW(render::animationHtml(*r.scenario, &r.plan, &r.execution, o), std::invalid_argument);
    o = test::delayedOverlay(r);
    o.replans[1].predicted.resize(3);
    EXPECT_THROW(render::animationHtml(*r.scenario, &r.plan, &r.execution, o), std::invalid_argument);
    o = test::delayedOverlay(r);
    o.replans[2].time = 1.0;  // before the previous call
    EXPECT_THROW(render::animationHtml(*r.scenario, &r.plan, &r.execution, o), std::invalid_argument);
    // A call without a prediction is allowed: no predicted disks while it is in force.
    o = test::delayedOverlay(r);
    o.replans[1].predicted.clear();
    EXPECT_TRUE(sceneData(render::animationHtml(*r.scenario, &r.plan, &r.execution, o))["online"]["predictions"][1].is_null());
}

TEST(PathFigure, IsWellFormedSvgWithPathsObstaclesAndCollisions)
{
    const test::Recorded &r = test::warehouseDemo();
    const std::string svg = render::pathFigureSvg(*r.scenario, &r.plan, &r.execution);
    expectWellFormedSvg(svg);
    EXPECT_EQ(count(svg, "<circle class=\"obstacle\""), r.scenario->obstacles.size());
    EXPECT_EQ(count(svg, "<polyline class=\"planned\""), 1u);
    EXPECT_EQ(count(svg, "<circle class=\"waypoint\""), r.plan.waypoints.size());
    EXPECT_EQ(count(svg, "<polyline class=\"executed\""), 1u);
    EXPECT_EQ(count(svg, "<g class=\"collision\">"), r.execution.collision->collisions.size());

    render::PathFigureOptions o;
    o.obstacleTrajectories = false;
    const std::string bare = render::pathFigureSvg(*r.scenario, nullptr, nullptr, o);
    expectWellFormedSvg(bare);
    EXPECT_EQ(count(bare, "class=\"obstacle\""), 0u);
    EXPECT_EQ(count(bare, "class=\"planned\""), 0u);
    o.pixelsPerMetre = -1.0;
    EXPECT_THROW(render::pathFigureSvg(*r.scenario, nullptr, nullptr, o), std::invalid_argument);
}

TEST(TrackingFigure, OnePanelPerAxisWithTheThreeCurvesAndTheSegmentBoundaries)
{
    const test::Recorded &r = test::warehouseDemo();
    render::TrackingFigureOptions o;
    o.from = 8.0;
    o.to = 18.0;
    const std::string svg = render::trackingFigureSvg(r.execution, o);
    expectWellFormedSvg(svg);
    for (const char *cls : {"executed", "reference", "planned"})
        EXPECT_EQ(count(svg, std::string("<path class=\"") + cls + "\""), 3u) << cls;
    std::size_t boundaries = 0;
    for (const control::SegmentSummary &s : r.execution.segments)
        boundaries += s.tf >= 8.0 - 1e-9 && s.tf <= 18.0 + 1e-9;
    EXPECT_EQ(count(svg, "<rect class=\"boundary\" x="), 3 * boundaries + 1);  // and one in the legend
    for (const char *label : {">x, m<", ">y, m<", ">yaw, rad<", ">t, s<"})
        EXPECT_EQ(count(svg, label), 1u) << label;

    o.yaw = false;
    o.maxPoints = 50;
    const std::string two = render::trackingFigureSvg(r.execution, o);
    EXPECT_EQ(count(two, "<path class=\"executed\""), 2u);
    // Thinned to at most 50 points per curve.
    const std::smatch m = [&] {
        std::smatch match;
        std::regex_search(two, match, std::regex("<path class=\"executed\" d=\"([^\"]*)\""));
        return match;
    }();
    EXPECT_LE(count(m[1].str(), "L") + 1, 50u);
}

TEST(TrackingFigure, RefusesAnEmptyReportOrWindow)
{
    EXPECT_THROW(render::trackingFigureSvg(control::ExecutionReport{}), std::invalid_argument);
    render::TrackingFigureOptions o;
    o.from = 1000.0;
    o.to = 1001.0;
    EXPECT_THROW(render::trackingFigureSvg(test::warehouseDemo().execution, o), std::invalid_argument);
    o = {};
    o.width = 10.0;
    EXPECT_THROW(render::trackingFigureSvg(test::warehouseDemo().execution, o), std::invalid_argument);
}
