#include "ompl_aatsipp/ParamParsing.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <memory>

#include <ompl/util/Exception.h>
#include <ompl/util/String.h>

namespace ompl_aatsipp
{
    namespace
    {
        std::string trimmed(const std::string &s)
        {
            const auto blank = [](unsigned char c) { return std::isspace(c) != 0; };
            const auto b = std::find_if_not(s.begin(), s.end(), blank);
            const auto e = std::find_if_not(s.rbegin(), s.rend(), blank).base();
            return b < e ? std::string(b, e) : std::string();
        }

        template <typename T>
        struct Kind;
        template <>
        struct Kind<bool>
        {
            static constexpr const char *what = "a boolean (1/0, true/false, yes/no, on/off)";
            static std::optional<bool> parse(const std::string &v) { return parseBoolParam(v); }
            static std::string str(bool v) { return v ? "1" : "0"; }
        };
        template <>
        struct Kind<double>
        {
            static constexpr const char *what = "a number";
            static std::optional<double> parse(const std::string &v) { return parseRealParam(v); }
            static std::string str(double v) { return ompl::toString(v); }  // as OMPL's SpecificParam<double> prints it
        };
        template <>
        struct Kind<long>
        {
            static constexpr const char *what = "an integer";
            static std::optional<long> parse(const std::string &v) { return parseIntegerParam(v); }
            static std::string str(long v) { return std::to_string(v); }
        };
    }

    std::optional<bool> parseBoolParam(const std::string &value)
    {
        std::string v = trimmed(value);
        std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (v == "1" || v == "true" || v == "yes" || v == "on")
            return true;
        if (v == "0" || v == "false" || v == "no" || v == "off")
            return false;
        return std::nullopt;
    }

    std::optional<double> parseRealParam(const std::string &value)
    {
        const std::string v = trimmed(value);
        if (v.empty())
            return std::nullopt;
        char *end = nullptr;
        errno = 0;
        const double d = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size() || errno == ERANGE)
            return std::nullopt;
        return d;
    }

    std::optional<long> parseIntegerParam(const std::string &value)
    {
        const std::string v = trimmed(value);
        if (v.empty())
            return std::nullopt;
        char *end = nullptr;
        errno = 0;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (end != v.c_str() + v.size() || errno == ERANGE)
            return std::nullopt;
        return n;
    }

    template <typename T>
    StrictParam<T>::StrictParam(std::string owner, const std::string &name, std::function<void(T)> setter,
                                std::function<T()> getter)
      : ompl::base::GenericParam(name), owner_(std::move(owner)), setter_(std::move(setter)), getter_(std::move(getter))
    {
    }

    template <typename T>
    bool StrictParam<T>::setValue(const std::string &value)
    {
        const std::optional<T> v = Kind<T>::parse(value);
        if (!v)
            throw ompl::Exception(owner_ + ": parameter " + name_ + " = '" + value + "' is not " + Kind<T>::what);
        setter_(*v);
        return true;
    }

    template <typename T>
    std::string StrictParam<T>::getValue() const
    {
        return getter_ ? Kind<T>::str(getter_()) : "";
    }

    template <typename T>
    void declareStrictParam(ompl::base::ParamSet &params, const std::string &owner, const std::string &name,
                            std::function<void(T)> setter, std::function<T()> getter, const std::string &rangeSuggestion)
    {
        auto p = std::make_shared<StrictParam<T>>(owner, name, std::move(setter), std::move(getter));
        p->setRangeSuggestion(rangeSuggestion);
        params.add(p);
    }

    template class StrictParam<bool>;
    template class StrictParam<double>;
    template class StrictParam<long>;
    template void declareStrictParam<bool>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                           std::function<void(bool)>, std::function<bool()>, const std::string &);
    template void declareStrictParam<double>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                             std::function<void(double)>, std::function<double()>, const std::string &);
    template void declareStrictParam<long>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                           std::function<void(long)>, std::function<long()>, const std::string &);
}
