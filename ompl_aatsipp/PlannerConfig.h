#ifndef OMPL_AATSIPP_PLANNER_CONFIG_H
#define OMPL_AATSIPP_PLANNER_CONFIG_H

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

/**
 * @file
 * Named planner configurations in MoveIt's `planner_configs` style (the block of
 * ompl_planning.yaml), so one file configures this project and a MoveIt set-up alike:
 *
 *     planner_configs:
 *       AATSIPPkConfigDefault:
 *         type: geometric::AATSIPP
 *       AATSIPPkConfigInflated:
 *         type: geometric::AATSIPP
 *         inflate: 0.2       # m, the paper's delta
 *
 * The layout and the rules are in docs/selecting-by-name.md.
 */
namespace ompl_aatsipp
{
    /** @brief Thrown when a configuration file cannot be read or breaks the layout; the message is "file:line: detail". */
    class PlannerConfigError : public std::invalid_argument
    {
    public:
        PlannerConfigError(std::string file, int line, const std::string &detail);
        /** @brief The file as it was named to the reader. */
        const std::string &file() const { return file_; }
        /** @brief 1-based line, 0 when the whole file is meant. */
        int line() const { return line_; }

    private:
        std::string file_;
        int line_;
    };

    /** @brief One named configuration: a planner type and its parameters as strings, as OMPL's ParamSet takes them. */
    struct PlannerConfig
    {
        std::string name;  ///< the configuration's key, e.g. "AATSIPPkConfigDefault"; becomes the planner's name
        std::string type;  ///< registry name, e.g. "geometric::AATSIPP"
        std::map<std::string, std::string> params;  ///< every other key, its scalar as written
        int line = 0;      ///< 1-based line of the configuration's key; 0 when not read from a file
    };

    /**
     * @brief Parses the `planner_configs` mapping of a YAML document; other top-level keys (MoveIt's
     * per-group sections) are ignored. Each configuration must be a mapping of scalars with a
     * non-empty `type`. Configurations come back in file order. Throws PlannerConfigError
     * (naming `sourceName`, the line, the configuration and the key) on bad YAML, a missing or
     * non-mapping `planner_configs`, a missing `type`, a duplicate name, or a value that is
     * null, a list or a mapping.
     */
    std::vector<PlannerConfig> parsePlannerConfigs(const std::string &yaml, const std::string &sourceName);
    /** @brief Reads a file; see parsePlannerConfigs(). */
    std::vector<PlannerConfig> readPlannerConfigs(const std::string &path);

    /** @brief The configuration called `name`; throws PlannerConfigError listing the names there are. */
    const PlannerConfig &findPlannerConfig(const std::vector<PlannerConfig> &configs, const std::string &name);
}

#endif
