#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "online/Disturbance.h"

using namespace ompl_aatsipp::online;

namespace
{
    std::string refusal(const std::string &text)
    {
        try
        {
            parseDisturbance(text);
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "accepted";
    }
}

TEST(OnlineDisturbance, ReadsEveryNameAndValue)
{
    EXPECT_EQ(parseDisturbance("none").kind, DisturbanceKind::None);
    EXPECT_EQ(parseDisturbance("executed").kind, DisturbanceKind::Executed);
    const Disturbance d = parseDisturbance("delay:1.5");
    EXPECT_EQ(d.kind, DisturbanceKind::Delay);
    EXPECT_DOUBLE_EQ(d.value, 1.5);
    EXPECT_DOUBLE_EQ(parseDisturbance("speed:0.2").value, 0.2);
    EXPECT_EQ(parseDisturbance("noise:0.05").kind, DisturbanceKind::Noise);
    EXPECT_DOUBLE_EQ(parseDisturbance("noise:0.05").value, 0.05);
    EXPECT_DOUBLE_EQ(parseDisturbance("delay:0").value, 0.0);
}

TEST(OnlineDisturbance, SpellingReadsBack)
{
    for (const std::string text : {"none", "executed", "delay:1", "speed:0.2", "noise:0.05"})
        EXPECT_EQ(parseDisturbance(text).str(), text);
}

TEST(OnlineDisturbance, RefusesBadInputByMessage)
{
    EXPECT_EQ(refusal("wind:2"), "disturbance 'wind:2': unknown name 'wind' (known: none, executed, delay, speed, noise)");
    EXPECT_EQ(refusal(""), "disturbance '': unknown name '' (known: none, executed, delay, speed, noise)");
    EXPECT_EQ(refusal("delay"), "disturbance 'delay': delay needs a value, delay:VALUE (seconds)");
    EXPECT_EQ(refusal("speed:"), "disturbance 'speed:': speed needs a value, speed:VALUE (a relative factor)");
    EXPECT_EQ(refusal("noise:abc"), "disturbance 'noise:abc': value 'abc' is not a number");
    EXPECT_EQ(refusal("delay:1s"), "disturbance 'delay:1s': value '1s' is not a number");
    EXPECT_EQ(refusal("delay:nan"), "disturbance 'delay:nan': value 'nan' is not finite");
    EXPECT_EQ(refusal("delay:inf"), "disturbance 'delay:inf': value 'inf' is not finite");
    EXPECT_EQ(refusal("delay:-1"), "disturbance 'delay:-1': value -1 is negative; give seconds >= 0");
    EXPECT_EQ(refusal("speed:1"), "disturbance 'speed:1': value 1 must be below 1 (progress scaled by 1 +- value)");
    EXPECT_EQ(refusal("executed:1"), "disturbance 'executed:1': executed takes no value");
}
