#include "runtime/headless_mission.hpp"

#include <algorithm>
#include <stdexcept>
#include <QCoreApplication>
#include <cstdio>
#include <fstream>

#include "core/review/json_pose.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/scene_overlay.hpp"
#include "runtime/first_pose_gate.hpp"
#include "runtime/frame_recorder.hpp"
#include "runtime/inspection_map.hpp"
#include "runtime/inspection_setup.hpp"
#include "runtime/scene_route.hpp"
#include "runtime/sim_truth.hpp"

namespace sitewalk::runtime {

HeadlessMission::HeadlessMission(const std::filesystem::path& out, HeadlessMissionOptions options)
    : options_(std::move(options)) {
    scene_ = std::make_shared<const robot::sim::Scene>(
        options_.overlay.empty() ? robot::sim::loadSceneByName(options_.scene)
                                 : robot::sim::loadSceneWithOverlay(options_.scene, options_.overlay));
    robot::sim::MissionConfig cfg;
    cfg.sim.seed = options_.seed;
    cfg.sim.lidar_kind = options_.lidar;
    cfg.sim.camera_config.rate_hz = options_.fps;
    cfg.speedup = options_.speedup;
    cfg.max_duration_s = options_.max_seconds;
    mission_ = std::make_unique<robot::sim::SimMission>(scene_, cfg);
    // The SLAM map frame is the base where the robot was put down on the site.
    scene_from_map_ = mission_->world().gtBasePose();
    const core::Pose3 lidar = mission_->world().lidarExtrinsic();
    const auto profile = mission_->world().config().lidar_config.kind == robot::sim::LidarKind::UnitreeL1
                             ? core::slam::LidarProfile::UnitreeL1
                             : core::slam::LidarProfile::Spinning;
    if (options_.navigation) {
        NavDriverOptions o;
        o.localization = options_.navigation->localization;
        o.slam_map = options_.navigation->slam_map;
        if (o.slam_map) o.localization = NavLocalization::Slam;
        o.lidar_extrinsic = lidar;
        o.lidar = profile;
        o.start_pose = scene_from_map_;
        if (!options_.site_map.empty() && o.localization == NavLocalization::Slam) {
            // SLAM localizes on the site's map: its frame is the site's, where the site's first
            // walk started in the scene, which only a simulated site knows.
            if (o.slam_map)
                throw std::runtime_error("A site visit plans on the scene's map: --slam-map plans on a map SLAM builds from "
                                         "nothing as it walks. Run it with --slam, or with --new-map.");
            if (!options_.truth_origin)
                throw std::runtime_error("The site's map was not made on the simulator, so a simulated walk cannot plan in "
                                         "its frame with --slam. Run it without --slam, or with --new-map.");
            o.start_pose = *options_.truth_origin;
        }
        o.mission = options_.navigation->mission;
        o.watch_collisions = true;  // the report says whether the true footprint touched the scene
        auto driver = std::make_unique<NavMotionDriver>(*scene_, o);
        nav_ = driver.get();
        mission_->setDriver(std::move(driver));
    }
    if (!options_.site_map.empty() && nav_ && nav_->localization()) {
        std::string error;
        if (!nav_->loadMap(options_.site_map, &error))
            throw std::runtime_error("The site's map cannot be read: " + error + " Run the mission with --new-map to map the site again.");
    }
    scene_from_truth_ = options_.truth_origin.value_or(scene_from_map_);
    if (!nav_ || !nav_->localization()) {
        // SLAM runs whatever drives: every frame is stored with the pose the robot believed.
        LocalizationConfig cfg_slam;
        cfg_slam.lidar_extrinsic = lidar;
        cfg_slam.lidar = profile;
        cfg_slam.floor_z = (scene_from_map_.inverse() * Eigen::Vector3d(0, 0, scene_->floor_z.value_or(0.0))).z();
        own_slam_ = std::make_unique<Localization>(cfg_slam);
        std::string error;
        if (!options_.site_map.empty() && !own_slam_->loadMap(options_.site_map, &error))
            throw std::runtime_error("The site's map cannot be read: " + error + " Run the mission with --new-map to map the site again.");
        mission_->addSweepSink([this](const robot::sim::LidarSweep& s) {
            own_slam_->onSweep(s.cloud, SweepOdometry{s.odom_start, s.odom_middle, s.odom_end});
        });
    }

    InspectionSetup setup;
    setup.kind = SourceKind::Simulator;
    setup.site = scene_->name;
    setup.source = scene_->id;
    setup.settings = {{"scene", scene_->id},
                      {"scene_file", scene_->source_file},
                      {"overlay", scene_->overlay},
                      {"overlay_file", scene_->overlay_file},
                      // The simulator's truth only: where the stored truth's map frame lies in the scene.
                      {"sim_truth_origin", nlohmann::json::parse(core::review::poseToJson(scene_from_truth_).dump())},
                      {"seed", options_.seed},
                      {"lidar", robot::sim::lidarName(mission_->world().config().lidar_config.kind)},
                      {"fps", options_.fps},
                      {"speedup", options_.speedup},
                      {"ai", options_.analysis.has_value()},
                      {"navigation", !options_.navigation ? "route_follower"
                                     : options_.navigation->slam_map ? "slam_map"
                                     : options_.navigation->localization == NavLocalization::Slam ? "slam"
                                                                                                   : "ground_truth"}};
    setup.camera = cfg.sim.camera_config.model();
    setup.camera->base_T_camera = mission_->world().cameraExtrinsic();
    store_ = createInspection(out, setup);
}

HeadlessMission::~HeadlessMission() = default;

core::nav::Mission HeadlessMission::navigationMission() const {
    if (options_.navigation && options_.navigation->mission) return *options_.navigation->mission;
    return sceneRoute(*scene_);
}

HeadlessMissionResult HeadlessMission::run(const Progress& progress, const std::function<void(const QString&)>& analysis_line) {
    HeadlessMissionResult result;
    std::unique_ptr<ai::stages::AnalysisSession> analysis;
    if (options_.analysis) {
        analysis = std::make_unique<ai::stages::AnalysisSession>(*store_, *options_.analysis);
        analysis->start(analysis_line);
    }
    const Localization& slam = own_slam_ ? *own_slam_ : *nav_->localization();
    std::unique_ptr<core::review::McapRecording> recording;
    if (!options_.record.empty()) {
        recording = std::make_unique<core::review::McapRecording>(options_.record, options_.record_options);
        recording->setMounts(mission_->world().lidarExtrinsic(), mission_->world().cameraExtrinsic());
        // Added after SLAM's sink: the correction recorded with a sweep is the one SLAM made of it.
        mission_->addSweepSink([&recording, &slam](const robot::sim::LidarSweep& s) {
            recording->addSweep(s.cloud, s.odom_start, slam.mapFromOdom());
        });
        if (analysis) {
            auto& pipeline = analysis->pipeline();
            QObject::connect(&pipeline, &ai::stages::AnalysisPipeline::frameDone, &pipeline,
                             [this, &recording](qint64 frame_id) {
                                 core::FrameTrace t;
                                 const auto frame = store_->frame(frame_id);
                                 if (!frame) return;
                                 t.frame = *frame;
                                 t.assessment = store_->latestAssessment(frame_id);
                                 recording->addVerdict(t);
                             });
            QObject::connect(&pipeline, &ai::stages::AnalysisPipeline::stageStarted, &pipeline,
                             [this, &recording](qint64 frame_id, const QString& stage) {
                                 const auto frame = store_->frame(frame_id);
                                 recording->addStageEvent(stage.toStdString() + " for frame " +
                                                              std::to_string(frame ? frame->index : -1),
                                                          stage.toStdString(), 2);
                             });
            QObject::connect(&pipeline, &ai::stages::AnalysisPipeline::frameSkipped, &pipeline,
                             [this, &recording](qint64 frame_id, const QString& reason) {
                                 const auto frame = store_->frame(frame_id);
                                 recording->addStageEvent("Frame " + std::to_string(frame ? frame->index : -1) +
                                                              " skipped: " + reason.toStdString(),
                                                          "selection", 2);
                             });
        }
    }
    FrameRecorder recorder(*store_, frameSource(SourceKind::Simulator, scene_->id));
    if (analysis)
        recorder.addSink([&analysis](const core::FrameRecord& rec) {
            analysis->pipeline().enqueueFrame(rec.id);
            QCoreApplication::processEvents();  // let the analysis run while the robot walks
        });
    auto store = [&](const robot::sim::SimCameraFrame& f, const std::optional<core::Pose3>& pose) {
        if (!pose) ++result.frames_without_pose;
        const core::FrameRecord rec = recorder.record(f.frame.image, pose, simFrameTruth(f, scene_from_truth_));
        if (recording) recording->addFrame(rec, f.frame.image.bytes);
        if (!options_.snapshots.empty()) {
            char name[64];
            std::snprintf(name, sizeof name, "%s_%05d.jpg", scene_->id.c_str(), rec.index);
            std::ofstream(options_.snapshots / name, std::ios::binary)
                .write(reinterpret_cast<const char*>(f.frame.image.bytes.data()),
                       static_cast<std::streamsize>(f.frame.image.bytes.size()));
        }
    };
    // Frames taken before SLAM's first pose wait for it (see first_pose_gate.hpp).
    FirstPoseGate<robot::sim::SimCameraFrame> gate;
    const auto pose_of = [&slam](const robot::sim::SimCameraFrame& f) { return slam.mapPose(f.odom_base); };
    mission_->addFrameSink([&](const robot::sim::SimCameraFrame& f) {
        for (const auto& [frame, pose] : gate.offer(f, slam.mapPose(f.odom_base), pose_of)) store(frame, pose);
    });
    if (progress)
        mission_->setProgress([&](double p, const std::string& status) { progress(p, status, recorder.stored()); });
    result.walk = mission_->run();
    for (const auto& [frame, pose] : gate.flush(pose_of)) store(frame, pose);
    store_->setEnded(core::wallNow());
    result.pose_error = ai::eval::storedPosesAgainstTruth(store_->frames(), store_->frameTruths());
    std::string error;
    if (!saveInspectionMap(slam, *store_, &error)) result.map_error = error;
    if (!options_.site_map.empty()) {
        // Localized on the site's map when SLAM tracked on it for nearly the whole walk and ended
        // tracking: a walk lost for more than a tenth of its sweeps is not in the site's frame.
        const int sweeps = std::max(1, slam.sweeps());
        const double lost = static_cast<double>(slam.lostSweeps()) / sweeps;
        result.on_site_map = slam.tracking() && lost <= 0.1 && result.frames_without_pose * 10 <= std::max(1, result.walk.frames);
        if (!result.on_site_map)
            result.site_map_note = "SLAM could not keep the robot on the site's map (lost for " +
                                   std::to_string(slam.lostSweeps()) + " of " + std::to_string(slam.sweeps()) +
                                   " sweeps, " + std::to_string(result.frames_without_pose) + " frames without a pose)";
    }
    if (nav_) result.navigation = nav_->stats();
    if (analysis) result.analysis = analysis->finishAndWait();
    if (recording) {
        // The verdicts that came in after the walk are in; then the summary and index.
        recording->finish();
        result.recording = recording->stats();
    }
    return result;
}

}  // namespace sitewalk::runtime
