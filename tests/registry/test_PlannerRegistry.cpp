#include <functional>
#include <map>
#include <utility>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "RegistryFixtures.h"
#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlannerRegistry.h"
#include "ompl_aatsipp/ScenarioSetup.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

namespace
{
    std::string thrownMessage(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const ompl::Exception &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no ompl::Exception was thrown";
        return {};
    }

    const AATSIPP &asSipp(const ob::PlannerPtr &p)
    {
        const auto *sipp = dynamic_cast<const AATSIPP *>(p.get());
        if (!sipp)
            throw std::logic_error("not an AATSIPP");
        return *sipp;
    }

    class Quiet : public ::testing::Environment
    {
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
    };
    const auto *quiet = ::testing::AddGlobalTestEnvironment(new Quiet);
}

TEST(PlannerRegistry, BuiltinsHoldTheThreeConfigurationsByName)
{
    const PlannerRegistry r = PlannerRegistry::withBuiltins();
    EXPECT_EQ(r.names(), (std::vector<std::string>{"geometric::AA-SIPP", "geometric::AATSIPP", "geometric::SIPP"}));
    auto si = createSpaceInformation(test::gapScenario());

    const ob::PlannerPtr aat = r.allocate(kAATSIPPName, si);
    EXPECT_EQ(aat->getName(), "AATSIPP");
    EXPECT_TRUE(asSipp(aat).getAnyAngle());
    EXPECT_TRUE(asSipp(aat).getPlanForTurns());
    EXPECT_EQ(asSipp(aat).getConnectedness(), 2u);

    const ob::PlannerPtr aa = r.allocate(kAASIPPName, si);
    EXPECT_EQ(aa->getName(), "AA-SIPP");
    EXPECT_TRUE(asSipp(aa).getAnyAngle());
    EXPECT_FALSE(asSipp(aa).getPlanForTurns());

    const ob::PlannerPtr sipp = r.allocate(kSIPPName, si);
    EXPECT_EQ(sipp->getName(), "SIPP");
    EXPECT_FALSE(asSipp(sipp).getAnyAngle());
    EXPECT_FALSE(asSipp(sipp).getPlanForTurns());
    EXPECT_EQ(asSipp(sipp).getConnectedness(), 3u);

    // Every allocation is a new planner.
    EXPECT_NE(r.allocate(kAATSIPPName, si), aat);
    EXPECT_FALSE(r.description(kSIPPName).empty());
}

TEST(PlannerRegistry, TheAllocatorsAreOmplPlannerAllocators)
{
    // What OMPL's SimpleSetup::setPlannerAllocator and MoveIt's tables take.
    const ob::PlannerAllocator allocators[] = {allocateAATSIPP, allocateAASIPP, allocateSIPP,
                                               defaultPlannerRegistry().allocator(kAATSIPPName)};
    auto si = createSpaceInformation(test::gapScenario());
    for (const ob::PlannerAllocator &a : allocators)
        EXPECT_NE(dynamic_cast<AATSIPP *>(a(si).get()), nullptr);
}

TEST(PlannerRegistry, UnknownNamesAreRefusedNamingTheKnownOnes)
{
    const PlannerRegistry r = PlannerRegistry::withBuiltins();
    auto si = createSpaceInformation(test::gapScenario());
    const std::string msg = thrownMessage([&] { r.allocate("geometric::AATSIP", si); });
    EXPECT_NE(msg.find("unknown planner 'geometric::AATSIP'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("geometric::AATSIPP, geometric::SIPP"), std::string::npos) << msg;
    EXPECT_NE(thrownMessage([&] { r.description("x"); }).find("unknown planner 'x'"), std::string::npos);
    EXPECT_NE(thrownMessage([] { PlannerRegistry().allocator("x"); }).find("known: none"), std::string::npos);
}

TEST(PlannerRegistry, AddRefusesEmptyNamesTakenNamesAndEmptyAllocators)
{
    PlannerRegistry r = PlannerRegistry::withBuiltins();
    EXPECT_NE(thrownMessage([&] { r.add("", allocateAATSIPP); }).find("non-empty name"), std::string::npos);
    EXPECT_NE(thrownMessage([&] { r.add("mine", ob::PlannerAllocator()); }).find("allocator of 'mine' is empty"), std::string::npos);
    EXPECT_NE(thrownMessage([&] { r.add(kAATSIPPName, allocateSIPP); }).find("registered already"), std::string::npos);
    // The refused add left the entry as it was.
    auto si = createSpaceInformation(test::gapScenario());
    EXPECT_EQ(r.allocate(kAATSIPPName, si)->getName(), "AATSIPP");
    EXPECT_TRUE(r.remove(kAATSIPPName));
    EXPECT_FALSE(r.remove(kAATSIPPName));
    r.add(kAATSIPPName, allocateSIPP);
    EXPECT_EQ(r.allocate(kAATSIPPName, si)->getName(), "SIPP");
}

TEST(PlannerRegistry, HoldsAnyOmplPlanner)
{
    PlannerRegistry r;
    r.add("geometric::RRTConnect", [](const ob::SpaceInformationPtr &si) { return std::make_shared<ompl::geometric::RRTConnect>(si); },
          "OMPL's RRTConnect");
    auto si = createSpaceInformation(test::gapScenario());
    const ConfiguredPlanner c = r.allocate(PlannerConfig{"RRTConnectkConfigDefault", "geometric::RRTConnect", {{"range", "2.5"}}, 0}, si);
    EXPECT_EQ(c.planner->getName(), "RRTConnectkConfigDefault");
    EXPECT_TRUE(c.report.ok());
    EXPECT_DOUBLE_EQ(c.planner->as<ompl::geometric::RRTConnect>()->getRange(), 2.5);
    EXPECT_THROW(r.allocate("geometric::AATSIPP", si), ompl::Exception);
}

TEST(PlannerRegistry, AConfigurationSetsNameAndParameters)
{
    auto si = createSpaceInformation(test::gapScenario());
    const PlannerConfig config{"Inflated", kAATSIPPName, {{"inflate", "0.2"}, {"connectedness", "3"}, {"any_angle", "false"}}, 7};
    const ConfiguredPlanner c = defaultPlannerRegistry().allocate(config, si);
    ASSERT_TRUE(c.report.ok());
    EXPECT_EQ(c.planner->getName(), "Inflated");
    EXPECT_DOUBLE_EQ(asSipp(c.planner).getInflate(), 0.2);
    EXPECT_EQ(asSipp(c.planner).getConnectedness(), 3u);
    EXPECT_FALSE(asSipp(c.planner).getAnyAngle());

    // A preset's values can be overridden like any other.
    const ConfiguredPlanner aa = defaultPlannerRegistry().allocate(PlannerConfig{"", kAASIPPName, {{"plan_for_turns", "1"}}, 0}, si);
    EXPECT_EQ(aa.planner->getName(), "AA-SIPP");
    EXPECT_TRUE(asSipp(aa.planner).getPlanForTurns());
}

TEST(PlannerRegistry, UnknownKeysAndRefusedValuesAreReportedNotApplied)
{
    auto si = createSpaceInformation(test::gapScenario());
    const PlannerConfig config{"Bad",
                               kAATSIPPName,
                               {{"inflat", "0.2"},           // typo
                                {"connectedness", "7"},      // out of 2..5: the setter throws
                                {"inflate", "lots"},         // not a number
                                {"any_angle", "maybe"},      // OMPL would read this as true
                                {"plan_for_turns", "no"},    // YAML's false, which OMPL would read as true
                                {"arrival_tolerance", "0.2"}},  // valid: applied
                               0};
    const ConfiguredPlanner c = defaultPlannerRegistry().allocate(config, si);
    EXPECT_FALSE(c.report.ok());
    EXPECT_EQ(c.report.unknown, (std::vector<std::string>{"inflat"}));
    ASSERT_EQ(c.report.rejected.size(), 3u);
    EXPECT_NE(c.report.rejected[0].find("any_angle = 'maybe': AATSIPP: parameter any_angle = 'maybe' is not a boolean"),
              std::string::npos)
        << c.report.rejected[0];
    EXPECT_NE(c.report.rejected[1].find("connectedness = '7'"), std::string::npos) << c.report.rejected[1];
    EXPECT_NE(c.report.rejected[1].find("2..5"), std::string::npos) << c.report.rejected[1];
    EXPECT_NE(c.report.rejected[2].find("inflate = 'lots'"), std::string::npos) << c.report.rejected[2];

    const AATSIPP &p = asSipp(c.planner);
    EXPECT_EQ(p.getConnectedness(), 2u);
    EXPECT_DOUBLE_EQ(p.getInflate(), 0.0);
    EXPECT_TRUE(p.getAnyAngle());
    EXPECT_FALSE(p.getPlanForTurns());
    EXPECT_DOUBLE_EQ(p.getArrivalTolerance(), 0.2);
}

TEST(PlannerRegistry, BooleansTakeYamlSpellings)
{
    auto si = createSpaceInformation(test::gapScenario());
    for (const auto &[text, value] : std::map<std::string, bool>{
             {"1", true}, {"true", true}, {"True", true}, {"YES", true}, {"on", true},
             {"0", false}, {"false", false}, {"False", false}, {"no", false}, {"Off", false}})
    {
        AATSIPP planner(si);
        planner.setAnyAngle(!value);
        const ParamReport r = applyPlannerParams(planner, {{"any_angle", text}});
        EXPECT_TRUE(r.ok()) << text;
        EXPECT_EQ(planner.getAnyAngle(), value) << text;
    }
}

// One reading of parameter strings: the registry's applyPlannerParams, OMPL's params().setParams()
// and params().setParam() agree on every string, accepted or refused (the plugin's configurations
// reach the planner through setParams, see test_PlannerPlugin).
TEST(PlannerRegistry, TheSameStringsMeanTheSameThroughEveryPath)
{
    auto si = createSpaceInformation(test::gapScenario());
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"any_angle", "no"},       {"any_angle", "Off"},         {"any_angle", "YES"},       {"any_angle", " 0 "},
        {"any_angle", "maybe"},    {"any_angle", ""},            {"any_angle", "2"},         {"plan_for_turns", "false"},
        {"inflate", "0.2"},        {"inflate", "0.2m"},          {"inflate", "-1"},          {"inflate", "nan"},
        {"connectedness", "3"},    {"connectedness", "3.0"},     {"connectedness", "-5"},    {"arrival_tolerance", "1e-2"}};
    for (const auto &[key, value] : cases)
    {
        SCOPED_TRACE(key + " = '" + value + "'");
        AATSIPP viaRegistry(si), viaSetParams(si), viaSetParam(si);
        const bool registryOk = applyPlannerParams(viaRegistry, {{key, value}}).ok();
        bool setParamsOk = true, setParamOk = true;
        try
        {
            setParamsOk = viaSetParams.params().setParams({{key, value}});
        }
        catch (const ompl::Exception &)
        {
            setParamsOk = false;
        }
        try
        {
            setParamOk = viaSetParam.params().setParam(key, value);
        }
        catch (const ompl::Exception &)
        {
            setParamOk = false;
        }
        EXPECT_EQ(registryOk, setParamsOk);
        EXPECT_EQ(registryOk, setParamOk);
        EXPECT_EQ(viaRegistry.params()[key].getValue(), viaSetParams.params()[key].getValue());
        EXPECT_EQ(viaRegistry.params()[key].getValue(), viaSetParam.params()[key].getValue());
        if (!registryOk)
        {
            EXPECT_EQ(viaRegistry.params()[key].getValue(), AATSIPP(si).params()[key].getValue()) << "a refused value is not stored";
        }
    }
    AATSIPP planner(si);
    ASSERT_TRUE(planner.params().setParams({{"any_angle", "no"}, {"plan_for_turns", "no"}}));
    EXPECT_FALSE(planner.getAnyAngle());
    EXPECT_FALSE(planner.getPlanForTurns());
    EXPECT_EQ(thrownMessage([&] { planner.params().setParam("any_angle", "maybe"); }),
              "AATSIPP: parameter any_angle = 'maybe' is not a boolean (1/0, true/false, yes/no, on/off)");
    EXPECT_EQ(thrownMessage([&] { planner.params().setParam("inflate", "0.2m"); }),
              "AATSIPP: parameter inflate = '0.2m' is not a number");
}

TEST(PlannerRegistry, PlansWhenSelectedByName)
{
    for (const std::string &name : defaultPlannerRegistry().names())
    {
        // Turns that take no time need a validator that accepts them to pass OMPL's own check.
        auto scenario = std::make_shared<Scenario>(*test::gapScenario());
        scenario->settings.planForTurns = name == kAATSIPPName;
        auto space = createSpaceInformation(scenario);
        auto pdef = createProblemDefinition(space);
        const ob::PlannerPtr planner = defaultPlannerRegistry().allocate(name, space);
        planner->setProblemDefinition(pdef);
        ASSERT_EQ(planner->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
        const Plan plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        EXPECT_GT(plan.cost(), 7.0) << name;  // at least the straight 7 m at 1 m/s
        EXPECT_TRUE(pdef->getSolutionPath()->check()) << name;
    }
}

namespace moveit_like
{
    // The shape of MoveIt's ompl_interface types (planning_context_manager.h), without MoveIt.
    struct ModelBasedPlanningContextSpecification
    {
        std::map<std::string, std::string> config_;
    };
    using ConfiguredPlannerAllocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr &si, const std::string &new_name,
                                                                    const ModelBasedPlanningContextSpecification &spec)>;
    struct PlanningContextManager
    {
        std::map<std::string, ConfiguredPlannerAllocator> known;
        void registerPlannerAllocator(const std::string &planner_id, const ConfiguredPlannerAllocator &pa) { known[planner_id] = pa; }
    };
}

TEST(PlannerRegistry, RegistersWithMoveItsPlannerAllocatorSignature)
{
    moveit_like::PlanningContextManager pcm;
    // The lines of docs/selecting-by-name.md, verbatim but for the namespace of the MoveIt types.
    for (const std::string &type : ompl_aatsipp::defaultPlannerRegistry().names())
        pcm.registerPlannerAllocator(type, [type](const ob::SpaceInformationPtr &si, const std::string &new_name,
                                                  const moveit_like::ModelBasedPlanningContextSpecification &spec) {
            return ompl_aatsipp::allocateConfiguredPlanner(type, si, new_name, spec.config_);
        });
    ASSERT_EQ(pcm.known.size(), 3u);

    // MoveIt hands over the whole config, "type" and its context keys included.
    moveit_like::ModelBasedPlanningContextSpecification spec;
    spec.config_ = {{"type", "geometric::AATSIPP"}, {"longest_valid_segment_fraction", "0.005"}, {"inflate", "0.1"}};
    auto si = createSpaceInformation(test::gapScenario());
    const ob::PlannerPtr p = pcm.known.at("geometric::AATSIPP")(si, "base/AATSIPPkConfigDefault", spec);
    EXPECT_EQ(p->getName(), "base/AATSIPPkConfigDefault");
    EXPECT_DOUBLE_EQ(asSipp(p).getInflate(), 0.1);
    EXPECT_THROW(allocateConfiguredPlanner("geometric::Nope", si, "", {}), ompl::Exception);
}
