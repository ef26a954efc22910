#ifndef OMPL_AATSIPP_DETAIL_OMPL_COMPAT_H
#define OMPL_AATSIPP_DETAIL_OMPL_COMPAT_H

#include <cstddef>
#include <string>

#include <ompl/base/PlannerStatus.h>
#include <ompl/config.h>

// What differs between the OMPL versions ompl_aatsipp supports (1.5 to 2.x), in one place. The
// rest of the code is the same for all of them (docs/ompl-versions.md).
namespace ompl_aatsipp::detail
{
    /** OMPL 1.6 added ompl::base::SpaceTimeStateSpace (with the ST-RRT* planner); OMPL 1.5 has none. */
    inline constexpr bool kOmplHasSpaceTimeStateSpace = OMPL_VERSION_VALUE >= 1006000;

    /**
     * "major.minor.patch" of the OMPL compiled against. Debian's OMPL 1.5.2 defines OMPL_VERSION
     * as "", later releases as the version; the numeric macros are right in all of them.
     */
    inline std::string omplVersionString()
    {
        return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION);
    }

    /**
     * The status enumerator's name. PlannerStatus::asString() says "Unknown status" for ABORT
     * (and for INFEASIBLE, which releases after 1.5 add after ABORT); the names tell them apart.
     */
    inline const char *plannerStatusName(ompl::base::PlannerStatus s)
    {
        static const char *names[] = {"UNKNOWN", "INVALID_START",        "INVALID_GOAL", "UNRECOGNIZED_GOAL_TYPE", "TIMEOUT",
                                      "APPROXIMATE_SOLUTION", "EXACT_SOLUTION", "CRASH",        "ABORT",                  "INFEASIBLE"};
        static_assert(sizeof names / sizeof names[0] >= ompl::base::PlannerStatus::TYPE_COUNT, "a PlannerStatus without a name");
        const auto k = static_cast<std::size_t>(ompl::base::PlannerStatus::StatusType(s));
        return k < ompl::base::PlannerStatus::TYPE_COUNT ? names[k] : "?";
    }
}

#endif
