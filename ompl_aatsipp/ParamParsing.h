#ifndef OMPL_AATSIPP_PARAM_PARSING_H
#define OMPL_AATSIPP_PARAM_PARSING_H

#include <functional>
#include <optional>
#include <string>

#include <ompl/base/GenericParam.h>

/**
 * @file
 * The one reading of parameter strings that this project's planners and state space use, so
 * that a value means the same through `params().setParam()`, `params().setParams()`, the
 * PlannerRegistry and the planner plugin. OMPL's own SpecificParam<bool> reads every string but
 * "0" and "false" as true (so "no" switches a flag on) and its numbers accept trailing text
 * ("0.2m" reads as 0.2); these parameters refuse both.
 */
namespace ompl_aatsipp
{
    /** @brief true for 1/true/yes/on, false for 0/false/no/off (any case); empty for anything else. */
    std::optional<bool> parseBoolParam(const std::string &value);
    /** @brief The whole string as a number (surrounding blanks allowed); empty when it is not one. */
    std::optional<double> parseRealParam(const std::string &value);
    /** @brief The whole string as a decimal integer (surrounding blanks allowed); empty when it is not one or does not fit. */
    std::optional<long> parseIntegerParam(const std::string &value);

    /**
     * @brief A parameter whose string is read by the functions above. setValue() throws
     * ompl::Exception naming `owner`, the parameter and the value when the string does not parse
     * (and whatever the setter throws for a value it refuses); it never stores a default.
     * getValue() gives "0"/"1" for booleans and the number otherwise, as OMPL's parameters do.
     */
    template <typename T>
    class StrictParam : public ompl::base::GenericParam
    {
    public:
        StrictParam(std::string owner, const std::string &name, std::function<void(T)> setter, std::function<T()> getter);
        bool setValue(const std::string &value) override;
        std::string getValue() const override;

    private:
        std::string owner_;
        std::function<void(T)> setter_;
        std::function<T()> getter_;
    };

    /** @brief Declares a StrictParam<T> (T = bool, double or long) in `params` with a range suggestion. */
    template <typename T>
    void declareStrictParam(ompl::base::ParamSet &params, const std::string &owner, const std::string &name,
                            std::function<void(T)> setter, std::function<T()> getter, const std::string &rangeSuggestion);

    extern template class StrictParam<bool>;
    extern template class StrictParam<double>;
    extern template class StrictParam<long>;
    extern template void declareStrictParam<bool>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                                  std::function<void(bool)>, std::function<bool()>, const std::string &);
    extern template void declareStrictParam<double>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                                    std::function<void(double)>, std::function<double()>, const std::string &);
    extern template void declareStrictParam<long>(ompl::base::ParamSet &, const std::string &, const std::string &,
                                                  std::function<void(long)>, std::function<long()>, const std::string &);
}

#endif
