// The paper's Tables 1 to 3 and the robustness table, beside the paper's numbers, and the CSV
// files of every run and every collision.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "Experiment.h"
#include "ompl_aatsipp/io/WriteFile.h"

namespace ompl_aatsipp::paper
{
    namespace
    {
        // The columns writeRun() writes: runs.csv and aa-sipp-m-runs.csv.
        constexpr const char *kRunHeader =
            "task,inflate,a_max,solved,verified,cost,planning_ms,dynamic_free,static_free,rmse1,rmse2,min_dynamic_clearance,"
            "reference_within_limits,reference_max_speed,reference_max_acceleration,inflate_waits\n";

        void writeRun(std::ostream &csv, std::size_t task, double inflate, double aMax, const PlanResult &p, const Execution &e,
                      bool inflateWaits)
        {
            csv << task << ',' << inflate << ',' << aMax << ',' << p.solved << ',' << p.verified << ','
                << (p.solved ? p.cost : std::nan("")) << ',' << p.planningTime * 1e3 << ',' << e.dynamicFree << ',' << e.staticFree
                << ',' << e.rmse1 << ',' << e.rmse2 << ',' << e.minDynamicClearance << ',' << e.referenceWithinLimits << ','
                << e.referenceMaxSpeed << ',' << e.referenceMaxAcceleration << ',' << inflateWaits << '\n';
        }

        double mean(const std::vector<double> &v)
        {
            double s = 0.0;
            for (double x : v)
                s += x;
            return v.empty() ? std::nan("") : s / v.size();
        }
    }

    void writeResults(const Results &r, const std::string &outDir)
    {
        const std::vector<double> &inflates = r.inflates, &aMaxes = r.aMaxes;
        const std::vector<PlanResult> &plans = r.plans, &movesOnlyPlans = r.movesOnlyPlans, &awarePlans = r.awarePlans;
        const std::vector<Execution> &runs = r.runs, &movesOnlyRuns = r.movesOnlyRuns, &awareRuns = r.awareRuns;
        const std::vector<AwarePairing> &aware = r.aware;
        const std::vector<ctl::TrackingAwarePlanning> &awareSettings = r.awareSettings;
        const std::vector<Condition> &conditions = r.conditions;
        const std::vector<std::size_t> &pairings = r.pairings, &robustOk = r.robustOk, &robustN = r.robustN,
                                       &robustEarly = r.robustEarly;
        const std::size_t T = r.tasks, I = inflates.size(), A = aMaxes.size(), W = aware.size(), C = conditions.size(),
                          P = pairings.size();
        const double wall = r.wall;
        const unsigned threads = r.threads;

        std::filesystem::create_directories(outDir);
        std::ostringstream runsCsv, colCsv;
        runsCsv << kRunHeader;
        colCsv << "task,inflate,a_max,obstacle,time,depth,planned_clearance,deviation_plan,deviation_reference,along_track,"
                  "planned_at_rest,cause\n";
        std::map<std::string, int> causes;
        for (std::size_t d = 0; d < I; ++d)
            for (std::size_t i : r.taskList)
            {
                const PlanResult &p = plans[d * T + i];
                for (std::size_t a = 0; a < A; ++a)
                {
                    const Execution &e = runs[(d * T + i) * A + a];
                    writeRun(runsCsv, i, inflates[d], aMaxes[a], p, e, true);
                    for (const Collision &c : e.collisions)
                    {
                        colCsv << i << ',' << inflates[d] << ',' << aMaxes[a] << ',' << c.obstacle << ',' << c.time << ',' << c.depth
                               << ',' << c.plannedClearance << ',' << c.deviationPlan << ',' << c.deviationReference << ','
                               << c.alongTrack << ',' << c.plannedAtRest << ',' << c.cause << '\n';
                        if (inflates[d] == 0.0)
                            ++causes[c.cause];
                    }
                }
            }
        for (std::size_t d = 0; d < I; ++d)
            for (std::size_t i : r.taskList)
                for (std::size_t a = 0; a < A && inflates[d] != 0.0; ++a)
                    writeRun(runsCsv, i, inflates[d], aMaxes[a], movesOnlyPlans[d * T + i], movesOnlyRuns[(d * T + i) * A + a], false);
        if (!r.peerPlans.empty())
        {
            std::ostringstream peerCsv;
            peerCsv << kRunHeader;
            for (std::size_t d = 0; d < I; ++d)
                for (std::size_t i = 0; i < T; ++i)
                    for (std::size_t a = 0; a < A; ++a)
                        writeRun(peerCsv, i, inflates[d], aMaxes[a], r.peerPlans[d * T + i], r.peerRuns[(d * T + i) * A + a], false);
            io::writeFileAtomically(outDir + "/aa-sipp-m-runs.csv", peerCsv.str());
        }
        io::writeFileAtomically(outDir + "/runs.csv", runsCsv.str());
        io::writeFileAtomically(outDir + "/collisions.csv", colCsv.str());
        if (r.taskList.size() != T)
            return;  // a shard's: the tables need every task (the merge writes them)

        const double paperSuccess[3] = {57, 69, 73}, paperRmse1[3] = {0.06980, 0.04705, 0.03077}, paperRmse2[3] = {0.02156, 0.01997, 0.01878};
        const auto paperIdx = [&](double a) { return a == 5.0 ? 0 : a == 8.0 ? 1 : a == 15.0 ? 2 : -1; };
        std::ostringstream out;
        out.precision(4);
        std::size_t solved0 = 0;
        for (std::size_t i = 0; i < T; ++i)
            solved0 += plans[i].solved;
        out << "Instances: seed " << r.seed << ", " << r.obstacles << " obstacles, " << T << " tasks; " << solved0
            << " tasks solved by the planner without inflation (unsolved tasks are counted as failures of the planner, not of "
               "the execution, and left out of the rates below). Wall time " << wall << " s on " << threads << " threads.\n\n";
        out << "Table 1 (inflate = " << inflates[0] << "): success = no collision with a dynamic obstacle (the paper's measure); "
            << "the column 'incl. static' also requires no contact with blocked cells.\n\n"
            << "| a_max | success | paper | incl. static | RMSE1 | paper | RMSE2 | paper | reference within limits |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
        for (std::size_t a = 0; a < A; ++a)
        {
            std::vector<double> r1, r2;
            std::size_t ok = 0, okStatic = 0, limits = 0, n = 0;
            for (std::size_t i = 0; i < T; ++i)
            {
                if (!plans[i].solved)
                    continue;
                const Execution &e = runs[i * A + a];
                ++n;
                ok += e.dynamicFree;
                okStatic += e.dynamicFree && e.staticFree;
                limits += e.referenceWithinLimits;
                r1.push_back(e.rmse1);
                r2.push_back(e.rmse2);
            }
            const int p = paperIdx(aMaxes[a]);
            out << "| " << aMaxes[a] << " | " << 100.0 * ok / n << " % | " << (p >= 0 ? std::to_string(int(paperSuccess[p])) + " %" : "-")
                << " | " << 100.0 * okStatic / n << " % | " << mean(r1) << " | " << (p >= 0 ? std::to_string(paperRmse1[p]) : "-") << " | "
                << mean(r2) << " | " << (p >= 0 ? std::to_string(paperRmse2[p]) : "-") << " | " << limits << "/" << n << " |\n";
        }

        const double paperT2[3][4] = {{72, 82, 86, 84}, {82, 86, 87, 85}, {86, 86, 87, 85}};
        const double paperCost[4] = {100.3, 100.96, 101.45, 103.7};
        // Success rate and cost at each inflate of one set of plans, with the paper's in brackets.
        // Costs are normalised by base's plans at the first inflate (0).
        const auto table2 = [&](const std::vector<PlanResult> &planned, const std::vector<Execution> &executed,
                                const std::vector<PlanResult> &base) {
            out << "| a_max |";
            for (std::size_t d = 0; d < I; ++d)
                out << " inflate " << inflates[d] << " success | cost |";
            out << "\n|---|";
            for (std::size_t d = 0; d < I; ++d)
                out << "---|---|";
            out << "\n";
            for (std::size_t a = 0; a < A; ++a)
            {
                out << "| " << aMaxes[a] << " |";
                for (std::size_t d = 0; d < I; ++d)
                {
                    std::size_t ok = 0, n = 0;
                    std::vector<double> rel;
                    for (std::size_t i = 0; i < T; ++i)
                    {
                        const PlanResult &p = planned[d * T + i];
                        if (!p.solved)
                            continue;
                        ++n;
                        ok += executed[(d * T + i) * A + a].dynamicFree;
                        if (base[i].solved)
                            rel.push_back(100.0 * p.cost / base[i].cost);
                    }
                    const int p = paperIdx(aMaxes[a]);
                    const int q = inflates[d] == 0.05 ? 0 : inflates[d] == 0.1 ? 1 : inflates[d] == 0.2 ? 2 : inflates[d] == 0.5 ? 3 : -1;
                    out << " " << 100.0 * ok / std::max<std::size_t>(n, 1) << " %";
                    if (p >= 0 && q >= 0)
                        out << " (" << paperT2[p][q] << " %)";
                    out << " | " << mean(rel) << " %";
                    if (q >= 0)
                        out << " (" << paperCost[q] << " %)";
                    out << " |";
                }
                out << "\n";
            }
            out << "| planner solved |";
            for (std::size_t d = 0; d < I; ++d)
            {
                std::size_t n = 0;
                for (std::size_t i = 0; i < T; ++i)
                    n += planned[d * T + i].solved;
                out << " " << n << " / " << T << " | |";
            }
            out << "\n";
        };
        out << "\nTable 2: success rate and mean planned cost normalised by the uninflated plan's cost (tasks solved at both), "
               "paper's values in brackets.\n\n";
        table2(plans, runs, plans);
        out << "\nTable 2 with AA-SIPP-m's inflation (inflate_waits = 0: the margin in move checks only, the waits keep "
               "contact as their only limit), same measures.\n\n";
        table2(movesOnlyPlans, movesOnlyRuns, plans);
        if (!r.peerPlans.empty())
        {
            out << "\nTable 2 for AA-SIPP-m's own plans of the same tasks (its inflatecollisionintervals = inflate, in move "
                   "checks only), executed by the same controller; costs normalised by its own uninflated plans.\n\n";
            table2(r.peerPlans, r.peerRuns, r.peerPlans);
        }
        out << "\nCollision causes without inflation (all a_max together):\n\n| cause | collisions |\n|---|---|\n";
        for (const auto &[cause, n] : causes)
            out << "| " << cause << " | " << n << " |\n";
        // Table 3: tracking-aware planning against the paper's best configuration (instantaneous plan, inflate 0.2).
        std::size_t best = I;
        for (std::size_t d = 0; d < I; ++d)
            if (std::abs(inflates[d] - 0.2) < 1e-12)
                best = d;
        out << "\nTable 3: tracking-aware planning (acceleration = a_max, inflate = the closed loop's error bound), "
               "success over executions of solved plans, and mean arrival time over the tasks solved by both it and the paper's "
               "best configuration (instantaneous plan, inflate 0.2).\n\n"
            << "| configuration | a_max | inflate (m) | planner solved | success | incl. static | mean arrival | paper-best arrival "
               "| max dev. from reference (m) | reference within limits | executed within limits |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (std::size_t w = 0; w < W; ++w)
            for (std::size_t a = 0; a < A; ++a)
            {
                std::size_t n = 0, ok = 0, okStatic = 0, refOk = 0, exeOk = 0;
                double maxDev = 0.0;
                std::vector<double> ours, theirs;
                for (std::size_t i = 0; i < T; ++i)
                {
                    const PlanResult &p = awarePlans[(w * A + a) * T + i];
                    const Execution &e = awareRuns[(w * A + a) * T + i];
                    if (!p.solved)
                        continue;
                    ++n;
                    ok += e.dynamicFree;
                    okStatic += e.dynamicFree && e.staticFree;
                    refOk += e.referenceWithinLimits;
                    exeOk += e.executedWithinLimits;
                    maxDev = std::max(maxDev, e.maxDeviation2);
                    if (best < I && plans[best * T + i].solved)
                    {
                        ours.push_back(p.cost);
                        theirs.push_back(plans[best * T + i].cost);
                    }
                }
                out << "| " << aware[w].name << " | " << aMaxes[a] << " | " << awareSettings[w * A + a].inflate << " | " << n << " / " << T << " | "
                    << 100.0 * ok / std::max<std::size_t>(n, 1) << " % | " << 100.0 * okStatic / std::max<std::size_t>(n, 1) << " % | "
                    << mean(ours) << " s | " << mean(theirs) << " s | " << maxDev << " | " << refOk << "/" << n << " | " << exeOk << "/"
                    << n << " |\n";
            }
        {
            std::size_t refOk = 0, n = 0;
            for (std::size_t i = 0; i < T; ++i)
                for (std::size_t a = 0; a < A; ++a)
                    if (plans[i].solved)
                    {
                        ++n;
                        refOk += runs[i * A + a].referenceWithinLimits;
                    }
            out << "\nThe paper's pairing (instantaneous plan, inflate " << inflates[0] << "): the reference stays within v_max and a_max in "
                << refOk << " of " << n << " executions.\n";
        }
        out << "\nRobustness: success (no dynamic collision) of solved plans when the world differs from the plan's assumptions.\n\n"
            << "| pairing | condition |";
        for (std::size_t a = 0; a < A; ++a)
            out << " a_max " << aMaxes[a] << " |";
        out << "\n|---|---|";
        for (std::size_t a = 0; a < A; ++a)
            out << "---|";
        out << "\n";
        for (std::size_t pairing = 0; pairing < P; ++pairing)
            for (std::size_t c = 0; c < C; ++c)
            {
                out << "| " << (pairings[pairing] == W ? "paper-best (instantaneous plan, inflate 0.2)" : aware[pairings[pairing]].name)
                    << " | " << conditions[c].name
                    << " |";
                for (std::size_t a = 0; a < A; ++a)
                {
                    const std::size_t k = (pairing * C + c) * A + a;
                    out << " " << 100.0 * robustOk[k] / std::max<std::size_t>(robustN[k], 1) << " % (" << robustN[k] << " runs, "
                        << robustN[k] - robustOk[k] << " failed, " << robustEarly[k] << " in the first second) |";
                }
                out << "\n";
            }
        std::size_t verified = 0, solvedAll = 0;
        for (const auto *set : {&plans, &movesOnlyPlans, &awarePlans})
            for (const PlanResult &p : *set)
            {
                solvedAll += p.solved;
                verified += p.verified;
            }
        out << "\nEvery plan checked by the independent verifier: " << verified << " of " << solvedAll << " valid.\n";
        io::writeFileAtomically(outDir + "/tables.md", out.str());
        std::printf("%s", out.str().c_str());
    }
}
