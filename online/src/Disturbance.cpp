#include "online/Disturbance.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ompl_aatsipp::online
{
    namespace
    {
        std::string number(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        [[noreturn]] void refuse(const std::string &text, const std::string &why)
        {
            throw std::invalid_argument("disturbance '" + text + "': " + why);
        }
    }

    const std::vector<std::string> &disturbanceNames()
    {
        static const std::vector<std::string> names = {"none", "executed", "delay", "speed", "noise"};
        return names;
    }

    std::string Disturbance::str() const
    {
        switch (kind)
        {
            case DisturbanceKind::None:
                return "none";
            case DisturbanceKind::Executed:
                return "executed";
            case DisturbanceKind::Delay:
                return "delay:" + number(value);
            case DisturbanceKind::Speed:
                return "speed:" + number(value);
            case DisturbanceKind::Noise:
                return "noise:" + number(value);
        }
        return "none";
    }

    Disturbance parseDisturbance(const std::string &text)
    {
        const std::size_t colon = text.find(':');
        const std::string name = text.substr(0, colon);
        const bool hasValue = colon != std::string::npos;
        const std::string valueText = hasValue ? text.substr(colon + 1) : std::string();

        Disturbance d;
        if (name == "none" || name == "executed")
        {
            if (hasValue)
                refuse(text, name + " takes no value");
            d.kind = name == "none" ? DisturbanceKind::None : DisturbanceKind::Executed;
            return d;
        }
        if (name == "delay")
            d.kind = DisturbanceKind::Delay;
        else if (name == "speed")
            d.kind = DisturbanceKind::Speed;
        else if (name == "noise")
            d.kind = DisturbanceKind::Noise;
        else
        {
            std::string known;
            for (const std::string &n : disturbanceNames())
                known += (known.empty() ? "" : ", ") + n;
            refuse(text, "unknown name '" + name + "' (known: " + known + ")");
        }
        const std::string unit = d.kind == DisturbanceKind::Delay ? "seconds" : d.kind == DisturbanceKind::Speed ? "a relative factor" : "metres";
        if (!hasValue || valueText.empty())
            refuse(text, name + " needs a value, " + name + ":VALUE (" + unit + ")");
        char *end = nullptr;
        const double v = std::strtod(valueText.c_str(), &end);
        if (end == valueText.c_str() || *end != '\0')
            refuse(text, "value '" + valueText + "' is not a number");
        if (!std::isfinite(v))
            refuse(text, "value '" + valueText + "' is not finite");
        if (v < 0.0)
            refuse(text, "value " + valueText + " is negative; give " + unit + " >= 0");
        if (d.kind == DisturbanceKind::Speed && v >= 1.0)
            refuse(text, "value " + valueText + " must be below 1 (progress scaled by 1 +- value)");
        d.value = v;
        return d;
    }
}
