#include "robot/sim/camera_renderer.hpp"

#include <X11/Xlib.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkJPEGWriter.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <unordered_set>

#include "robot/sim/sign_texture.hpp"

namespace sitewalk::robot::sim {

namespace {

// Triangles with per-cell colours, one actor for all opaque parts (and one for translucent).
struct MeshBuilder {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colors;
    MeshBuilder() { colors->SetNumberOfComponents(3); }

    void add(const TriangleMesh& m, const Eigen::Vector3f& c) {
        const vtkIdType base = points->GetNumberOfPoints();
        for (const auto& v : m.vertices) points->InsertNextPoint(v.x(), v.y(), v.z());
        const unsigned char rgb[3] = {static_cast<unsigned char>(std::lround(255 * c.x())),
                                      static_cast<unsigned char>(std::lround(255 * c.y())),
                                      static_cast<unsigned char>(std::lround(255 * c.z()))};
        for (const auto& t : m.triangles) {
            const vtkIdType ids[3] = {base + t[0], base + t[1], base + t[2]};
            cells->InsertNextCell(3, ids);
            colors->InsertNextTypedTuple(rgb);
        }
    }
    void quad(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
              const Eigen::Vector3f& d, const unsigned char rgb[3]) {
        const vtkIdType base = points->GetNumberOfPoints();
        for (const auto* p : {&a, &b, &c, &d}) points->InsertNextPoint(p->x(), p->y(), p->z());
        const vtkIdType t0[3] = {base, base + 1, base + 2}, t1[3] = {base, base + 2, base + 3};
        cells->InsertNextCell(3, t0);
        colors->InsertNextTypedTuple(rgb);
        cells->InsertNextCell(3, t1);
        colors->InsertNextTypedTuple(rgb);
    }
    vtkSmartPointer<vtkActor> actor(double opacity) {
        if (cells->GetNumberOfCells() == 0) return nullptr;
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        poly->SetPolys(cells);
        poly->GetCellData()->SetScalars(colors);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        mapper->SetScalarModeToUseCellData();
        mapper->SetColorModeToDirectScalars();
        auto a = vtkSmartPointer<vtkActor>::New();
        a->SetMapper(mapper);
        a->GetProperty()->SetInterpolationToFlat();
        a->GetProperty()->SetOpacity(opacity);
        a->GetProperty()->SetAmbient(0.25);
        a->GetProperty()->SetDiffuse(0.8);
        a->GetProperty()->SetSpecular(0.05);
        return a;
    }
};

// Voxels as boxes with only the faces that no neighbour of the same size hides.
void addVoxels(MeshBuilder& mb, const Scene& scene) {
    struct Key {
        std::int64_t v;
        bool operator==(const Key& o) const { return v == o.v; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const { return std::hash<std::int64_t>()(k.v); }
    };
    auto key = [](const Eigen::Vector3f& lo, float s) {
        const std::int64_t x = std::lround(lo.x() / s) + 100000, y = std::lround(lo.y() / s) + 100000,
                           z = std::lround(lo.z() / s) + 100000;
        return Key{(x << 42) | (y << 21) | z | (std::int64_t(std::lround(s * 1000)) << 58)};
    };
    std::unordered_set<Key, KeyHash> occupied;
    for (const auto& v : scene.voxels) occupied.insert(key(v.min, v.size));
    const Eigen::Vector3f c = scene.voxel_material.color;
    for (const auto& v : scene.voxels) {
        const float s = v.size;
        const Eigen::Vector3f lo = v.min, hi = v.min + Eigen::Vector3f::Constant(s);
        for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
                Eigen::Vector3f n = Eigen::Vector3f::Zero();
                n[axis] = side ? s : -s;
                if (occupied.count(key(lo + n, s))) continue;
                // Shade faces by direction so corners read in flat light.
                const float shade = axis == 2 ? (side ? 1.0f : 0.6f) : (axis == 0 ? 0.85f : 0.75f);
                const unsigned char rgb[3] = {static_cast<unsigned char>(255 * c.x() * shade),
                                              static_cast<unsigned char>(255 * c.y() * shade),
                                              static_cast<unsigned char>(255 * c.z() * shade)};
                const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
                Eigen::Vector3f p0 = lo;
                p0[axis] = side ? hi[axis] : lo[axis];
                Eigen::Vector3f p1 = p0, p2 = p0, p3 = p0;
                p1[a1] += s;
                p2[a1] += s;
                p2[a2] += s;
                p3[a2] += s;
                mb.quad(p0, p1, p2, p3, rgb);
            }
    }
}

}  // namespace

struct CameraRenderer::Impl {
    vtkNew<vtkRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkWindowToImageFilter> grab;
    vtkNew<vtkJPEGWriter> jpeg;
};

std::optional<std::string> CameraRenderer::displayProblem() {
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
        return std::string("the simulated camera needs an X display and DISPLAY is not set: run under Xvfb, "
                           "e.g. `xvfb-run -a -s \"-screen 0 1920x1080x24\" <command>`");
    // One connection stays open for the life of the process: Xvfb resets itself when its
    // last client leaves, and a renderer created during that reset could not connect.
    static std::mutex mutex;
    static Display* keep = nullptr;
    static std::string kept_name;
    std::lock_guard lock(mutex);
    if (keep && kept_name == name) return std::nullopt;
    Display* d = nullptr;
    for (int attempt = 0; attempt < 20 && !d; ++attempt) {
        d = XOpenDisplay(nullptr);
        if (!d) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (!d)
        return std::string("cannot open the X display \"") + name +
               "\" for the simulated camera: start Xvfb or run under `xvfb-run -a <command>`";
    if (keep) XCloseDisplay(keep);
    keep = d;
    kept_name = name;
    return std::nullopt;
}

CameraRenderer::CameraRenderer(const Scene& scene, CameraConfig cfg) : impl_(std::make_unique<Impl>()), cfg_(cfg) {
    if (auto problem = displayProblem()) throw std::runtime_error(*problem);
    auto& w = impl_->window;
    w->SetOffScreenRendering(1);
    w->SetSize(cfg_.width, cfg_.height);
    w->SetMultiSamples(0);
    w->AddRenderer(impl_->renderer);
    auto& r = impl_->renderer;
    r->SetBackground(0.78, 0.8, 0.82);  // hall ceiling and far walls
    r->AutomaticLightCreationOff();
    vtkNew<vtkLight> sky;
    sky->SetLightTypeToSceneLight();
    sky->SetPositional(false);
    sky->SetPosition(0.3, 0.5, 1.0);
    sky->SetFocalPoint(0, 0, 0);
    sky->SetIntensity(0.75);
    r->AddLight(sky);
    vtkNew<vtkLight> head;
    head->SetLightTypeToHeadlight();
    head->SetIntensity(0.45);
    r->AddLight(head);

    MeshBuilder opaque, clear;
    if (scene.floor_z) {
        const float z = float(*scene.floor_z) - 0.001f;
        const auto lo = scene.extent.min(), hi = scene.extent.max();
        const float m = 15.f;
        const Eigen::Vector3f fc = scene.floor_material.color;
        const unsigned char rgb[3] = {static_cast<unsigned char>(255 * fc.x()), static_cast<unsigned char>(255 * fc.y()),
                                      static_cast<unsigned char>(255 * fc.z())};
        opaque.quad({float(lo.x()) - m, float(lo.y()) - m, z}, {float(hi.x()) + m, float(lo.y()) - m, z},
                    {float(hi.x()) + m, float(hi.y()) + m, z}, {float(lo.x()) - m, float(hi.y()) + m, z}, rgb);
    }
    for (const auto& o : scene.objects)
        for (const auto& p : o.parts) (p.material.opacity < 0.99f ? clear : opaque).add(p.mesh, p.material.color);
    addVoxels(opaque, scene);
    if (auto a = opaque.actor(1.0)) r->AddActor(a);
    if (auto a = clear.actor(0.8)) r->AddActor(a);
    // Printed faces: textured quads just in front of their boards.
    for (const auto& o : scene.objects)
        for (const auto& f : o.faces) {
            vtkNew<vtkPlaneSource> plane;
            plane->SetOrigin(f.origin.data());
            Eigen::Vector3d p1 = f.origin + f.u, p2 = f.origin + f.v;
            plane->SetPoint1(p1.data());
            plane->SetPoint2(p2.data());
            vtkNew<vtkPolyDataMapper> mapper;
            mapper->SetInputConnection(plane->GetOutputPort());
            vtkNew<vtkTexture> tex;
            tex->SetInputData(renderSignImage(f, 512));
            tex->InterpolateOn();
            vtkNew<vtkActor> actor;
            actor->SetMapper(mapper);
            actor->SetTexture(tex);
            actor->GetProperty()->SetAmbient(0.5);
            actor->GetProperty()->SetDiffuse(0.6);
            r->AddActor(actor);
        }
    impl_->grab->SetInput(w);
    impl_->grab->SetInputBufferTypeToRGB();
    impl_->grab->ReadFrontBufferOff();
    impl_->jpeg->SetInputConnection(impl_->grab->GetOutputPort());
    impl_->jpeg->WriteToMemoryOn();
    impl_->jpeg->SetQuality(cfg_.jpeg_quality);
}

CameraRenderer::~CameraRenderer() = default;

core::EncodedImage CameraRenderer::render(const core::Pose3& T, core::Timestamp stamp) {
    vtkCamera* cam = impl_->renderer->GetActiveCamera();
    const Eigen::Vector3d eye = T.translation();
    const Eigen::Vector3d fwd = T.linear().col(0), up = T.linear().col(2);
    cam->SetPosition(eye.data());
    const Eigen::Vector3d focal = eye + fwd;
    cam->SetFocalPoint(focal.data());
    cam->SetViewUp(up.data());
    cam->SetViewAngle(cfg_.vfov_deg());
    cam->SetClippingRange(0.05, 120.0);
    impl_->window->Render();
    impl_->grab->Modified();
    impl_->jpeg->Write();
    vtkUnsignedCharArray* out = impl_->jpeg->GetResult();
    core::EncodedImage img;
    img.stamp = stamp;
    img.width = cfg_.width;
    img.height = cfg_.height;
    img.encoding = "jpeg";
    if (out) {
        const auto* p = out->GetPointer(0);
        img.bytes.assign(p, p + out->GetNumberOfValues());
    }
    if (img.bytes.empty()) throw std::runtime_error("the simulated camera produced no image (VTK read-back failed)");
    return img;
}

}  // namespace sitewalk::robot::sim
