#include "robot/sim/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sitewalk::robot::sim {

using Eigen::AlignedBox3f;
using Eigen::Vector3f;

namespace {
constexpr int kBins = 12;
constexpr int kMaxLeaf = 4;

float halfArea(const AlignedBox3f& b) {
    if (b.isEmpty()) return 0.f;
    const Vector3f d = b.sizes();
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
}
}  // namespace

RayCaster::RayCaster(const Scene& scene) {
    floor_z_ = scene.floor_z ? std::optional<float>(float(*scene.floor_z)) : std::nullopt;
    floor_reflectivity_ = scene.floor_material.reflectivity;
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
        for (const auto& part : scene.objects[o].parts) {
            const auto& m = part.mesh;
            for (const auto& t : m.triangles) {
                const Vector3f& a = m.vertices[t[0]];
                tris_.push_back({a, m.vertices[t[1]] - a, m.vertices[t[2]] - a});
                prim_object_.push_back(static_cast<std::int32_t>(o));
                prim_reflectivity_.push_back(part.material.reflectivity);
            }
        }
    for (const auto& v : scene.voxels) {
        vox_lo_.push_back(v.min);
        vox_hi_.push_back(v.min + Vector3f::Constant(v.size));
        prim_object_.push_back(kVoxel);
        prim_reflectivity_.push_back(scene.voxel_material.reflectivity);
    }
    build();
}

void RayCaster::build() {
    const std::size_t n = prim_object_.size();
    std::vector<AlignedBox3f> boxes(n);
    std::vector<Vector3f> centres(n);
    const std::size_t nt = tris_.size();
    for (std::size_t i = 0; i < n; ++i) {
        AlignedBox3f b;
        if (i < nt) {
            const Tri& t = tris_[i];
            b.extend(t.v0).extend(t.v0 + t.e1).extend(t.v0 + t.e2);
        } else {
            b.extend(vox_lo_[i - nt]).extend(vox_hi_[i - nt]);
        }
        boxes[i] = b;
        centres[i] = b.center();
    }
    prim_index_.resize(n);
    for (std::size_t i = 0; i < n; ++i) prim_index_[i] = static_cast<std::uint32_t>(i);
    nodes_.clear();
    nodes_.reserve(2 * n / kMaxLeaf + 2);
    nodes_.push_back(Node{{0, 0, 0}, 0, {0, 0, 0}, static_cast<std::int32_t>(n)});
    if (n == 0) return;
    std::vector<int> todo{0};
    while (!todo.empty()) {
        const int node = todo.back();
        todo.pop_back();
        const int left = split(node, boxes, centres);
        if (left > 0) {
            todo.push_back(left);
            todo.push_back(left + 1);
        }
    }
}

// Sets the node's bounds; splits it in two children when that pays (returns the left
// child's index) or leaves it a leaf (returns 0).
int RayCaster::split(int node_index, std::vector<AlignedBox3f>& boxes, std::vector<Vector3f>& centres) {
    const int first = nodes_[node_index].first, count = nodes_[node_index].count;
    AlignedBox3f bounds, cbounds;
    for (int i = first; i < first + count; ++i) {
        bounds.extend(boxes[prim_index_[i]]);
        cbounds.extend(centres[prim_index_[i]]);
    }
    for (int k = 0; k < 3; ++k) {
        nodes_[node_index].lo[k] = bounds.min()[k];
        nodes_[node_index].hi[k] = bounds.max()[k];
    }
    if (count <= kMaxLeaf) return 0;
    // Binned SAH over the longest centroid axis.
    const Vector3f ext = cbounds.sizes();
    int axis = 0;
    if (ext.y() > ext[axis]) axis = 1;
    if (ext.z() > ext[axis]) axis = 2;
    if (ext[axis] <= 1e-7f) return 0;  // all centres coincide
    const float lo = cbounds.min()[axis], scale = kBins / ext[axis];
    AlignedBox3f bin_box[kBins];
    int bin_count[kBins] = {};
    auto binOf = [&](std::uint32_t p) { return std::min(kBins - 1, int((centres[p][axis] - lo) * scale)); };
    for (int i = first; i < first + count; ++i) {
        const int b = binOf(prim_index_[i]);
        bin_count[b]++;
        bin_box[b].extend(boxes[prim_index_[i]]);
    }
    float right_area[kBins];
    int right_count[kBins];
    AlignedBox3f acc;
    int c = 0;
    for (int b = kBins - 1; b > 0; --b) {
        acc.extend(bin_box[b]);
        c += bin_count[b];
        right_area[b] = halfArea(acc);
        right_count[b] = c;
    }
    float best = std::numeric_limits<float>::max();
    int best_split = -1;
    acc.setEmpty();
    c = 0;
    for (int b = 0; b < kBins - 1; ++b) {
        acc.extend(bin_box[b]);
        c += bin_count[b];
        if (c == 0 || right_count[b + 1] == 0) continue;
        const float cost = halfArea(acc) * c + right_area[b + 1] * right_count[b + 1];
        if (cost < best) {
            best = cost;
            best_split = b;
        }
    }
    if (best_split < 0) return 0;
    if (best >= halfArea(bounds) * count && count <= 2 * kMaxLeaf) return 0;
    auto mid = std::partition(prim_index_.begin() + first, prim_index_.begin() + first + count,
                              [&](std::uint32_t p) { return binOf(p) <= best_split; });
    const int left_count = static_cast<int>(mid - (prim_index_.begin() + first));
    if (left_count == 0 || left_count == count) return 0;
    const int left = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{{0, 0, 0}, first, {0, 0, 0}, left_count});
    nodes_.push_back(Node{{0, 0, 0}, first + left_count, {0, 0, 0}, count - left_count});
    nodes_[node_index].first = left;
    nodes_[node_index].count = 0;
    return left;
}

bool RayCaster::cast(const Vector3f& o, const Vector3f& d, float t_max, Hit& hit, float t_min) const {
    float best = t_max;
    int best_prim = -1;
    bool floor_hit = false;
    if (floor_z_ && d.z() < -1e-6f) {
        const float t = (*floor_z_ - o.z()) / d.z();
        if (t > t_min && t < best) {
            best = t;
            floor_hit = true;
        }
    }
    if (!nodes_.empty() && nodes_[0].count + nodes_[0].first > 0) {
        const Vector3f inv(1.f / (d.x() != 0 ? d.x() : 1e-30f), 1.f / (d.y() != 0 ? d.y() : 1e-30f),
                           1.f / (d.z() != 0 ? d.z() : 1e-30f));
        auto slab = [&](const Node& n) {
            float t0 = t_min, t1 = best;
            for (int k = 0; k < 3; ++k) {
                float a = (n.lo[k] - o[k]) * inv[k], b = (n.hi[k] - o[k]) * inv[k];
                if (a > b) std::swap(a, b);
                t0 = a > t0 ? a : t0;
                t1 = b < t1 ? b : t1;
            }
            return t0 <= t1 ? t0 : std::numeric_limits<float>::infinity();
        };
        const std::size_t nt = tris_.size();
        int stack[96];
        int sp = 0;
        if (slab(nodes_[0]) < std::numeric_limits<float>::infinity()) stack[sp++] = 0;
        while (sp > 0) {
            const Node& n = nodes_[stack[--sp]];
            if (n.count > 0) {
                for (int i = n.first; i < n.first + n.count; ++i) {
                    const std::uint32_t p = prim_index_[i];
                    if (p < nt) {
                        // Moller-Trumbore, both sides.
                        const Tri& tr = tris_[p];
                        const Vector3f pv = d.cross(tr.e2);
                        const float det = tr.e1.dot(pv);
                        if (std::abs(det) < 1e-12f) continue;
                        const float id = 1.f / det;
                        const Vector3f tv = o - tr.v0;
                        const float u = tv.dot(pv) * id;
                        if (u < 0.f || u > 1.f) continue;
                        const Vector3f qv = tv.cross(tr.e1);
                        const float v = d.dot(qv) * id;
                        if (v < 0.f || u + v > 1.f) continue;
                        const float t = tr.e2.dot(qv) * id;
                        if (t > t_min && t < best) {
                            best = t;
                            best_prim = static_cast<int>(p);
                        }
                    } else {
                        const Vector3f& lo = vox_lo_[p - nt];
                        const Vector3f& hi = vox_hi_[p - nt];
                        float t0 = t_min, t1 = best;
                        for (int k = 0; k < 3; ++k) {
                            float a = (lo[k] - o[k]) * inv[k], b = (hi[k] - o[k]) * inv[k];
                            if (a > b) std::swap(a, b);
                            t0 = a > t0 ? a : t0;
                            t1 = b < t1 ? b : t1;
                        }
                        if (t0 <= t1 && t0 > t_min && t0 < best) {
                            best = t0;
                            best_prim = static_cast<int>(p);
                        }
                    }
                }
                continue;
            }
            const float tl = slab(nodes_[n.first]), tr = slab(nodes_[n.first + 1]);
            const float inf = std::numeric_limits<float>::infinity();
            // Push the far child first so the near one is visited next.
            if (tl <= tr) {
                if (tr < inf) stack[sp++] = n.first + 1;
                if (tl < inf) stack[sp++] = n.first;
            } else {
                if (tl < inf) stack[sp++] = n.first;
                if (tr < inf) stack[sp++] = n.first + 1;
            }
        }
    }
    if (best_prim < 0 && !floor_hit) return false;
    hit.t = best;
    if (best_prim < 0) {
        hit.object = kFloor;
        hit.reflectivity = floor_reflectivity_;
        hit.normal = Vector3f::UnitZ();
        return true;
    }
    hit.object = prim_object_[best_prim];
    hit.reflectivity = prim_reflectivity_[best_prim];
    const std::size_t nt = tris_.size();
    if (std::size_t(best_prim) < nt) {
        const Tri& tr = tris_[best_prim];
        Vector3f nrm = tr.e1.cross(tr.e2).normalized();
        hit.normal = nrm.dot(d) > 0 ? -nrm : nrm;
    } else {
        const Vector3f p = o + best * d;
        const Vector3f c = 0.5f * (vox_lo_[best_prim - nt] + vox_hi_[best_prim - nt]);
        const Vector3f r = p - c;
        Eigen::Index k;
        r.cwiseAbs().maxCoeff(&k);
        hit.normal = Vector3f::Zero();
        hit.normal[k] = r[k] > 0 ? 1.f : -1.f;
    }
    return true;
}

}  // namespace sitewalk::robot::sim
