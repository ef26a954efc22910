#ifndef OMPL_AATSIPP_CONTROL_SRC_REQUIRE_H
#define OMPL_AATSIPP_CONTROL_SRC_REQUIRE_H

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

// Private to the library's sources: one wording for every range check, so messages read alike
// ("TrackerParams.aMax must be > 0, got -1") and NaN is refused by every test (comparisons with
// NaN are false).
namespace ompl_aatsipp::control::detail
{
    inline std::string formatNumber(double value)
    {
        std::ostringstream out;
        out.precision(17);
        out << value;
        return out.str();
    }

    [[noreturn]] inline void fail(const std::string &field, const std::string &what, double value)
    {
        throw std::invalid_argument(field + " must be " + what + ", got " + formatNumber(value));
    }

    inline void requireFinite(const std::string &field, double value)
    {
        if (!std::isfinite(value))
            fail(field, "finite", value);
    }

    inline void requireAbove(const std::string &field, double value, double limit)
    {
        if (!(value > limit))
            fail(field, "> " + formatNumber(limit), value);
        requireFinite(field, value);
    }

    inline void requireAtLeast(const std::string &field, double value, double limit)
    {
        if (!(value >= limit))
            fail(field, ">= " + formatNumber(limit), value);
        requireFinite(field, value);
    }

    inline void requireBelow(const std::string &field, double value, double limit, const std::string &why)
    {
        if (!(value < limit))
            fail(field, "< " + formatNumber(limit) + why, value);
        requireFinite(field, value);
    }
}

#endif
