#ifndef OMPL_AATSIPP_BENCHMARKS_BENCHMARK_SUPPORT_H
#define OMPL_AATSIPP_BENCHMARKS_BENCHMARK_SUPPORT_H

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/PlanVerifier.h"

// What the benchmark programs share: the warehouse instances and the planner configurations.
namespace ompl_aatsipp::bench
{
    /** @brief One AAt-SIPP family configuration, set through the planner's declared parameters. */
    struct SippConfig
    {
        std::string name;            ///< planner name in logs and tables
        bool anyAngle = true;        ///< false = SIPP
        bool planForTurns = true;    ///< false = AA-SIPP
        unsigned int connectedness = 2;
        double inflate = 0.0;        ///< m
        /// further planner parameters by name (as `params().setParam`), set after the ones above
        std::vector<std::pair<std::string, std::string>> params;
    };

    /** @brief AATSIPP (defaults), AA-SIPP, SIPP (8-connected) and AATSIPP inflate 0.2, in that order. */
    const std::vector<SippConfig> &sippConfigs();
    /** @brief The configuration named `name`; throws std::invalid_argument naming the known ones. */
    const SippConfig &sippConfig(const std::string &name);

    /** @brief A planner on si with the configuration applied by name (params().setParam), named cfg.name. */
    std::shared_ptr<AATSIPP> makePlanner(const ompl::base::SpaceInformationPtr &si, const SippConfig &cfg);

    /** @brief data/warehouse-70x46.xml of the source tree. */
    std::string defaultMapPath();

    /** @brief The paper's set-up on the map at `mapPath`: `numObstacles` planned obstacles, `numTasks` tasks. */
    InstanceSet warehouseInstances(const std::string &mapPath, std::uint32_t seed, std::size_t numObstacles,
                                   std::size_t numTasks);

    /**
     * @brief The verifier's verdict on a plan against what the planner promises: its turn model,
     * `inflate` metres of clearance from every obstacle except the `waived` ones (indices into
     * scenario.obstacles, see AATSIPP::getWaivedObstacles), which must only not be touched.
     * Clearances are those of the inflated check.
     */
    VerificationReport verifyAsPromised(const Scenario &scenario, const Plan &plan, double inflate, bool planForTurns,
                                        const std::vector<std::size_t> &waived = {});
    /** @brief verifyAsPromised() with the planner's settings and the obstacles its last solve() waived. */
    VerificationReport verifyAgainstPlanner(const Scenario &scenario, const Plan &plan, const AATSIPP &planner);

    /** @brief The value at quantile q in [0, 1] of `values`, linear between closest ranks; NaN when empty. */
    double quantile(std::vector<double> values, double q);
}

#endif
