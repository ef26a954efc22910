// The planner on small fuzzed scenarios. The bytes are decoded into a grid of at most 12 x 12
// cells, a robot, up to four obstacles and the planner settings; what Scenario::validate accepts
// is planned with AATSIPP. Oracles: an exact solution must pass the independent plan verifier,
// and a second planner on the same inputs must return the same bits (determinism).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_aatsipp/AATSIPP.h"
#include "ompl_aatsipp/PlanVerifier.h"
#include "ompl_aatsipp/ScenarioSetup.h"
#include "ompl_aatsipp/io/PlanJson.h"
#include "ompl_aatsipp/io/ScenarioJson.h"

namespace ob = ompl::base;
using namespace ompl_aatsipp;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    /** Reads the input front to back; past its end every read is 0. */
    class Bytes
    {
    public:
        Bytes(const uint8_t *data, std::size_t size) : data_(data), size_(size) {}
        unsigned byte() { return pos_ < size_ ? data_[pos_++] : 0u; }
        double unit() { return byte() / 255.0; }
        /** Usually a tame value in [lo, hi]; one time in 16 the raw bits of a double, to reach the extremes. */
        double value(double lo, double hi)
        {
            if ((byte() & 15u) != 15u)
                return lo + (hi - lo) * unit();
            std::uint64_t bits = 0;
            for (int k = 0; k < 8; ++k)
                bits = bits << 8 | byte();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            return v;
        }

    private:
        const uint8_t *data_;
        std::size_t size_;
        std::size_t pos_ = 0;
    };

    Scenario decode(Bytes &in)
    {
        Scenario s;
        const int w = 2 + static_cast<int>(in.byte() % 11), h = 2 + static_cast<int>(in.byte() % 11);
        const double cs = (in.byte() & 1u) ? 1.0 : 0.25 + 1.75 * in.unit();
        s.grid = Grid(w, h, cs);
        const unsigned density = in.byte() % 96;
        for (int r = 0; r < h; ++r)
            for (int c = 0; c < w; ++c)
                s.grid.setBlocked({c, r}, in.byte() < density);
        const auto cell = [&] {
            const unsigned k = (in.byte() << 8 | in.byte()) % static_cast<unsigned>(w * h);
            return Cell{static_cast<int>(k % w), static_cast<int>(k / w)};
        };
        s.robot.radius = in.value(0.05 * cs, 0.55 * cs);
        s.robot.moveSpeed = in.value(0.2, 3.0);
        s.robot.rotationSpeed = in.value(0.1, 6.0);
        s.robot.start = cell();
        s.robot.goal = (in.byte() & 7u) == 0 ? s.robot.start : cell();
        s.robot.startHeading = in.value(-kPi, kPi);
        if (in.byte() & 1u)
            s.robot.goalHeading = in.value(-kPi, kPi);
        s.grid.setBlocked(s.robot.start, false);
        s.grid.setBlocked(s.robot.goal, false);

        const unsigned flags = in.byte();
        s.settings.anyAngle = flags & 1u;
        s.settings.planForTurns = flags & 2u;
        s.settings.connectedness = 2 + static_cast<int>((flags >> 2) % 4);
        s.settings.inflate = (flags & 64u) ? in.value(0.0, 0.3 * cs) : 0.0;

        const unsigned n = in.byte() % 5;
        for (unsigned i = 0; i < n; ++i)
        {
            DynamicObstacle o;
            o.id = "o" + std::to_string(i);
            o.radius = in.value(0.05 * cs, 0.6 * cs);
            const unsigned m = 1 + in.byte() % 5;
            double t = 0.0;
            for (unsigned k = 0; k < m; ++k)
            {
                Point2 p;
                if (in.byte() & 1u)
                    p = s.grid.center(cell());  // AA-SIPP-m obstacles move between cell centres
                else
                    p = {in.value(0.0, w * cs), in.value(0.0, h * cs)};
                o.waypoints.push_back({t, p.x, p.y, in.value(-kPi, kPi)});
                t += (in.byte() & 3u) == 0 ? 0.0 : in.value(0.0, 4.0);
            }
            s.obstacles.push_back(o);
        }
        return s;
    }

    struct Outcome
    {
        ob::PlannerStatus status;
        Plan plan;
        bool waived = false;  // some obstacle was checked without inflation (AATSIPP::setWaiveInflationAtEnds)
    };

    Outcome plan(const std::shared_ptr<const Scenario> &s)
    {
        const ob::SpaceInformationPtr si = createSpaceInformation(s, s->settings.inflate);
        const ob::ProblemDefinitionPtr pdef = createProblemDefinition(si);
        auto planner = std::make_shared<AATSIPP>(si);
        planner->applySettings(s->settings);
        planner->setProblemDefinition(pdef);
        planner->setup();
        Outcome out{planner->solve(ob::timedPlannerTerminationCondition(5.0)), {}};
        out.waived = !planner->getWaivedObstacles().empty();
        if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
            out.plan = toPlan(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
        return out;
    }

    bool sameBits(const Plan &a, const Plan &b)
    {
        // memcmp of an empty vector's data() (null) would itself be undefined behaviour.
        return a.waypoints.size() == b.waypoints.size() &&
               (a.waypoints.empty() ||
                std::memcmp(a.waypoints.data(), b.waypoints.data(), a.waypoints.size() * sizeof(TimedPose)) == 0);
    }
}

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, std::size_t size)
{
    Bytes in(data, size);
    auto s = std::make_shared<Scenario>(decode(in));
    try
    {
        s->validate();
    }
    catch (const ScenarioError &)
    {
        return 0;
    }
    // Triage: OMPL_AATSIPP_FUZZ_PRINT=1 fuzz_planner <input> prints the decoded scenario as JSON.
    static const bool print = std::getenv("OMPL_AATSIPP_FUZZ_PRINT") != nullptr;
    if (print)
        std::fprintf(stderr, "%s", io::scenarioToJson(*s).c_str());
    const Outcome first = plan(s);
    if (first.status == ob::PlannerStatus::TIMEOUT)
        return 0;  // a slow input is reported by libFuzzer's -timeout, not here
    if (first.status == ob::PlannerStatus::EXACT_SOLUTION)
    {
        if (print)
            std::fprintf(stderr, "%s", io::planToJson(first.plan).c_str());
        // Never a physical contact; the inflated margin too, unless the planner waived it for an
        // obstacle at the start or the goal (the verifier takes one inflation for all obstacles).
        for (const double inflate : {0.0, first.waived ? 0.0 : s->settings.inflate})
        {
            VerifierOptions options;
            options.inflate = inflate;
            options.instantaneousTurns = !s->settings.planForTurns;
            const VerificationReport report = verifyPlan(*s, first.plan, options);
            if (!report.valid)
            {
                std::fprintf(stderr, "verifier (inflate %g):\n", inflate);
                for (const std::string &v : report.violations)
                    std::fprintf(stderr, "  %s\n", v.c_str());
                std::abort();
            }
        }
    }
    const Outcome second = plan(s);
    if (ob::PlannerStatus::StatusType(second.status) != ob::PlannerStatus::StatusType(first.status) || !sameBits(first.plan, second.plan))
    {
        std::fprintf(stderr, "non-deterministic: status %s then %s\n", first.status.asString().c_str(),
                     second.status.asString().c_str());
        std::abort();
    }
    return 0;
}
