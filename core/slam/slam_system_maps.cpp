// SlamSystem: the maps it builds (grid, OctoMap) and their files (save, load).
#include <algorithm>
#include <cmath>

#include "core/slam/map_io.hpp"
#include "core/slam/slam_system.hpp"

namespace sitewalk::core::slam {

std::vector<Pose3> SlamSystem::keyframePoses() const {
    std::vector<Pose3> out;
    const Pose3 Einv = config_.lidar_extrinsic.inverse();
    if (mode_ == SlamMode::Localization)
        for (const Pose3& p : loaded_places_) out.push_back(p * Einv);
    else
        for (const Keyframe& k : keyframes_) out.push_back(graph_.pose(k.id) * Einv);
    return out;
}

std::vector<Timestamp> SlamSystem::keyframeStamps() const {
    std::vector<Timestamp> out;
    for (const Keyframe& k : keyframes_) out.push_back(k.stamp);
    return out;
}

// Clouds and sensor poses the grid and OctoMap are built from. Localization mode has no
// keyframe clouds: each saved place sees the loaded points within range.
static void mapSources(const std::vector<Keyframe>& kfs, const PoseGraph& graph,
                       const std::vector<Eigen::Vector3f>& loaded, const std::vector<Pose3>& places, double range,
                       std::vector<Points>& storage, std::vector<const Points*>& clouds, std::vector<Pose3>& poses) {
    if (!kfs.empty()) {
        for (const Keyframe& k : kfs) {
            if (k.cloud.empty()) continue;  // a revisit: an older keyframe holds this place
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
    if (mode_ == SlamMode::Mapping) {
        // Kept up to date with the keyframes since the last call; a loop moves them: rebuilt
        if (!octomap_cache_ || octomap_graph_version_ != graph_version_ ||
            octomap_inserted_ > static_cast<int>(keyframes_.size())) {
            octomap_cache_ = std::make_unique<octomap::OcTree>(config_.octomap.resolution);
            octomap_inserted_ = 0;
            octomap_graph_version_ = graph_version_;
        }
        std::vector<const Points*> clouds;
        std::vector<Pose3> poses;
        for (; octomap_inserted_ < static_cast<int>(keyframes_.size()); ++octomap_inserted_) {
            const Keyframe& k = keyframes_[static_cast<std::size_t>(octomap_inserted_)];
            if (k.cloud.empty()) continue;
            clouds.push_back(&k.cloud);
            poses.push_back(graph_.pose(k.id));
        }
        if (!clouds.empty()) insertIntoOctoMap(*octomap_cache_, clouds, poses, config_.octomap);
        return std::make_unique<octomap::OcTree>(*octomap_cache_);
    }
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
        for (const Keyframe& k : keyframes_) {
            g.stamps.push_back(k.stamp);
            const ScanContext* d = loops_.descriptors().find(k.id);
            g.descriptors.push_back(d ? *d : ScanContext{});
        }
    } else {
        for (const Pose3& p : loaded_places_) g.graph.addNode(p);
        g.descriptors = loaded_descriptors_;
    }
    if (!writeGraphJson(dir / "graph.json", g, error)) return false;
    const auto tree = octoMap();
    if (!tree->writeBinary((dir / "map.bt").string())) {
        if (error) *error = "Writing " + (dir / "map.bt").string() + " failed (disk full?).";
        return false;
    }
    return writeGridPgm(dir / "map.pgm", dir / "map.yaml", occupancyGrid(), error);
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
    loaded_descriptors_ = g.descriptors;
    loops_.clear();
    loop_queue_.clear();
    rebuild_next_ = -1;
    rebuild_map_ = PointMap(config_.display_voxel);
    octomap_cache_.reset();
    octomap_inserted_ = 0;
    break_paths_.clear();
    chain_broken_ = relocalized_edge_ = relocalize_now_ = false;
    lost_sweeps_ = skip_streak_ = mapping_tries_ = 0;
    path_length_ = 0;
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
    last_tracked_.reset();
    kidnap_search_ = false;
    search_sweeps_ = 0;
    state_ = TrackingState::Initializing;
    return true;
}

}  // namespace sitewalk::core::slam
