#include "app/gui/voxel_layer.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <octomap/OcTree.h>
#include <unordered_set>

namespace sitewalk::gui {
namespace {

// Keeps every k-th voxel so at most `cap` remain, spread over the whole map.
void thin(VoxelSet& set, std::size_t cap) {
    set.total = set.centres.size();
    if (cap == 0 || set.centres.size() <= cap) return;
    const double step = static_cast<double>(set.centres.size()) / static_cast<double>(cap);
    VoxelSet out;
    out.total = set.total;
    for (std::size_t i = 0; i < cap; ++i) {
        const auto k = static_cast<std::size_t>(static_cast<double>(i) * step);
        out.centres.push_back(set.centres[k]);
        out.sizes.push_back(set.sizes[k]);
    }
    set = std::move(out);
}

}  // namespace

std::shared_ptr<const VoxelSet> readOctoMapVoxels(const std::filesystem::path& bt, std::size_t cap, QString* error) {
    std::ifstream in(bt, std::ios::binary);
    if (!in) {
        if (error) *error = QCoreApplication::translate("sitewalk::gui::VoxelLayer", "The OctoMap file %1 cannot be read.").arg(QString::fromStdString(bt.string()));
        return nullptr;
    }
    octomap::OcTree tree(0.1);
    if (!tree.readBinary(in)) {
        if (error)
            *error = QCoreApplication::translate("sitewalk::gui::VoxelLayer",
                                                 "%1 is not an OctoMap binary file (.bt) or is damaged; the voxels are drawn from the point "
                        "map instead.")
                         .arg(QString::fromStdString(bt.filename().string()));
        return nullptr;
    }
    auto set = std::make_shared<VoxelSet>();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
        if (!tree.isNodeOccupied(*it)) continue;
        const auto c = it.getCoordinate();
        set->centres.emplace_back(c.x(), c.y(), c.z());
        set->sizes.push_back(static_cast<float>(it.getSize()));
    }
    thin(*set, cap);
    return set;
}

std::shared_ptr<const VoxelSet> voxelsFromPoints(const std::vector<Eigen::Vector3f>& points, double size,
                                                 std::size_t cap) {
    auto set = std::make_shared<VoxelSet>();
    if (!(size > 0)) return set;
    struct KeyHash {
        std::size_t operator()(const Eigen::Vector3i& k) const {
            return (static_cast<std::size_t>(k.x()) * 73856093u) ^ (static_cast<std::size_t>(k.y()) * 19349663u) ^
                   (static_cast<std::size_t>(k.z()) * 83492791u);
        }
    };
    std::unordered_set<Eigen::Vector3i, KeyHash> cells;
    cells.reserve(points.size() / 4 + 16);
    const double inv = 1.0 / size;
    for (const auto& p : points) {
        if (!p.allFinite()) continue;
        const Eigen::Vector3i k(static_cast<int>(std::floor(p.x() * inv)), static_cast<int>(std::floor(p.y() * inv)),
                                static_cast<int>(std::floor(p.z() * inv)));
        if (!cells.insert(k).second) continue;
        set->centres.push_back(((k.cast<double>() + Eigen::Vector3d::Constant(0.5)) * size).cast<float>());
        set->sizes.push_back(static_cast<float>(size));
    }
    thin(*set, cap);
    return set;
}

}  // namespace sitewalk::gui
