// sitewalk-bench selection [--json] [--scenes A,B,C] [--fps 1]: how many VLM calls frame
// selection saves against analysing every frame at a fixed rate on the simulated walks, and
// whether every hazard the camera saw is still in at least one selected frame.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "ai/video/frame_selector.hpp"
#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_mission.hpp"
#include "robot/sim/virtual_display.hpp"

namespace sitewalk::bench {

namespace {

struct SceneResult {
    std::string scene;
    int frames = 0, selected = 0;
    std::set<std::string> seen, covered;
    std::map<std::string, int> reasons;
    double sim_seconds = 0, wall_seconds = 0, selector_ms = 0;
};

SceneResult runScene(const std::string& name, double fps, int width, const ai::video::FrameSelectorConfig& sel_cfg) {
    SceneResult r;
    r.scene = name;
    auto scene = std::make_shared<const robot::sim::Scene>(robot::sim::loadSceneByName(name));
    robot::sim::MissionConfig cfg;
    cfg.sim.camera_config.rate_hz = fps;
    cfg.sim.camera_config.width = width;
    cfg.sim.camera_config.height = width * 9 / 16;
    robot::sim::SimMission mission(scene, cfg);
    ai::video::FrameSelector selector(sel_cfg);
    mission.addFrameSink([&](const robot::sim::SimCameraFrame& f) {
        ++r.frames;
        for (const auto& h : f.visible_hazards) r.seen.insert(h);
        const auto t0 = std::chrono::steady_clock::now();
        const auto d = selector.offer(f.frame.image, f.gt_base);
        r.selector_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++r.reasons[d.reason];
        if (!d.keep) return;
        ++r.selected;
        for (const auto& h : f.visible_hazards) r.covered.insert(h);
    });
    const auto summary = mission.run();
    r.sim_seconds = summary.sim_seconds;
    r.wall_seconds = summary.wall_seconds;
    return r;
}

}  // namespace

int benchSelection(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("VLM calls saved by frame selection on the simulated scenes, and hazard coverage."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"scenes", tr("Comma-separated scene ids (default A,B,C)."), "IDS", "A,B,C"});
    p.addOption({"fps", tr("The fixed capture rate compared against (default 1)."), "FPS", "1"});
    p.addOption({"width", tr("Camera image width in pixels (default 640)."), "PX", "640"});
    p.addOption({"min-difference", tr("Image change that makes a frame new (default 0.08)."), "D"});
    if (const auto rc = readOptions(p, "selection", args)) return *rc;
    const double fps = p.value("fps").toDouble();
    const int width = p.value("width").toInt();
    if (!(fps > 0) || fps > 30 || width < 64 || width > 4096) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-bench selection: --fps takes 0-30 and --width 64-4096.")));
        return 2;
    }
    ai::video::FrameSelectorConfig sel_cfg;
    if (p.isSet("min-difference")) sel_cfg.min_difference = p.value("min-difference").toDouble();

    robot::sim::VirtualDisplay display;  // the simulated camera renders with VTK
    if (auto problem = display.ensure()) {
        std::fprintf(stderr, "sitewalk-bench selection: %s\n", problem->c_str());
        return 1;
    }
    nlohmann::json scenes = nlohmann::json::array();
    int frames = 0, selected = 0, seen = 0, covered = 0;
    try {
        for (const QString& id : p.value("scenes").split(',', Qt::SkipEmptyParts)) {
            const SceneResult r = runScene(id.trimmed().toStdString(), fps, width, sel_cfg);
            frames += r.frames;
            selected += r.selected;
            seen += static_cast<int>(r.seen.size());
            covered += static_cast<int>(r.covered.size());
            std::vector<std::string> missed;
            for (const auto& h : r.seen)
                if (!r.covered.count(h)) missed.push_back(h);
            scenes.push_back({{"scene", r.scene},
                              {"frames_fixed_rate", r.frames},
                              {"frames_selected", r.selected},
                              {"vlm_call_reduction", r.frames ? 1.0 - static_cast<double>(r.selected) / r.frames : 0.0},
                              {"hazards_visible", r.seen.size()},
                              {"hazards_covered", r.covered.size()},
                              {"hazards_missed", missed},
                              {"reasons", r.reasons},
                              {"selector_ms_per_frame", r.frames ? r.selector_ms / r.frames : 0.0},
                              {"sim_seconds", r.sim_seconds},
                              {"wall_seconds", r.wall_seconds}});
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-bench selection: %s\n", e.what());
        return 1;
    }
    const nlohmann::json j{{"fps", fps},
                           {"min_difference", sel_cfg.min_difference},
                           {"frames_fixed_rate", frames},
                           {"frames_selected", selected},
                           {"vlm_call_reduction", frames ? 1.0 - static_cast<double>(selected) / frames : 0.0},
                           {"hazard_coverage", seen ? static_cast<double>(covered) / seen : 1.0},
                           {"scenes", scenes}};
    if (p.isSet("json")) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        for (const auto& s : scenes)
            std::printf("scene %s: %d of %d frames selected (%.0f %% fewer VLM calls), hazards covered %d/%d\n",
                        s["scene"].get<std::string>().c_str(), s["frames_selected"].get<int>(),
                        s["frames_fixed_rate"].get<int>(), 100 * s["vlm_call_reduction"].get<double>(),
                        s["hazards_covered"].get<int>(), s["hazards_visible"].get<int>());
        std::printf("overall: %.0f %% fewer VLM calls, hazard coverage %.0f %%\n", 100 * j["vlm_call_reduction"].get<double>(),
                    100 * j["hazard_coverage"].get<double>());
    }
    return 0;
}

}  // namespace sitewalk::bench
