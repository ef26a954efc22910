#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "RegistryFixtures.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlannerConfig.h"
#include "ompl_aatsipp/PlannerRegistry.h"
#include "ompl_aatsipp/ScenarioSetup.h"

using namespace ompl_aatsipp;

namespace
{
    PlannerConfigError errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const PlannerConfigError &e)
        {
            return e;
        }
        ADD_FAILURE() << "no PlannerConfigError was thrown";
        return PlannerConfigError("", 0, "");
    }

    PlannerConfigError parseError(const std::string &yaml) { return errorOf([&] { parsePlannerConfigs(yaml, "cfg.yaml"); }); }
}

TEST(PlannerConfig, ReadsTheExampleFileInOrder)
{
    const std::vector<PlannerConfig> configs = readPlannerConfigs(test::examplesPath("planner_configs.yaml"));
    ASSERT_EQ(configs.size(), 4u);
    EXPECT_EQ(configs[0].name, "AATSIPPkConfigDefault");
    EXPECT_EQ(configs[0].type, "geometric::AATSIPP");
    EXPECT_TRUE(configs[0].params.empty());
    EXPECT_EQ(configs[1].name, "AATSIPPkConfigInflated");
    EXPECT_EQ(configs[1].params, (std::map<std::string, std::string>{{"inflate", "0.2"}}));  // the comment is not part of it
    EXPECT_EQ(configs[2].type, "geometric::AA-SIPP");
    EXPECT_EQ(configs[3].type, "geometric::SIPP");
    EXPECT_GT(configs[1].line, configs[0].line);
    // Every type of the file is registered.
    for (const PlannerConfig &c : configs)
        EXPECT_TRUE(defaultPlannerRegistry().contains(c.type)) << c.type;
}

TEST(PlannerConfig, ReadsAMoveItOmplPlanningYaml)
{
    // MoveIt's layout: stock planners beside ours, per-group sections with lists, comments.
    const std::string yaml = R"(planner_configs:
  RRTConnectkConfigDefault:
    type: geometric::RRTConnect
    range: 0.0  # Max motion added to tree. ==> maxDistance_ default: 0.0, if 0.0, set on setup()
  AATSIPPkConfigDefault:
    type: geometric::AATSIPP
    inflate: "0.1"
    any_angle: true
arm:
  default_planner_config: RRTConnectkConfigDefault
  planner_configs:
    - RRTConnectkConfigDefault
    - AATSIPPkConfigDefault
  projection_evaluator: joints(shoulder_pan_joint,shoulder_lift_joint)
  longest_valid_segment_fraction: 0.005
)";
    const std::vector<PlannerConfig> configs = parsePlannerConfigs(yaml, "ompl_planning.yaml");
    ASSERT_EQ(configs.size(), 2u);
    EXPECT_EQ(configs[0].params.at("range"), "0.0");
    EXPECT_EQ(configs[1].params, (std::map<std::string, std::string>{{"inflate", "0.1"}, {"any_angle", "true"}}));
    EXPECT_EQ(configs[1].line, 5);
    EXPECT_EQ(findPlannerConfig(configs, "AATSIPPkConfigDefault").type, "geometric::AATSIPP");
}

TEST(PlannerConfig, ErrorsNameFileLineConfigAndKey)
{
    PlannerConfigError e = parseError("planner_configs:\n  A:\n    type: geometric::AATSIPP\n  B:\n    inflate: 0.1\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:4: planner config 'B' has no 'type' (e.g. type: geometric::AATSIPP)");
    EXPECT_EQ(e.file(), "cfg.yaml");
    EXPECT_EQ(e.line(), 4);

    e = parseError("planner_configs:\n  A:\n    type: geometric::AATSIPP\n    inflate: [0.1, 0.2]\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:4: planner config 'A': 'inflate' must be a scalar, got a list");

    e = parseError("planner_configs:\n  A:\n    type: geometric::AATSIPP\n    inflate:\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:4: planner config 'A': 'inflate' must be a scalar, got null");

    e = parseError("planner_configs:\n  A:\n    type: geometric::AATSIPP\n    inflate: 0.1\n    inflate: 0.2\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:5: planner config 'A': key 'inflate' is given twice");

    e = parseError("planner_configs:\n  A:\n    type: geometric::AATSIPP\n  A:\n    type: geometric::SIPP\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:4: planner config 'A' is defined twice");

    e = parseError("planner_configs:\n  A: geometric::AATSIPP\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:2: planner config 'A' must be a mapping with a 'type', got a scalar");

    e = parseError("planner_configs:\n  - A\n");
    EXPECT_STREQ(e.what(), "cfg.yaml:2: 'planner_configs' must be a mapping of named configurations, got a list");

    e = parseError("arm:\n  planner_configs: [A]\n");
    EXPECT_STREQ(e.what(), "cfg.yaml: no 'planner_configs' mapping");

    e = parseError("planner_configs:\n  A:\n    type: [unclosed\n");
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("cfg.yaml:4: not valid YAML"), std::string::npos) << e.what();

    e = parseError("- just\n- a list\n");
    EXPECT_STREQ(e.what(), "cfg.yaml: the document must be a mapping holding 'planner_configs', got a list");

    e = errorOf([] { readPlannerConfigs("/nonexistent/planner_configs.yaml"); });
    EXPECT_STREQ(e.what(), "/nonexistent/planner_configs.yaml: cannot open the file");
    // Refused before reading, as every reader refuses them: a directory, a device without end.
    e = errorOf([] { readPlannerConfigs("/tmp"); });
    EXPECT_STREQ(e.what(), "/tmp: is a directory, not a file");
    e = errorOf([] { readPlannerConfigs("/dev/zero"); });
    EXPECT_STREQ(e.what(), "/dev/zero: is not a regular file (a device, a pipe or a socket)");

    e = errorOf([] { findPlannerConfig(parsePlannerConfigs("planner_configs:\n  A:\n    type: t\n  B:\n    type: t\n", "x"), "C"); });
    EXPECT_STREQ(e.what(), "no planner config 'C' (there are: A, B)");
}

TEST(PlannerConfig, FromFileToConfiguredPlanner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto configs = readPlannerConfigs(test::examplesPath("planner_configs.yaml"));
    auto si = createSpaceInformation(test::gapScenario());
    const ConfiguredPlanner c = defaultPlannerRegistry().allocate(findPlannerConfig(configs, "AATSIPPkConfigInflated"), si);
    EXPECT_TRUE(c.report.ok());
    EXPECT_EQ(c.planner->getName(), "AATSIPPkConfigInflated");
    std::string inflate;
    ASSERT_TRUE(c.planner->params().getParam("inflate", inflate));
    EXPECT_DOUBLE_EQ(std::stod(inflate), 0.2);
}
