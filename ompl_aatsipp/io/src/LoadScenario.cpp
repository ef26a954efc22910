#include "ompl_aatsipp/io/LoadScenario.h"

#include <string>
#include <unordered_map>

#include "AASippMParts.h"
#include "Text.h"
#include "XmlDocument.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/FormatError.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

namespace ompl_aatsipp::io
{
    namespace
    {
        AASippMInstance readAnyAASippM(const std::string &path)
        {
            const detail::XmlDocument doc(path);
            if (doc.root().FirstChildElement("map") != nullptr)
                return detail::readAASippM(doc, path);
            if (doc.root().FirstChildElement("log") == nullptr)
                doc.fail(doc.root(), "<root> has neither <map> (an all-in-one AA-SIPP-m file) nor <log> "
                                     "(a log naming its task and map files)");
            return readAASippM(filesNamedByLog(path));
        }

        Scenario read(const std::string &path, const LoadOptions &options)
        {
            const std::string ext = detail::extensionOf(path);
            if (ext == ".json")
                return readScenarioJson(path);
            if (ext == ".xml")
            {
                const AASippMInstance inst = readAnyAASippM(path);
                try
                {
                    return scenarioForAgent(inst, options.agentIndex, options.replayEarlierLoggedAgents);
                }
                catch (const ScenarioError &e)
                {
                    throw FormatError(path, "", e.what());
                }
            }
            if (ext == ".map")
                throw FormatError(path, "", "a MovingAI map holds no robot or task; reference it from a JSON scenario's "
                                            "\"grid\": {\"map\": ...}");
            if (ext == ".yaml" || ext == ".yml")
                throw FormatError(path, "", "a ROS map_server map holds no robot or task; reference it from a JSON "
                                            "scenario's \"grid\": {\"map\": ...} or give it as --map with --task");
            throw FormatError(path, "", "unknown scenario file extension '" + ext + "', expected .json or .xml");
        }
    }

    void requireUniqueObstacleIds(const Scenario &s, const std::string &source)
    {
        // An empty id is named by its index.
        std::unordered_map<std::string, std::size_t> first;
        for (std::size_t i = 0; i < s.obstacles.size(); ++i)
        {
            if (s.obstacles[i].id.empty())
                continue;
            const auto [it, inserted] = first.emplace(s.obstacles[i].id, i);
            if (!inserted)
                throw FormatError(source, "", "obstacles " + std::to_string(it->second) + " and " + std::to_string(i) +
                                                  " have the same id '" + s.obstacles[i].id + "'");
        }
    }

    Scenario loadScenario(const std::string &path, const LoadOptions &options)
    {
        Scenario s = read(path, options);
        requireUniqueObstacleIds(s, path);
        try
        {
            s.validate();
        }
        catch (const ScenarioError &e)
        {
            throw FormatError(path, "", e.what());
        }
        return s;
    }
}
