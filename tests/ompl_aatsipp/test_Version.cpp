// The generated Version.h and the library's version() tell the same version, project()'s.
#include <string>

#include <gtest/gtest.h>

#include "ompl_aatsipp/Version.h"

TEST(Version, HeaderMacrosAgreeWithTheLibrary)
{
    EXPECT_STREQ(ompl_aatsipp::version(), OMPL_AATSIPP_VERSION_STRING);
    EXPECT_EQ(ompl_aatsipp::versionValue(), static_cast<unsigned int>(OMPL_AATSIPP_VERSION_VALUE));
}

TEST(Version, StringAndValueAreMadeOfTheParts)
{
    EXPECT_EQ(std::to_string(OMPL_AATSIPP_VERSION_MAJOR) + "." + std::to_string(OMPL_AATSIPP_VERSION_MINOR) + "." +
                  std::to_string(OMPL_AATSIPP_VERSION_PATCH),
              OMPL_AATSIPP_VERSION_STRING);
    EXPECT_EQ(OMPL_AATSIPP_VERSION_VALUE, OMPL_AATSIPP_VERSION_MAJOR * 1000000 + OMPL_AATSIPP_VERSION_MINOR * 1000 + OMPL_AATSIPP_VERSION_PATCH);
}

TEST(Version, IsTheProjectVersion)
{
    EXPECT_STREQ(ompl_aatsipp::version(), OMPL_AATSIPP_PROJECT_VERSION);
}
