#include "ompl_aatsipp/io/FormatError.h"

#include <utility>

namespace ompl_aatsipp::io
{
    namespace
    {
        std::string compose(const std::string &file, const std::string &location, const std::string &detail)
        {
            return file + (location.empty() ? "" : ":" + location) + ": " + detail;
        }
    }

    FormatError::FormatError(std::string file, std::string location, const std::string &detail)
      : ScenarioError(compose(file, location, detail)), file_(std::move(file)), location_(std::move(location))
    {
    }
}
