#include "ompl_aatsipp/PlanScenario.h"

#include <chrono>

#include <ompl/geometric/PathGeometric.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/ScenarioSetup.h"

namespace ompl_aatsipp
{
    namespace
    {
        double secondsSince(std::chrono::steady_clock::time_point begin)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        }
    }

    PlanOutcome planScenario(const std::shared_ptr<const Scenario> &scenario, const PlanRequest &request)
    {
        auto si = createSpaceInformation(scenario);
        auto pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        planner->applySettings(request.settings.over(scenario->settings));
        if (request.acceleration)
            planner->setAcceleration(*request.acceleration);
        if (request.arrivalTolerance)
            planner->setArrivalTolerance(*request.arrivalTolerance);
        if (request.relativeArrivalTolerance)
            planner->setRelativeArrivalTolerance(*request.relativeArrivalTolerance);
        if (request.diveWindow)
        {
            SearchTuning tuning = planner->getTuning();
            tuning.diveWindow = *request.diveWindow;
            planner->setTuning(tuning);
        }
        if (request.inflateWaits)
            planner->setInflateWaits(*request.inflateWaits);
        planner->setProblemDefinition(pdef);

        PlanOutcome out;
        auto begin = std::chrono::steady_clock::now();
        planner->setup();
        out.setupSeconds = secondsSince(begin);
        begin = std::chrono::steady_clock::now();
        out.status = planner->solveWithin(request.timeLimit);
        out.solveSeconds = secondsSince(begin);

        out.searchExhausted = planner->searchExhausted();
        out.settings.anyAngle = planner->getAnyAngle();
        out.settings.planForTurns = planner->getPlanForTurns();
        out.settings.connectedness = static_cast<int>(planner->getConnectedness());
        out.settings.inflate = planner->getInflate();
        out.acceleration = planner->getAcceleration();
        out.inflateWaits = planner->getInflateWaits();
        out.expansions = planner->getExpansions();
        out.generated = planner->getGeneratedStates();
        if (out.status == ompl::base::PlannerStatus::EXACT_SOLUTION)
            out.plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        return out;
    }

    VerifierOptions verifierOptionsFor(const PlanOutcome &outcome)
    {
        VerifierOptions options;
        options.instantaneousTurns = !outcome.settings.planForTurns;
        options.acceleration = outcome.acceleration;
        return options;
    }
}
