#ifndef OMPL_AATSIPP_PLUGIN_PLANNER_PLUGIN_H
#define OMPL_AATSIPP_PLUGIN_PLANNER_PLUGIN_H

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <cstdio>
#include <fstream>
#include <iterator>

#include <dlfcn.h>

#include <ompl/base/Planner.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>

/**
 * @file
 * What an OMPL application needs to use a planner plugin: the interface the plugin implements
 * and its C entry points, with a small loader. Depends on OMPL's headers only, so an
 * application includes this file and never sees the planner's own headers or libraries.
 *
 * A plugin is a shared library that exports, with C linkage:
 * - `unsigned int ompl_planner_plugin_abi_version()`: the kPluginAbiVersion it implements;
 * - `unsigned int ompl_planner_plugin_ompl_version()`: the OMPL_VERSION_VALUE it was built against;
 * - `PlannerPlugin *ompl_planner_plugin_create(unsigned int abi, unsigned int omplVersion)`:
 *   the plugin, or null when `abi` or the major.minor of `omplVersion` differs from its own
 *   (then `ompl_planner_plugin_last_error()` says why);
 * - `void ompl_planner_plugin_destroy(PlannerPlugin *)`;
 * - `const char *ompl_planner_plugin_last_error()`;
 * - `const char ompl_planner_plugin_ompl_tag[]`: OMPL_PLANNER_PLUGIN_OMPL_TAG, the OMPL version as
 *   text that a loader reads from the file before opening it (pluginOmplVersion()).
 *
 * The library must stay loaded while anything it allocated (planners, problems) is alive: keep
 * the LoadedPlannerPlugin until then.
 */
#define OMPL_AATSIPP_PLUGIN_STRINGIFY_(x) #x
#define OMPL_AATSIPP_PLUGIN_STRINGIFY(x) OMPL_AATSIPP_PLUGIN_STRINGIFY_(x)
/** @brief The OMPL version a plugin was compiled against, as it stands in the plugin's file. */
#define OMPL_PLANNER_PLUGIN_OMPL_TAG                                                                                       \
    "ompl_planner_plugin built against OMPL " OMPL_AATSIPP_PLUGIN_STRINGIFY(OMPL_MAJOR_VERSION) "." OMPL_AATSIPP_PLUGIN_STRINGIFY( \
        OMPL_MINOR_VERSION) "." OMPL_AATSIPP_PLUGIN_STRINGIFY(OMPL_PATCH_VERSION)

namespace ompl_aatsipp::plugin
{
    /** @brief Version of this interface; a plugin built for another one refuses to load. */
    inline constexpr unsigned int kPluginAbiVersion = 1;

    /** @brief One named configuration read by the plugin: a planner type and parameters as OMPL's ParamSet takes them. */
    struct NamedPlannerConfig
    {
        std::string name;  ///< the configuration's name, e.g. "AATSIPPkConfigDefault"
        std::string type;  ///< a name from PlannerPlugin::plannerNames(), e.g. "geometric::AATSIPP"
        std::map<std::string, std::string> params;  ///< for `planner->params().setParams(params)`
    };

    /** @brief What a planner plugin offers an application. Every method may throw (ompl::Exception or std::exception). */
    class PlannerPlugin
    {
    public:
        virtual ~PlannerPlugin() = default;
        /** @brief Name and version of the plugin, e.g. "ompl_aatsipp 0.1.0 (OMPL 1.5.2)". */
        virtual std::string description() const = 0;
        /** @brief The planner types allocatePlanner() knows, e.g. "geometric::AATSIPP". */
        virtual std::vector<std::string> plannerNames() const = 0;
        /** @brief A new planner of `type` on `si`; throws for an unknown type. */
        virtual ompl::base::PlannerPtr allocatePlanner(const std::string &type, const ompl::base::SpaceInformationPtr &si) const = 0;
        /**
         * @brief The named configurations of a file (MoveIt's planner_configs layout), in file
         * order, their values as written: the planners read them (`any_angle: no` is false, a
         * value that does not parse makes setParams() throw), so they mean the same here as
         * through the planner registry.
         */
        virtual std::vector<NamedPlannerConfig> readPlannerConfigs(const std::string &path) const = 0;
        /**
         * @brief A SimpleSetup for a problem file the plugin understands, with its space
         * information, start, goal and optimization objective set and no planner yet; solve() and
         * simplifySolution() work on it as on any SimpleSetup.
         */
        virtual ompl::geometric::SimpleSetupPtr loadProblem(const std::string &path) const = 0;
    };

    /** @brief Signature of `ompl_planner_plugin_create`. */
    using CreateFunction = PlannerPlugin *(*)(unsigned int abiVersion, unsigned int omplVersionValue);
    /** @brief Signature of `ompl_planner_plugin_destroy`. */
    using DestroyFunction = void (*)(PlannerPlugin *plugin);
    /** @brief Signature of `ompl_planner_plugin_abi_version` and `ompl_planner_plugin_ompl_version`. */
    using VersionFunction = unsigned int (*)();
    /** @brief Signature of `ompl_planner_plugin_last_error`. */
    using LastErrorFunction = const char *(*)();

    /** @brief "major.minor.patch" of an OMPL_VERSION_VALUE (major * 1000000 + minor * 1000 + patch). */
    inline std::string omplVersionString(unsigned int value)
    {
        return std::to_string(value / 1000000) + "." + std::to_string(value / 1000 % 1000) + "." + std::to_string(value % 1000);
    }

    /**
     * @brief The OMPL_VERSION_VALUE the plugin file at `path` was built against, read from its
     * OMPL_PLANNER_PLUGIN_OMPL_TAG without loading it; 0 when the file has no tag. Throws
     * std::runtime_error when the file cannot be read (a plugin is named by its path, not
     * searched for as dlopen() searches a bare library name).
     */
    inline unsigned int pluginOmplVersion(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw std::runtime_error("cannot load planner plugin " + path + ": no readable file at this path");
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string tag = "ompl_planner_plugin built against OMPL ";
        for (auto pos = bytes.find(tag); pos != std::string::npos; pos = bytes.find(tag, pos + 1))
        {
            unsigned int major = 0, minor = 0, patch = 0;
            if (std::sscanf(bytes.c_str() + pos + tag.size(), "%3u.%3u.%3u", &major, &minor, &patch) == 3)
                return major * 1000000 + minor * 1000 + patch;
        }
        return 0;
    }

    /** @brief A plugin library opened with dlopen() and the plugin it created; closes both in the right order. */
    class LoadedPlannerPlugin
    {
    public:
        /**
         * @brief Checks the OMPL version the plugin at `path` was built against (major.minor must
         * equal this application's OMPL_VERSION_VALUE's) before it opens the file, so that a
         * plugin of another OMPL never brings a second OMPL library into the process; then opens
         * it, checks the interface version and creates the plugin. Throws std::runtime_error
         * naming the path and the reason.
         */
        explicit LoadedPlannerPlugin(const std::string &path, unsigned int omplVersionValue = OMPL_VERSION_VALUE)
        {
            const unsigned int built = pluginOmplVersion(path);
            if (built == 0)
                throw std::runtime_error("planner plugin " + path +
                                         " does not say which OMPL it was built against (no ompl_planner_plugin_ompl_tag): not opened");
            if (built / 1000 != omplVersionValue / 1000)
                throw std::runtime_error("planner plugin " + path + " refused to load: the plugin was built against OMPL " +
                                         omplVersionString(built) + ", the application uses OMPL " + omplVersionString(omplVersionValue) +
                                         ": rebuild the plugin (not opened, so that one process never holds two OMPLs)");
            handle_ = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle_)
                throw std::runtime_error("cannot load planner plugin " + path + ": " + ::dlerror());
            try
            {
                const auto abi = symbol<VersionFunction>(path, "ompl_planner_plugin_abi_version");
                const auto ompl = symbol<VersionFunction>(path, "ompl_planner_plugin_ompl_version");
                const auto create = symbol<CreateFunction>(path, "ompl_planner_plugin_create");
                const auto lastError = symbol<LastErrorFunction>(path, "ompl_planner_plugin_last_error");
                destroy_ = symbol<DestroyFunction>(path, "ompl_planner_plugin_destroy");
                if (abi() != kPluginAbiVersion)
                    throw std::runtime_error("planner plugin " + path + " implements interface version " + std::to_string(abi()) +
                                             ", this application version " + std::to_string(kPluginAbiVersion));
                omplVersion_ = ompl();
                plugin_ = create(kPluginAbiVersion, omplVersionValue);
                if (!plugin_)
                    throw std::runtime_error("planner plugin " + path + " refused to load: " + lastError());
            }
            catch (...)
            {
                ::dlclose(handle_);
                throw;
            }
        }
        ~LoadedPlannerPlugin()
        {
            if (plugin_)
                destroy_(plugin_);
            ::dlclose(handle_);
        }
        LoadedPlannerPlugin(const LoadedPlannerPlugin &) = delete;
        LoadedPlannerPlugin &operator=(const LoadedPlannerPlugin &) = delete;

        /** @brief The plugin; valid while this object lives. */
        PlannerPlugin &operator*() const { return *plugin_; }
        PlannerPlugin *operator->() const { return plugin_; }
        /** @brief The OMPL_VERSION_VALUE the plugin was built against. */
        unsigned int omplVersion() const { return omplVersion_; }

    private:
        template <typename F>
        F symbol(const std::string &path, const char *name) const
        {
            void *s = ::dlsym(handle_, name);
            if (!s)
                throw std::runtime_error("planner plugin " + path + " has no entry point " + name);
            return reinterpret_cast<F>(s);
        }

        void *handle_ = nullptr;
        PlannerPlugin *plugin_ = nullptr;
        DestroyFunction destroy_ = nullptr;
        unsigned int omplVersion_ = 0;
    };
}

extern "C"
{
    /** @brief The kPluginAbiVersion the plugin implements. */
    unsigned int ompl_planner_plugin_abi_version();
    /** @brief The OMPL_VERSION_VALUE the plugin was built against. */
    unsigned int ompl_planner_plugin_ompl_version();
    /** @brief The plugin, or null when `abiVersion` or OMPL's major.minor of `omplVersionValue` is not the plugin's. */
    ompl_aatsipp::plugin::PlannerPlugin *ompl_planner_plugin_create(unsigned int abiVersion, unsigned int omplVersionValue);
    /** @brief Deletes a plugin made by ompl_planner_plugin_create(). */
    void ompl_planner_plugin_destroy(ompl_aatsipp::plugin::PlannerPlugin *plugin);
    /** @brief Why the last ompl_planner_plugin_create() returned null (empty when it did not). */
    const char *ompl_planner_plugin_last_error();
    /** @brief OMPL_PLANNER_PLUGIN_OMPL_TAG as the plugin was compiled. */
    extern const char ompl_planner_plugin_ompl_tag[];
}

#endif
