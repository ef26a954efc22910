// The ompl_aatsipp planner plugin: this project's planners, its planner_configs reader and its
// scenario files behind plugin/PlannerPlugin.h, for applications that load it with dlopen().
#include "plugin/PlannerPlugin.h"

#include <ompl/util/Exception.h>

#include "ompl_aatsipp/PlannerConfig.h"
#include "ompl_aatsipp/PlannerRegistry.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/Version.h"
#include "ompl_aatsipp/io/LoadScenario.h"

#define OMPL_AATSIPP_PLUGIN_EXPORT __attribute__((visibility("default")))

namespace
{
    using namespace ompl_aatsipp;
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    thread_local std::string lastError;

    class AATSIPPPlugin : public plugin::PlannerPlugin
    {
    public:
        std::string description() const override
        {
            return std::string("ompl_aatsipp ") + ompl_aatsipp::version() + " (OMPL " + plugin::omplVersionString(OMPL_VERSION_VALUE) + ")";
        }

        std::vector<std::string> plannerNames() const override { return defaultPlannerRegistry().names(); }

        ob::PlannerPtr allocatePlanner(const std::string &type, const ob::SpaceInformationPtr &si) const override
        {
            return defaultPlannerRegistry().allocate(type, si);
        }

        std::vector<plugin::NamedPlannerConfig> readPlannerConfigs(const std::string &path) const override
        {
            std::vector<plugin::NamedPlannerConfig> out;
            for (const PlannerConfig &c : ompl_aatsipp::readPlannerConfigs(path))
                out.push_back({c.name, c.type, c.params});
            return out;
        }

        og::SimpleSetupPtr loadProblem(const std::string &path) const override
        {
            return createSimpleSetup(std::make_shared<const Scenario>(io::loadScenario(path)));
        }
    };
}

extern "C"
{
    OMPL_AATSIPP_PLUGIN_EXPORT unsigned int ompl_planner_plugin_abi_version() { return plugin::kPluginAbiVersion; }

    OMPL_AATSIPP_PLUGIN_EXPORT unsigned int ompl_planner_plugin_ompl_version() { return OMPL_VERSION_VALUE; }

    OMPL_AATSIPP_PLUGIN_EXPORT extern const char ompl_planner_plugin_ompl_tag[];
    const char ompl_planner_plugin_ompl_tag[] = OMPL_PLANNER_PLUGIN_OMPL_TAG;

    OMPL_AATSIPP_PLUGIN_EXPORT plugin::PlannerPlugin *ompl_planner_plugin_create(unsigned int abiVersion, unsigned int omplVersionValue)
    {
        lastError.clear();
        if (abiVersion != plugin::kPluginAbiVersion)
        {
            lastError = "the application asks for plugin interface version " + std::to_string(abiVersion) + ", this plugin implements " +
                        std::to_string(plugin::kPluginAbiVersion);
            return nullptr;
        }
        // OMPL keeps its ABI within a minor version (libompl.so.<minor>): major.minor must match.
        if (omplVersionValue / 1000 != OMPL_VERSION_VALUE / 1000)
        {
            lastError = "the plugin was built against OMPL " + plugin::omplVersionString(OMPL_VERSION_VALUE) +
                        ", the application uses OMPL " + plugin::omplVersionString(omplVersionValue) + ": rebuild the plugin";
            return nullptr;
        }
        try
        {
            return new AATSIPPPlugin();
        }
        catch (const std::exception &e)
        {
            lastError = e.what();
            return nullptr;
        }
    }

    OMPL_AATSIPP_PLUGIN_EXPORT void ompl_planner_plugin_destroy(plugin::PlannerPlugin *p) { delete p; }

    OMPL_AATSIPP_PLUGIN_EXPORT const char *ompl_planner_plugin_last_error() { return lastError.c_str(); }
}
