#include "ompl_aatsipp/Version.h"

namespace ompl_aatsipp
{
    const char *version() { return OMPL_AATSIPP_VERSION_STRING; }

    unsigned int versionValue() { return OMPL_AATSIPP_VERSION_VALUE; }
}
