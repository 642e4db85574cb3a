#pragma once
// A CPU ray caster over a scene: the triangles of every object and the OctoMap voxels in one
// bounding-volume hierarchy (binned SAH), plus the analytic floor plane. Built once per
// scene; cast() is const and may be called from several threads at once.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

class RayCaster {
public:
    static constexpr int kFloor = -1;   // Hit::object for the floor plane
    static constexpr int kVoxel = -2;   // Hit::object for an OctoMap voxel

    struct Hit {
        float t = 0;                    // distance along the (unit) direction
        int object = kFloor;            // index into Scene::objects, or kFloor / kVoxel
        float reflectivity = 0.5f;
        Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
    };

    explicit RayCaster(const Scene& scene);

    // Nearest hit along origin + t * dir for t in (t_min, t_max]; dir must be unit length.
    bool cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float t_max, Hit& hit,
              float t_min = 1e-4f) const;
    std::size_t primitiveCount() const { return prim_object_.size(); }
    std::size_t nodeCount() const { return nodes_.size(); }

private:
    struct Node {
        float lo[3];
        std::int32_t first;  // leaf: first primitive; inner: left child (right = left + 1)
        float hi[3];
        std::int32_t count;  // > 0 for a leaf
    };
    struct Tri {
        Eigen::Vector3f v0, e1, e2;
    };

    void build();
    int split(int node, std::vector<Eigen::AlignedBox3f>& boxes, std::vector<Eigen::Vector3f>& centres);

    std::vector<Node> nodes_;
    std::vector<std::uint32_t> prim_index_;  // leaf order -> primitive
    // Primitives: triangles first, then voxels.
    std::vector<Tri> tris_;
    std::vector<Eigen::Vector3f> vox_lo_, vox_hi_;
    std::vector<std::int32_t> prim_object_;
    std::vector<float> prim_reflectivity_;
    std::optional<float> floor_z_;
    float floor_reflectivity_ = 0.3f;
};

}  // namespace sitewalk::robot::sim
