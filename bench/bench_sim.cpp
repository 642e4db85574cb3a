// sitewalk-bench sim [--json] [--scene A] [--seconds S]: how fast the simulator runs on
// one core with the LiDAR at 10 Hz and the camera at 2 fps (1280x720), in simulated seconds
// per wall second, plus the cost of one sweep and one frame.
#include <QCommandLineParser>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "robot/sim/route_follower.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_world.hpp"
#include "robot/sim/virtual_display.hpp"

namespace sitewalk::bench {

namespace {

struct Run {
    double sim_s = 0, wall_s = 0, cpu_s = 0;  // cpu: this process's CPU time (all threads)
    int sweeps = 0, frames = 0;
    double points = 0;
};

// Walks the route for `seconds` simulated seconds with the given sensors on.
Run walk(const std::shared_ptr<const robot::sim::Scene>& scene, bool lidar, bool camera, double seconds) {
    robot::sim::SimConfig cfg;
    cfg.seed = 1;
    cfg.lidar = lidar;
    cfg.camera = camera;
    cfg.camera_config.rate_hz = 2;
    robot::sim::SimWorld world(scene, cfg);
    robot::sim::RouteFollower follower(scene->route);
    Run r;
    world.setSink({.on_state = {},
                   .on_sweep = [&](const robot::sim::LidarSweep& s) { ++r.sweeps; r.points += double(s.cloud.size()); },
                   .on_camera = [&](const robot::sim::SimCameraFrame&) { ++r.frames; }});
    if (camera) world.captureNow();  // the first frame builds the VTK scene: not part of the rate
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto start = world.now();
    while (world.now() - start < seconds) {
        const auto cmd = follower.update({world.now(), world.gtPlanar(), nullptr});
        world.move(cmd);
        world.step(0.05);
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
    r.sim_s = world.now() - start;
    return r;
}

}  // namespace

int benchSim(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Simulator speed: LiDAR 10 Hz + camera 2 fps on one core."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"scene", tr("Scene id or file (default A)."), "scene", "A"});
    p.addOption({"seconds", tr("Simulated seconds per run (default 20)."), "s", "20"});
    if (const auto rc = readOptions(p, "sim", args)) return *rc;
    const double seconds = std::max(2.0, p.value("seconds").toDouble());
    setenv("LP_NUM_THREADS", "1", 1);  // Mesa's software rasteriser on one core too
    robot::sim::VirtualDisplay display;
    if (auto problem = display.ensure()) {
        std::fprintf(stderr, "sitewalk-bench sim: %s\n", problem->c_str());
        return 1;
    }
    try {
        const auto t_load = std::chrono::steady_clock::now();
        auto scene = std::make_shared<const robot::sim::Scene>(robot::sim::loadSceneByName(p.value("scene").toStdString()));
        robot::sim::RayCaster probe(*scene);
        const double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_load).count();
        const Run both = walk(scene, true, true, seconds);
        const Run lidar = walk(scene, true, false, seconds / 2);
        const Run cam = walk(scene, false, true, seconds / 2);
        // Per-item costs in CPU time: steady on a shared machine, and what one core pays.
        const double lidar_ms = lidar.sweeps ? 1000.0 * lidar.cpu_s / lidar.sweeps : 0;
        const double cam_ms = cam.frames ? 1000.0 * cam.cpu_s / cam.frames : 0;
        const nlohmann::json j{{"bench", "sim"},
                               {"scene", scene->id},
                               {"triangles", scene->triangleCount()},
                               {"voxels", scene->voxels.size()},
                               {"bvh_nodes", probe.nodeCount()},
                               {"scene_load_and_bvh_ms", load_ms},
                               {"sim_seconds", both.sim_s},
                               {"wall_seconds", both.wall_s},
                               {"realtime_factor", both.wall_s > 0 ? both.sim_s / both.wall_s : 0.0},
                               {"cpu_seconds", both.cpu_s},
                               {"realtime_factor_per_cpu_second", both.cpu_s > 0 ? both.sim_s / both.cpu_s : 0.0},
                               {"sweeps", both.sweeps},
                               {"frames", both.frames},
                               {"points_per_sweep", both.sweeps ? both.points / both.sweeps : 0.0},
                               {"lidar_only_realtime_factor", lidar.wall_s > 0 ? lidar.sim_s / lidar.wall_s : 0.0},
                               {"lidar_ms_per_sweep", lidar_ms},
                               {"camera_ms_per_frame_1280x720", cam_ms},
                               {"goal_realtime_factor", 1.0}};
        if (p.isSet("json")) {
            std::printf("%s\n", j.dump(2).c_str());
        } else {
            std::printf("Simulator on scene %s (%zu triangles, %zu voxels)\n", scene->id.c_str(), scene->triangleCount(),
                        scene->voxels.size());
            std::printf("  LiDAR 10 Hz + camera 2 fps: %.1f s simulated in %.1f s wall = %.2fx real time (goal >= 1x)\n",
                        both.sim_s, both.wall_s, both.wall_s > 0 ? both.sim_s / both.wall_s : 0.0);
            std::printf("  per CPU second: %.2fx real time (%.1f CPU s)\n", both.cpu_s > 0 ? both.sim_s / both.cpu_s : 0.0,
                        both.cpu_s);
            std::printf("  one sweep (%.0f points): %.1f ms CPU; one 1280x720 frame: %.1f ms CPU\n",
                        both.sweeps ? both.points / both.sweeps : 0.0, lidar_ms, cam_ms);
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-bench sim: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::bench
