#pragma once
// The 3D view's camera as plain math: orbit / pan / zoom around a target, a top-down
// (orthographic) mode, and the ray through a pixel so a click can be put on the floor.
// The renderer copies this into a vtkCamera; picking never needs VTK.
#include <Eigen/Core>
#include <optional>

namespace sitewalk::gui {

struct OrbitCamera {
    Eigen::Vector3d target = Eigen::Vector3d::Zero();  // the point orbited around
    double distance = 12.0;                            // eye to target, m (perspective)
    double azimuth = -2.2;                             // rad, around +z, 0 looks along +x
    double elevation = 0.75;                           // rad above the floor plane
    double view_angle_deg = 40.0;                      // vertical field of view
    bool top_down = false;                             // orthographic, looking down -z
    double ortho_half_height = 8.0;                    // m: half the view's height when top-down

    Eigen::Vector3d eye() const;
    Eigen::Vector3d forward() const;  // unit, eye towards target
    Eigen::Vector3d up() const;       // unit, screen up
    Eigen::Vector3d right() const;    // unit, screen right

    // Mouse gestures in pixels of a view `height` pixels tall.
    void orbit(double dx_px, double dy_px);
    void pan(double dx_px, double dy_px, int height_px);
    void zoom(double factor);  // > 1 moves closer

    // The world ray through pixel (x, y) (origin top-left) of a width × height view.
    struct Ray {
        Eigen::Vector3d origin, direction;
    };
    Ray rayThrough(double x, double y, int width, int height) const;
    // Where that ray meets the plane z = floor_z, if it does (in front of the eye).
    std::optional<Eigen::Vector3d> floorPoint(double x, double y, int width, int height,
                                              double floor_z = 0.0) const;
};

}  // namespace sitewalk::gui
