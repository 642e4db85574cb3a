#include "core/slam/slam_system.hpp"

#include <algorithm>
#include <cmath>

#include "core/slam/map_io.hpp"

namespace sitewalk::core::slam {

static Matrix6d information(double sigma_t, double sigma_r) {
    Matrix6d I = Matrix6d::Zero();
    I.diagonal() << Eigen::Vector3d::Constant(1 / (sigma_t * sigma_t)), Eigen::Vector3d::Constant(1 / (sigma_r * sigma_r));
    return I;
}

static LoopConfig loopConfig(const SlamConfig& c) {
    LoopConfig l = c.loop;
    l.search_radius = c.loop_search_radius;
    l.min_travel = c.loop_min_travel;
    l.submap_half = c.loop_submap_half;
    return l;
}

SlamSystem::SlamSystem(const SlamConfig& config)
    : config_(config), odometry_(config.odometry), graph_(config.graph), point_map_(config.display_voxel),
      loops_(loopConfig(config), config.place) {
    odometry_.resetTo(config_.lidar_extrinsic, true);
}

Pose3 SlamSystem::correction(int keyframe) const {
    if (keyframe < 0 || keyframe >= static_cast<int>(keyframes_.size())) return Pose3::Identity();
    return graph_.pose(keyframe) * keyframes_[static_cast<std::size_t>(keyframe)].odom_pose.inverse();
}

Pose3 SlamSystem::currentPose() const {
    return correction(static_cast<int>(keyframes_.size()) - 1) * odometry_.pose() * config_.lidar_extrinsic.inverse();
}

std::optional<Pose3> SlamSystem::poseAt(Timestamp t) const {
    const auto sensor = trajectory_.poseAt(t, [this](int k) { return correction(k); });
    if (!sensor) return std::nullopt;
    return *sensor * config_.lidar_extrinsic.inverse();
}

std::optional<Pose3> SlamSystem::odometryPoseAt(Timestamp t) const {
    const auto sensor = trajectory_.poseAt(t, [](int) { return Pose3::Identity(); });
    if (!sensor) return std::nullopt;
    return *sensor * config_.lidar_extrinsic.inverse();
}

SlamUpdate SlamSystem::processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base) {
    return processSweep(sweep, odom_base, std::nullopt, std::nullopt);
}

SlamUpdate SlamSystem::processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base,
                                    const std::optional<Pose3>& odom_first, const std::optional<Pose3>& odom_last) {
    ++stats_.sweeps;
    SlamUpdate u;
    const TrackingState before = state_;
    // Motion prior from the robot's odometry, turned into sensor motion
    std::optional<Pose3> prior;
    if (odom_base && last_odom_base_ && odom_base->matrix().allFinite() && last_odom_base_->matrix().allFinite()) {
        const Pose3& E = config_.lidar_extrinsic;
        prior = E.inverse() * (last_odom_base_->inverse() * *odom_base) * E;
    }
    MotionHints hints;
    hints.motion = prior;
    hints.attitude_only = config_.odometry_attitude_only;
    const Pose3& E = config_.lidar_extrinsic;
    if (odom_first && odom_last && odom_first->matrix().allFinite() && odom_last->matrix().allFinite())
        hints.sweep_motion = E.inverse() * (odom_first->inverse() * *odom_last) * E;
    // The odometry frame's z is up (the robot's IMU levels it). Only from callers that give the
    // sweep's first/last odometry, so odom_base is known to be at the sweep's middle: a pose
    // from the sweep's end is off by up to a degree of gait pitch.
    if (hints.sweep_motion && odom_base && odom_base->matrix().allFinite() && mode_ == SlamMode::Mapping)
        hints.up = (odom_base->linear() * E.linear()).transpose() * Eigen::Vector3d::UnitZ();
    const OdometryResult r = odometry_.registerSweep(sweep, hints);
    if (r.accepted || !r.frame.empty()) last_odom_base_ = odom_base;
    state_ = r.state;
    u.note = r.note;
    u.fitness = r.fitness;

    // Unusable input (empty, invalid, out of order, frozen) for a while: tracking is lost
    skip_streak_ = r.frame.empty() ? skip_streak_ + 1 : 0;
    if (skip_streak_ >= config_.lost_after_skips) {
        state_ = TrackingState::Lost;
        u.note = "No usable LiDAR data for " + std::to_string(skip_streak_) + " sweeps (" + r.note +
                 "); check the LiDAR. Tracking resumes when good sweeps arrive.";
        if (mode_ == SlamMode::Localization) relocalize_now_ = true;
    }

    // Lost: relocalize against the loaded map (localization) or the own keyframes (mapping)
    // Floor and ceiling match almost anywhere: a sweep that stays poor is as lost
    const bool poor = r.state == TrackingState::Lost || (r.state == TrackingState::Degraded && !r.frame.empty());
    lost_sweeps_ = poor ? lost_sweeps_ + 1 : (r.frame.empty() ? lost_sweeps_ : 0);
    const bool lost = r.state == TrackingState::Lost || lost_sweeps_ >= (mode_ == SlamMode::Localization ? 2 : 3);
    watchForKidnap(r);  // localization mode: may start a search (kidnap_search_, relocalize_now_)
    if ((lost || relocalize_now_ || kidnap_search_) && !r.frame.empty()) {
        state_ = TrackingState::Lost;
        const bool due = relocalize_now_ ||
                         (!kidnap_search_ && (std::max(0, lost_sweeps_ - 2) % std::max(1, config_.relocalize_every)) == 0);
        if (mode_ == SlamMode::Localization) {
            u.note = "Tracking lost: looking for the robot on the loaded map.";
            if (due) {
                relocalize_now_ = false;
                u.relocalized = tryRelocalize(r.frame, r.stamp);
            }
        } else if (due) {
            relocalize_now_ = false;
            u.note = "Tracking lost: looking for the robot on the map built so far.";
            u.relocalized = relocalizeInOwnMap(r.frame);
            // Only a real loss (not a poor stretch the odometry still tracks) starts over
            if (!u.relocalized && r.state == TrackingState::Lost && ++mapping_tries_ >= config_.mapping_relocalize_tries) {
                // Somewhere new: map on, joined to the old map only by a weak edge until a loop
                odometry_.resetTo(odometry_.pose(), true);
                chain_broken_ = !keyframes_.empty();
                if (chain_broken_) ++stats_.map_breaks, break_paths_.push_back(path_length_);
                mapping_tries_ = 0;
                lost_sweeps_ = 0;
                u.note = "Tracking lost: mapping continues on a new local map; drive back to a mapped place to join it up.";
            }
        }
    }
    if (u.relocalized) {
        last_odom_pose_ = odometry_.pose();
        state_ = TrackingState::Ok;
        lost_sweeps_ = 0;
        mapping_tries_ = 0;
        u.note = "Relocalized: tracking again.";
    }
    if (state_ == TrackingState::Lost && before != TrackingState::Lost) ++stats_.tracking_lost;

    if (r.accepted && !u.relocalized) {
        const int kf = static_cast<int>(keyframes_.size()) - 1;
        trajectory_.add(r.stamp, r.pose, kf);
        path_length_ += (last_odom_pose_.inverse() * r.pose).translation().norm();
        last_odom_pose_ = r.pose;
        if (mode_ == SlamMode::Mapping && (r.state == TrackingState::Ok || keyframes_.empty())) {
            bool need = keyframes_.empty() || chain_broken_ || relocalized_edge_;
            if (!need) {
                const Pose3 d = keyframes_.back().odom_pose.inverse() * r.pose;
                need = d.translation().norm() > config_.keyframe_distance ||
                       Eigen::AngleAxisd(d.rotation()).angle() > config_.keyframe_angle;
            }
            if (need) {
                addKeyframe(r);
                u.keyframe_added = true;
            }
        }
    } else if (!r.accepted) {
        ++stats_.skipped;
    }
    if (mode_ == SlamMode::Mapping) u.loop_closed = stepBackEnd();
    u.processed = r.accepted;
    u.state = state_;
    u.stamp = r.stamp;
    u.pose = currentPose();
    u.map_version = point_map_.version();
    return u;
}

void SlamSystem::addKeyframe(const OdometryResult& r) {
    Keyframe k;
    k.id = static_cast<int>(keyframes_.size());
    k.stamp = r.stamp;
    k.odom_pose = r.pose;
    k.path_length = path_length_;
    const double r2 = config_.keyframe_max_range * config_.keyframe_max_range;
    for (const auto& p : voxelDownsample(r.frame, config_.keyframe_voxel))
        if (p.squaredNorm() <= r2) k.cloud.push_back(p);
    const Pose3 map_pose = keyframes_.empty() ? r.pose : correction(k.id - 1) * r.pose;
    graph_.addNode(map_pose);
    if (k.id > 0) {
        PoseGraphEdge e;
        e.from = k.id - 1;
        e.to = k.id;
        e.measurement = keyframes_.back().odom_pose.inverse() * r.pose;
        const double turn = Eigen::AngleAxisd(e.measurement.rotation()).angle();
        e.information = chain_broken_ ? information(config_.break_sigma_t, config_.break_sigma_r)
                        : relocalized_edge_ ? information(config_.loop_sigma_t, config_.loop_sigma_r)
                                            : information(config_.odom_sigma_t + config_.odom_sigma_t_per_rad * turn,
                                                          config_.odom_sigma_r + config_.odom_sigma_r_per_rad * turn);
        graph_.addEdge(e);
    }
    chain_broken_ = relocalized_edge_ = false;
    keyframes_.push_back(std::move(k));
    stats_.keyframes = keyframes_.size();
    Keyframe& added = keyframes_.back();
    const ScanContext descriptor = loops_.describe(added.cloud, map_pose);
    if (config_.loop_closure) queueLoopSearch(added, descriptor);
    dropRedundantCloud(added);
    if (!added.cloud.empty()) loops_.remember(added.id, descriptor);
    addToPointMap(added);
}

SlamMapSizes SlamSystem::mapSizes() const {
    SlamMapSizes s;
    s.keyframes = keyframes_.size();
    for (const Keyframe& k : keyframes_) {
        s.keyframe_clouds += k.cloud.empty() ? 0 : 1;
        s.keyframe_points += k.cloud.size();
    }
    s.point_map_voxels = point_map_.size();
    s.local_map_voxels = odometry_.map().voxelCount();
    s.local_map_points = odometry_.map().pointCount();
    s.trajectory_samples = trajectory_.size();
    s.graph_edges = graph_.edges().size();
    s.descriptors = loops_.descriptors().size();
    return s;
}

void LatestSweepSlot::put(PointCloud sweep, std::optional<Pose3> odom_base) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (item_) ++dropped_;
    item_ = Item{std::move(sweep), odom_base};
}

std::optional<LatestSweepSlot::Item> LatestSweepSlot::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<Item> out = std::move(item_);
    item_.reset();
    return out;
}

std::size_t LatestSweepSlot::dropped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
}

}  // namespace sitewalk::core::slam
