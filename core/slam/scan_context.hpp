#pragma once
// Scan Context-style place descriptor: the sweep seen from above as a polar grid (rings of
// range x sectors of azimuth), each cell holding the highest point in it. A ring key (one
// value per ring, the same whatever the heading) finds candidates fast; comparing the full
// grids under every column shift finds the best one and the heading change between the two
// visits. Pure values and functions, any thread; the database has one owner.
#include <Eigen/Core>
#include <vector>

#include "core/slam/preprocessing.hpp"
#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct ScanContextConfig {
    int rings = 20;
    int sectors = 60;
    double max_radius = 20.0;    // m
    double min_radius = 0.5;     // m: the robot's own body
    double height_offset = 1.0;  // m added to the height so floor returns count as filled
    int candidates = 8;          // ring-key neighbours compared in full
    double max_distance = 0.35;  // accepted grid distance (0 = identical, 1 = unrelated)
};

struct ScanContext {
    Eigen::MatrixXf cells;     // rings x sectors, height + offset above the sensor; 0 = empty
    Eigen::VectorXf ring_key;  // per ring: mean of its cells
    bool empty() const { return cells.size() == 0; }
};

// `points` in a level frame: origin at the sensor, z up along gravity, x the heading.
ScanContext makeScanContext(const Points& points, const ScanContextConfig& config);

// Sensor-frame points of a sensor whose map pose is `sensor_pose`, levelled (roll and pitch
// removed, heading kept) for the descriptor.
Points levelled(const Points& sensor_points, const Pose3& sensor_pose);
// The rotation taking level-frame vectors into the sensor frame of `sensor_pose`.
Eigen::Matrix3d levelToSensor(const Pose3& sensor_pose);

struct ScanContextMatch {
    double distance = 1.0;  // mean column cosine distance at the best shift
    int shift = 0;          // query column j matches candidate column j + shift
    double yaw = 0;         // rad: heading of the query relative to the candidate
};
ScanContextMatch compareScanContexts(const ScanContext& query, const ScanContext& candidate);

// Keyframe descriptors by id, searched by ring key then by the full shifted comparison.
class ScanContextDatabase {
public:
    explicit ScanContextDatabase(const ScanContextConfig& config = {}) : config_(config) {}
    void add(int id, ScanContext descriptor);
    void remove(int id);
    void clear() { entries_.clear(); }
    std::size_t size() const { return entries_.size(); }
    const ScanContext* find(int id) const;

    struct Candidate {
        int id = -1;
        ScanContextMatch match;
    };
    // Best matches (best first) among ids `allowed` accepts, within max_distance.
    template <typename Allowed>
    std::vector<Candidate> query(const ScanContext& q, Allowed allowed, int max_results) const {
        std::vector<int> pool;
        for (std::size_t i = 0; i < entries_.size(); ++i)
            if (allowed(entries_[i].id)) pool.push_back(static_cast<int>(i));
        return rank(q, pool, max_results);
    }

private:
    std::vector<Candidate> rank(const ScanContext& q, std::vector<int>& pool, int max_results) const;
    struct Entry {
        int id;
        ScanContext descriptor;
    };
    ScanContextConfig config_;
    std::vector<Entry> entries_;
};

}  // namespace sitewalk::core::slam
