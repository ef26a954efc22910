// aatsipp generate: the paper's experiment set-up, obstacles planned by prioritized AAt-SIPP and random tasks.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "Commands.h"
#include "Options.h"
#include "Steps.h"
#include "ompl_aatsipp/InstanceGenerator.h"
#include "ompl_aatsipp/io/AASippM.h"
#include "ompl_aatsipp/io/AASippMPrioritized.h"
#include "ompl_aatsipp/io/AASippMWriter.h"
#include "ompl_aatsipp/io/MapFile.h"
#include "ompl_aatsipp/io/ScenarioJson.h"
#include "ompl_aatsipp/render/ProgressBar.h"

using namespace ompl_aatsipp;

namespace aatsipp_cli
{
    namespace
    {
        struct GenerateCommand
        {
            std::string map, output;
            InstanceSetOptions options;
            std::string order = "fifo";
            bool xml = false;

            int run()
            {
                requireDistinctFiles({{"--map", map}}, {{"--output", output + "/task_000.json"}, {"--output", output + "/task_000.xml"}});
                removeEarlierOutputs(output, {}, "task_[0-9]{3,}\\.(json|xml)");
                const Grid grid = io::readMapFile(map);
                options.obstacleOrder = io::prioritizationOrder(order);
                render::ProgressBar bar(options.numObstacles, "obstacles planned");
                options.progress = [&bar](std::size_t done, std::size_t) { bar.set(done); };
                const InstanceSet set = generateInstances(grid, options);
                bar.finish();
                std::filesystem::create_directories(output);
                // Every task file holds the same obstacles: rendered once for all of them.
                const io::SharedObstaclesJson obstacles(set.obstacles);
                const std::optional<io::SharedObstaclesXml> obstaclesXml =
                    xml ? std::make_optional<io::SharedObstaclesXml>(set.grid, set.obstacles) : std::nullopt;
                for (std::size_t i = 0; i < set.tasks.size(); ++i)
                {
                    char name[32];
                    std::snprintf(name, sizeof name, "task_%03zu", i);
                    Scenario s;
                    s.name = name;
                    s.grid = set.grid;
                    s.robot = set.tasks[i];
                    obstacles.write(output + "/" + name + ".json", s);
                    if (obstaclesXml)
                        obstaclesXml->write(output + "/" + name + ".xml", s);
                }
                std::printf("%zu obstacles planned in %.3f s (%zu prioritized calls, %zu searched again), %zu tasks written to %s\n",
                            set.obstacles.size(), set.obstaclePlanningTime, set.obstacleTries, set.obstaclesSearchedAgain,
                            set.tasks.size(), output.c_str());
                return 0;
            }
        };
    }

    Command addGenerateCommand(CLI::App &app)
    {
        auto c = std::make_shared<GenerateCommand>();
        InstanceSetOptions &gen = c->options;
        CLI::App *cmd =
            app.add_subcommand("generate", "the paper's experiment set-up: obstacles planned by prioritized AAt-SIPP, random tasks");
        cmd->add_option("--map", c->map, "grid: AA-SIPP-m map .xml, MovingAI .map or ROS map_server .yaml (1 m cells)")->required();
        cmd->add_option("--seed", gen.seed, "random seed")->capture_default_str();
        cmd->add_option("--obstacles", gen.numObstacles, "number of dynamic obstacles")->capture_default_str();
        cmd->add_option("--tasks", gen.numTasks, "number of robot tasks")->capture_default_str();
        cmd->add_option("--arrival-tolerance", gen.arrivalTolerance,
                        "s: each obstacle's plan may arrive this much later than the best its search can prove (0 = exact)")
            ->capture_default_str();
        cmd->add_option("--concurrent-robots", gen.concurrentRobots, "obstacles searched at once, each on a thread")
            ->capture_default_str()
            ->check(CLI::Range(1u, kMaxConcurrentRobots));
        cmd->add_option("--robots-ahead", gen.robotsAhead,
                        "obstacle r is searched among those of ranks up to r - this, its plan kept if the ones between avoid it "
                        "(0: --concurrent-robots; the obstacles depend on this number, not on the threads or the machine)")
            ->capture_default_str();
        cmd->add_option("--order", c->order,
                        "order the obstacles are planned in, AA-SIPP-m's <prioritization> (random: shuffled with --seed); "
                        "the obstacles depend on it")
            ->capture_default_str()
            ->check(CLI::IsMember(io::prioritizationNames()));
        cmd->add_option("--time-limit", gen.timeLimit, "s, wall time for planning the obstacles (inf for none)")
            ->capture_default_str()
            ->check(timeLimitSeconds());
        cmd->add_option("--output", c->output, "folder for task_NNN.json scenarios")->required();
        cmd->add_flag("--xml", c->xml, "also write each task as an AA-SIPP-m all-in-one task_NNN.xml");
        return {cmd, [c] { return c->run(); }};
    }
}
