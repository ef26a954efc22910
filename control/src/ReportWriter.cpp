#include "control/ReportWriter.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace ompl_aatsipp::control
{
    namespace
    {
        struct Column
        {
            const char *name;
            double (*get)(const TrajectorySample &);
        };

        // One table for both formats, so CSV headers and JSON keys cannot drift apart.
        const Column kColumns[] = {
            {"t", [](const TrajectorySample &s) { return s.t; }},
            {"segment", [](const TrajectorySample &s) { return static_cast<double>(s.segment); }},
            {"x", [](const TrajectorySample &s) { return s.executed.position.x(); }},
            {"y", [](const TrajectorySample &s) { return s.executed.position.y(); }},
            {"yaw", [](const TrajectorySample &s) { return s.executed.position.z(); }},
            {"vx", [](const TrajectorySample &s) { return s.executed.velocity.x(); }},
            {"vy", [](const TrajectorySample &s) { return s.executed.velocity.y(); }},
            {"vyaw", [](const TrajectorySample &s) { return s.executed.velocity.z(); }},
            {"ax", [](const TrajectorySample &s) { return s.executed.acceleration.x(); }},
            {"ay", [](const TrajectorySample &s) { return s.executed.acceleration.y(); }},
            {"ayaw", [](const TrajectorySample &s) { return s.executed.acceleration.z(); }},
            {"ref_x", [](const TrajectorySample &s) { return s.reference.position.x(); }},
            {"ref_y", [](const TrajectorySample &s) { return s.reference.position.y(); }},
            {"ref_yaw", [](const TrajectorySample &s) { return s.reference.position.z(); }},
            {"ref_vx", [](const TrajectorySample &s) { return s.reference.velocity.x(); }},
            {"ref_vy", [](const TrajectorySample &s) { return s.reference.velocity.y(); }},
            {"ref_vyaw", [](const TrajectorySample &s) { return s.reference.velocity.z(); }},
            {"ref_ax", [](const TrajectorySample &s) { return s.reference.acceleration.x(); }},
            {"ref_ay", [](const TrajectorySample &s) { return s.reference.acceleration.y(); }},
            {"ref_ayaw", [](const TrajectorySample &s) { return s.reference.acceleration.z(); }},
            {"plan_x", [](const TrajectorySample &s) { return s.planned.x(); }},
            {"plan_y", [](const TrajectorySample &s) { return s.planned.y(); }},
            {"plan_yaw", [](const TrajectorySample &s) { return s.planned.z(); }},
        };

        // %.17g round-trips a double; JSON has no inf/nan, so they become null there.
        void number(std::ostream &out, double value, bool json)
        {
            if (json && !std::isfinite(value))
            {
                out << "null";
                return;
            }
            char buffer[32];
            const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
            out.write(buffer, n);
        }

        void string(std::ostream &out, const std::string &value)
        {
            out << '"';
            for (const char c : value)
            {
                const auto code = static_cast<unsigned char>(c);
                if (c == '"' || c == '\\')
                    out << '\\' << c;
                else if (c == '\n')
                    out << "\\n";
                else if (c == '\t')
                    out << "\\t";
                else if (code < 0x20)
                {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\u%04x", code);
                    out << buffer;
                }
                else
                    out << c;
            }
            out << '"';
        }

        // Writes `"key": ` after a comma unless it is the first member of its object.
        class Object
        {
        public:
            explicit Object(std::ostream &out) : out_(out) { out_ << '{'; }
            ~Object() { out_ << '}'; }
            Object(const Object &) = delete;
            Object &operator=(const Object &) = delete;

            std::ostream &key(const char *name)
            {
                if (!first_)
                    out_ << ',';
                first_ = false;
                string(out_, name);
                out_ << ':';
                return out_;
            }
            void field(const char *name, double value) { number(key(name), value, true); }
            void field(const char *name, std::size_t value) { key(name) << value; }
            void field(const char *name, bool value) { key(name) << (value ? "true" : "false"); }
            void field(const char *name, const std::string &value) { string(key(name), value); }
            template <typename Vector>
            void vector(const char *name, const Vector &value)
            {
                std::ostream &out = key(name);
                out << '[';
                for (Eigen::Index i = 0; i < value.size(); ++i)
                {
                    if (i > 0)
                        out << ',';
                    number(out, value[i], true);
                }
                out << ']';
            }

        private:
            std::ostream &out_;
            bool first_ = true;
        };

        const char *caseName(ProfileCase c)
        {
            switch (c)
            {
                case ProfileCase::AtRest:
                    return "AtRest";
                case ProfileCase::Feasible:
                    return "Feasible";
                case ProfileCase::InfeasibleMinimumAcceleration:
                    return "InfeasibleMinimumAcceleration";
                case ProfileCase::InfeasiblePaperVelocity:
                    return "InfeasiblePaperVelocity";
            }
            return "unknown";
        }

        void writeLimits(std::ostream &out, const LimitUsage &limits)
        {
            Object o(out);
            o.field("vMax", limits.vMax);
            o.field("aMax", limits.aMax);
            o.field("referenceMaxSpeed", limits.referenceMaxSpeed);
            o.field("referenceMaxAcceleration", limits.referenceMaxAcceleration);
            o.field("referenceMaxSpeedSegment", limits.referenceMaxSpeedSegment);
            o.field("referenceMaxAccelerationSegment", limits.referenceMaxAccelerationSegment);
            o.field("executedMaxSpeed", limits.executedMaxSpeed);
            o.field("executedMaxSpeedTime", limits.executedMaxSpeedTime);
            o.field("executedMaxAcceleration", limits.executedMaxAcceleration);
            o.field("executedMaxAccelerationTime", limits.executedMaxAccelerationTime);
            o.field("infeasibleSegments", limits.infeasibleSegments);
            o.field("referenceWithinLimits", limits.referenceWithinLimits);
            o.field("executedWithinLimits", limits.executedWithinLimits);
        }

        void writeSegment(std::ostream &out, const SegmentSummary &segment)
        {
            Object o(out);
            o.field("index", segment.index);
            o.field("t0", segment.t0);
            o.field("tf", segment.tf);
            o.vector("start", segment.start);
            o.vector("goal", segment.goal);
            o.field("distance", segment.distance);
            o.field("direction", segment.direction);
            o.field("discriminant", segment.discriminant);
            o.field("profileCase", std::string(caseName(segment.profileCase)));
            o.field("rampTime", segment.rampTime);
            o.field("cruiseSpeed", segment.cruiseSpeed);
            o.field("peakSpeed", segment.peakSpeed);
            o.field("peakAcceleration", segment.peakAcceleration);
        }

        void writeCollision(std::ostream &out, const CollisionReport &collision)
        {
            Object o(out);
            o.field("collisionFree", collision.collisionFree());
            o.field("minDynamicClearance", collision.minDynamicClearance);
            o.field("minDynamicClearanceTime", collision.minDynamicClearanceTime);
            o.field("closestObstacleId", collision.closestObstacleId);
            o.field("minStaticClearance", collision.minStaticClearance);
            o.field("minStaticClearanceTime", collision.minStaticClearanceTime);
            std::ostream &list = o.key("collisions");
            list << '[';
            for (std::size_t i = 0; i < collision.collisions.size(); ++i)
            {
                const CollisionRecord &c = collision.collisions[i];
                if (i > 0)
                    list << ',';
                Object r(list);
                r.field("kind", std::string(c.kind == CollisionKind::Static ? "static" : "dynamic"));
                r.field("obstacleIndex", c.obstacleIndex);
                r.field("obstacleId", c.obstacleId);
                r.field("startTime", c.startTime);
                r.field("endTime", c.endTime);
                r.field("deepestTime", c.deepestTime);
                r.field("depth", c.depth);
                r.vector("robotPosition", c.robotPosition);
                r.vector("obstaclePosition", c.obstaclePosition);
            }
            list << ']';
        }
    }

    void writeCsv(const ExecutionReport &report, std::ostream &out)
    {
        bool first = true;
        for (const Column &column : kColumns)
        {
            out << (first ? "" : ",") << column.name;
            first = false;
        }
        out << '\n';
        for (const TrajectorySample &sample : report.samples)
        {
            first = true;
            for (const Column &column : kColumns)
            {
                if (!first)
                    out << ',';
                first = false;
                number(out, column.get(sample), false);
            }
            out << '\n';
        }
    }

    void writeJson(const ExecutionReport &report, std::ostream &out, bool withSamples)
    {
        {
            Object root(out);
            {
                Object summary(root.key("summary"));
                summary.field("rmse1", report.rmse1);
                summary.field("rmse2", report.rmse2);
                summary.field("maxDeviation1", report.maxDeviation1);
                summary.field("maxDeviation1Time", report.maxDeviation1Time);
                summary.field("maxDeviation2", report.maxDeviation2);
                summary.field("maxDeviation2Time", report.maxDeviation2Time);
                summary.field("maxYawDeviation1", report.maxYawDeviation1);
                summary.field("maxYawDeviation2", report.maxYawDeviation2);
                summary.field("success", report.success);
                summary.field("collisionChecked", report.collision.has_value());
                summary.field("sampleCount", report.samples.size());
                summary.field("sampleStep", report.sampleStep);
                summary.field("samplesCapped", report.samplesCapped);
                summary.field("integratorSteps", report.integratorSteps);
                summary.field("fastForwardedTime", report.fastForwardedTime);
                writeLimits(summary.key("limits"), report.limits);
            }
            std::ostream &segments = root.key("segments");
            segments << '[';
            for (std::size_t i = 0; i < report.segments.size(); ++i)
            {
                if (i > 0)
                    segments << ',';
                writeSegment(segments, report.segments[i]);
            }
            segments << ']';
            if (report.collision)
                writeCollision(root.key("collision"), *report.collision);
            else
                root.key("collision") << "null";
            if (withSamples)
            {
                Object samples(root.key("samples"));
                for (const Column &column : kColumns)
                {
                    std::ostream &values = samples.key(column.name);
                    values << '[';
                    for (std::size_t i = 0; i < report.samples.size(); ++i)
                    {
                        if (i > 0)
                            values << ',';
                        number(values, column.get(report.samples[i]), true);
                    }
                    values << ']';
                }
            }
        }
        out << '\n';
    }
}
