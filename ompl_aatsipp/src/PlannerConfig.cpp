#include "ompl_aatsipp/PlannerConfig.h"

#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ompl_aatsipp/detail/ReadableFile.h"

namespace ompl_aatsipp
{
    namespace
    {
        std::string locate(const std::string &file, int line, const std::string &detail)
        {
            if (file.empty())
                return detail;
            return line > 0 ? file + ":" + std::to_string(line) + ": " + detail : file + ": " + detail;
        }

        int lineOf(const YAML::Node &node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }

        const char *kindOf(const YAML::Node &node)
        {
            switch (node.Type())
            {
                case YAML::NodeType::Null:
                    return "null";
                case YAML::NodeType::Sequence:
                    return "a list";
                case YAML::NodeType::Map:
                    return "a mapping";
                default:
                    return "a scalar";
            }
        }

        PlannerConfig parseOne(const YAML::Node &key, const YAML::Node &body, const std::string &source)
        {
            PlannerConfig config;
            config.name = key.Scalar();
            config.line = lineOf(key);
            const std::string where = "planner config '" + config.name + "'";
            if (!body.IsMap())
                throw PlannerConfigError(source, config.line, where + " must be a mapping with a 'type', got " + kindOf(body));
            std::set<std::string> seen;
            for (const auto &kv : body)
            {
                if (!kv.first.IsScalar())
                    throw PlannerConfigError(source, lineOf(kv.first), where + ": keys must be scalars");
                const std::string name = kv.first.Scalar();
                if (!seen.insert(name).second)
                    throw PlannerConfigError(source, lineOf(kv.first), where + ": key '" + name + "' is given twice");
                if (!kv.second.IsScalar())
                    throw PlannerConfigError(source, lineOf(kv.first),
                                             where + ": '" + name + "' must be a scalar, got " + kindOf(kv.second));
                if (name == "type")
                    config.type = kv.second.Scalar();
                else
                    config.params[name] = kv.second.Scalar();
            }
            if (config.type.empty())
                throw PlannerConfigError(source, config.line, where + " has no 'type' (e.g. type: geometric::AATSIPP)");
            return config;
        }
    }

    PlannerConfigError::PlannerConfigError(std::string file, int line, const std::string &detail)
      : std::invalid_argument(locate(file, line, detail)), file_(std::move(file)), line_(line)
    {
    }

    std::vector<PlannerConfig> parsePlannerConfigs(const std::string &yaml, const std::string &sourceName)
    {
        YAML::Node root;
        try
        {
            root = YAML::Load(yaml);
        }
        catch (const YAML::Exception &e)
        {
            throw PlannerConfigError(sourceName, e.mark.is_null() ? 0 : e.mark.line + 1, "not valid YAML: " + e.msg);
        }
        if (!root.IsMap())
            throw PlannerConfigError(sourceName, 0, std::string("the document must be a mapping holding 'planner_configs', got ") +
                                                        kindOf(root));
        const YAML::Node block = root["planner_configs"];
        if (!block)
            throw PlannerConfigError(sourceName, 0, "no 'planner_configs' mapping");
        if (!block.IsMap())
            throw PlannerConfigError(sourceName, lineOf(block),
                                     std::string("'planner_configs' must be a mapping of named configurations, got ") + kindOf(block));

        std::vector<PlannerConfig> configs;
        std::set<std::string> names;
        for (const auto &kv : block)
        {
            if (!kv.first.IsScalar() || kv.first.Scalar().empty())
                throw PlannerConfigError(sourceName, lineOf(kv.first), "planner config names must be non-empty scalars");
            if (!names.insert(kv.first.Scalar()).second)
                throw PlannerConfigError(sourceName, lineOf(kv.first), "planner config '" + kv.first.Scalar() + "' is defined twice");
            configs.push_back(parseOne(kv.first, kv.second, sourceName));
        }
        return configs;
    }

    std::vector<PlannerConfig> readPlannerConfigs(const std::string &path)
    {
        if (const auto problem = detail::unreadableInputFile(path))
            throw PlannerConfigError(path, 0, *problem == "cannot open file" ? "cannot open the file" : *problem);
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw PlannerConfigError(path, 0, "cannot open the file");
        std::ostringstream text;
        text << in.rdbuf();
        return parsePlannerConfigs(text.str(), path);
    }

    const PlannerConfig &findPlannerConfig(const std::vector<PlannerConfig> &configs, const std::string &name)
    {
        std::string known;
        for (const PlannerConfig &c : configs)
        {
            if (c.name == name)
                return c;
            known += (known.empty() ? "" : ", ") + c.name;
        }
        throw PlannerConfigError("", 0, "no planner config '" + name + "' (there are: " + (known.empty() ? "none" : known) + ")");
    }
}
