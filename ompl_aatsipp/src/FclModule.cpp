// Opens libompl_aatsipp_fcl.so (FclBroadphase.h) for FclValidityChecker, once per process.

#include "FclBroadphase.h"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <unistd.h>

namespace ompl_aatsipp::detail
{
    namespace
    {
        constexpr const char *kModuleFile = "libompl_aatsipp_fcl.so";

        std::string folderOf(const std::string &path)
        {
            const std::size_t slash = path.rfind('/');
            return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
        }
    }

    FclModule openFclModule(const std::vector<std::string> &candidates)
    {
        std::string tried;
        const auto refuse = [&](const std::string &path, const std::string &why) {
            tried += "\n  " + path + ": " + why;
        };
        for (const std::string &path : candidates)
        {
            if (path.empty())
                continue;
            if (::access(path.c_str(), R_OK) != 0)
            {
                refuse(path, "no such readable file");
                continue;
            }
            // Never closed: the broadphases made by it live as long as their checkers, which
            // may be destroyed at exit in any order.
            void *handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (!handle)
            {
                const char *e = ::dlerror();
                refuse(path, e ? e : "dlopen failed");
                continue;
            }
            const auto abi = reinterpret_cast<FclModuleAbiFn>(::dlsym(handle, kFclModuleAbiSymbol));
            const auto make = reinterpret_cast<FclBroadphaseFn>(::dlsym(handle, kFclBroadphaseSymbol));
            if (!abi || !make)
            {
                refuse(path, std::string("not the module: it has no ") + (abi ? kFclBroadphaseSymbol : kFclModuleAbiSymbol));
                ::dlclose(handle);
                continue;
            }
            if (abi() != kFclModuleAbi)
            {
                refuse(path, "built for interface version " + std::to_string(abi()) + ", this library needs " +
                                 std::to_string(kFclModuleAbi));
                ::dlclose(handle);
                continue;
            }
            return {path, make};
        }
        throw std::runtime_error(std::string("cannot open FCL's module ") + kModuleFile +
                                 " (set OMPL_AATSIPP_FCL_MODULE to its path); tried:" + (tried.empty() ? " nothing" : tried));
    }

    std::vector<std::string> fclModuleCandidates()
    {
        if (const char *env = std::getenv("OMPL_AATSIPP_FCL_MODULE"); env && *env)
            return {env};
        std::vector<std::string> out;
        // Beside the shared library or executable this code is in: an installed plugin or
        // shared library finds the module where it was installed, even if the prefix moved.
        Dl_info info;
        if (::dladdr(reinterpret_cast<void *>(&fclModuleCandidates), &info) && info.dli_fname && *info.dli_fname)
        {
            const std::string dir = folderOf(info.dli_fname);
            out.push_back(dir + "/" + kModuleFile);
            out.push_back(dir + "/ompl_aatsipp/" + kModuleFile);
        }
        out.emplace_back(OMPL_AATSIPP_FCL_MODULE_BUILD);
        out.emplace_back(OMPL_AATSIPP_FCL_MODULE_INSTALL);
        return out;
    }

    std::unique_ptr<const BlockedCellsBroadphase> makeBlockedCellsBroadphase(const std::vector<AxisBox> &boxes, double thickness)
    {
        // Opened once per process; a failure is remembered, so every checker reports the same.
        static const FclModule module = [] {
            try
            {
                return openFclModule(fclModuleCandidates());
            }
            catch (const std::runtime_error &e)
            {
                FclModule failed;
                failed.path = e.what();
                return failed;
            }
        }();
        if (!module.make)
            throw std::runtime_error(module.path);
        std::string error;
        std::unique_ptr<const BlockedCellsBroadphase> out(module.make(boxes.data(), boxes.size(), thickness, &error));
        if (!out)
            throw std::runtime_error("FCL's broadphase over " + std::to_string(boxes.size()) + " boxes failed: " + error);
        return out;
    }
}
