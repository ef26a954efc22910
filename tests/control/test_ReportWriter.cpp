#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/ReportWriter.h"
#include "control/Tracker.h"
#include "TestWorkspace.h"

using namespace ompl_aatsipp::control;
using ompl_aatsipp::control::test::TestWorkspace;

namespace
{
    ExecutionReport sampleReport(const Workspace *workspace)
    {
        const PlannedPath plan{{0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 1.0}, {3.0, 2.0, 0.0, 1.0}};
        return Tracker().execute(plan, workspace);
    }

    std::vector<std::string> split(const std::string &line)
    {
        std::vector<std::string> cells;
        std::stringstream in(line);
        std::string cell;
        while (std::getline(in, cell, ','))
            cells.push_back(cell);
        return cells;
    }
}

TEST(ReportWriter, CsvHasOneRowPerSampleAndRoundTrips)
{
    const ExecutionReport report = sampleReport(nullptr);
    std::stringstream out;
    writeCsv(report, out);
    std::string line;
    std::getline(out, line);
    const std::vector<std::string> header = split(line);
    ASSERT_EQ(header.size(), 23u);
    EXPECT_EQ(header.front(), "t");
    EXPECT_EQ(header[2], "x");
    EXPECT_EQ(header[11], "ref_x");
    EXPECT_EQ(header.back(), "plan_yaw");
    std::size_t rows = 0;
    while (std::getline(out, line))
    {
        const std::vector<std::string> cells = split(line);
        ASSERT_EQ(cells.size(), header.size());
        const TrajectorySample &s = report.samples[rows];
        EXPECT_EQ(std::stod(cells[0]), s.t);
        EXPECT_EQ(std::stoul(cells[1]), s.segment);
        EXPECT_EQ(std::stod(cells[3]), s.executed.position.y());
        EXPECT_EQ(std::stod(cells[17]), s.reference.acceleration.x());
        EXPECT_EQ(std::stod(cells[22]), s.planned.z());
        ++rows;
    }
    EXPECT_EQ(rows, report.samples.size());
}

TEST(ReportWriter, JsonParsesAndCarriesTheSummary)
{
    TestWorkspace workspace;
    workspace.radius = 0.3;
    workspace.disks = {{"o\"1", 0.3, {{0.0, 0.0, -1.0}, {3.0, 0.0, 2.0}}}};
    const ExecutionReport report = sampleReport(&workspace);
    std::stringstream out;
    writeJson(report, out);
    const nlohmann::json json = nlohmann::json::parse(out.str());
    EXPECT_DOUBLE_EQ(json["summary"]["rmse1"].get<double>(), report.rmse1);
    EXPECT_DOUBLE_EQ(json["summary"]["rmse2"].get<double>(), report.rmse2);
    EXPECT_EQ(json["summary"]["success"].get<bool>(), report.success);
    EXPECT_EQ(json["summary"]["integratorSteps"].get<std::size_t>(), report.integratorSteps);
    EXPECT_GT(report.integratorSteps, 0u);
    EXPECT_DOUBLE_EQ(json["summary"]["fastForwardedTime"].get<double>(), report.fastForwardedTime);
    EXPECT_DOUBLE_EQ(json["summary"]["sampleStep"].get<double>(), report.sampleStep);
    EXPECT_EQ(json["summary"]["samplesCapped"].get<bool>(), report.samplesCapped);
    EXPECT_EQ(json["summary"]["limits"]["referenceWithinLimits"].get<bool>(), report.limits.referenceWithinLimits);
    EXPECT_EQ(json["segments"].size(), report.segments.size());
    EXPECT_EQ(json["segments"][1]["profileCase"].get<std::string>(), "Feasible");
    ASSERT_FALSE(json["collision"].is_null());
    ASSERT_EQ(json["collision"]["collisions"].size(), report.collision->collisions.size());
    ASSERT_FALSE(report.collision->collisions.empty());
    EXPECT_EQ(json["collision"]["collisions"][0]["obstacleId"].get<std::string>(), "o\"1");
    EXPECT_DOUBLE_EQ(json["collision"]["minStaticClearance"].get<double>(), report.collision->minStaticClearance);
    EXPECT_EQ(json["samples"]["t"].size(), report.samples.size());
    EXPECT_EQ(json["samples"]["ref_y"][3].get<double>(), report.samples[3].reference.position.y());

    // Without obstacles the dynamic clearance is +infinity, written as null.
    TestWorkspace empty;
    std::stringstream open;
    writeJson(sampleReport(&empty), open, false);
    EXPECT_TRUE(nlohmann::json::parse(open.str())["collision"]["minDynamicClearance"].is_null());

    std::stringstream bare;
    writeJson(sampleReport(nullptr), bare, false);
    const nlohmann::json summary = nlohmann::json::parse(bare.str());
    EXPECT_TRUE(summary["collision"].is_null());
    EXPECT_FALSE(summary.contains("samples"));
}
