#pragma once
// What the 3D map shows, as plain data. The GUI thread edits a copy and hands an immutable
// snapshot to the render thread; each layer has a version so unchanged layers are reused.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/hazard_state.hpp"
#include "app/gui/voxel_layer.hpp"
#include "core/store/records.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::gui {

struct FindingMarker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    int severity = 0;  // 1..5
    bool selected = false;
    core::Id finding_id = 0;  // 0: a register entry this visit's findings did not see
    // The site register's state (coloured by it instead of the severity, hazard_state.hpp);
    // a hazard not there now is drawn as a ring on the floor instead of a pin.
    std::optional<HazardState> state = std::nullopt;
};

// The map's markers for these findings: one at the hazard when the finding has a place on the
// map (or the floor), else one at each of its frames' poses (where the robot stood: a finding
// from before places, or one whose frames could not be placed). With the site's register: each
// finding's register state, and a marker for each entry no finding of this visit saw.
std::vector<FindingMarker> findingMarkers(const std::vector<core::FindingRecord>& findings,
                                          const std::vector<core::FrameRecord>& frames,
                                          const SiteRegisterView* site_register = nullptr);

struct MapScene {
    // Map points (map frame), shared between snapshots: replace the pointer and bump the
    // version to change them.
    std::shared_ptr<const std::vector<Eigen::Vector3f>> points;
    std::uint64_t points_version = 0;
    std::optional<core::Pose2> robot;             // robot base on the floor
    double footprint_length = 0.70, footprint_width = 0.31;  // Go2, m
    std::vector<Eigen::Vector3d> trajectory;      // where the robot has been
    std::vector<Eigen::Vector3d> planned_path;    // where it is going
    std::vector<core::Pose2> waypoints;
    int selected_waypoint = -1;
    std::optional<core::Pose2> goal;
    std::vector<FindingMarker> findings;
    // Where the frame selected on the timeline or in the trace was taken, and which way
    // the camera looked (drawn as a yellow camera cone).
    std::optional<core::Pose2> selected_frame;
    bool show_grid = true;
    // OctoMap voxels: from the saved .bt when there is one, else made from `points` at
    // live_voxel_size on the render thread. Drawn only when show_voxels.
    std::shared_ptr<const VoxelSet> voxels;
    bool show_voxels = false;
    double live_voxel_size = 0.2;
};

using MapSceneSnapshot = std::shared_ptr<const MapScene>;

// Height → colour: a calm perceptual ramp (map_scene.cpp: navy low, grey, pale yellow high,
// lightness rising evenly; not a rainbow), in 0..255 RGB. `daylight`: the part of the ramp
// that stands out on the daylight theme's light background (dark to mid), else the part for
// the dark one (mid to light).
struct Rgb {
    unsigned char r, g, b;
};
Rgb heightColour(float z, float z_min, float z_max, bool daylight = false);
// The whole ramp, t in 0..1.
Rgb heightRampColour(float t);
// Severity 1..5 → colour (yellow to dark red); 0 → grey.
Rgb severityColour(int severity);

// What the 3D view draws of the map points: one point per `voxel` m cube (the accumulated
// LiDAR map is far denser than a screen shows, and a carpet of floor points hides the
// walls), the floor (within `floor_band` of the floor level, the 5th percentile of the
// heights) in a faded grey, everything above it coloured by its height over the floor
// (heightColour: dark at the floor, light at 2.5 m and above). Pure; runs on the render thread.
struct DisplayCloud {
    std::vector<Eigen::Vector3f> points;
    std::vector<Rgb> colours;
    float floor_z = 0;
    std::size_t floor_points = 0;  // of `points`
};
inline constexpr Rgb kFloorColour{128, 132, 138};
DisplayCloud displayCloud(const std::vector<Eigen::Vector3f>& cloud, float voxel = 0.08f, float floor_band = 0.12f,
                          bool daylight = false);

}  // namespace sitewalk::gui
