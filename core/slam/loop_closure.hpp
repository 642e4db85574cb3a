#pragma once
// Loop closure front end: finds places the newest keyframe may have seen before (near the
// drifted estimate, or anywhere by Scan Context with a heading guess), verifies each by ICP
// against the candidate's keyframe submap, and keeps only loops that pass three checks:
// the match is good (fitness, rmse), the two clouds overlap both ways, and the correction
// it implies is no more than the odometry can have drifted since. The pose graph's robust
// kernel is the last line of defence. Not thread-safe; one owner (SlamSystem).
#include <string>
#include <vector>

#include "core/slam/keyframe.hpp"
#include "core/slam/place_recognition.hpp"
#include "core/slam/pose_graph.hpp"
#include "core/slam/scan_context.hpp"

namespace sitewalk::core::slam {

struct LoopConfig {
    double search_radius = 3.0;    // m: proximity candidates around the drifted estimate
    double min_travel = 12.0;      // m travelled since the candidate
    int submap_half = 3;           // keyframes each side in the target submap
    bool scan_context = true;      // also look anywhere by descriptor
    ScanContextConfig descriptor;
    int max_verifications = 3;     // ICP checks per keyframe
    double min_overlap = 0.3;      // share of the candidate's points near the aligned sweep
    double min_constraint = 0.02;  // weakest translation direction (see translationConstraint)
    double drift_floor_t = 0.5;    // m: correction always allowed
    double drift_rate_t = 0.06;    // m of correction allowed per m travelled
    double drift_floor_r = 0.1;    // rad
    double drift_rate_r = 0.01;    // rad per m travelled
    double cooldown = 2.0;         // m travelled after an accepted loop before the next search
    // Loop edge information follows the match's geometry (weak along a corridor's axis)
    // instead of being the same in every direction.
    bool geometric_information = true;
};

struct LoopCandidate {
    int target = -1;
    Pose3 guess = Pose3::Identity();  // target sensor <- current sensor
    bool by_descriptor = false;
    double descriptor_distance = 1.0;
};

enum class LoopVerdict { Accepted, PoorMatch, NoOverlap, Inconsistent, Degenerate };
const char* toString(LoopVerdict verdict);

struct LoopCheck {
    LoopVerdict verdict = LoopVerdict::PoorMatch;
    LoopCandidate candidate;
    Pose3 measurement = Pose3::Identity();  // target sensor <- current sensor, from ICP
    double fitness = 0, rmse = 0, overlap = 0, constraint = 0;
    double correction_t = 0, correction_r = 0;  // how far the loop moves the estimate
    // Mean n n^T of the matched plane normals, in the current sensor frame: which translation
    // directions the match pins down (a corridor leaves its axis nearly free).
    Eigen::Matrix3d translation_structure = Eigen::Matrix3d::Identity() / 3.0;
};

class LoopDetector {
public:
    LoopDetector(const LoopConfig& config, const PlaceConfig& place) : config_(config), place_(place), db_(config.descriptor) {}

    // The descriptor of a sensor-frame cloud taken at `map_pose` (only roll and pitch matter).
    ScanContext describe(const Points& cloud, const Pose3& map_pose) const;
    // Keyframes that may be loop targets later (those that keep their cloud).
    void remember(int keyframe, ScanContext descriptor);
    // A keyframe that no longer keeps its cloud is no loop target any more.
    void forget(int keyframe) { db_.remove(keyframe); }
    // Candidates for keyframe `current` (the newest, described by `query`), best first.
    std::vector<LoopCandidate> candidates(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                                          const ScanContext& query) const;
    // `check_drift` false: the chain between the two crosses a lost stretch, so any
    // correction is plausible.
    LoopCheck verify(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current,
                     const LoopCandidate& candidate, bool check_drift = true) const;
    // The same with the current keyframe's cloud given (it may no longer hold it).
    LoopCheck verify(const std::vector<Keyframe>& keyframes, const PoseGraph& graph, int current, const Points& cloud,
                     const LoopCandidate& candidate, bool check_drift = true) const;
    const ScanContextDatabase& descriptors() const { return db_; }
    const LoopConfig& config() const { return config_; }
    void clear() { db_.clear(); }

private:
    LoopConfig config_;
    PlaceConfig place_;
    ScanContextDatabase db_;
};

// How well `source` at `pose` pins down translation against `map`: the smallest eigenvalue
// of the mean n n^T over points matched to planar voxels (about 1/3 when surfaces face every
// way, near 0 in a featureless corridor where ICP can slide along it).
double translationConstraint(const Points& source, const VoxelHashMap& map, const Pose3& pose, double distance);
// The matrix behind it: mean n n^T over the matched planar points (map frame); zero if none.
Eigen::Matrix3d translationStructure(const Points& source, const VoxelHashMap& map, const Pose3& pose, double distance);

// Information of a loop edge from its match: rotation from sigma_r; translation from
// sigma_t in the directions the match pins down, fading to `floor` (share of full
// information) along the directions it leaves free. `structure` is in the current sensor
// frame (LoopCheck::translation_structure).
Matrix6d loopInformation(const Eigen::Matrix3d& structure, double sigma_t, double sigma_r, double floor);

// Overlap of two clouds: share of `a`'s points within `distance` of `b` placed at `b_in_a`.
double overlapShare(const Points& a, const Points& b, const Pose3& b_in_a, double distance);

}  // namespace sitewalk::core::slam
