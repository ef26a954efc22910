#include "ompl_aatsipp/io/LoadScenario.h"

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
            throw FormatError(path, "", "unknown scenario file extension '" + ext + "', expected .json or .xml");
        }
    }

    Scenario loadScenario(const std::string &path, const LoadOptions &options)
    {
        Scenario s = read(path, options);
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
