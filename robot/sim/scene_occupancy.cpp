#include "robot/sim/scene_occupancy.hpp"

#include <algorithm>
#include <cmath>

namespace sitewalk::robot::sim {

namespace {

using Poly = std::vector<Eigen::Vector3d>;

// Keeps the part of a convex polygon on the side sign * (z - z0) >= 0.
Poly clipZ(const Poly& in, double z0, double sign) {
    Poly out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Eigen::Vector3d& a = in[i];
        const Eigen::Vector3d& b = in[(i + 1) % in.size()];
        const double da = sign * (a.z() - z0), db = sign * (b.z() - z0);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

bool insideXY(const Poly& p, double x, double y) {
    bool in = false;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        const double xi = p[i].x(), yi = p[i].y(), xj = p[j].x(), yj = p[j].y();
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
}

void markPolygon(core::slam::OccupancyGrid& g, const Poly& p) {
    if (p.empty()) return;
    // Edges (vertical walls project to segments), sampled finely enough to touch every cell.
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Eigen::Vector2d a = p[i].head<2>(), b = p[(i + 1) % p.size()].head<2>();
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * g.resolution))));
        for (int k = 0; k <= n; ++k) {
            const Eigen::Vector2d q = a + (b - a) * (double(k) / n);
            if (auto c = g.worldToCell(q.x(), q.y())) g.set(c->x(), c->y(), core::slam::OccupancyGrid::kOccupied);
        }
    }
    if (p.size() < 3) return;
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    for (const auto& v : p) x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
    const int cx0 = static_cast<int>(std::floor((x0 - g.origin.x()) / g.resolution));
    const int cy0 = static_cast<int>(std::floor((y0 - g.origin.y()) / g.resolution));
    const int cx1 = static_cast<int>(std::floor((x1 - g.origin.x()) / g.resolution));
    const int cy1 = static_cast<int>(std::floor((y1 - g.origin.y()) / g.resolution));
    for (int cy = std::max(0, cy0); cy <= std::min(g.height - 1, cy1); ++cy)
        for (int cx = std::max(0, cx0); cx <= std::min(g.width - 1, cx1); ++cx) {
            const Eigen::Vector2d c = g.cellCenter(cx, cy);
            if (insideXY(p, c.x(), c.y())) g.set(cx, cy, core::slam::OccupancyGrid::kOccupied);
        }
}

}  // namespace

core::slam::OccupancyGrid sceneOccupancy(const Scene& scene, double resolution, HeightBand band, double margin) {
    const Eigen::Vector2d lo = scene.extent.min() - Eigen::Vector2d::Constant(margin);
    const Eigen::Vector2d hi = scene.extent.max() + Eigen::Vector2d::Constant(margin);
    core::slam::OccupancyGrid g = core::slam::OccupancyGrid::covering(lo, hi, resolution);
    std::fill(g.cells.begin(), g.cells.end(), core::slam::OccupancyGrid::kFree);
    const double floor = scene.floor_z.value_or(0.0);
    const double zmin = floor + band.min, zmax = floor + band.max;
    for (const SceneObject& o : scene.objects)
        for (const Part& part : o.parts) {
            const auto& v = part.mesh.vertices;
            for (const Eigen::Vector3i& t : part.mesh.triangles) {
                Poly poly{v[t[0]].cast<double>(), v[t[1]].cast<double>(), v[t[2]].cast<double>()};
                const double tz0 = std::min({poly[0].z(), poly[1].z(), poly[2].z()});
                const double tz1 = std::max({poly[0].z(), poly[1].z(), poly[2].z()});
                if (tz1 < zmin || tz0 > zmax) continue;
                poly = clipZ(clipZ(poly, zmin, +1), zmax, -1);
                markPolygon(g, poly);
            }
        }
    for (const Scene::Voxel& vx : scene.voxels) {
        if (vx.min.z() + vx.size < zmin || vx.min.z() > zmax) continue;
        const Eigen::Vector3d a = vx.min.cast<double>();
        const double s = vx.size;
        markPolygon(g, {a, a + Eigen::Vector3d(s, 0, 0), a + Eigen::Vector3d(s, s, 0), a + Eigen::Vector3d(0, s, 0)});
    }
    return g;
}

}  // namespace sitewalk::robot::sim
