// The plugin as an application sees it: through plugin/PlannerPlugin.h and dlopen() only.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <ompl/base/spaces/TimeStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_aatsipp/Version.h"
#include "plugin/PlannerPlugin.h"

namespace ob = ompl::base;
namespace plugin = ompl_aatsipp::plugin;

namespace
{
    const std::string kPlugin = OMPL_AATSIPP_PLUGIN_PATH;

    std::string loadError(const std::string &path, unsigned int omplVersion = OMPL_VERSION_VALUE)
    {
        try
        {
            plugin::LoadedPlannerPlugin p(path, omplVersion);
        }
        catch (const std::runtime_error &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "the plugin loaded";
        return {};
    }
}

TEST(PlannerPlugin, LoadsAndListsThePlanners)
{
    const plugin::LoadedPlannerPlugin p(kPlugin);
    EXPECT_EQ(p.omplVersion(), static_cast<unsigned int>(OMPL_VERSION_VALUE));
    EXPECT_EQ(p->description().rfind(std::string("ompl_aatsipp ") + OMPL_AATSIPP_VERSION_STRING + " (OMPL ", 0), 0u) << p->description();
    EXPECT_NE(p->description().find("OMPL " + plugin::omplVersionString(OMPL_VERSION_VALUE)), std::string::npos);
    EXPECT_EQ(p->plannerNames(), (std::vector<std::string>{"geometric::AA-SIPP", "geometric::AATSIPP", "geometric::SIPP"}));
}

TEST(PlannerPlugin, RefusesAnotherOmplMinorVersion)
{
    const unsigned int other = (OMPL_MAJOR_VERSION * 1000 + OMPL_MINOR_VERSION + 1) * 1000;
    const std::string msg = loadError(kPlugin, other);
    EXPECT_NE(msg.find("refused to load"), std::string::npos) << msg;
    EXPECT_NE(msg.find("built against OMPL " + plugin::omplVersionString(OMPL_VERSION_VALUE)), std::string::npos) << msg;
    EXPECT_NE(msg.find("the application uses OMPL " + plugin::omplVersionString(other)), std::string::npos) << msg;
    // Another patch release of the same minor version is fine.
    EXPECT_NO_THROW(plugin::LoadedPlannerPlugin(kPlugin, OMPL_VERSION_VALUE / 1000 * 1000 + 999));
}

TEST(PlannerPlugin, ItsFileSaysTheOmplItWasBuiltAgainst)
{
    EXPECT_EQ(plugin::pluginOmplVersion(kPlugin), static_cast<unsigned int>(OMPL_VERSION_VALUE));
}

TEST(PlannerPlugin, APluginOfAnotherOmplIsNeverOpened)
{
    // A copy of the plugin whose tag names OMPL 9.<minor>.<patch>: refused before dlopen(), so
    // its OMPL library never joins this process.
    std::ifstream in(kPlugin, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string tag = OMPL_PLANNER_PLUGIN_OMPL_TAG;
    const auto pos = bytes.find(tag);
    ASSERT_NE(pos, std::string::npos);
    const std::string other = "9" + tag.substr(tag.find(" OMPL ") + 7);
    bytes.replace(pos + tag.find(" OMPL ") + 6, other.size(), other);
    const std::string copy = ::testing::TempDir() + "ompl_aatsipp_plugin_of_another_ompl.so";
    std::ofstream(copy, std::ios::binary) << bytes;

    const std::string msg = loadError(copy);
    EXPECT_NE(msg.find("built against OMPL " + other), std::string::npos) << msg;
    EXPECT_NE(msg.find("the application uses OMPL " + plugin::omplVersionString(OMPL_VERSION_VALUE)), std::string::npos) << msg;
    EXPECT_NE(msg.find("not opened"), std::string::npos) << msg;
    EXPECT_EQ(::dlopen(copy.c_str(), RTLD_NOW | RTLD_NOLOAD), nullptr);

    // Without a tag it cannot be checked before opening: also refused.
    bytes.replace(pos, tag.size(), std::string(tag.size(), 'x'));
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_NE(loadError(copy).find("does not say which OMPL it was built against"), std::string::npos);
    std::filesystem::remove(copy);
}

TEST(PlannerPlugin, RefusesAnotherInterfaceVersionThroughTheCEntryPoint)
{
    void *handle = ::dlopen(kPlugin.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(handle, nullptr) << ::dlerror();
    const auto create = reinterpret_cast<plugin::CreateFunction>(::dlsym(handle, "ompl_planner_plugin_create"));
    const auto lastError = reinterpret_cast<plugin::LastErrorFunction>(::dlsym(handle, "ompl_planner_plugin_last_error"));
    ASSERT_NE(create, nullptr);
    ASSERT_NE(lastError, nullptr);
    EXPECT_EQ(create(plugin::kPluginAbiVersion + 1, OMPL_VERSION_VALUE), nullptr);
    EXPECT_NE(std::string(lastError()).find("interface version 2"), std::string::npos) << lastError();
    ::dlclose(handle);
}

TEST(PlannerPlugin, ExportsOnlyItsEntryPoints)
{
    void *handle = ::dlopen(kPlugin.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(handle, nullptr) << ::dlerror();
    for (const char *entry : {"ompl_planner_plugin_abi_version", "ompl_planner_plugin_ompl_version", "ompl_planner_plugin_create",
                              "ompl_planner_plugin_destroy", "ompl_planner_plugin_last_error", "ompl_planner_plugin_ompl_tag"})
        EXPECT_NE(::dlsym(handle, entry), nullptr) << entry;
    // ompl_aatsipp::defaultPlannerRegistry() and ompl_aatsipp::io::loadScenario(...) stay inside.
    EXPECT_EQ(::dlsym(handle, "_ZN12ompl_aatsipp22defaultPlannerRegistryEv"), nullptr);
    EXPECT_EQ(::dlsym(handle, "_ZN12ompl_aatsipp2io12loadScenarioERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKNS0_11LoadOptionsE"),
              nullptr);
    ::dlclose(handle);
}

TEST(PlannerPlugin, MissingFilesAndEntryPointsAreNamed)
{
    EXPECT_NE(loadError("/nonexistent/libplugin.so").find("cannot load planner plugin /nonexistent/libplugin.so"), std::string::npos);
    // libm is a shared library that names no OMPL: not opened. With a tag appended it is
    // opened, and has none of the entry points.
    void *libm = ::dlopen("libm.so.6", RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(libm, nullptr) << ::dlerror();
    Dl_info info{};
    ASSERT_NE(::dladdr(::dlsym(libm, "cos"), &info), 0);
    const std::string libmPath = info.dli_fname;
    ::dlclose(libm);
    EXPECT_NE(loadError(libmPath).find("does not say which OMPL it was built against"), std::string::npos) << libmPath;
    const std::string tagged = ::testing::TempDir() + "ompl_aatsipp_tagged_libm.so";
    {
        std::ifstream in(libmPath, std::ios::binary);
        std::ofstream out(tagged, std::ios::binary);
        out << in.rdbuf() << OMPL_PLANNER_PLUGIN_OMPL_TAG;
    }
    EXPECT_NE(loadError(tagged).find("has no entry point ompl_planner_plugin_abi_version"), std::string::npos);
    std::filesystem::remove(tagged);
}

TEST(PlannerPlugin, PlansAProblemItLoads)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const plugin::LoadedPlannerPlugin p(kPlugin);
    ompl::geometric::SimpleSetupPtr setup = p->loadProblem(std::string(OMPL_AATSIPP_DATA_DIR) + "/aa-sipp-m/all_in_one_example.xml");
    const auto configs = p->readPlannerConfigs(std::string(OMPL_AATSIPP_EXAMPLES_DIR) + "/planner_configs.yaml");
    ASSERT_EQ(configs.size(), 4u);
    ob::PlannerPtr planner = p->allocatePlanner(configs[1].type, setup->getSpaceInformation());
    planner->setName(configs[1].name);
    ASSERT_TRUE(planner->params().setParams(configs[1].params));
    setup->setPlanner(planner);
    ASSERT_EQ(setup->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(setup->getSolutionPath().getStateCount(), 2u);
    EXPECT_TRUE(setup->getSolutionPath().check());
    // SimpleSetup's simplifier on the plugin's problem: no crash, the arrival stays, the path stays correct.
    const auto arrival = [&] {
        const ompl::geometric::PathGeometric &path = setup->getSolutionPath();
        return path.getState(path.getStateCount() - 1)->as<ob::CompoundState>()->as<ob::TimeStateSpace::StateType>(1)->position;
    };
    const double before = arrival();
    setup->simplifySolution(1.0);
    EXPECT_DOUBLE_EQ(arrival(), before);
    EXPECT_TRUE(setup->getSolutionPath().check());
    std::string inflate;
    ASSERT_TRUE(planner->params().getParam("inflate", inflate));
    EXPECT_DOUBLE_EQ(std::stod(inflate), 0.2);
    EXPECT_THROW(p->allocatePlanner("geometric::Nope", setup->getSpaceInformation()), std::exception);
    EXPECT_THROW(p->loadProblem("/nonexistent.json"), std::exception);
    planner.reset();
    setup.reset();  // before the plugin closes
}

// The configurations' strings mean what they mean through the registry: the planner reads them.
TEST(PlannerPlugin, ConfigurationValuesAreReadByThePlanner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string path = testing::TempDir() + "plugin_bool_configs.yaml";
    std::ofstream(path) << "planner_configs:\n"
                           "  Spelled:\n    type: geometric::AATSIPP\n    any_angle: no\n    plan_for_turns: Off\n"
                           "  Unparsable:\n    type: geometric::AATSIPP\n    any_angle: maybe\n";
    const plugin::LoadedPlannerPlugin p(kPlugin);
    ompl::geometric::SimpleSetupPtr setup = p->loadProblem(std::string(OMPL_AATSIPP_DATA_DIR) + "/aa-sipp-m/all_in_one_example.xml");
    const auto configs = p->readPlannerConfigs(path);
    ASSERT_EQ(configs.size(), 2u);
    ob::PlannerPtr planner = p->allocatePlanner(configs[0].type, setup->getSpaceInformation());
    ASSERT_TRUE(planner->params().setParams(configs[0].params));
    EXPECT_EQ(planner->params()["any_angle"].getValue(), "0");
    EXPECT_EQ(planner->params()["plan_for_turns"].getValue(), "0");
    ob::PlannerPtr refused = p->allocatePlanner(configs[1].type, setup->getSpaceInformation());
    try
    {
        refused->params().setParams(configs[1].params);
        ADD_FAILURE() << "any_angle: maybe was accepted";
    }
    catch (const std::exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("any_angle = 'maybe' is not a boolean"), std::string::npos) << e.what();
    }
    EXPECT_EQ(refused->params()["any_angle"].getValue(), "1") << "a refused value must not be stored";
    planner.reset();
    refused.reset();
    setup.reset();  // before the plugin closes
}
