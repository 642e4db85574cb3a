#include "app/gui/orbit_camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sitewalk::gui {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinElevation = 0.05;
constexpr double kMaxElevation = kPi / 2 - 0.02;
}  // namespace

Eigen::Vector3d OrbitCamera::forward() const {
    if (top_down) return {0, 0, -1};
    const double ce = std::cos(elevation);
    // The eye sits behind the target along the azimuth, raised by the elevation.
    return -Eigen::Vector3d(ce * std::cos(azimuth), ce * std::sin(azimuth), std::sin(elevation));
}

Eigen::Vector3d OrbitCamera::eye() const {
    if (top_down) return target + Eigen::Vector3d(0, 0, std::max(50.0, distance));
    return target - distance * forward();
}

Eigen::Vector3d OrbitCamera::up() const {
    if (top_down) return {0, 1, 0};  // map north is screen up
    return right().cross(forward()).normalized();
}

Eigen::Vector3d OrbitCamera::right() const {
    if (top_down) return {1, 0, 0};
    return forward().cross(Eigen::Vector3d::UnitZ()).normalized();
}

void OrbitCamera::orbit(double dx_px, double dy_px) {
    if (top_down) return;
    azimuth -= dx_px * 0.01;
    elevation = std::clamp(elevation + dy_px * 0.01, kMinElevation, kMaxElevation);
}

void OrbitCamera::pan(double dx_px, double dy_px, int height_px) {
    const double h = std::max(1, height_px);
    const double world_per_px =
        top_down ? 2.0 * ortho_half_height / h
                 : 2.0 * distance * std::tan(view_angle_deg * kPi / 360.0) / h;
    Eigen::Vector3d r = right(), u = up();
    if (!top_down) {
        // Keep panning on the floor plane so the target stays at the same height.
        r.z() = 0;
        u = Eigen::Vector3d::UnitZ().cross(r).normalized();
        r.normalize();
    }
    target += (-dx_px * r + dy_px * u) * world_per_px;
}

void OrbitCamera::zoom(double factor) {
    if (factor <= 0) return;
    if (top_down)
        ortho_half_height = std::clamp(ortho_half_height / factor, 0.5, 500.0);
    else
        distance = std::clamp(distance / factor, 0.5, 500.0);
}

OrbitCamera::Ray OrbitCamera::rayThrough(double x, double y, int width, int height) const {
    const double w = std::max(1, width), h = std::max(1, height);
    const double nx = (2.0 * x / w) - 1.0;   // -1 left .. 1 right
    const double ny = 1.0 - (2.0 * y / h);   // -1 bottom .. 1 top
    const double aspect = w / h;
    if (top_down) {
        const Eigen::Vector3d o = eye() + right() * nx * ortho_half_height * aspect +
                                  up() * ny * ortho_half_height;
        return {o, forward()};
    }
    const double t = std::tan(view_angle_deg * kPi / 360.0);
    const Eigen::Vector3d d = forward() + right() * nx * t * aspect + up() * ny * t;
    return {eye(), d.normalized()};
}

std::optional<Eigen::Vector3d> OrbitCamera::floorPoint(double x, double y, int width, int height,
                                                       double floor_z) const {
    const Ray ray = rayThrough(x, y, width, height);
    if (std::abs(ray.direction.z()) < 1e-9) return std::nullopt;
    const double s = (floor_z - ray.origin.z()) / ray.direction.z();
    if (s <= 0) return std::nullopt;
    return ray.origin + s * ray.direction;
}

}  // namespace sitewalk::gui
