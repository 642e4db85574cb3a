#pragma once
// Pose graph over keyframes, optimised by sparse Levenberg-Marquardt on SE(3). Loop edges
// carry a Cauchy kernel, loops that still disagree after the robust solve are switched off
// (worst first), and a last plain least-squares solve over the survivors closes them fully,
// so one wrong loop cannot bend the map. Not thread-safe; one owner.
#include <Eigen/Core>
#include <vector>

#include "core/types/pose.hpp"

namespace sitewalk::core::slam {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct PoseGraphConfig {
    int max_iterations = 15;
    // On the whitened loop error (sqrt chi2). Large enough that a right loop with a metre of
    // drift still pulls the graph most of the way; a wrong one with metres of error fades.
    double cauchy_scale = 3.0;
    double reject_chi2 = 25.0;     // a loop edge whose chi2 stays above this is rejected
    int max_rejections = 5;        // per optimize() call
    bool final_least_squares = true;  // after rejection, solve the survivors without the kernel
};

struct PoseGraphEdge {
    int from = 0, to = 0;
    Pose3 measurement = Pose3::Identity();  // from^-1 * to
    Matrix6d information = Matrix6d::Identity();
    bool loop = false;
    bool active = true;
};

struct OptimizeReport {
    int iterations = 0;
    double initial_cost = 0, final_cost = 0;
    int rejected_loops = 0;
};

class PoseGraph {
public:
    explicit PoseGraph(const PoseGraphConfig& config = {}) : config_(config) {}

    int addNode(const Pose3& pose);
    void addEdge(const PoseGraphEdge& edge);
    std::size_t size() const { return poses_.size(); }
    const Pose3& pose(int i) const { return poses_[static_cast<std::size_t>(i)]; }
    void setPose(int i, const Pose3& pose) { poses_[static_cast<std::size_t>(i)] = pose; }
    const std::vector<PoseGraphEdge>& edges() const { return edges_; }
    void clear() { poses_.clear(), edges_.clear(); }

    // Node 0 stays fixed. Rejects loops that disagree with the rest, then re-optimises.
    OptimizeReport optimize();
    // Whitened squared error of one edge at the current poses.
    double chi2(const PoseGraphEdge& e) const;

private:
    double solveOnce(int& iterations, bool robust);
    double cost(bool robust) const;

    PoseGraphConfig config_;
    std::vector<Pose3> poses_;
    std::vector<PoseGraphEdge> edges_;
};

// Adjoint of T for tangent vectors in (rho, phi) order.
Matrix6d adjoint(const Pose3& T);

}  // namespace sitewalk::core::slam
