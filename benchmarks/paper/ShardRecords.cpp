// The paper experiment's shard records: every plan and execution of a shard's tasks, written at
// full precision, so that the merge computes the tables from the very numbers one run has.
#include <set>
#include <stdexcept>

#include "Experiment.h"

namespace ompl_aatsipp::paper
{
    namespace
    {
        const char *const kSets[] = {"plans", "moves-only", "aware"};

        void writePlan(std::string &out, int set, std::size_t index, const PlanResult &p)
        {
            out += std::string("plan\t") + kSets[set] + '\t' + std::to_string(index) + '\t' + std::to_string(p.solved) + '\t' +
                   std::to_string(p.verified) + '\t' + bench::exact(p.cost) + '\t' + bench::exact(p.planningTime) + '\n';
        }

        void writeExecution(std::string &out, int set, std::size_t index, const Execution &e)
        {
            out += std::string("run\t") + kSets[set] + '\t' + std::to_string(index);
            for (bool b : {e.dynamicFree, e.staticFree, e.referenceWithinLimits, e.executedWithinLimits})
                out += '\t' + std::to_string(b);
            for (double v : {e.rmse1, e.rmse2, e.minDynamicClearance, e.referenceMaxSpeed, e.referenceMaxAcceleration, e.executedMaxSpeed,
                             e.executedMaxAcceleration, e.maxDeviation2})
                out += '\t' + bench::exact(v);
            out += '\n';
            for (const Collision &c : e.collisions)
            {
                out += std::string("collision\t") + kSets[set] + '\t' + std::to_string(index) + '\t' + bench::escapeField(c.obstacle);
                for (double v : {c.time, c.depth, c.plannedClearance, c.deviationPlan, c.deviationReference, c.alongTrack})
                    out += '\t' + bench::exact(v);
                out += '\t' + std::to_string(c.plannedAtRest) + '\n';
            }
        }

        int setOf(const bench::ShardRecord &r)
        {
            for (int k = 0; k < 3; ++k)
                if (r.fields[1] == kSets[k])
                    return k;
            throw std::invalid_argument(r.where + ": unknown set '" + r.fields[1] + "'");
        }

        bool toBool(const bench::ShardRecord &r, std::size_t field)
        {
            const std::size_t v = bench::toSize(r, field);
            if (v > 1)
                throw std::invalid_argument(r.where + ": field " + std::to_string(field + 1) + " is not 0 or 1");
            return v == 1;
        }
    }

    std::string shardRecords(const Results &r)
    {
        const std::size_t T = r.tasks, I = r.inflates.size(), A = r.aMaxes.size(), W = r.aware.size();
        std::string out = "meta\t" + std::to_string(r.obstacles) + '\t' + bench::exact(r.wall) + '\t' + std::to_string(r.threads) + '\n';
        for (std::size_t i : r.taskList)
        {
            out += "task\t" + std::to_string(i) + '\n';
            for (std::size_t d = 0; d < I; ++d)
            {
                writePlan(out, 0, d * T + i, r.plans[d * T + i]);
                writePlan(out, 1, d * T + i, r.movesOnlyPlans[d * T + i]);
                for (std::size_t a = 0; a < A; ++a)
                {
                    writeExecution(out, 0, (d * T + i) * A + a, r.runs[(d * T + i) * A + a]);
                    writeExecution(out, 1, (d * T + i) * A + a, r.movesOnlyRuns[(d * T + i) * A + a]);
                }
            }
            for (std::size_t k = 0; k < W * A; ++k)
            {
                writePlan(out, 2, k * T + i, r.awarePlans[k * T + i]);
                writeExecution(out, 2, k * T + i, r.awareRuns[k * T + i]);
            }
        }
        for (std::size_t k = 0; k < r.robustN.size(); ++k)
            out += "robust\t" + std::to_string(k) + '\t' + std::to_string(r.robustN[k]) + '\t' + std::to_string(r.robustOk[k]) + '\t' +
                   std::to_string(r.robustEarly[k]) + '\n';
        return out;
    }

    void mergeShardRecords(Results &r, const std::vector<bench::ShardRecord> &records)
    {
        const std::size_t T = r.tasks, I = r.inflates.size(), A = r.aMaxes.size(), W = r.aware.size();
        r.plans.assign(I * T, {});
        r.movesOnlyPlans.assign(I * T, {});
        r.awarePlans.assign(W * A * T, {});
        r.runs.assign(I * T * A, {});
        r.movesOnlyRuns.assign(I * T * A, {});
        r.awareRuns.assign(W * A * T, {});
        const std::size_t R = r.pairings.size() * r.conditions.size() * A;
        r.robustN.assign(R, 0);
        r.robustOk.assign(R, 0);
        r.robustEarly.assign(R, 0);
        r.wall = 0.0;
        r.threads = 0;
        std::set<std::size_t> tasks;
        bool haveMeta = false;
        std::vector<PlanResult> *plans[] = {&r.plans, &r.movesOnlyPlans, &r.awarePlans};
        std::vector<Execution> *runs[] = {&r.runs, &r.movesOnlyRuns, &r.awareRuns};
        const auto at = [](const bench::ShardRecord &rec, auto &v, std::size_t k) -> auto & {
            if (k >= v.size())
                throw std::invalid_argument(rec.where + ": index " + std::to_string(k) + " is outside the grid of these options");
            return v[k];
        };
        Execution *last = nullptr;
        for (const bench::ShardRecord &rec : records)
        {
            const std::string &kind = rec.fields[0];
            if (kind == "meta")
            {
                bench::requireFields(rec, 4);
                const std::size_t obstacles = bench::toSize(rec, 1);
                if (haveMeta && obstacles != r.obstacles)
                    throw std::invalid_argument(rec.where + ": " + std::to_string(obstacles) + " obstacles, another shard has " +
                                                std::to_string(r.obstacles));
                haveMeta = true;
                r.obstacles = obstacles;
                r.wall += bench::toDouble(rec, 2);
                r.threads += static_cast<unsigned>(bench::toSize(rec, 3));
            }
            else if (kind == "task")
            {
                bench::requireFields(rec, 2);
                const std::size_t i = bench::toSize(rec, 1);
                if (i >= T)
                    throw std::invalid_argument(rec.where + ": task " + std::to_string(i) + " is outside the " + std::to_string(T) + " tasks");
                if (!tasks.insert(i).second)
                    throw std::invalid_argument(rec.where + ": task " + std::to_string(i) + " is in two shards");
            }
            else if (kind == "plan")
            {
                bench::requireFields(rec, 7);
                PlanResult &p = at(rec, *plans[setOf(rec)], bench::toSize(rec, 2));
                p.solved = toBool(rec, 3);
                p.verified = toBool(rec, 4);
                p.cost = bench::toDouble(rec, 5);
                p.planningTime = bench::toDouble(rec, 6);
            }
            else if (kind == "run")
            {
                bench::requireFields(rec, 15);
                Execution &e = at(rec, *runs[setOf(rec)], bench::toSize(rec, 2));
                e.dynamicFree = toBool(rec, 3);
                e.staticFree = toBool(rec, 4);
                e.referenceWithinLimits = toBool(rec, 5);
                e.executedWithinLimits = toBool(rec, 6);
                double *values[] = {&e.rmse1, &e.rmse2, &e.minDynamicClearance, &e.referenceMaxSpeed, &e.referenceMaxAcceleration,
                                    &e.executedMaxSpeed, &e.executedMaxAcceleration, &e.maxDeviation2};
                for (std::size_t k = 0; k < 8; ++k)
                    *values[k] = bench::toDouble(rec, 7 + k);
                e.collisions.clear();
                last = &e;
            }
            else if (kind == "collision")
            {
                bench::requireFields(rec, 11);
                Execution &e = at(rec, *runs[setOf(rec)], bench::toSize(rec, 2));
                if (&e != last)
                    throw std::invalid_argument(rec.where + ": a collision not after its run");
                Collision c;
                c.obstacle = bench::unescapeField(rec.fields[3]);
                double *values[] = {&c.time, &c.depth, &c.plannedClearance, &c.deviationPlan, &c.deviationReference, &c.alongTrack};
                for (std::size_t k = 0; k < 6; ++k)
                    *values[k] = bench::toDouble(rec, 4 + k);
                c.plannedAtRest = toBool(rec, 10);
                c.cause = classify(c);
                e.collisions.push_back(c);
            }
            else if (kind == "robust")
            {
                bench::requireFields(rec, 5);
                const std::size_t k = bench::toSize(rec, 1);
                at(rec, r.robustN, k) += bench::toSize(rec, 2);
                r.robustOk[k] += bench::toSize(rec, 3);
                r.robustEarly[k] += bench::toSize(rec, 4);
            }
            else
                throw std::invalid_argument(rec.where + ": unknown record '" + kind + "'");
        }
        for (std::size_t i = 0; i < T; ++i)
            if (!tasks.count(i))
                throw std::invalid_argument("--merge: no shard has task " + std::to_string(i));
        r.taskList.assign(tasks.begin(), tasks.end());
    }
}
