#ifndef OMPL_AATSIPP_IO_FORMAT_ERROR_H
#define OMPL_AATSIPP_IO_FORMAT_ERROR_H

#include <string>

#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::io
{
    /**
     * @brief Thrown when a file cannot be read or does not follow its format.
     *
     * The message is "file:location: detail", where location is a line number for XML and
     * MovingAI files and a JSON pointer for JSON files (omitted when the problem concerns the
     * whole file), and detail names the field and the offending value, e.g.
     * "task.xml:5: agent 2: attribute 'goal.x' = 'abc' is not a number".
     */
    class FormatError : public ScenarioError
    {
    public:
        FormatError(std::string file, std::string location, const std::string &detail);

        /** @brief The file as it was named to the reader. */
        const std::string &file() const { return file_; }
        /** @brief Line number or JSON pointer; empty when the whole file is meant. */
        const std::string &location() const { return location_; }

    private:
        std::string file_;
        std::string location_;
    };
}

#endif
