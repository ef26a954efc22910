#ifndef OMPL_AATSIPP_DETAIL_SIPP_SEARCH_H
#define OMPL_AATSIPP_DETAIL_SIPP_SEARCH_H

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "ompl_aatsipp/MotionTiming.h"
#include "ompl_aatsipp/SafeIntervals.h"
#include "ompl_aatsipp/Scenario.h"

namespace ompl_aatsipp::detail
{
    /** Search settings, already validated by the caller. */
    struct SearchOptions
    {
        bool anyAngle = true;
        bool planForTurns = true;
        unsigned int connectedness = 2;
        double moveSpeed = 1.0;      // m/s
        double rotationSpeed = M_PI; // rad/s
        double radius = 0.5;         // m
        double acceleration = 0.0;   // m/s^2; 0 = instantaneous (uniform motion), see MotionTiming

        MotionTiming timing() const { return {moveSpeed, rotationSpeed, acceleration}; }
    };

    struct SearchQuery
    {
        Cell start;
        double startTime = 0.0;
        double startHeading = 0.0;
        Cell goal;
        std::optional<double> goalHeading;
    };

    enum class SearchOutcome
    {
        Solved,
        InvalidStart,
        InvalidGoal,
        NoPath,
        Timeout
    };

    struct SearchResult
    {
        SearchOutcome outcome = SearchOutcome::NoPath;
        std::string message;
        Plan plan;
        std::uint64_t expansions = 0;
        std::uint64_t generated = 0;
    };

    /** The 2^k neighbourhood of AA-SIPP-m's connectedness k in 2..5, as (dcol, drow) pairs. */
    std::vector<std::pair<int, int>> neighbourhood(unsigned int k);

    /**
     * The OMPL-free core of AAt-SIPP (Algorithm 1): A* over (cell, safe interval, heading)
     * states with implicit waits, parent shortcuts and rotation-aware dominance.
     */
    class SippSearch
    {
    public:
        SippSearch(const Grid &grid, SafeIntervalTable &table, const SearchOptions &options);

        /** Runs one query; `stop` is polled every few expansions. */
        SearchResult run(const SearchQuery &query, const std::function<bool()> &stop);

        /** A search node, for PlannerData: pose at arrival and the index of its parent (-1 at the root). */
        struct Visited
        {
            TimedPose pose;
            int parent;
        };
        std::vector<Visited> visited() const;

    private:
        struct Node
        {
            std::uint32_t cell;
            std::uint32_t interval;
            double g;        // arrival time
            double heading;  // rad, heading on arrival
            double depart;   // departure time from the parent's cell
            int parent;
            bool open;
            bool terminal;   // reached the goal in its last safe interval (cost includes the final turn)
            double cost;     // g of a terminal node plus the final turn
        };
        struct QueueItem
        {
            double f, g;
            int id;
            bool operator<(const QueueItem &o) const { return f != o.f ? f > o.f : g < o.g; }
        };

        double turnTime(double from, double to) const;
        double heuristic(std::uint32_t cell) const;
        bool moveClear(std::uint32_t cell, std::size_t move);
        bool lineOfSight(std::uint32_t a, std::uint32_t b);
        void generate(int fromId, Cell to);
        void addSuccessor(std::uint32_t cell, std::uint32_t interval, double heading, double g, double depart, int parent,
                          bool lastInterval);
        bool dominated(std::uint32_t cell, std::uint32_t interval, double heading, double g) const;
        Plan extract(int terminalId) const;

        const Grid &grid_;
        SafeIntervalTable &table_;
        SearchOptions options_;
        MotionTiming timing_;
        std::vector<std::pair<int, int>> moves_;
        std::vector<std::int8_t> moveClear_;                 // per cell and move: -1 unknown, 0 blocked, 1 clear
        std::unordered_map<std::uint64_t, bool> sightCache_; // parent shortcuts
        Point2 goalPoint_;
        std::uint32_t goalCell_ = 0;
        std::optional<double> goalHeading_;
        std::vector<Node> nodes_;
        std::priority_queue<QueueItem> open_;
        std::unordered_map<std::uint64_t, std::vector<int>> states_;  // (cell, interval) -> nodes
        std::uint64_t generated_ = 0;
    };
}

#endif
