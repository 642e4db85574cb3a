#pragma once
// One inspection walk on the simulator, headless (the CLI's `mission`): the robot walks the
// route (the simulator's simple follower, or the runtime's navigation), SLAM runs on every
// sweep whatever drives, each frame is stored with the pose SLAM estimated and the truth in
// its own table, frames go to the live analysis when one is given, and at the end the SLAM
// map is saved into the inspection's maps/. Runs on the caller's thread.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ai/eval/pose_agreement.hpp"
#include "ai/stages/analysis_session.hpp"
#include "core/nav/mission.hpp"
#include "core/review/mcap_recording.hpp"
#include "core/store/inspection_store.hpp"
#include "robot/sim/sim_mission.hpp"
#include "runtime/nav_motion_driver.hpp"

namespace sitewalk::runtime {

struct HeadlessNavigation {
    NavLocalization localization = NavLocalization::GroundTruth;
    bool slam_map = false;                       // plan on SLAM's grid instead of the scene map
    std::optional<core::nav::Mission> mission;   // default: the scene's route
};

struct HeadlessMissionOptions {
    std::string scene = "A";                     // id or scene file
    std::filesystem::path overlay;               // a later day of the scene (robot/sim/scene_overlay.hpp); empty: none
    std::uint64_t seed = 1;
    double fps = 2;                              // camera frames per simulated second
    double speedup = 0;                          // 0: as fast as possible
    double max_seconds = 1800;                   // simulated
    std::optional<robot::sim::LidarKind> lidar;  // empty: the scene's
    std::optional<HeadlessNavigation> navigation;  // empty: the simulator's route follower
    std::optional<ai::stages::SessionOptions> analysis;  // empty: frames only
    std::filesystem::path snapshots;             // also write every JPEG here (empty: no)
    // A site's saved SLAM map to localize on from the start (runtime/site_visit.hpp), so every
    // pose is in the site's frame. With --nav's SLAM, the navigation's SLAM localizes on it (a
    // simulated site only: the planner needs the site's frame in the scene, truth_origin).
    std::filesystem::path site_map;
    // The simulator only: where the stored truth's map frame is in the scene. Default: where the
    // robot starts (its SLAM map's origin); a site visit passes the site's first visit's start.
    std::optional<core::Pose3> truth_origin;
    // Also record the walk live as MCAP for Foxglove (core/review/mcap_recording.hpp): every
    // sweep, frame, transform and verdict as it comes. Empty: no recording.
    std::filesystem::path record;
    core::review::McapRecordingOptions record_options;
};

struct HeadlessMissionResult {
    robot::sim::MissionSummary walk;
    std::optional<NavDriverStats> navigation;
    std::optional<ai::stages::SessionOutcome> analysis;
    ai::eval::PoseAgreement pose_error;          // stored poses against the truth
    int frames_without_pose = 0;                 // taken while SLAM had no pose yet
    std::string map_error;                       // empty: the SLAM map is in maps/
    // With a site map: whether the walk stayed localized on it (and why not, in words).
    bool on_site_map = false;
    std::string site_map_note;
    std::optional<core::review::McapRecordingStats> recording;  // with `record`
};

class HeadlessMission {
public:
    // Loads the scene, creates the inspection in `out` (absent or empty) and the simulator.
    // Throws robot::sim::SceneError, core::StoreError, std::runtime_error (no display, a
    // corpus or prompt the analysis cannot read) with a sentence a user can act on.
    HeadlessMission(const std::filesystem::path& out, HeadlessMissionOptions options);
    ~HeadlessMission();

    // Progress about once per simulated second: 0..1, the driver's status, frames stored.
    using Progress = std::function<void(double progress, const std::string& status, int frames)>;
    HeadlessMissionResult run(const Progress& progress = {}, const std::function<void(const QString&)>& analysis_line = {});

    core::InspectionStore& store() { return *store_; }
    const robot::sim::Scene& scene() const { return *scene_; }
    robot::sim::SimMission& simulation() { return *mission_; }
    // The mission the navigation runs (the scene's route unless given).
    core::nav::Mission navigationMission() const;

private:
    HeadlessMissionOptions options_;
    std::shared_ptr<const robot::sim::Scene> scene_;
    std::unique_ptr<robot::sim::SimMission> mission_;
    std::unique_ptr<core::InspectionStore> store_;
    NavMotionDriver* nav_ = nullptr;             // owned by mission_
    std::unique_ptr<Localization> own_slam_;     // when the driver does not localize with SLAM
    core::Pose3 scene_from_map_ = core::Pose3::Identity();
    core::Pose3 scene_from_truth_ = core::Pose3::Identity();
};

}  // namespace sitewalk::runtime
