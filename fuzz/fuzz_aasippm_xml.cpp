// AA-SIPP-m XML: every entry point that reads a file (all-in-one instance, map, log, the names a
// log gives) and the scenarios built from what was read. Anything but a FormatError or
// ScenarioError escaping, or a sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>

#include "FuzzInput.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/FormatError.h"

using namespace ompl_aatsipp;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    const std::string path = fuzz::inputFile(data, size, ".xml");
    try
    {
        const io::AASippMInstance inst = io::readAASippM(path);
        for (std::size_t i = 0; i < inst.agents.size() && i < 4; ++i)
            for (bool replay : {false, true})
                try
                {
                    io::scenarioForAgent(inst, i, replay).validate();
                }
                catch (const ScenarioError &)
                {
                }
    }
    catch (const ScenarioError &)
    {
    }
    try
    {
        const Grid grid = io::readAASippMMap(path);
        io::readAASippMLog(path, grid);
    }
    catch (const ScenarioError &)
    {
    }
    try
    {
        // Only the names: following them would let an input make the target read any file.
        io::filesNamedByLog(path);
    }
    catch (const ScenarioError &)
    {
    }
    return 0;
}
