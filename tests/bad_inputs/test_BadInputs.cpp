#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "control/IntegratorParams.h"
#include "control/TrackerParams.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/detail/OmplCompat.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/LoadScenario.h"
#include "ompl_aatsipp/io/MovingAi.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/RosMap.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

namespace
{
    const std::string kDir = OMPL_AATSIPP_BAD_INPUTS_DIR;

    /** One line of catalogue.tsv: how the file is read, the file, and the exact message. */
    struct Case
    {
        std::string check;
        std::string file;
        std::string message;
        int line;
    };

    std::vector<Case> catalogue()
    {
        std::ifstream in(kDir + "/catalogue.tsv");
        std::vector<Case> cases;
        int n = 0;
        for (std::string line; std::getline(in, line);)
        {
            ++n;
            if (line.empty() || line[0] == '#')
                continue;
            const std::size_t a = line.find('\t'), b = line.find('\t', a + 1);
            if (a == std::string::npos || b == std::string::npos)
                ADD_FAILURE() << "catalogue.tsv:" << n << ": expected check<TAB>file<TAB>message";
            else
                cases.push_back({line.substr(0, a), line.substr(a + 1, b - a - 1), line.substr(b + 1), n});
        }
        return cases;
    }

    /** Every message an OMPL planner logs, so the planner's reasons can be compared too. */
    class Capture : public ompl::msg::OutputHandler
    {
    public:
        Capture() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        }
        ~Capture() override
        {
            ompl::msg::useOutputHandler(previous_);
            ompl::msg::setLogLevel(level_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_INFO)
                lines.push_back(text);
        }
        std::vector<std::string> lines;

    private:
        ompl::msg::OutputHandler *previous_;
        ompl::msg::LogLevel level_;
    };

    /** The planner's answer: "<status>: <what it logged, messages joined by ' | '>". */
    std::string planOutcome(const std::string &path)
    {
        auto scenario = std::make_shared<Scenario>(io::loadScenario(path));
        const ob::SpaceInformationPtr si = createSpaceInformation(scenario, scenario->settings.inflate);
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        planner->applySettings(scenario->settings);
        planner->setProblemDefinition(pdef);
        Capture capture;
        const ob::PlannerStatus status = planner->solve(10.0);
        std::string logged;
        for (const std::string &line : capture.lines)
            logged += (logged.empty() ? "" : " | ") + line;
        return std::string(ompl_aatsipp::detail::plannerStatusName(status)) + ": " + logged;
    }

    /** Reads the file as `check` says; the refusal's message with the catalogue directory removed. */
    std::string refusal(const Case &c)
    {
        const std::string path = kDir + "/" + c.file;
        const std::map<std::string, std::function<void()>> readers = {
            {"movingai", [&] { io::readMovingAiMap(path); }},
            {"rosmap", [&] { io::readRosMap(path); }},
            {"aasippm", [&] { io::readAASippM(path); }},
            {"aasippm-map", [&] { io::readAASippMMap(path); }},
            {"scenario", [&] { io::readScenarioJson(path); }},
            {"load", [&] { io::loadScenario(path); }},
            {"plan", [&] { io::readPlanJson(path); }},
        };
        std::string message;
        if (c.check == "planner")
            message = planOutcome(path);
        else
        {
            const auto reader = readers.find(c.check);
            if (reader == readers.end())
                return "unknown check '" + c.check + "'";
            try
            {
                reader->second();
                return "(accepted)";
            }
            catch (const io::FormatError &e)
            {
                message = e.what();
            }
            catch (const std::exception &e)
            {
                return std::string("not a FormatError: ") + e.what();
            }
        }
        for (std::size_t at; (at = message.find(kDir + "/")) != std::string::npos;)
            message.erase(at, kDir.size() + 1);
        return message;
    }
}

// With OMPL_AATSIPP_BAD_INPUTS_REGENERATE=<file>, the catalogue is also written there with the
// messages as they are now, for a reviewed update after a deliberate change of wording.
TEST(BadInputCatalogue, EveryCaseIsRefusedWithItsExactMessage)
{
    const std::vector<Case> cases = catalogue();
    std::ofstream regenerated;
    if (const char *path = std::getenv("OMPL_AATSIPP_BAD_INPUTS_REGENERATE"))
    {
        regenerated.open(path);
        std::ifstream in(kDir + "/catalogue.tsv");
        for (std::string line; std::getline(in, line) && line.rfind('#', 0) == 0;)
            regenerated << line << "\n";
    }
    for (const Case &c : cases)
    {
        const std::string actual = refusal(c);
        EXPECT_EQ(actual, c.message) << "catalogue.tsv:" << c.line << " (" << c.check << " " << c.file << ")";
        if (regenerated)
            regenerated << c.check << '\t' << c.file << '\t' << actual << "\n";
    }
}

TEST(BadInputCatalogue, HasFortyDistinctCasesAndEveryFileIsListed)
{
    const std::vector<Case> cases = catalogue();
    std::set<std::string> files, messages;
    for (const Case &c : cases)
    {
        EXPECT_TRUE(files.insert(c.file).second) << c.file << " is listed twice";
        EXPECT_TRUE(messages.insert(c.message).second) << "two cases share the message " << c.message;
    }
    EXPECT_GE(cases.size(), 40u);
    for (const char *dir : {"movingai", "rosmap", "aasippm", "scenario", "plan", "planner"})
        for (const auto &entry : std::filesystem::directory_iterator(kDir + "/" + dir))
        {
            // A ROS map's case is its YAML file; the images beside it are what the YAML names.
            if (std::string(dir) == "rosmap" && entry.path().extension() != ".yaml")
                continue;
            const std::string rel = std::string(dir) + "/" + entry.path().filename().string();
            EXPECT_EQ(files.count(rel), 1u) << rel << " is not in catalogue.tsv";
        }
}

// The decision documented in docs/hardening.md: start == goal is a query, not an error. The plan
// is the start itself, or a turn in place when a different goal heading is required.
TEST(BadInputCatalogue, StartEqualsGoalIsATrivialPlan)
{
    Scenario s;
    s.grid = Grid(4, 3);
    s.robot.radius = 0.4;
    s.robot.rotationSpeed = 1.0;
    s.robot.start = s.robot.goal = {1, 1};
    for (const std::optional<double> heading : {std::optional<double>(), std::optional<double>(1.5)})
    {
        s.robot.goalHeading = heading;
        auto scenario = std::make_shared<Scenario>(s);
        EXPECT_NO_THROW(scenario->validate());
        const ob::SpaceInformationPtr si = createSpaceInformation(scenario);
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        planner->setProblemDefinition(pdef);
        ASSERT_EQ(planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
        const Plan plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        EXPECT_EQ(plan.waypoints.front().t, 0.0);
        EXPECT_DOUBLE_EQ(plan.cost(), heading ? 1.5 : 0.0);  // the turn at 1 rad/s
    }
}

// Refusals that have no file: parameters set in code, with their exact messages.
TEST(BadInputCatalogue, ParametersSetInCodeAreRefusedByName)
{
    const auto messageOf = [](const std::function<void()> &f) -> std::string {
        try
        {
            f();
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "(accepted)";
    };
    control::TrackerParams tracker;
    tracker.aMax = 0.0;
    EXPECT_EQ(messageOf([&] { tracker.validate(); }), "TrackerParams.aMax must be > 0, got 0");
    tracker = {};
    tracker.lambda1 = 1.0;
    EXPECT_EQ(messageOf([&] { tracker.validate(); }), "TrackerParams.lambda1 must be < 0 (a stable pole), got 1");
    control::IntegratorParams integrator;
    integrator.step = -0.01;
    EXPECT_EQ(messageOf([&] { integrator.validate(); }), "IntegratorParams.step must be > 0, got -0.01");

    Scenario s;
    s.grid = Grid(3, 3);
    s.robot.start = {0, 0};
    s.robot.goal = {2, 2};
    auto planner = std::make_shared<AATSIPP>(createSpaceInformation(std::make_shared<Scenario>(s)));
    EXPECT_EQ(messageOf([&] { planner->setConnectedness(1); }), "AATSIPP: connectedness must be 2..5 (2^k neighbourhood), got 1");
    EXPECT_EQ(messageOf([&] { planner->params().setParam("inflate", "-1"); }),
              "AATSIPP: inflate must be a non-negative number of metres, at most 1e6, got -1.000000");
    EXPECT_EQ(planner->getInflate(), 0.0);  // refused, not stored
    // An unsigned parameter given a negative string is refused with that value, not wrapped to 2^32 - 5.
    EXPECT_EQ(messageOf([&] { planner->params().setParam("connectedness", "-5"); }),
              "AATSIPP: connectedness must be 2..5 (2^k neighbourhood), got -5");
    EXPECT_EQ(planner->getConnectedness(), 2u);
    EXPECT_EQ(messageOf([&] { planner->params().setParam("arrival_tolerance", "-0.5"); }),
              "AATSIPP: arrival_tolerance must be a non-negative number of seconds, at most 1e9, got -0.500000");
    EXPECT_EQ(messageOf([&] { planner->params().setParam("arrival_tolerance", "2e9"); }),
              "AATSIPP: arrival_tolerance must be a non-negative number of seconds, at most 1e9, got 2000000000.000000");
    EXPECT_EQ(planner->getArrivalTolerance(), 0.05);
    EXPECT_EQ(messageOf([&] { planner->params().setParam("connectedness", "-1"); }),
              "AATSIPP: connectedness must be 2..5 (2^k neighbourhood), got -1");
    EXPECT_EQ(messageOf([&] { planner->params().setParam("connectedness", "7"); }),
              "AATSIPP: connectedness must be 2..5 (2^k neighbourhood), got 7");
    EXPECT_EQ(planner->getConnectedness(), 2u);
    Scenario turning = s;  // the rotation speed is the scenario's, refused there
    turning.robot.rotationSpeed = -2.0;
    EXPECT_EQ(messageOf([&] { createSpaceInformation(std::make_shared<Scenario>(turning)); }),
              "robot.rotationSpeed must be a positive finite number, got -2");
    EXPECT_EQ(messageOf([] { Grid(0, 5); }), "grid size must be positive, got width 0 and height 5");
}
