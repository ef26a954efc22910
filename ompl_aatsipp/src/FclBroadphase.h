#ifndef OMPL_AATSIPP_SRC_FCL_BROADPHASE_H
#define OMPL_AATSIPP_SRC_FCL_BROADPHASE_H

// Private to the library (not installed): the blocked cells as FCL boxes in a broadphase
// manager, the static half of FclValidityChecker. It lives in a module of its own,
// libompl_aatsipp_fcl.so (src/FclBroadphase.cpp, the only code that includes FCL), which the
// checker opens the first time it asks about the blocked cells. A process that never does
// (`aatsipp plan`: the search and the verifier have their own geometry) never loads FCL, whose
// relocations cost a few milliseconds at every start. The module sees nothing but this header.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace ompl_aatsipp::detail
{
    /** A box [x0, x1] x [y0, y1] (m) of blocked cells. */
    struct AxisBox
    {
        double x0, y0, x1, y1;
    };

    /** The blocked cells' boxes for a disk at z = 0. */
    class BlockedCellsBroadphase
    {
    public:
        virtual ~BlockedCellsBroadphase() = default;
        /** Whether a disk of radius r centred at (x, y) overlaps a box (FCL's collide). */
        virtual bool overlaps(double x, double y, double r) const = 0;
        /** Distance from the disk's boundary to the nearest box; minus the deepest penetration when they overlap. */
        virtual double clearance(double x, double y, double r) const = 0;
    };

    /** Bumped whenever this header changes: a module built from another version is refused. */
    constexpr int kFclModuleAbi = 1;

    /** The module's entry points, found by name with dlsym. */
    using FclModuleAbiFn = int (*)();
    using FclBroadphaseFn = BlockedCellsBroadphase *(*)(const AxisBox *boxes, std::size_t count, double thickness,
                                                        std::string *error);
    constexpr const char *kFclModuleAbiSymbol = "ompl_aatsipp_fcl_abi";
    constexpr const char *kFclBroadphaseSymbol = "ompl_aatsipp_fcl_broadphase";

    /** An opened module's broadphase constructor. */
    struct FclModule
    {
        std::string path;
        FclBroadphaseFn make = nullptr;
    };

    /**
     * Opens the first of `candidates` (paths) that is the module of this version; throws
     * std::runtime_error naming every path tried and why each was refused.
     */
    FclModule openFclModule(const std::vector<std::string> &candidates);

    /**
     * Where the module is looked for, in order: only $OMPL_AATSIPP_FCL_MODULE when it is set;
     * otherwise beside the binary that holds this library (and in its ompl_aatsipp/ folder), the
     * build tree's module, and the installed one.
     */
    std::vector<std::string> fclModuleCandidates();

    /** The boxes in a broadphase, from the module opened once per process; throws std::runtime_error when it cannot be opened. */
    std::unique_ptr<const BlockedCellsBroadphase> makeBlockedCellsBroadphase(const std::vector<AxisBox> &boxes,
                                                                             double thickness);
}

#endif
