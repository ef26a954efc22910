#include "ompl_aatsipp/PrioritizedPlanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/detail/Geometry.h"
#include "ompl_aatsipp/detail/SippSearch.h"

namespace ompl_aatsipp
{
    DynamicObstacle asObstacle(const std::string &id, double radius, const Plan &plan)
    {
        DynamicObstacle o;
        o.id = id;
        o.radius = radius;
        o.waypoints = plan.waypoints;
        return o;
    }

    PrioritizedResult planPrioritized(const Grid &grid, const std::vector<DynamicObstacle> &obstacles,
                                      const std::vector<RobotTask> &tasks, const PrioritizedOptions &options)
    {
        if (!(options.arrivalTolerance >= 0.0) || !std::isfinite(options.arrivalTolerance))
            throw std::invalid_argument("planPrioritized: PrioritizedOptions.arrivalTolerance must be a non-negative number of seconds, got " +
                                        std::to_string(options.arrivalTolerance));
        if (!(options.timeLimit > 0.0))
            throw std::invalid_argument("planPrioritized: PrioritizedOptions.timeLimit must be a positive number of seconds, got " +
                                        std::to_string(options.timeLimit));
        using Clock = std::chrono::steady_clock;
        const auto begin = Clock::now();
        const auto deadline = begin + std::chrono::duration<double>(options.timeLimit);

        PrioritizedResult result;
        std::vector<std::size_t> order(tasks.size());
        std::iota(order.begin(), order.end(), 0);
        if (options.order == PrioritizedOptions::Order::ShortestFirst)
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
                const auto len = [&](std::size_t i) {
                    return detail::norm(detail::sub(grid.center(tasks[i].robot.start), grid.center(tasks[i].robot.goal)));
                };
                return len(a) < len(b);
            });
        else if (options.order == PrioritizedOptions::Order::Random)
        {
            std::mt19937 rng(options.seed);
            std::shuffle(order.begin(), order.end(), rng);
        }

        Scenario base;
        base.grid = grid;
        base.obstacles = obstacles;
        for (unsigned int attempt = 0; attempt < std::max(1u, options.maxTries); ++attempt)
        {
            ++result.tries;
            result.plans.assign(tasks.size(), std::nullopt);
            result.solved = 0;
            std::optional<std::size_t> failed;

            // One table per robot geometry; robots of the usual single fleet share one, updated incrementally.
            std::unique_ptr<SafeIntervalTable> table;
            double tableRadius = -1.0, tableSpeed = -1.0;
            // One search on that table for the robots of one set of options: its caches of the
            // static map's line-of-sight and swept-disk answers stay valid from robot to robot.
            std::unique_ptr<detail::SippSearch> shared;
            detail::SearchOptions sharedOptions;

            for (std::size_t rank = 0; rank < order.size(); ++rank)
            {
                const std::size_t i = order[rank];
                const RobotSpec &r = tasks[i].robot;
                if (!table || r.radius != tableRadius || r.moveSpeed != tableSpeed)
                {
                    shared.reset();
                    table = std::make_unique<SafeIntervalTable>(base, r.radius, r.moveSpeed, options.settings.inflate);
                    tableRadius = r.radius;
                    tableSpeed = r.moveSpeed;
                    for (std::size_t k = 0; k < rank; ++k)
                        if (result.plans[order[k]])
                            table->addObstacle(asObstacle(tasks[order[k]].id, tasks[order[k]].robot.radius, *result.plans[order[k]]));
                }
                else if (rank > 0 && result.plans[order[rank - 1]])
                {
                    const std::size_t prev = order[rank - 1];
                    table->addObstacle(asObstacle(tasks[prev].id, tasks[prev].robot.radius, *result.plans[prev]));
                }
                // The reservations of robots still waiting to be planned are specific to this robot's
                // query. The table keeps a reference to its scenario's grid: the scenario outlives it.
                Scenario withPlanned;
                std::unique_ptr<SafeIntervalTable> reserved;
                SafeIntervalTable *use = table.get();
                if (options.startSafeInterval > 0.0 && rank + 1 < order.size())
                {
                    withPlanned = base;
                    for (std::size_t k = 0; k < rank; ++k)
                        if (result.plans[order[k]])
                            withPlanned.obstacles.push_back(
                                asObstacle(tasks[order[k]].id, tasks[order[k]].robot.radius, *result.plans[order[k]]));
                    reserved = std::make_unique<SafeIntervalTable>(withPlanned, r.radius, r.moveSpeed, options.settings.inflate);
                    for (std::size_t k = rank + 1; k < order.size(); ++k)
                        reserved->addReservation(grid.center(tasks[order[k]].robot.start), tasks[order[k]].robot.radius, 0.0,
                                                 options.startSafeInterval);
                    use = reserved.get();
                }

                detail::SearchOptions so;
                so.anyAngle = options.settings.anyAngle;
                so.planForTurns = options.settings.planForTurns;
                so.connectedness = static_cast<unsigned int>(options.settings.connectedness);
                so.moveSpeed = r.moveSpeed;
                so.rotationSpeed = r.rotationSpeed;
                so.radius = r.radius;
                so.arrivalTolerance = options.arrivalTolerance;
                std::unique_ptr<detail::SippSearch> own;
                detail::SippSearch *search = nullptr;
                if (use == table.get())
                {
                    if (!shared || !(sharedOptions == so))
                    {
                        shared = std::make_unique<detail::SippSearch>(grid, *table, so);
                        sharedOptions = so;
                    }
                    search = shared.get();
                }
                else
                {
                    own = std::make_unique<detail::SippSearch>(grid, *use, so);
                    search = own.get();
                }
                const detail::SearchResult sr = search->run({r.start, 0.0, r.startHeading, r.goal, r.goalHeading},
                                                            [&] { return Clock::now() > deadline; });
                if (sr.outcome == detail::SearchOutcome::Timeout)
                {
                    result.timedOut = true;
                    break;
                }
                if (sr.outcome != detail::SearchOutcome::Solved)
                {
                    if (!failed)
                        failed = rank;
                    if (options.reorderOnFailure)
                        break;
                    continue;
                }
                result.plans[i] = sr.plan;
                ++result.solved;
            }
            result.order = order;
            if (result.timedOut || !failed || !options.reorderOnFailure)
                break;
            // Re-order: the robot that failed goes first next time.
            const std::size_t f = order[*failed];
            order.erase(order.begin() + static_cast<std::ptrdiff_t>(*failed));
            order.insert(order.begin(), f);
        }
        result.runtime = std::chrono::duration<double>(Clock::now() - begin).count();
        return result;
    }
}
