#pragma once
// How far an estimated trajectory is from the truth: the figures `sitewalk-bench slam`
// prints. Both trajectories are base poses in the map frame (the base at the start), pose i
// of one taken at the same time as pose i of the other.
//
// Two absolute trajectory errors (RMS of the position error):
// - ate_m, anchored at the start: the estimate as the map shows it. A tilt that the odometry
//   picks up early stays in every later pose, so a 0.3 deg roll shows as ~5 cm of height
//   10 m out. This is the stricter figure.
// - ate_aligned_m, after the best rigid fit of the estimated positions onto the true ones
//   (rotation and translation, no scale; Umeyama's closed form). This is ATE as the TUM RGB-D
//   benchmark's tool and evo's `--align` compute it.
//   A constant tilt or heading error drops out; drift along the route does not.
#include <cstddef>
#include <vector>

#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

struct TrajectoryError {
    double ate_m = 0;
    double ate_aligned_m = 0;
    double rte_percent = 0;    // mean translation error over rte_segment_m of path, in % of it
    double rte_segment_m = 0;  // 10 m; half the path when the path is shorter
    std::size_t rte_segments = 0;
    double tilt_rms_deg = 0;   // roll and pitch error, RMS over both
    double end_drift_m = 0;    // position error of the last pose
    double path_m = 0;         // length of the true path
    std::size_t poses = 0;     // pairs compared (the shorter trajectory's length)
};

// Fewer than two pairs give all zeros.
TrajectoryError trajectoryError(const std::vector<Pose3>& estimate, const std::vector<Pose3>& truth,
                                double rte_segment_m = 10.0);

}  // namespace sitewalk::core::slam
