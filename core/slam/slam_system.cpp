#include "core/slam/slam_system.hpp"

#include <algorithm>
#include <cmath>

#include "core/slam/map_io.hpp"

namespace sitewalk::core::slam {

static Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

static Matrix6d information(double sigma_t, double sigma_r) {
    Matrix6d I = Matrix6d::Zero();
    I.diagonal() << Eigen::Vector3d::Constant(1 / (sigma_t * sigma_t)), Eigen::Vector3d::Constant(1 / (sigma_r * sigma_r));
    return I;
}

SlamSystem::SlamSystem(const SlamConfig& config)
    : config_(config), odometry_(config.odometry), graph_(config.graph), point_map_(config.display_voxel) {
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

SlamUpdate SlamSystem::processSweep(const PointCloud& sweep, const std::optional<Pose3>& odom_base) {
    ++stats_.sweeps;
    SlamUpdate u;
    // Motion prior from the robot's odometry, turned into sensor motion
    std::optional<Pose3> prior;
    if (odom_base && last_odom_base_ && odom_base->matrix().allFinite()) {
        const Pose3& E = config_.lidar_extrinsic;
        prior = E.inverse() * (last_odom_base_->inverse() * *odom_base) * E;
    }
    const OdometryResult r = odometry_.registerSweep(sweep, prior);
    if (r.accepted || !r.frame.empty()) last_odom_base_ = odom_base;
    state_ = r.state;
    u.note = r.note;
    u.fitness = r.fitness;

    // Lost: relocalize against the loaded map, or start a fresh local map when mapping
    // On a fixed map, floor and ceiling match anywhere: a sweep that stays poor is as lost
    const bool poor = r.state == TrackingState::Lost ||
                      (mode_ == SlamMode::Localization && r.state == TrackingState::Degraded && !r.frame.empty());
    lost_sweeps_ = poor ? lost_sweeps_ + 1 : 0;
    const bool lost = r.state == TrackingState::Lost || lost_sweeps_ >= 2;
    if ((lost || relocalize_now_) && !r.frame.empty()) {
        if (mode_ == SlamMode::Localization) {
            if (relocalize_now_ || (lost_sweeps_ - 2) % std::max(1, config_.relocalize_every) == 0) {
                relocalize_now_ = false;
                u.relocalized = tryRelocalize(r.frame, r.stamp);
            }
        } else {
            relocalize_now_ = false;
            odometry_.resetTo(odometry_.pose(), true);
            u.note = "tracking lost: mapping continues on a new local map";
        }
    }
    if (u.relocalized) state_ = TrackingState::Ok;

    if (r.accepted) {
        const int kf = static_cast<int>(keyframes_.size()) - 1;
        trajectory_.add(r.stamp, r.pose, kf);
        path_length_ += (last_odom_pose_.inverse() * r.pose).translation().norm();
        last_odom_pose_ = r.pose;
        if (mode_ == SlamMode::Mapping && (r.state == TrackingState::Ok || keyframes_.empty())) {
            bool need = keyframes_.empty();
            if (!need) {
                const Pose3 d = keyframes_.back().odom_pose.inverse() * r.pose;
                need = d.translation().norm() > config_.keyframe_distance ||
                       Eigen::AngleAxisd(d.rotation()).angle() > config_.keyframe_angle;
            }
            if (need) {
                addKeyframe(r);
                u.keyframe_added = true;
                if (config_.loop_closure) u.loop_closed = tryLoopClosure();
            }
        }
    } else {
        ++stats_.skipped;
    }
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
    k.cloud = voxelDownsample(r.frame, config_.keyframe_voxel);
    const Pose3 map_pose = keyframes_.empty() ? r.pose : correction(k.id - 1) * r.pose;
    graph_.addNode(map_pose);
    if (k.id > 0) {
        PoseGraphEdge e;
        e.from = k.id - 1;
        e.to = k.id;
        e.measurement = keyframes_.back().odom_pose.inverse() * r.pose;
        e.information = information(config_.odom_sigma_t, config_.odom_sigma_r);
        graph_.addEdge(e);
    }
    point_map_.add(transformed(k.cloud, map_pose));
    keyframes_.push_back(std::move(k));
    stats_.keyframes = keyframes_.size();
}

bool SlamSystem::tryLoopClosure() {
    const Keyframe& cur = keyframes_.back();
    const Pose3 cur_pose = graph_.pose(cur.id);
    int best = -1;
    double best_d = config_.loop_search_radius;
    for (const Keyframe& k : keyframes_) {
        if (cur.path_length - k.path_length < config_.loop_min_travel) break;
        const double d = (graph_.pose(k.id).translation() - cur_pose.translation()).norm();
        if (d < best_d) best_d = d, best = k.id;
    }
    if (best < 0) return false;
    // Target: the candidate's neighbourhood, in the candidate's frame
    VoxelHashMap target({0.2, 20, 100.0});
    const Pose3 cand_inv = graph_.pose(best).inverse();
    const int n = static_cast<int>(keyframes_.size());
    for (int j = std::max(0, best - config_.loop_submap_half); j <= std::min(n - 1, best + config_.loop_submap_half); ++j) {
        if (cur.path_length - keyframes_[static_cast<std::size_t>(j)].path_length < config_.loop_min_travel) continue;
        target.addPoints(transformed(keyframes_[static_cast<std::size_t>(j)].cloud, cand_inv * graph_.pose(j)));
    }
    const PlaceMatch m = verifyPlace(cur.cloud, target, cand_inv * cur_pose, config_.place);
    if (!m.accepted) return false;
    PoseGraphEdge e;
    e.from = best;
    e.to = cur.id;
    e.measurement = m.pose;
    e.loop = true;
    e.information = information(config_.loop_sigma_t, config_.loop_sigma_r);
    graph_.addEdge(e);
    const OptimizeReport rep = graph_.optimize();
    stats_.loops_rejected += rep.rejected_loops;
    const bool kept = graph_.edges().back().active;
    if (kept) ++stats_.loops_accepted;
    rebuildPointMap();
    return kept;
}

void SlamSystem::rebuildPointMap() {
    point_map_.clear();
    for (const Keyframe& k : keyframes_) point_map_.add(transformed(k.cloud, graph_.pose(k.id)));
}

bool SlamSystem::tryRelocalize(const Points& frame, Timestamp) {
    if (!place_map_ || loaded_places_.empty()) return false;
    const PlaceMatch m = relocalize(voxelDownsample(frame, 0.3), *place_map_, loaded_places_, config_.place);
    if (!m.accepted) return false;
    odometry_.resetTo(m.pose, false);
    ++stats_.relocalizations;
    return true;
}

std::vector<Pose3> SlamSystem::keyframePoses() const {
    std::vector<Pose3> out;
    const Pose3 Einv = config_.lidar_extrinsic.inverse();
    if (mode_ == SlamMode::Localization)
        for (const Pose3& p : loaded_places_) out.push_back(p * Einv);
    else
        for (const Keyframe& k : keyframes_) out.push_back(graph_.pose(k.id) * Einv);
    return out;
}

// Clouds and sensor poses the grid and OctoMap are built from. Localization mode has no
// keyframe clouds: each saved place sees the loaded points within range.
static void mapSources(const std::vector<Keyframe>& kfs, const PoseGraph& graph,
                       const std::vector<Eigen::Vector3f>& loaded, const std::vector<Pose3>& places, double range,
                       std::vector<Points>& storage, std::vector<const Points*>& clouds, std::vector<Pose3>& poses) {
    if (!kfs.empty()) {
        for (const Keyframe& k : kfs) {
            clouds.push_back(&k.cloud);
            poses.push_back(graph.pose(k.id));
        }
        return;
    }
    storage.resize(places.size());
    for (std::size_t i = 0; i < places.size(); ++i) {
        const Pose3 inv = places[i].inverse();
        for (const auto& p : loaded) {
            const Eigen::Vector3d q = inv * p.cast<double>();
            if (q.squaredNorm() < range * range) storage[i].push_back(q);
        }
    }
    for (std::size_t i = 0; i < places.size(); ++i) {
        clouds.push_back(&storage[i]);
        poses.push_back(places[i]);
    }
}

OccupancyGrid SlamSystem::occupancyGrid() const {
    std::vector<Points> storage;
    std::vector<const Points*> clouds;
    std::vector<Pose3> poses;
    static const std::vector<Keyframe> none;
    mapSources(mode_ == SlamMode::Mapping ? keyframes_ : none, graph_, loaded_points_, loaded_places_,
               config_.grid.max_range, storage, clouds, poses);
    OccupancyGrid g = buildOccupancyGrid(clouds, poses, config_.grid);
    g.version = point_map_.version();
    g.stamp = trajectory_.empty() ? Timestamp{} : trajectory_.end();
    return g;
}

std::unique_ptr<octomap::OcTree> SlamSystem::octoMap() const {
    std::vector<Points> storage;
    std::vector<const Points*> clouds;
    std::vector<Pose3> poses;
    static const std::vector<Keyframe> none;
    mapSources(mode_ == SlamMode::Mapping ? keyframes_ : none, graph_, loaded_points_, loaded_places_,
               config_.octomap.max_range, storage, clouds, poses);
    return buildOctoMap(clouds, poses, config_.octomap);
}

bool SlamSystem::saveMap(const std::filesystem::path& dir, std::string* error) const {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        if (error) *error = "Cannot create the map folder " + dir.string() + ": " + ec.message();
        return false;
    }
    if (!writePcd(dir / "map.pcd", point_map_.points(), error)) return false;
    SavedGraph g;
    g.lidar_extrinsic = config_.lidar_extrinsic;
    if (mode_ == SlamMode::Mapping) {
        g.graph = graph_;
        for (const Keyframe& k : keyframes_) g.stamps.push_back(k.stamp);
    } else {
        for (const Pose3& p : loaded_places_) g.graph.addNode(p);
    }
    if (!writeGraphJson(dir / "graph.json", g, error)) return false;
    const auto tree = octoMap();
    if (!tree->writeBinary((dir / "map.bt").string())) {
        if (error) *error = "Writing " + (dir / "map.bt").string() + " failed (disk full?).";
        return false;
    }
    return true;
}

bool SlamSystem::loadMap(const std::filesystem::path& dir, std::string* error) {
    std::vector<Eigen::Vector3f> points;
    SavedGraph g;
    if (!readPcd(dir / "map.pcd", points, error) || !readGraphJson(dir / "graph.json", g, error)) return false;
    if (points.empty()) {
        if (error) *error = "The map in " + dir.string() + " has no points; map the site again.";
        return false;
    }
    mode_ = SlamMode::Localization;
    config_.lidar_extrinsic = g.lidar_extrinsic;
    keyframes_.clear();
    graph_.clear();
    trajectory_.clear();
    loaded_points_ = std::move(points);
    loaded_places_.clear();
    for (std::size_t i = 0; i < g.graph.size(); ++i) loaded_places_.push_back(g.graph.pose(static_cast<int>(i)));
    Points map_points;
    map_points.reserve(loaded_points_.size());
    for (const auto& p : loaded_points_) map_points.push_back(p.cast<double>());
    odometry_ = LidarOdometry(config_.odometry);
    odometry_.setStaticMap(map_points);
    odometry_.resetTo(config_.lidar_extrinsic, false);
    place_map_ = std::make_shared<VoxelHashMap>(odometry_.map());
    point_map_.clear();
    point_map_.add(map_points);
    last_odom_base_.reset();
    state_ = TrackingState::Initializing;
    return true;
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
