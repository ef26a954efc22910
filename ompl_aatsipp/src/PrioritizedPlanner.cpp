#include "ompl_aatsipp/PrioritizedPlanner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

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

    double PrioritizedResult::sumOfCosts() const
    {
        double sum = 0.0;
        for (const std::optional<Plan> &p : plans)
            if (p)
                sum += p->cost();
        return sum;
    }

    double PrioritizedResult::makespan() const
    {
        double latest = 0.0;
        for (const std::optional<Plan> &p : plans)
            if (p)
                latest = std::max(latest, p->cost());
        return latest;
    }

    namespace
    {
        using Clock = std::chrono::steady_clock;
        // In double nanoseconds, so that an infinite time limit is no limit.
        using Deadline = std::chrono::time_point<Clock, std::chrono::duration<double, std::nano>>;

        /**
         * What one thread plans with: a table of the robots accepted so far (for one robot
         * geometry, rebuilt when it changes) and a search on it that is reused from robot to
         * robot, its caches of the static map's answers staying valid.
         */
        struct Lane
        {
            std::unique_ptr<SafeIntervalTable> table;
            double radius = -1.0, speed = -1.0;
            std::size_t added = 0;  // accepted robots already in the table
            std::unique_ptr<detail::SippSearch> search;
            detail::SearchOptions searchOptions;
        };

        class Planner
        {
        public:
            Planner(const Grid &grid, const std::vector<DynamicObstacle> &obstacles, const std::vector<RobotTask> &tasks,
                    const PrioritizedOptions &options, Deadline deadline)
              : grid_(grid), tasks_(tasks), options_(options), deadline_(deadline)
            {
                base_.grid = grid;
                base_.obstacles = obstacles;
            }

            /** One try in the given order: result.plans, solved, timedOut; the rank of the first failure, if any. */
            std::optional<std::size_t> plan(const std::vector<std::size_t> &order, PrioritizedResult &result);

        private:
            /** Plans the robot of rank `rank` among the first `upto` accepted robots. */
            detail::SearchResult planOne(Lane &lane, std::size_t rank, std::size_t upto);
            /** True when the robot's plan meets one of the accepted robots [from, end). */
            bool meetsAccepted(std::size_t task, const Plan &plan, std::size_t from) const;
            DynamicObstacle obstacleOf(std::size_t task) const
            {
                return asObstacle(tasks_[task].id, tasks_[task].robot.radius, *result_->plans[task]);
            }

            const Grid &grid_;
            const std::vector<RobotTask> &tasks_;
            const PrioritizedOptions &options_;
            Deadline deadline_;
            Scenario base_;
            const std::vector<std::size_t> *order_ = nullptr;
            PrioritizedResult *result_ = nullptr;
            std::vector<std::size_t> accepted_;  // tasks with a plan, in rank order
            std::atomic<bool> abort_{false};     // the try ends: searches still running stop
        };

        detail::SearchResult Planner::planOne(Lane &lane, std::size_t rank, std::size_t upto)
        {
            const std::vector<std::size_t> &order = *order_;
            const RobotSpec &r = tasks_[order[rank]].robot;
            detail::SearchOptions so;
            so.anyAngle = options_.settings.anyAngle;
            so.planForTurns = options_.settings.planForTurns;
            so.connectedness = static_cast<unsigned int>(options_.settings.connectedness);
            so.moveSpeed = r.moveSpeed;
            so.rotationSpeed = r.rotationSpeed;
            so.radius = r.radius;
            so.arrivalTolerance = options_.arrivalTolerance;
            const detail::SearchQuery query{r.start, 0.0, r.startHeading, r.goal, r.goalHeading};
            const auto stop = [&] { return abort_ || Clock::now() > deadline_; };

            // The reservations of robots still waiting to be planned are specific to this robot's
            // query: a table of its own. It keeps a reference to its scenario's grid, which outlives it.
            if (options_.startSafeInterval > 0.0 && rank + 1 < order.size())
            {
                Scenario withPlanned = base_;
                for (std::size_t k = 0; k < upto; ++k)
                    withPlanned.obstacles.push_back(obstacleOf(accepted_[k]));
                SafeIntervalTable reserved(withPlanned, r.radius, r.moveSpeed, options_.settings.inflate);
                for (std::size_t k = rank + 1; k < order.size(); ++k)
                    reserved.addReservation(grid_.center(tasks_[order[k]].robot.start), tasks_[order[k]].robot.radius, 0.0,
                                            options_.startSafeInterval);
                detail::SippSearch own(grid_, reserved, so);
                return own.run(query, stop);
            }
            // The lane's table is brought up to date only when it is searched: the accepted robots
            // it lacks are added then (the table's answers do not depend on when they came).
            if (!lane.table || r.radius != lane.radius || r.moveSpeed != lane.speed)
            {
                lane.search.reset();
                lane.table = std::make_unique<SafeIntervalTable>(base_, r.radius, r.moveSpeed, options_.settings.inflate);
                lane.radius = r.radius;
                lane.speed = r.moveSpeed;
                lane.added = 0;
            }
            for (; lane.added < upto; ++lane.added)
                lane.table->addObstacle(obstacleOf(accepted_[lane.added]));
            if (!lane.search || !(lane.searchOptions == so))
            {
                lane.search = std::make_unique<detail::SippSearch>(grid_, *lane.table, so);
                lane.searchOptions = so;
            }
            return lane.search->run(query, stop);
        }

        bool Planner::meetsAccepted(std::size_t task, const Plan &plan, std::size_t from) const
        {
            // Judged as the search judges: the plan's rests must lie in safe intervals and its
            // moves leave at safe departures of a table of those robots (within the search's own
            // 1e-9 s on interval ends), so a kept plan is one that a search among them could make.
            constexpr double kTimeEps = 1e-9;
            Scenario s;
            s.grid = grid_;
            for (std::size_t k = from; k < accepted_.size(); ++k)
                s.obstacles.push_back(obstacleOf(accepted_[k]));
            const RobotSpec &r = tasks_[task].robot;
            SafeIntervalTable table(s, r.radius, r.moveSpeed, options_.settings.inflate);
            const std::vector<TimedPose> &w = plan.waypoints;
            for (std::size_t i = 0; i < w.size();)
            {
                // The rest at w[i]'s cell (turns included) until the next move, or for ever.
                std::size_t j = i;
                while (j + 1 < w.size() && w[j + 1].x == w[i].x && w[j + 1].y == w[i].y)
                    ++j;
                const Cell c = grid_.cellAt({w[i].x, w[i].y});
                const double until = j + 1 < w.size() ? w[j].t : std::numeric_limits<double>::infinity();
                const std::vector<Interval> &safe = table.cellIntervals(c);
                if (std::none_of(safe.begin(), safe.end(), [&](const Interval &I) {
                        return I.begin <= w[i].t + kTimeEps && until <= I.end + kTimeEps;
                    }))
                    return true;
                if (j + 1 < w.size() && !(table.earliestSafeDeparture(c, grid_.cellAt({w[j + 1].x, w[j + 1].y}), w[j].t, w[j].t) <= w[j].t))
                    return true;
                i = j + 1;
            }
            return false;
        }

        std::optional<std::size_t> Planner::plan(const std::vector<std::size_t> &order, PrioritizedResult &result)
        {
            order_ = &order;
            result_ = &result;
            const std::size_t n = order.size(), width = std::max(1u, options_.concurrentRobots);
            const std::size_t ahead = options_.robotsAhead == 0 ? width : options_.robotsAhead;
            accepted_.clear();
            accepted_.reserve(n);  // never reallocated while the lanes read it
            result.plans.assign(tasks_.size(), std::nullopt);
            result.solved = 0;
            abort_ = false;

            // Robot r is searched among the robots of ranks up to r - ahead, as soon as they are
            // decided, by whichever thread is free: the threads take the ranks in order, so each
            // lane's table only grows, and what a search is given depends on r alone.
            struct Slot
            {
                bool done = false;
                std::size_t upto = 0;  // accepted robots it was searched among
                detail::SearchResult found;
            };
            std::vector<Slot> slots(n);
            std::size_t decided = 0;                 // ranks [0, decided) are decided
            std::size_t next = 0;                    // the next rank a thread takes
            std::size_t searching = 0;               // searches running, the deciding thread's included
            std::vector<std::size_t> acceptedBy(n);  // accepted robots once rank r is decided
            std::mutex mutex;
            std::condition_variable changed;
            std::exception_ptr error;
            std::vector<Lane> lanes(std::min(width, std::max<std::size_t>(n, 1)));
            Lane again;  // the deciding thread's, for the robots searched again among all earlier ones
            // An error on any thread ends the try: every thread stops, the caller gets the first.
            const auto stopWith = [&](std::exception_ptr e) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!error)
                    error = e;
                abort_ = true;
                changed.notify_all();
            };

            const auto laneWork = [&](std::size_t lane) {
                try
                {
                    for (;;)
                    {
                        std::size_t r, upto;
                        {
                            std::unique_lock<std::mutex> lock(mutex);
                            // At most `width` searches at once: one the deciding thread makes
                            // again (which the next decisions wait for) keeps a thread's core.
                            changed.wait(lock, [&] {
                                return abort_ || next >= n ||
                                       ((next < ahead || decided > next - ahead) && searching < width);
                            });
                            if (abort_ || next >= n)
                                return;
                            r = next++;
                            upto = r < ahead ? 0 : acceptedBy[r - ahead];
                            ++searching;
                        }
                        detail::SearchResult found = planOne(lanes[lane], r, upto);
                        std::lock_guard<std::mutex> lock(mutex);
                        --searching;
                        slots[r].upto = upto;
                        slots[r].found = std::move(found);
                        slots[r].done = true;
                        changed.notify_all();
                    }
                }
                catch (...)
                {
                    stopWith(std::current_exception());
                }
            };
            std::vector<std::thread> threads;
            for (std::size_t lane = 0; lane < lanes.size(); ++lane)
                threads.emplace_back(laneWork, lane);

            // Decides the ranks in order, as if one by one. A search among fewer robots that finds
            // nothing finds nothing among more either; a plan that meets a robot accepted after
            // its search began is searched again among all the earlier robots, on this thread.
            std::optional<std::size_t> failed;
            try
            {
                for (std::size_t r = 0; r < n; ++r)
                {
                    Slot *slot;
                    {
                        std::unique_lock<std::mutex> lock(mutex);
                        changed.wait(lock, [&] { return abort_ || slots[r].done; });
                        if (abort_)
                            break;
                        slot = &slots[r];
                    }
                    const std::size_t i = order[r];
                    detail::SearchResult &sr = slot->found;
                    if (sr.outcome == detail::SearchOutcome::Solved && accepted_.size() > slot->upto &&
                        meetsAccepted(i, sr.plan, slot->upto))
                    {
                        ++result.replanned;
                        {
                            std::lock_guard<std::mutex> lock(mutex);
                            ++searching;
                        }
                        sr = planOne(again, r, accepted_.size());
                        std::lock_guard<std::mutex> lock(mutex);
                        --searching;
                        changed.notify_all();
                    }
                    bool stop = false;
                    if (sr.outcome == detail::SearchOutcome::Timeout)
                    {
                        result.timedOut = true;
                        stop = true;
                    }
                    else if (sr.outcome != detail::SearchOutcome::Solved)
                    {
                        if (!failed)
                            failed = r;
                        stop = options_.reorderOnFailure;
                    }
                    std::lock_guard<std::mutex> lock(mutex);
                    if (stop)
                    {
                        abort_ = true;
                        changed.notify_all();
                        break;
                    }
                    if (sr.outcome == detail::SearchOutcome::Solved)
                    {
                        result.plans[i] = std::move(sr.plan);
                        ++result.solved;
                        accepted_.push_back(i);
                    }
                    acceptedBy[r] = accepted_.size();
                    decided = r + 1;
                    changed.notify_all();
                }
            }
            catch (...)
            {
                stopWith(std::current_exception());
            }
            for (std::thread &t : threads)
                t.join();
            if (error)
                std::rethrow_exception(error);
            return failed;
        }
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
        if (options.concurrentRobots < 1 || options.concurrentRobots > kMaxConcurrentRobots)
            throw std::invalid_argument("planPrioritized: PrioritizedOptions.concurrentRobots must be 1 to " +
                                        std::to_string(kMaxConcurrentRobots) + " (a thread and a table each), got " +
                                        std::to_string(options.concurrentRobots));
        const auto begin = Clock::now();
        const Deadline deadline = begin + std::chrono::duration<double>(options.timeLimit);

        PrioritizedResult result;
        std::vector<std::size_t> order(tasks.size());
        std::iota(order.begin(), order.end(), 0);
        const auto len = [&](std::size_t i) {
            return detail::norm(detail::sub(grid.center(tasks[i].robot.start), grid.center(tasks[i].robot.goal)));
        };
        // One generator for the first order and the shuffles after failures: deterministic for a seed.
        std::mt19937 rng(options.seed);
        if (options.order == PrioritizedOptions::Order::ShortestFirst)
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return len(a) < len(b); });
        else if (options.order == PrioritizedOptions::Order::LongestFirst)
            std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return len(a) > len(b); });
        else if (options.order == PrioritizedOptions::Order::Random)
            std::shuffle(order.begin(), order.end(), rng);

        Planner planner(grid, obstacles, tasks, options, deadline);
        for (unsigned int attempt = 0; attempt < std::max(1u, options.maxTries); ++attempt)
        {
            ++result.tries;
            const std::optional<std::size_t> failed = planner.plan(order, result);
            result.order = order;
            if (result.timedOut || !failed || !options.reorderOnFailure)
                break;
            if (options.reorder == PrioritizedOptions::Reorder::Shuffle)
            {
                std::shuffle(order.begin(), order.end(), rng);
                continue;
            }
            // Re-order: the robot that failed goes first next time.
            const std::size_t f = order[*failed];
            order.erase(order.begin() + static_cast<std::ptrdiff_t>(*failed));
            order.insert(order.begin(), f);
        }
        result.runtime = std::chrono::duration<double>(Clock::now() - begin).count();
        return result;
    }
}
