#include "ompl_aatsipp/AATSIPP.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_aatsipp/FclValidityChecker.h"
#include "ompl_aatsipp/ParamParsing.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/TimeAugmentedMotionValidator.h"
#include "ompl_aatsipp/TimeAugmentedStateSpace.h"
#include "ompl_aatsipp/detail/SippSearch.h"
#include "CollisionRoots.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_aatsipp
{
    namespace
    {
        constexpr double kMaxStartTime = 1e9;

        // Beyond this the geometry's cell arithmetic leaves the range of int (see detail::forEachCellNear).
        constexpr double kMaxMetres = 1e6;

        // An unsigned parameter read as a signed integer: a string "-5" is refused with its own
        // value, not wrapped to 2^32 - 5 by the string conversion. `what` says what is valid.
        void declareUnsignedParam(ob::ParamSet &params, const std::string &name, const std::string &what,
                                  std::function<void(unsigned int)> set, std::function<unsigned int()> get, const std::string &range)
        {
            declareStrictParam<long>(
                params, "AATSIPP", name,
                [name, what, set](long n) {
                    if (n < 0 || n > static_cast<long>(std::numeric_limits<unsigned int>::max()))
                        throw ompl::Exception("AATSIPP: " + name + " must be " + what + ", got " + std::to_string(n));
                    set(static_cast<unsigned int>(n));
                },
                [get] { return static_cast<long>(get()); }, range);
        }

        /**
         * The first time from t on at which the obstacle's centre is at least R from p (it is
         * nearer at t), a microsecond late so that it is beyond R then; infinity when it never is.
         */
        double leavesReach(const DynamicObstacle &o, Point2 p, double R, double t)
        {
            const std::vector<TimedPose> &w = o.waypoints;
            for (std::size_t k = 0; k + 1 < w.size(); ++k)
            {
                const double t0 = std::max(t, w[k].t), t1 = w[k + 1].t;
                if (!(t1 > t0))
                    continue;
                const TimedPose a = o.at(t0);
                const double dt = t1 - w[k].t;
                const Point2 d{a.x - p.x, a.y - p.y}, v{(w[k + 1].x - w[k].x) / dt, (w[k + 1].y - w[k].y) / dt};
                if (detail::dot(d, d) >= R * R)
                    return t0 + 1e-6;
                // Where its centre leaves the disk of radius R about p, within this segment.
                double in, out;
                if (detail::crossing(d, v, R * R, in, out) && out <= t1 - t0)
                    return t0 + out + 1e-6;
            }
            return std::numeric_limits<double>::infinity();
        }

        template <typename T>
        void declare(ob::ParamSet &params, const std::string &name, std::function<void(T)> set, std::function<T()> get,
                     const std::string &range)
        {
            declareStrictParam<T>(params, "AATSIPP", name, std::move(set), std::move(get), range);
        }
    }

    AATSIPP::AATSIPP(const ob::SpaceInformationPtr &si) : ob::Planner(si, "AATSIPP")
    {
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        specs_.directed = true;
        specs_.multithreaded = false;

        // Every string is read by ParamParsing.h: "no" is false, "maybe" and "0.2m" are refused.
        ob::ParamSet &p = params();
        declare<bool>(p, "any_angle", [this](bool v) { setAnyAngle(v); }, [this] { return getAnyAngle(); }, "0,1");
        declare<bool>(p, "plan_for_turns", [this](bool v) { setPlanForTurns(v); }, [this] { return getPlanForTurns(); }, "0,1");
        declareUnsignedParam(
            p, "connectedness", "2..5 (2^k neighbourhood)", [this](unsigned int k) { setConnectedness(k); },
            [this] { return getConnectedness(); }, "2:1:5");
        declare<double>(p, "inflate", [this](double v) { setInflate(v); }, [this] { return getInflate(); }, "0.:0.05:2.");
        declare<bool>(p, "inflate_waits", [this](bool v) { setInflateWaits(v); }, [this] { return getInflateWaits(); }, "0,1");
        declare<double>(p, "acceleration", [this](double v) { setAcceleration(v); }, [this] { return getAcceleration(); },
                        "0.:0.5:50.");
        declare<bool>(p, "waive_inflation_at_ends", [this](bool v) { setWaiveInflationAtEnds(v); },
                      [this] { return getWaiveInflationAtEnds(); }, "0,1");
        declare<double>(p, "arrival_tolerance", [this](double v) { setArrivalTolerance(v); },
                        [this] { return getArrivalTolerance(); }, "0.:0.01:1.");

        addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_); });
        addPlannerProgressProperty("generated states INTEGER", [this] { return std::to_string(generated_); });
        addPlannerProgressProperty("evaluated moves INTEGER", [this] { return std::to_string(evaluatedMoves_); });
        addPlannerProgressProperty("best cost REAL", [this] { return std::to_string(solutionCost_); });
    }

    struct AATSIPP::PlanModel
    {
        const ob::StateValidityChecker *base;
        const Scenario *scenario;
        std::size_t replacements;
        double inflate;
        bool inflateWaits;
        bool planForTurns;
        double acceleration;
        std::vector<std::size_t> waived;
        bool operator==(const PlanModel &o) const
        {
            return base == o.base && scenario == o.scenario && replacements == o.replacements && inflate == o.inflate &&
                   inflateWaits == o.inflateWaits && planForTurns == o.planForTurns && acceleration == o.acceleration &&
                   waived == o.waived;
        }
    };

    AATSIPP::~AATSIPP() { freeDataStates(); }

    void AATSIPP::ensurePlanSpaceInformation()
    {
        const auto *base = dynamic_cast<const FclValidityChecker *>(si_->getStateValidityChecker().get());
        PlanModel model{base, scenario_.get(), replacements_, tableInflate_, inflateWaits_, planForTurns_, acceleration_, waived_};
        if (planSi_ && planModel_ && *planModel_ == model)
            return;
        auto si = std::make_shared<ob::SpaceInformation>(si_->getStateSpace());
        std::shared_ptr<const Scenario> scenario = scenario_;
        if (!replaced_.empty())
        {
            auto copy = std::make_shared<Scenario>(*scenario_);
            for (const auto &[i, o] : replaced_)
                copy->obstacles[i] = o;
            scenario = copy;
        }
        auto checker = base ? std::make_shared<FclValidityChecker>(si, *base, scenario, tableInflate_)
                            : std::make_shared<FclValidityChecker>(si, scenario, tableInflate_);
        checker->setWaivedObstacles(waived_);
        checker->setInflateWaits(inflateWaits_);
        si->setStateValidityChecker(checker);
        auto validator = std::make_shared<TimeAugmentedMotionValidator>(si);
        validator->setInstantaneousTurns(!planForTurns_);
        validator->setAcceleration(acceleration_);
        si->setMotionValidator(validator);
        si->setStateValidityCheckingResolution(si_->getStateValidityCheckingResolution());
        si->setup();
        planSi_ = std::move(si);
        planModel_ = std::make_unique<PlanModel>(std::move(model));
    }

    void AATSIPP::freeDataStates()
    {
        for (ob::State *s : dataStates_)
            si_->freeState(s);
        dataStates_.clear();
    }

    void AATSIPP::setAnyAngle(bool on) { anyAngle_ = on; }
    void AATSIPP::setPlanForTurns(bool on) { planForTurns_ = on; }

    void AATSIPP::setConnectedness(unsigned int k)
    {
        if (k < 2 || k > 5)
            throw ompl::Exception("AATSIPP: connectedness must be 2..5 (2^k neighbourhood), got " + std::to_string(k));
        connectedness_ = k;
    }

    void AATSIPP::setInflate(double metres)
    {
        if (!std::isfinite(metres) || metres < 0.0 || metres > kMaxMetres)
            throw ompl::Exception("AATSIPP: inflate must be a non-negative number of metres, at most 1e6, got " +
                                  std::to_string(metres));
        inflate_ = metres;
    }

    void AATSIPP::setInflateWaits(bool on) { inflateWaits_ = on; }

    double AATSIPP::getInflate() const
    {
        if (inflate_)
            return *inflate_;
        const auto *checker = dynamic_cast<const FclValidityChecker *>(si_->getStateValidityChecker().get());
        return checker ? checker->getInflate() : 0.0;
    }

    void AATSIPP::setAcceleration(double a)
    {
        if (!std::isfinite(a) || a < 0.0)
            throw ompl::Exception("AATSIPP: acceleration must be a non-negative number of m/s^2 (0 = instantaneous), got " +
                                  std::to_string(a));
        acceleration_ = a;
        tableStale_ = true;
    }

    void AATSIPP::setArrivalTolerance(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0.0 || seconds > kMaxStartTime)
            throw ompl::Exception("AATSIPP: arrival_tolerance must be a non-negative number of seconds, at most 1e9, got " +
                                  std::to_string(seconds));
        arrivalTolerance_ = seconds;
    }

    void AATSIPP::setTuning(const SearchTuning &tuning)
    {
        const double fraction = tuning.relativeArrivalTolerance;
        if (!std::isfinite(fraction) || fraction < 0.0 || fraction > 1.0)
            throw ompl::Exception("AATSIPP: SearchTuning::relativeArrivalTolerance must be a fraction between 0 and 1, got " +
                                  std::to_string(fraction));
        if (!(tuning.diveWindow >= 0.0))  // NaN too; +inf is no cap below the arrival bound
            throw ompl::Exception("AATSIPP: SearchTuning::diveWindow must be 0 or more seconds, got " +
                                  std::to_string(tuning.diveWindow));
        tuning_ = tuning;
    }

    void AATSIPP::setRelativeArrivalTolerance(double fraction)
    {
        SearchTuning tuning = tuning_;
        tuning.relativeArrivalTolerance = fraction;
        setTuning(tuning);
    }

    void AATSIPP::applySettings(const PlannerSettings &settings)
    {
        setAnyAngle(settings.anyAngle);
        setPlanForTurns(settings.planForTurns);
        setConnectedness(static_cast<unsigned int>(settings.connectedness));
        setInflate(settings.inflate);
    }

    void AATSIPP::setup()
    {
        ob::Planner::setup();
        auto scenario = scenarioOf(*si_);
        if (scenario != scenario_)
        {
            scenario_ = std::move(scenario);
            tableStale_ = true;
            replaced_.clear();
        }
        // The obstacles are bucketed and the search's per-cell arrays allocated here, outside
        // any termination condition; solve() only rebuilds them when a parameter changed since.
        ensureTable();
        ensureSearch();
    }

    void AATSIPP::clear()
    {
        ob::Planner::clear();
        searchHasData_ = false;  // the search object and its caches stay for the next solve()
        freeDataStates();
        expansions_ = generated_ = evaluatedMoves_ = 0;
        exhausted_ = false;
        solutionCost_ = std::numeric_limits<double>::infinity();
    }

    void AATSIPP::ensureTable()
    {
        const double inflate = getInflate();
        if (!table_ || tableStale_ || tableInflate_ != inflate)
        {
            waived_.clear();
            waivedAtStart_.clear();
            waivedUntil_.clear();
            waiverStale_ = false;
            const RobotSpec &robot = scenario_->robot;
            table_ = std::make_unique<SafeIntervalTable>(*scenario_, robot.radius,
                                                         MotionTiming{robot.moveSpeed, robot.rotationSpeed, acceleration_}, inflate);
            tableInflate_ = inflate;
            tableStale_ = false;
            for (const auto &[i, o] : replaced_)
                table_->replaceObstacle(i, o);
        }
        table_->setInflationScope(inflateWaits_ ? InflationScope::WaitsAndMoves : InflationScope::MovesOnly);
    }

    const DynamicObstacle &AATSIPP::obstacle(std::size_t i) const
    {
        const auto it = replaced_.find(i);
        return it != replaced_.end() ? it->second : scenario_->obstacles[i];
    }

    void AATSIPP::replaceObstacle(std::size_t i, const DynamicObstacle &o)
    {
        if (!table_)
            throw ompl::Exception("AATSIPP::replaceObstacle: call setup() first");
        if (i >= scenario_->obstacles.size())
            throw ompl::Exception("AATSIPP::replaceObstacle: obstacle " + std::to_string(i) + " of " +
                                  std::to_string(scenario_->obstacles.size()));
        replaced_[i] = o;
        ++replacements_;
        table_->replaceObstacle(i, o);
        waiverStale_ = true;
    }

    void AATSIPP::ensureSearch()
    {
        detail::SearchOptions options;
        options.anyAngle = anyAngle_;
        options.planForTurns = planForTurns_;
        options.connectedness = connectedness_;
        options.moveSpeed = scenario_->robot.moveSpeed;
        options.rotationSpeed = scenario_->robot.rotationSpeed;
        options.radius = scenario_->robot.radius;
        options.acceleration = acceleration_;
        options.gridHeuristic = tuning_.gridHeuristic;
        options.greedyTieExpansions = tuning_.greedyTieExpansions;
        options.greedyTieExpansionsPerCell = tuning_.greedyTieExpansionsPerCell;
        options.relativeToleranceAfter = tuning_.relativeToleranceAfter;
        options.arrivalTolerance = arrivalTolerance_;
        options.relativeArrivalTolerance = tuning_.relativeArrivalTolerance;
        options.diveWindow = tuning_.diveWindow;
        if (search_ && searchTable_ == table_.get() && *searchOptions_ == options)
            return;
        search_ = std::make_unique<detail::SippSearch>(scenario_->grid, *table_, options);
        searchOptions_ = std::make_unique<detail::SearchOptions>(options);
        searchTable_ = table_.get();
    }

    ob::PlannerStatus AATSIPP::solveWithin(double seconds)
    {
        if (!(seconds > 0.0))
            throw ompl::Exception("AATSIPP: the time limit must be a positive number of seconds (inf for none), got " +
                                  std::to_string(seconds));
        // ompl::time::seconds() adds the limit to the clock in 64-bit nanoseconds, which
        // overflows past 292 years: a limit of 1e10 s would read as one already reached.
        if (seconds > kLongestTimeLimit)
            return solve(ob::plannerNonTerminatingCondition());
        // Without an evaluation thread: the search polls the condition every 32 expansions.
        return solve(ob::timedPlannerTerminationCondition(seconds));
    }

    ob::PlannerStatus AATSIPP::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        expansions_ = generated_ = evaluatedMoves_ = 0;
        exhausted_ = false;
        solutionCost_ = std::numeric_limits<double>::infinity();

        // Every solve() plans afresh from the first start, also without clear() in between.
        pis_.restart();
        const ob::State *start = pis_.nextStart();
        if (start == nullptr)
        {
            OMPL_ERROR("%s: no start state", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        const auto *s = start->as<TimeAugmentedStateSpace::StateType>();
        // Beyond ~1e9 s a double no longer resolves the microseconds a turn or a move lasts.
        if (!(s->getTime() >= 0.0 && s->getTime() <= kMaxStartTime))
        {
            OMPL_ERROR("%s: start time %g s is outside [0, %g] s", getName().c_str(), s->getTime(), kMaxStartTime);
            return ob::PlannerStatus::INVALID_START;
        }
        const Grid &grid = scenario_->grid;
        const auto startCell = grid.cellCenteredAt({s->getX(), s->getY()});
        if (!startCell)
        {
            OMPL_ERROR("%s: start (%g, %g) is not at a cell centre", getName().c_str(), s->getX(), s->getY());
            return ob::PlannerStatus::INVALID_START;
        }

        const auto *goal = dynamic_cast<const ob::GoalState *>(pdef_->getGoal().get());
        if (goal == nullptr)
        {
            OMPL_ERROR("%s: the goal must be a GoalState or SpaceTimeGoal", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        const auto *g = goal->getState()->as<TimeAugmentedStateSpace::StateType>();
        const auto goalCell = grid.cellCenteredAt({g->getX(), g->getY()});
        if (!goalCell)
        {
            OMPL_ERROR("%s: goal (%g, %g) is not at a cell centre", getName().c_str(), g->getX(), g->getY());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        std::optional<double> goalHeading = g->getYaw();
        if (const auto *stg = dynamic_cast<const SpaceTimeGoal *>(goal))
            goalHeading = stg->getHeading();

        ensureTable();
        const double inflate = tableInflate_;
        // Obstacles within the inflation of the start now are checked at contact until they leave
        // it (no plan could keep the inflation from them before); those that end within it of the
        // goal only where they rest there for ever (the robot keeps the inflation from them while
        // they move).
        std::vector<std::size_t> waived, atStart, atGoal;
        std::vector<double> until;
        if (inflate > 0.0 && waiveAtEnds_)
        {
            const Point2 sp = grid.center(*startCell), gp = grid.center(*goalCell);
            for (std::size_t i = 0; i < scenario_->obstacles.size(); ++i)
            {
                const DynamicObstacle &o = obstacle(i);
                const double R = scenario_->robot.radius + o.radius + inflate;
                const TimedPose now = o.at(s->getTime()), last = o.at(o.endTime());
                const bool nearStart = std::hypot(now.x - sp.x, now.y - sp.y) < R;
                const bool nearGoal = std::hypot(last.x - gp.x, last.y - gp.y) < R;
                if (nearStart || nearGoal)
                    waived.push_back(i);
                if (nearStart)
                {
                    atStart.push_back(i);
                    until.push_back(leavesReach(o, sp, R, s->getTime()));
                }
                else if (nearGoal)
                    atGoal.push_back(i);
            }
        }
        const auto applyWaiver = [&](const std::vector<double> &ends) {
            if (waived != waived_ || atStart != waivedAtStart_ || ends != waivedUntil_ || waiverStale_)
            {
                table_->waiveInflation(atStart, atGoal, ends);
                waived_ = waived;
                waivedAtStart_ = atStart;
                waivedUntil_ = ends;
                waiverStale_ = false;
            }
        };
        applyWaiver(until);
        ensureSearch();
        searchHasData_ = true;

        detail::SearchQuery query{*startCell, s->getTime(), s->getYaw(), *goalCell, goalHeading};
        detail::SearchResult r = search_->run(query, [&ptc] { return ptc.eval(); });
        // A waiver that ends can leave no plan where one on the obstacle's whole way has one (it
        // parks beside the only way on): then the whole way, as the last resort before no plan.
        if (r.outcome == detail::SearchOutcome::NoPath &&
            std::any_of(until.begin(), until.end(), [](double u) { return std::isfinite(u); }))
        {
            const std::uint64_t before = r.expansions, generatedBefore = r.generated, movesBefore = r.evaluatedMoves;
            applyWaiver(std::vector<double>(until.size(), std::numeric_limits<double>::infinity()));
            r = search_->run(query, [&ptc] { return ptc.eval(); });
            r.expansions += before;
            r.generated += generatedBefore;
            r.evaluatedMoves += movesBefore;
        }
        expansions_ = r.expansions;
        generated_ = r.generated;
        evaluatedMoves_ = r.evaluatedMoves;

        switch (r.outcome)
        {
            case detail::SearchOutcome::InvalidStart:
                OMPL_ERROR("%s: %s", getName().c_str(), r.message.c_str());
                return ob::PlannerStatus::INVALID_START;
            case detail::SearchOutcome::InvalidGoal:
                OMPL_ERROR("%s: %s", getName().c_str(), r.message.c_str());
                return ob::PlannerStatus::INVALID_GOAL;
            case detail::SearchOutcome::Timeout:
                OMPL_INFORM("%s: %s", getName().c_str(), r.message.c_str());
                return ob::PlannerStatus::TIMEOUT;
            case detail::SearchOutcome::NoPath:
                exhausted_ = true;
                OMPL_INFORM("%s: %s", getName().c_str(), r.message.c_str());
                return ob::PlannerStatus::ABORT;
            case detail::SearchOutcome::Solved:
                break;
        }

        // The path judges by this plan's model (see the class comment). The states are handed
        // over rather than copied (PathGeometric's copy clones every state).
        ensurePlanSpaceInformation();
        og::PathGeometric built = toPath(planSi_, r.plan);
        auto path = std::make_shared<og::PathGeometric>(planSi_);
        path->getStates().swap(built.getStates());
        solutionCost_ = r.plan.cost();
        ob::PlannerSolution solution(path);
        solution.setPlannerName(getName());
        solution.cost_ = ob::Cost(solutionCost_);
        pdef_->addSolutionPath(solution);
        OMPL_INFORM("%s: arrival at t = %.6f s, %llu expansions, %llu generated states", getName().c_str(), solutionCost_,
                    static_cast<unsigned long long>(expansions_), static_cast<unsigned long long>(generated_));
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void AATSIPP::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["expansions INTEGER"] = std::to_string(expansions_);
        data.properties["generated states INTEGER"] = std::to_string(generated_);
        data.properties["evaluated moves INTEGER"] = std::to_string(evaluatedMoves_);
        data.properties["search exhausted BOOLEAN"] = exhausted_ ? "1" : "0";
        data.properties["waived obstacles INTEGER"] = std::to_string(waived_.size());
        if (!search_ || !searchHasData_)
            return;
        const auto visited = search_->visited();
        auto &states = const_cast<std::vector<ob::State *> &>(dataStates_);
        const std::size_t first = states.size();
        for (const auto &v : visited)
        {
            ob::State *st = si_->allocState();
            st->as<TimeAugmentedStateSpace::StateType>()->set(v.pose.x, v.pose.y, v.pose.yaw, v.pose.t);
            states.push_back(st);
        }
        for (std::size_t i = 0; i < visited.size(); ++i)
        {
            const ob::PlannerDataVertex vertex(states[first + i]);
            if (visited[i].parent < 0)
                data.addStartVertex(vertex);
            else
                data.addEdge(ob::PlannerDataVertex(states[first + visited[i].parent]), vertex);
        }
    }
}
