#include "core/slam/pose_graph.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace sitewalk::core::slam {

Matrix6d adjoint(const Pose3& T) {
    Matrix6d A = Matrix6d::Zero();
    const Eigen::Matrix3d R = T.rotation();
    A.topLeftCorner<3, 3>() = R;
    A.topRightCorner<3, 3>() = skew(T.translation()) * R;
    A.bottomRightCorner<3, 3>() = R;
    return A;
}

int PoseGraph::addNode(const Pose3& pose) {
    poses_.push_back(pose);
    return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::addEdge(const PoseGraphEdge& edge) { edges_.push_back(edge); }

static Vector6d edgeError(const PoseGraphEdge& e, const Pose3& Ti, const Pose3& Tj) {
    return log(e.measurement.inverse() * Ti.inverse() * Tj);
}

double PoseGraph::chi2(const PoseGraphEdge& e) const {
    const Vector6d r = edgeError(e, pose(e.from), pose(e.to));
    return r.dot(e.information * r);
}

// Cauchy weight on a whitened squared error: 1 inside the scale, fading outside it.
static double cauchyWeight(double chi2, double c2) { return 1.0 / (1.0 + chi2 / c2); }

double PoseGraph::cost(bool robust) const {
    const double c2 = config_.cauchy_scale * config_.cauchy_scale;
    double c = 0;
    for (const auto& e : edges_) {
        if (!e.active) continue;
        const double x = chi2(e);
        c += e.loop && robust ? c2 * std::log1p(x / c2) : x;
    }
    return c;
}

double PoseGraph::solveOnce(int& iterations, bool robust) {
    const int n = static_cast<int>(poses_.size());
    const double c2 = config_.cauchy_scale * config_.cauchy_scale;
    double lambda = 1e-4;
    double current = cost(robust);
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    bool analysed = false;
    for (int it = 0; it < config_.max_iterations; ++it) {
        ++iterations;
        // Normal equations (IRLS weights for the kernel), right perturbations T <- T exp(d)
        triplets.clear();
        Eigen::VectorXd b = Eigen::VectorXd::Zero(6 * n);
        auto addBlock = [&](int r, int c, const Matrix6d& M) {
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 6; ++i) triplets.emplace_back(6 * r + i, 6 * c + j, M(i, j));
        };
        for (const auto& e : edges_) {
            if (!e.active) continue;
            const Pose3& Ti = pose(e.from);
            const Pose3& Tj = pose(e.to);
            const Vector6d r = edgeError(e, Ti, Tj);
            const double w = e.loop && robust ? cauchyWeight(r.dot(e.information * r), c2) : 1.0;
            const Matrix6d Ji = -adjoint(Tj.inverse() * Ti);  // d r / d xi_i; d r / d xi_j ~ I
            const Matrix6d W = w * e.information;
            const Matrix6d WJi = W * Ji;
            addBlock(e.from, e.from, Ji.transpose() * WJi);
            addBlock(e.from, e.to, WJi.transpose());
            addBlock(e.to, e.from, WJi);
            addBlock(e.to, e.to, W);
            b.segment<6>(6 * e.from) += Ji.transpose() * W * r;
            b.segment<6>(6 * e.to) += W * r;
        }
        addBlock(0, 0, 1e9 * Matrix6d::Identity());  // anchor the first node
        for (int k = 0; k < 6 * n; ++k) triplets.emplace_back(k, k, 0.0);  // keeps the diagonal in the pattern
        Eigen::SparseMatrix<double> H(6 * n, 6 * n);
        H.setFromTriplets(triplets.begin(), triplets.end());
        const Eigen::VectorXd diag = H.diagonal();
        bool improved = false;
        for (int tries = 0; tries < 6 && !improved; ++tries) {
            Eigen::SparseMatrix<double> A = H;
            A.diagonal() += lambda * (diag.array() + 1e-9).matrix();
            if (!analysed) solver.analyzePattern(A), analysed = true;
            solver.factorize(A);
            if (solver.info() != Eigen::Success) {
                lambda *= 10;
                continue;
            }
            const Eigen::VectorXd dx = solver.solve(-b);
            const std::vector<Pose3> backup = poses_;
            for (int i = 0; i < n; ++i) poses_[static_cast<std::size_t>(i)] = poses_[static_cast<std::size_t>(i)] * exp(dx.segment<6>(6 * i));
            const double next = cost(robust);
            if (next < current) {
                improved = true;
                lambda = std::max(1e-7, lambda / 10);
                const bool done = (current - next) < 1e-6 * current;
                current = next;
                if (done) return current;
            } else {
                poses_ = backup;
                lambda *= 10;
            }
        }
        if (!improved) break;
    }
    return current;
}

OptimizeReport PoseGraph::optimize() {
    OptimizeReport report;
    if (poses_.size() < 2) return report;
    report.initial_cost = cost(true);
    report.final_cost = solveOnce(report.iterations, true);
    // Switch off loops that still disagree, one at a time (worst first), and re-solve
    for (int round = 0; round < config_.max_rejections; ++round) {
        int worst = -1;
        double worst_chi2 = config_.reject_chi2;
        for (std::size_t k = 0; k < edges_.size(); ++k) {
            if (!edges_[k].loop || !edges_[k].active) continue;
            const double c = chi2(edges_[k]);
            if (c > worst_chi2) worst_chi2 = c, worst = static_cast<int>(k);
        }
        if (worst < 0) break;
        edges_[static_cast<std::size_t>(worst)].active = false;
        ++report.rejected_loops;
        report.final_cost = solveOnce(report.iterations, true);
    }
    // The kernel leaves right loops a little open; close the survivors fully
    if (config_.final_least_squares) report.final_cost = solveOnce(report.iterations, false);
    return report;
}

}  // namespace sitewalk::core::slam
