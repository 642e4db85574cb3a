#include "core/slam/lidar_odometry.hpp"

#include <algorithm>
#include <cstring>
#include <functional>

namespace sitewalk::core::slam {

const char* toString(TrackingState state) {
    switch (state) {
    case TrackingState::Initializing: return "initializing";
    case TrackingState::Ok: return "ok";
    case TrackingState::Degraded: return "degraded";
    case TrackingState::Lost: return "lost";
    }
    return "unknown";
}

static Points transformed(const Points& points, const Pose3& T) {
    Points out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) out[i] = T * points[i];
    return out;
}

static VoxelMapConfig mapConfig(const OdometryConfig& c) {
    VoxelMapConfig m;
    m.voxel_size = c.voxel_size;
    m.max_points_per_voxel = c.max_points_per_voxel;
    m.max_distance = c.map_radius;
    m.max_points = c.max_map_points;
    m.min_plane_spread = c.min_plane_spread;
    return m;
}


LidarOdometry::LidarOdometry(const OdometryConfig& config)
    : config_(config), map_(mapConfig(config)), threshold_(config.threshold) {}

void LidarOdometry::setStaticMap(const Points& map_points) {
    VoxelMapConfig c = mapConfig(config_);
    if (!map_points.empty()) c.max_points = 0;  // a saved map is not trimmed
    map_ = VoxelHashMap(c);
    map_.addPoints(map_points);
    static_map_ = !map_points.empty();
    frame_up_.reset();  // another frame
}

void LidarOdometry::resetTo(const Pose3& pose, bool clear_local_map) {
    pose_ = pose;
    velocity_.setZero();
    bad_in_row_ = 0;
    state_ = TrackingState::Initializing;
    if (clear_local_map && !static_map_) {
        map_.clear();
        trimmed_at_.reset();
        started_ = false;
    }
}

std::size_t LidarOdometry::fingerprint(const PointCloud& sweep) const {
    std::size_t h = std::hash<std::size_t>{}(sweep.size());
    const std::size_t n = sweep.size();
    for (std::size_t k = 0; k < 16 && n > 0; ++k) {
        const Eigen::Vector3f& p = sweep.points[(k * 7919u) % n];
        std::uint32_t bits[3];
        std::memcpy(bits, p.data(), sizeof(bits));
        for (auto b : bits) h = h * 1000003u ^ b;
    }
    return h;
}

OdometryResult LidarOdometry::skip(std::string why, TrackingState state) {
    OdometryResult r;
    r.accepted = false;
    r.state = state;
    r.stamp = last_stamp_;
    r.pose = pose_;
    r.velocity = velocity_;
    r.note = std::move(why);
    return r;
}

OdometryResult LidarOdometry::registerSweep(const PointCloud& sweep, const std::optional<Pose3>& prior_motion) {
    MotionHints hints;
    hints.motion = prior_motion;
    return registerSweep(sweep, hints);
}

OdometryResult LidarOdometry::registerSweep(const PointCloud& sweep, const MotionHints& hints) {
    const std::optional<Pose3>& prior_motion = hints.motion;
    const std::optional<Pose3>& prior_sweep_motion = hints.sweep_motion;
    // Reject what cannot be used without touching the state
    if (started_ && sweep.stamp <= newest_stamp_) return skip("sweep older than the previous one", state_);
    const std::size_t fp = fingerprint(sweep);
    const bool frozen = started_ && !sweep.empty() && fp == last_fingerprint_;
    last_fingerprint_ = fp;
    if (started_) newest_stamp_ = sweep.stamp;
    if (frozen) return skip("the sensor sent the same sweep again (frozen?)", TrackingState::Degraded);
    // Range filter and the fine (map) voxel grid in one pass, times relative to the middle
    FilteredSweep fine = filterAndDownsample(sweep, config_.preprocess, config_.voxel_size * config_.map_voxel_factor);
    if (static_cast<int>(fine.points.size()) < config_.min_points)
        return skip("too few valid points in the sweep", started_ ? TrackingState::Degraded : state_);
    const double mid = midTime(fine);
    for (double& t : fine.times) t -= mid;
    if (!config_.deskew) std::fill(fine.times.begin(), fine.times.end(), 0.0);
    const FilteredSweep source = voxelDownsample(fine, config_.voxel_size * config_.source_voxel_factor);

    // Motion guess: external odometry when given, else constant velocity
    const Timestamp stamp = sweep.stamp + mid;
    const double dt = started_ ? stamp - last_stamp_ : 0.0;
    if (dt > config_.max_gap) velocity_.setZero();
    Pose3 motion = exp(velocity_ * dt);
    Vector6d twist_guess = velocity_;
    bool turn_given = false;   // an IMU says how the sensor turned (MotionHints::attitude_only)
    if (prior_motion && prior_motion->matrix().allFinite()) {
        if (hints.attitude_only) {
            motion.linear() = prior_motion->linear();
            if (dt > 1e-3) twist_guess.tail<3>() = log(*prior_motion).tail<3>() / dt;
            turn_given = true;
        } else {
            motion = *prior_motion;
            if (dt > 1e-3) twist_guess = log(motion) / dt;
        }
    }
    bool twist_given = false;  // the robot's odometry says how the sensor moved across the sweep
    if (prior_sweep_motion && prior_sweep_motion->matrix().allFinite() && !fine.times.empty()) {
        const auto [lo, hi] = std::minmax_element(fine.times.begin(), fine.times.end());
        if (*hi - *lo > 1e-3) {
            const Vector6d across = log(*prior_sweep_motion) / (*hi - *lo);
            if (hints.attitude_only) {
                twist_guess.tail<3>() = across.tail<3>();
                turn_given = true;
            } else {
                twist_guess = across;
                twist_given = true;
            }
        }
    }
    const Pose3 predicted = pose_ * motion;
    // Gravity: the first "up" fixes it in the odometry frame (a loaded map's frame is not known)
    std::optional<GravityPrior> gravity;
    if (hints.up && hints.up->allFinite() && hints.up->norm() > 0.5 && !static_map_ && config_.gravity_share > 0) {
        const Eigen::Vector3d up = hints.up->normalized();
        if (!frame_up_) frame_up_ = (predicted.linear() * up).normalized();
        gravity = GravityPrior{up, *frame_up_, config_.gravity_share};
    }
    const GravityPrior* g = gravity ? &*gravity : nullptr;

    OdometryResult r;
    r.stamp = stamp;
    r.predicted = predicted;
    r.valid_points = fine.points.size();
    last_stamp_ = stamp;
    newest_stamp_ = sweep.stamp;

    // The first sweep starts the map (deskewed with the guess: usually standing still)
    if (!started_ && !static_map_) {
        started_ = true;
        r.frame = deskewPoints(fine.points, fine.times, twist_guess);
        map_.addPoints(transformed(r.frame, pose_));
        map_start_ = pose_.translation();
        floor_isotropy_.reset();
        warmup_left_ = config_.warmup_sweeps;
        state_ = TrackingState::Ok;
        r.accepted = true;
        r.state = state_;
        r.pose = pose_;
        r.fitness = r.raw_fitness = 1.0;
        return r;
    }
    started_ = true;
    if (warmup_left_ > 0 && !static_map_) {
        --warmup_left_;
        if (dt > 1e-3) velocity_ = log(motion) / dt;
        pose_ = predicted;
        r.frame = deskewPoints(fine.points, fine.times, twist_guess);
        map_.addPoints(transformed(r.frame, pose_));
        state_ = TrackingState::Ok;
        r.accepted = true;
        r.state = state_;
        r.pose = pose_;
        r.velocity = velocity_;
        r.fitness = r.raw_fitness = 1.0;
        r.note = "building the first map";
        return r;
    }

    // Register pose and in-sweep twist (the twist only when no odometry gave it: see
    // SweepIcpConfig::solve_twist); if the guess was poor, retry wide from the guess and from
    // "no motion", then tighten again
    SweepIcpConfig icp_cfg = config_.sweep_icp;
    icp_cfg.solve_twist = icp_cfg.solve_twist && config_.deskew && !twist_given;
    // The longer solve is for a tracked guess; after an untracked sweep or a gap (velocity
    // forgotten) keep the shorter one
    if (state_ != TrackingState::Ok || dt > config_.max_gap)
        icp_cfg.twist_iterations = std::min(icp_cfg.twist_iterations, icp_cfg.recovery_twist_iterations);
    // A young map and a floor all round, no IMU: the floor holds the tilt (see OdometryConfig)
    r.floor_held_tilt = !static_map_ && !g && config_.young_floor_share > icp_cfg.floor_share && floor_isotropy_ &&
                        *floor_isotropy_ >= config_.broad_floor_isotropy &&
                        (predicted.translation() - map_start_).norm() < config_.young_map_distance;
    if (r.floor_held_tilt) icp_cfg.floor_share = config_.young_floor_share;
    // The sparse sensor's floor levels and held weak directions are for a guess that is the
    // LiDAR's own (or only an IMU's turn): with the robot's odometry giving the whole motion they
    // cost accuracy (the L1 on scene C, 240 s: ATE 0.04 -> 1.06 m)
    if (prior_motion && !hints.attitude_only) {
        icp_cfg.sparse_floor_planes = false;
        icp_cfg.degenerate_information = 0;
    }
    if (turn_given) {
        icp_cfg.pose_sigma_r = config_.imu_rotation_sigma;
        icp_cfg.twist_sigma_r = config_.imu_turn_rate_sigma;
    }
    const double sigma = threshold_.sigma();
    const double max_corr = 3.0 * sigma, kernel = sigma / 3.0;
    auto judged = [&](const SweepIcpResult& x) {
        return x.structure_points >= config_.min_structure_points ? x.structure_fitness : x.fitness;
    };
    SweepIcpResult icp =
        alignSweep(source.points, source.times, map_, predicted, twist_guess, max_corr, kernel, icp_cfg, g);
    if (judged(icp) < config_.ok_fitness) {
        const double wide = std::max(config_.retry_distance, max_corr);
        SweepIcpConfig wide_cfg = icp_cfg;
        wide_cfg.wide = true;
        wide_cfg.max_iterations = std::max(30, icp_cfg.max_iterations);
        for (const Pose3& guess : {predicted, pose_}) {
            SweepIcpResult alt =
                alignSweep(source.points, source.times, map_, guess, twist_guess, wide, wide / 3.0, wide_cfg, g);
            alt = alignSweep(source.points, source.times, map_, alt.pose, alt.twist, max_corr, kernel, icp_cfg, g);
            if (judged(alt) > judged(icp)) icp = alt;
        }
    }
    double fitness = judged(icp);
    const Pose3 step = pose_.inverse() * icp.pose;
    if (dt > 1e-3 && step.translation().norm() / dt > config_.max_speed) fitness = 0;
    r.fitness = fitness;
    r.raw_fitness = icp.fitness;
    r.rmse = icp.rmse;
    r.iterations = icp.iterations;
    r.correspondences = icp.correspondences;
    r.structure_points = icp.structure_points;
    r.information = icp.information;
    r.held_directions = icp.held_directions;
    r.sweep_twist = icp.twist;
    if (icp.floor_isotropy && fitness >= config_.ok_fitness) {
        const double x = *icp.floor_isotropy;
        floor_isotropy_ = floor_isotropy_ ? *floor_isotropy_ + config_.floor_isotropy_weight * (x - *floor_isotropy_) : x;
    }

    // Tracking state (a view of nothing but floor cannot tell x, y or yaw: degraded)
    const bool floor_only = icp.structure_points < config_.min_structure_points;
    if (fitness >= config_.ok_fitness && !floor_only) {
        state_ = TrackingState::Ok;
        bad_in_row_ = 0;
    } else if (fitness >= config_.ok_fitness) {
        state_ = TrackingState::Degraded;
        bad_in_row_ = 0;
        r.note = "little but the floor in view";
    } else if (fitness >= config_.lost_fitness) {
        state_ = TrackingState::Degraded;
        bad_in_row_ = 0;
        r.note = floor_only ? "little but the floor in view" : "few points match the map";
    } else {
        ++bad_in_row_;
        state_ = bad_in_row_ >= config_.lost_after ? TrackingState::Lost : TrackingState::Degraded;
        r.note = "the sweep does not match the map";
    }
    r.state = state_;

    if (fitness < config_.lost_fitness) {
        // Not believed: coast on the prediction, then stop
        pose_ = predicted;
        if (state_ == TrackingState::Lost) velocity_.setZero();
        r.pose = pose_;
        r.velocity = velocity_;
        r.frame = deskewPoints(fine.points, fine.times, twist_guess);
        return r;
    }
    if (fitness >= config_.ok_fitness) threshold_.update(predicted.inverse() * icp.pose, step);
    if (dt > 1e-3) velocity_ = log(step) / dt;
    pose_ = icp.pose;
    r.accepted = true;
    r.pose = pose_;
    r.velocity = velocity_;
    r.frame = deskewPoints(fine.points, fine.times, icp.twist);
    if (!static_map_ && fitness >= config_.grow_fitness) {
        map_.addPoints(transformed(r.frame, pose_));
        const Eigen::Vector3d at = pose_.translation();
        if (!trimmed_at_ || (at - *trimmed_at_).norm() >= config_.trim_every ||
            (config_.max_map_points > 0 && map_.pointCount() > config_.max_map_points)) {
            map_.removeFarFrom(at);
            trimmed_at_ = at;
        }
    }
    return r;
}

}  // namespace sitewalk::core::slam
