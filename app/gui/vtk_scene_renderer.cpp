#include "app/gui/vtk_scene_renderer.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkDiskSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace sitewalk::gui {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

// One actor over one polydata, rebuilt in place.
struct Layer {
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;

    Layer() {
        mapper->SetInputData(data);
        actor->SetMapper(mapper);
    }
};

void setPolyline(vtkPolyData* data, const std::vector<Eigen::Vector3d>& pts, double lift) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (const auto& p : pts) points->InsertNextPoint(p.x(), p.y(), p.z() + lift);
    if (pts.size() >= 2) {
        lines->InsertNextCell(static_cast<vtkIdType>(pts.size()));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(pts.size()); ++i) lines->InsertCellPoint(i);
    }
    data->Initialize();
    data->SetPoints(points);
    data->SetLines(lines);
    data->Modified();
}

vtkNew<vtkUnsignedCharArray> makeColours(vtkIdType n) {
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    colours->SetName("colours");
    colours->SetNumberOfTuples(n);
    return colours;
}

}  // namespace

struct VtkSceneRenderer::Impl {
    vtkSmartPointer<vtkRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    QString reason;

    Layer points, grid, trajectory, path, robot, heading, goal, frame;
    // Glyph layers: input points with colours, one small shape per point.
    vtkNew<vtkPolyData> waypoint_seeds, finding_seeds;
    vtkNew<vtkGlyph3D> waypoint_glyphs, finding_glyphs;
    vtkNew<vtkPolyDataMapper> waypoint_mapper, finding_mapper;
    vtkNew<vtkActor> waypoint_actor, finding_actor;
    // Register hazards not there on this visit: a ring on the floor instead of a pin.
    vtkNew<vtkPolyData> ring_seeds;
    vtkNew<vtkGlyph3D> ring_glyphs;
    vtkNew<vtkPolyDataMapper> ring_mapper;
    vtkNew<vtkActor> ring_actor;
    vtkNew<vtkCubeSource> robot_box;
    vtkNew<vtkConeSource> heading_cone, goal_cone, frame_cone;
    // OctoMap voxels: one unit cube per voxel, scaled by its size (instanced by the mapper).
    vtkNew<vtkPolyData> voxel_seeds;
    vtkNew<vtkCubeSource> voxel_cube;
    vtkNew<vtkGlyph3DMapper> voxel_mapper;
    vtkNew<vtkActor> voxel_actor;
    std::shared_ptr<const VoxelSet> live_voxels, shown_voxels;
    std::uint64_t live_voxels_version = ~0ull;
    std::uint64_t points_version = ~0ull;
    bool points_daylight = false, voxels_daylight = false;  // the theme the colours were made for
    Eigen::Vector3d bounds_min{-10, -10, 0}, bounds_max{10, 10, 0};

    void setup();
    void updatePoints(const MapScene& s, bool daylight);
    void updateGrid();
    void updateGlyphs(const MapScene& s);
    void updateRobot(const MapScene& s);
    void updateVoxels(const MapScene& s, bool daylight);
    void applyCamera(const OrbitCamera& c);
};

void VtkSceneRenderer::Impl::setup() {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    window->SetSize(64, 64);

    points.mapper->SetScalarModeToUsePointData();
    points.mapper->SetColorModeToDirectScalars();
    points.actor->GetProperty()->SetPointSize(3);
    grid.actor->GetProperty()->SetColor(0.45, 0.5, 0.55);
    grid.actor->GetProperty()->SetOpacity(0.6);
    trajectory.actor->GetProperty()->SetColor(0.2, 0.8, 1.0);
    trajectory.actor->GetProperty()->SetLineWidth(3);
    // The planned path wider and orange, the walked one thinner and cyan: told apart at a glance.
    path.actor->GetProperty()->SetColor(1.0, 0.55, 0.1);
    path.actor->GetProperty()->SetLineWidth(5);

    robot_box->SetXLength(1.0);
    robot_box->SetYLength(1.0);
    robot_box->SetZLength(1.0);
    robot.mapper->SetInputConnection(robot_box->GetOutputPort());
    robot.actor->GetProperty()->SetColor(0.95, 0.95, 0.95);
    heading_cone->SetResolution(12);
    heading_cone->SetHeight(0.35);
    heading_cone->SetRadius(0.12);
    heading.mapper->SetInputConnection(heading_cone->GetOutputPort());
    heading.actor->GetProperty()->SetColor(0.1, 0.9, 0.3);
    goal_cone->SetResolution(16);
    goal_cone->SetHeight(0.6);
    goal_cone->SetRadius(0.2);
    goal.mapper->SetInputConnection(goal_cone->GetOutputPort());
    goal.actor->GetProperty()->SetColor(1.0, 0.2, 0.9);
    // The selected frame: a camera cone at the place it was taken, looking its way.
    frame_cone->SetResolution(4);
    frame_cone->SetHeight(0.7);
    frame_cone->SetRadius(0.35);
    frame_cone->SetDirection(-1, 0, 0);  // apex at the camera, opening the way it looks
    frame.mapper->SetInputConnection(frame_cone->GetOutputPort());
    frame.actor->GetProperty()->SetColor(1.0, 0.92, 0.0);
    frame.actor->SetVisibility(0);

    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.18);
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    waypoint_glyphs->SetSourceConnection(sphere->GetOutputPort());
    waypoint_glyphs->SetInputData(waypoint_seeds);
    waypoint_glyphs->ScalingOff();
    waypoint_glyphs->SetColorModeToColorByScalar();
    waypoint_mapper->SetInputConnection(waypoint_glyphs->GetOutputPort());
    waypoint_mapper->SetColorModeToDirectScalars();
    waypoint_actor->SetMapper(waypoint_mapper);

    vtkNew<vtkConeSource> pin;  // a cone pointing down at the spot, like a map pin
    pin->SetDirection(0, 0, -1);
    pin->SetHeight(0.6);
    pin->SetRadius(0.22);
    pin->SetResolution(16);
    finding_glyphs->SetSourceConnection(pin->GetOutputPort());
    finding_glyphs->SetInputData(finding_seeds);
    finding_glyphs->ScalingOff();
    finding_glyphs->SetColorModeToColorByScalar();
    finding_mapper->SetInputConnection(finding_glyphs->GetOutputPort());
    finding_mapper->SetColorModeToDirectScalars();
    finding_actor->SetMapper(finding_mapper);

    vtkNew<vtkDiskSource> ring;
    ring->SetInnerRadius(0.32);
    ring->SetOuterRadius(0.5);
    ring->SetCircumferentialResolution(32);
    ring_glyphs->SetSourceConnection(ring->GetOutputPort());
    ring_glyphs->SetInputData(ring_seeds);
    ring_glyphs->ScalingOff();
    ring_glyphs->SetColorModeToColorByScalar();
    ring_mapper->SetInputConnection(ring_glyphs->GetOutputPort());
    ring_mapper->SetColorModeToDirectScalars();
    ring_actor->SetMapper(ring_mapper);
    ring_actor->SetVisibility(0);

    voxel_mapper->SetInputData(voxel_seeds);
    voxel_mapper->SetSourceConnection(voxel_cube->GetOutputPort());
    voxel_mapper->SetScaleArray("sizes");
    voxel_mapper->SetScaleModeToScaleByMagnitude();
    voxel_mapper->ScalingOn();
    voxel_mapper->SetColorModeToDirectScalars();
    voxel_mapper->SetScalarModeToUsePointData();
    voxel_actor->SetMapper(voxel_mapper);
    voxel_actor->SetVisibility(0);

    for (vtkActor* a : {voxel_actor.Get(), grid.actor.Get(), points.actor.Get(), trajectory.actor.Get(),
                        path.actor.Get(), robot.actor.Get(), heading.actor.Get(),
                        goal.actor.Get(), frame.actor.Get(), waypoint_actor.Get(), finding_actor.Get(), ring_actor.Get()})
        renderer->AddActor(a);
    updateGrid();
}

void VtkSceneRenderer::Impl::updatePoints(const MapScene& s, bool daylight) {
    if (s.points_version == points_version && daylight == points_daylight) return;
    points_version = s.points_version;
    points_daylight = daylight;
    static const std::vector<Eigen::Vector3f> kNone;
    // Thinned, the floor faded and obstacles by height (map_scene.hpp), here on the render thread.
    const DisplayCloud shown = displayCloud(s.points ? *s.points : kNone, 0.08f, 0.12f, daylight);
    const auto& cloud = shown.points;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> verts;
    const auto n = static_cast<vtkIdType>(cloud.size());
    pts->SetNumberOfPoints(n);
    auto colours = makeColours(n);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(-5), hi = Eigen::Vector3d::Constant(5);
    if (n > 0) lo = hi = cloud.front().cast<double>();
    for (vtkIdType i = 0; i < n; ++i) {
        const auto& p = cloud[static_cast<std::size_t>(i)];
        pts->SetPoint(i, p.x(), p.y(), p.z());
        lo = lo.cwiseMin(p.cast<double>());
        hi = hi.cwiseMax(p.cast<double>());
        const Rgb c = shown.colours[static_cast<std::size_t>(i)];
        const unsigned char rgb[3] = {c.r, c.g, c.b};
        colours->SetTypedTuple(i, rgb);
    }
    verts->AllocateEstimate(n, 1);
    for (vtkIdType i = 0; i < n; ++i) {
        verts->InsertNextCell(1);
        verts->InsertCellPoint(i);
    }
    points.data->Initialize();
    points.data->SetPoints(pts);
    points.data->SetVerts(verts);
    points.data->GetPointData()->SetScalars(colours);
    points.data->Modified();
    bounds_min = lo;
    bounds_max = hi;
    updateGrid();
}

void VtkSceneRenderer::Impl::updateGrid() {
    // A 1 m floor grid a little larger than the map.
    const double x0 = std::floor(bounds_min.x()) - 2, x1 = std::ceil(bounds_max.x()) + 2;
    const double y0 = std::floor(bounds_min.y()) - 2, y1 = std::ceil(bounds_max.y()) + 2;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    auto segment = [&](double ax, double ay, double bx, double by) {
        const vtkIdType a = pts->InsertNextPoint(ax, ay, 0);
        const vtkIdType b = pts->InsertNextPoint(bx, by, 0);
        const vtkIdType ids[2] = {a, b};
        lines->InsertNextCell(2, ids);
    };
    for (double x = x0; x <= x1; x += 1.0) segment(x, y0, x, y1);
    for (double y = y0; y <= y1; y += 1.0) segment(x0, y, x1, y);
    grid.data->Initialize();
    grid.data->SetPoints(pts);
    grid.data->SetLines(lines);
    grid.data->Modified();
}

void VtkSceneRenderer::Impl::updateGlyphs(const MapScene& s) {
    {
        vtkNew<vtkPoints> pts;
        auto colours = makeColours(static_cast<vtkIdType>(s.waypoints.size()));
        for (std::size_t i = 0; i < s.waypoints.size(); ++i) {
            pts->InsertNextPoint(s.waypoints[i].x, s.waypoints[i].y, 0.2);
            const bool sel = static_cast<int>(i) == s.selected_waypoint;
            const unsigned char rgb[3] = {static_cast<unsigned char>(sel ? 255 : 60),
                                          static_cast<unsigned char>(sel ? 255 : 140),
                                          static_cast<unsigned char>(sel ? 80 : 255)};
            colours->SetTypedTuple(static_cast<vtkIdType>(i), rgb);
        }
        waypoint_seeds->Initialize();
        waypoint_seeds->SetPoints(pts);
        waypoint_seeds->GetPointData()->SetScalars(colours);
        waypoint_seeds->Modified();
        waypoint_actor->SetVisibility(!s.waypoints.empty());
    }
    {
        // Pins for hazards there now (coloured by the register state when the inspection is a
        // site visit, else by severity); rings on the floor for those only remembered.
        vtkNew<vtkPoints> pins, rings;
        auto pin_colours = makeColours(0), ring_colours = makeColours(0);
        for (const auto& f : s.findings) {
            Rgb col = severityColour(f.severity);
            if (f.state) {
                const QColor c = hazardStateColour(*f.state);
                col = {static_cast<unsigned char>(c.red()), static_cast<unsigned char>(c.green()),
                       static_cast<unsigned char>(c.blue())};
            }
            if (f.selected) col = Rgb{255, 255, 255};
            const unsigned char rgb[3] = {col.r, col.g, col.b};
            if (f.state && !hazardStatePresent(*f.state)) {
                rings->InsertNextPoint(f.position.x(), f.position.y(), 0.04);
                ring_colours->InsertNextTypedTuple(rgb);
            } else {
                pins->InsertNextPoint(f.position.x(), f.position.y(), f.position.z() + 1.2);
                pin_colours->InsertNextTypedTuple(rgb);
            }
        }
        finding_seeds->Initialize();
        finding_seeds->SetPoints(pins);
        finding_seeds->GetPointData()->SetScalars(pin_colours);
        finding_seeds->Modified();
        finding_actor->SetVisibility(pins->GetNumberOfPoints() > 0);
        ring_seeds->Initialize();
        ring_seeds->SetPoints(rings);
        ring_seeds->GetPointData()->SetScalars(ring_colours);
        ring_seeds->Modified();
        ring_actor->SetVisibility(rings->GetNumberOfPoints() > 0);
    }
}

void VtkSceneRenderer::Impl::updateRobot(const MapScene& s) {
    robot.actor->SetVisibility(s.robot.has_value());
    heading.actor->SetVisibility(s.robot.has_value());
    if (s.robot) {
        const auto& r = *s.robot;
        robot.actor->SetScale(s.footprint_length, s.footprint_width, 0.3);
        robot.actor->SetOrientation(0, 0, r.yaw * kRadToDeg);
        robot.actor->SetPosition(r.x, r.y, 0.3);
        const double hx = r.x + std::cos(r.yaw) * (s.footprint_length / 2 + 0.2);
        const double hy = r.y + std::sin(r.yaw) * (s.footprint_length / 2 + 0.2);
        heading.actor->SetOrientation(0, 0, r.yaw * kRadToDeg);
        heading.actor->SetPosition(hx, hy, 0.3);
    }
    frame.actor->SetVisibility(s.selected_frame.has_value());
    if (s.selected_frame) {
        const auto& f = *s.selected_frame;
        frame.actor->SetOrientation(0, 0, f.yaw * kRadToDeg);
        // The cone's centre sits half its height ahead of the camera.
        frame.actor->SetPosition(f.x + std::cos(f.yaw) * 0.35, f.y + std::sin(f.yaw) * 0.35, 0.6);
    }
    goal.actor->SetVisibility(s.goal.has_value());
    if (s.goal) {
        goal.actor->SetOrientation(0, 0, s.goal->yaw * kRadToDeg);
        goal.actor->SetPosition(s.goal->x, s.goal->y, 0.15);
    }
}

void VtkSceneRenderer::Impl::updateVoxels(const MapScene& s, bool daylight) {
    voxel_actor->SetVisibility(s.show_voxels ? 1 : 0);
    if (!s.show_voxels) return;
    std::shared_ptr<const VoxelSet> set = s.voxels;
    if (!set) {
        // No saved OctoMap: cubes from the live point map, remade when the points change.
        if (live_voxels_version != s.points_version || !live_voxels) {
            static const std::vector<Eigen::Vector3f> kNone;
            live_voxels = voxelsFromPoints(s.points ? *s.points : kNone, s.live_voxel_size, kMaxVoxels);
            live_voxels_version = s.points_version;
        }
        set = live_voxels;
    }
    if (set == shown_voxels && daylight == voxels_daylight) return;
    shown_voxels = set;
    voxels_daylight = daylight;
    const auto n = static_cast<vtkIdType>(set->centres.size());
    vtkNew<vtkPoints> pts;
    pts->SetNumberOfPoints(n);
    vtkNew<vtkFloatArray> sizes;
    sizes->SetName("sizes");
    sizes->SetNumberOfTuples(n);
    auto colours = makeColours(n);
    float z_min = 0, z_max = 2.5f;
    for (const auto& c : set->centres) {
        z_min = std::min(z_min, c.z());
        z_max = std::max(z_max, c.z());
    }
    for (vtkIdType i = 0; i < n; ++i) {
        const auto& c = set->centres[static_cast<std::size_t>(i)];
        pts->SetPoint(i, c.x(), c.y(), c.z());
        sizes->SetValue(i, set->sizes[static_cast<std::size_t>(i)] * 0.92f);  // small gaps show the grid
        const Rgb col = heightColour(c.z(), z_min, z_max, daylight);
        const unsigned char rgb[3] = {col.r, col.g, col.b};
        colours->SetTypedTuple(i, rgb);
    }
    voxel_seeds->Initialize();
    voxel_seeds->SetPoints(pts);
    voxel_seeds->GetPointData()->AddArray(sizes);
    voxel_seeds->GetPointData()->SetScalars(colours);
    voxel_seeds->Modified();
}

void VtkSceneRenderer::Impl::applyCamera(const OrbitCamera& c) {
    vtkCamera* cam = renderer->GetActiveCamera();
    const Eigen::Vector3d eye = c.eye(), up = c.up();
    cam->SetFocalPoint(c.target.x(), c.target.y(), c.target.z());
    cam->SetPosition(eye.x(), eye.y(), eye.z());
    cam->SetViewUp(up.x(), up.y(), up.z());
    cam->SetViewAngle(c.view_angle_deg);
    cam->SetParallelProjection(c.top_down ? 1 : 0);
    cam->SetParallelScale(c.ortho_half_height);
    renderer->ResetCameraClippingRange();
}

VtkSceneRenderer::VtkSceneRenderer() : impl_(std::make_unique<Impl>()) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
        impl_->reason = QCoreApplication::translate(
            "sitewalk::gui::VtkSceneRenderer",
            "The 3D view needs an X display (run under a desktop session or xvfb-run).");
        return;
    }
    impl_->window = vtkSmartPointer<vtkRenderWindow>::New();
    if (!impl_->window) {
        impl_->reason = QCoreApplication::translate("sitewalk::gui::VtkSceneRenderer",
                                                    "VTK could not create an OpenGL window.");
        return;
    }
    impl_->setup();
}

VtkSceneRenderer::~VtkSceneRenderer() {
    if (impl_->window) impl_->window->Finalize();
}

bool VtkSceneRenderer::available() const { return impl_->window != nullptr; }
QString VtkSceneRenderer::unavailableReason() const { return impl_->reason; }

QImage VtkSceneRenderer::render(const MapScene& scene, const OrbitCamera& camera, QSize size,
                                const RenderStyle& style) {
    if (!available() || size.isEmpty()) return {};
    Impl& d = *impl_;
    const int w = size.width(), h = size.height();
    int* current = d.window->GetSize();
    if (current[0] != w || current[1] != h) d.window->SetSize(w, h);
    if (style.daylight)
        d.renderer->SetBackground(0.93, 0.94, 0.95);
    else
        d.renderer->SetBackground(0.10, 0.12, 0.15);
    d.grid.actor->SetVisibility(scene.show_grid);
    d.updatePoints(scene, style.daylight);
    setPolyline(d.trajectory.data, scene.trajectory, 0.05);
    setPolyline(d.path.data, scene.planned_path, 0.08);
    d.updateGlyphs(scene);
    d.updateRobot(scene);
    d.updateVoxels(scene, style.daylight);
    d.applyCamera(camera);
    d.window->Render();

    // VTK's rows run bottom-up; QImage's top-down.
    vtkNew<vtkUnsignedCharArray> pixels;
    if (d.window->GetPixelData(0, 0, w - 1, h - 1, 0, pixels) != 1) return {};
    QImage image(w, h, QImage::Format_RGB888);
    const unsigned char* src = pixels->GetPointer(0);
    for (int y = 0; y < h; ++y)
        std::memcpy(image.scanLine(h - 1 - y), src + static_cast<std::size_t>(y) * w * 3,
                    static_cast<std::size_t>(w) * 3);
    return image;
}

}  // namespace sitewalk::gui
