#include "BenchmarkSupport.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <ompl/util/Exception.h>

#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/MapFile.h"

namespace ompl_aatsipp::bench
{
    const std::vector<SippConfig> &sippConfigs()
    {
        static const std::vector<SippConfig> configs = {
            {"AATSIPP", true, true, 2, 0.0, {}},
            {"AA-SIPP", true, false, 2, 0.0, {}},
            {"SIPP", false, false, 3, 0.0, {}},
            {"AATSIPP inflate 0.2", true, true, 2, 0.2, {}},
        };
        return configs;
    }

    const SippConfig &sippConfig(const std::string &name)
    {
        std::string known;
        for (const SippConfig &c : sippConfigs())
        {
            if (c.name == name)
                return c;
            known += (known.empty() ? "" : ", ") + c.name;
        }
        throw std::invalid_argument("unknown planner configuration '" + name + "' (known: " + known + ")");
    }

    std::shared_ptr<AATSIPP> makePlanner(const ompl::base::SpaceInformationPtr &si, const SippConfig &cfg)
    {
        auto planner = std::make_shared<AATSIPP>(si);
        planner->setName(cfg.name);
        // By name, as OMPL Benchmark and apps configure planners.
        const std::pair<const char *, std::string> params[] = {
            {"any_angle", cfg.anyAngle ? "1" : "0"},
            {"plan_for_turns", cfg.planForTurns ? "1" : "0"},
            {"connectedness", std::to_string(cfg.connectedness)},
            {"inflate", std::to_string(cfg.inflate)},
        };
        for (const auto &[key, value] : params)
            if (!planner->params().setParam(key, value))
                throw std::invalid_argument("AATSIPP refused " + std::string(key) + " = " + value);
        for (const auto &[key, value] : cfg.params)
        {
            if (!planner->params().hasParam(key))
                throw std::invalid_argument("AATSIPP has no parameter " + key);
            try
            {
                if (!planner->params().setParam(key, value))
                    throw std::invalid_argument("AATSIPP refused " + key + " = " + value);
            }
            catch (const ompl::Exception &e)
            {
                throw std::invalid_argument(e.what());
            }
        }
        return planner;
    }

    std::string defaultMapPath() { return std::string(OMPL_AATSIPP_DATA_DIR) + "/warehouse-70x46.xml"; }

    InstanceSet warehouseInstances(const std::string &mapPath, std::uint32_t seed, std::size_t numObstacles,
                                   std::size_t numTasks)
    {
        InstanceSetOptions options;
        options.seed = seed;
        options.numObstacles = numObstacles;
        options.numTasks = numTasks;
        return generateInstances(io::readMapFile(mapPath), options);
    }

    VerificationReport verifyAsPromised(const Scenario &scenario, const Plan &plan, double inflate, bool planForTurns,
                                        const std::vector<std::size_t> &waived)
    {
        VerifierOptions options;
        options.inflate = inflate;
        options.instantaneousTurns = !planForTurns;
        if (inflate <= 0.0 || waived.empty())
            return verifyPlan(scenario, plan, options);

        Scenario inflated = scenario, contactOnly = scenario;
        inflated.obstacles.clear();
        contactOnly.obstacles.clear();
        for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
        {
            const bool w = std::find(waived.begin(), waived.end(), i) != waived.end();
            (w ? contactOnly : inflated).obstacles.push_back(scenario.obstacles[i]);
        }
        VerificationReport report = verifyPlan(inflated, plan, options);
        options.inflate = 0.0;
        const VerificationReport contact = verifyPlan(contactOnly, plan, options);
        report.valid = report.valid && contact.valid;
        for (const std::string &v : contact.violations)
            report.violations.push_back("waived obstacle (contact check): " + v);
        return report;
    }

    VerificationReport verifyAgainstPlanner(const Scenario &scenario, const Plan &plan, const AATSIPP &planner)
    {
        return verifyAsPromised(scenario, plan, planner.getInflate(), planner.getPlanForTurns(), planner.getWaivedObstacles());
    }

    double quantile(std::vector<double> values, double q)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        // Linear interpolation between closest ranks (numpy's default), so the median of 100 is the mean of two.
        const double pos = q * static_cast<double>(values.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const std::size_t hi = std::min(lo + 1, values.size() - 1);
        return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
    }
}
