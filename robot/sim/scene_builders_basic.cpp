// Builders for plain geometry and site furniture: box, cylinder, extrusion, mesh, wall,
// table, rack, machine, guardrail, cone.
#include <cmath>
#include <map>
#include <numbers>

#include "robot/sim/scene_builders.hpp"

namespace sitewalk::robot::sim {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

TriangleMesh at(TriangleMesh m, const Vector3d& t, double yaw = 0) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = t;
    m.transform(T);
    return m;
}

const Vector3f kGrey(0.62f, 0.63f, 0.65f);
const Vector3f kDark(0.18f, 0.18f, 0.2f);

}  // namespace

void PartSink::add(TriangleMesh mesh, const Vector3f& color, float reflectivity, float opacity) {
    mesh.transform(pose_);
    Part p;
    p.mesh = std::move(mesh);
    p.material.color = color;
    p.material.reflectivity = reflectivity;
    p.material.opacity = opacity;
    obj_.parts.push_back(std::move(p));
}

void PartSink::face(PrintedFace f) {
    f.origin = pose_ * f.origin;
    f.u = pose_.linear() * f.u;
    f.v = pose_.linear() * f.v;
    obj_.faces.push_back(std::move(f));
}

BuildFn findBuilder(const std::string& kind) {
    static const std::map<std::string, BuildFn> table = {
        {"box", buildBox},           {"cylinder", buildCylinder},   {"extrusion", buildExtrusion},
        {"mesh", buildMesh},         {"wall", buildWall},           {"table", buildTable},
        {"rack", buildRack},         {"machine", buildMachine},     {"guardrail", buildGuardrail},
        {"cone", buildCone},         {"ladder", buildLadder},       {"bricks", buildBricks},
        {"forklift", buildForklift}, {"lift_table", buildLiftTable}, {"cart", buildCart},
        {"worker", buildWorker},     {"ppe_on_floor", buildPpeOnFloor}, {"cord", buildCord},
        {"puddle", buildPuddle},     {"sign", buildSign},           {"water_container", buildWaterContainer},
        {"paint_can", buildPaintCan},
    };
    auto it = table.find(kind);
    return it == table.end() ? nullptr : it->second;
}

std::vector<std::string> builderKinds() {
    return {"box",    "cylinder", "extrusion", "mesh",       "wall",  "table",        "rack",
            "machine", "guardrail", "cone",    "ladder",     "bricks", "forklift",    "lift_table",
            "cart",   "worker",   "ppe_on_floor", "cord",    "puddle", "sign",        "water_container",
            "paint_can"};
}

void buildBox(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d s = f.size3("size", 0.002, 60);
    out.add(at(makeBox(s), {0, 0, s.z() / 2}), f.color("color", kGrey));
}

void buildCylinder(const Fields& f, PartSink& out, const BuildContext&) {
    const double r = f.number("radius", 0.002, 20), h = f.number("height", 0.002, 30);
    out.add(makeCylinder(r, h, f.integer("segments", 24, 3, 128)), f.color("color", kGrey));
}

void buildExtrusion(const Fields& f, PartSink& out, const BuildContext&) {
    const auto poly = f.polyline("polygon", 3);
    const double h = f.number("height", 0.002, 30);
    out.add(makeExtrusion(poly, h), f.color("color", kGrey));
}

void buildMesh(const Fields& f, PartSink& out, const BuildContext& ctx) {
    const std::string file = f.string("file");
    const std::filesystem::path path = ctx.scene_dir / file;
    if (!std::filesystem::exists(path)) f.fail("file", "mesh file not found: " + path.string());
    TriangleMesh m;
    try {
        m = readMeshFile(path);
    } catch (const std::exception& e) {
        f.fail("file", e.what());
    }
    const double scale = f.number("scale", 1.0, 1e-4, 1e4);
    for (auto& v : m.vertices) v *= float(scale);
    const auto b = m.bounds();
    if (b.sizes().maxCoeff() > 60)
        f.fail("scale", "the mesh is " + std::to_string(b.sizes().maxCoeff()) + " m across after scaling (absurd for a site)");
    out.add(std::move(m), f.color("color", kGrey));
}

// A straight wall from `from` to `to` (world x, y); the object's position and yaw are ignored.
void buildWall(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d a = f.point("from"), b = f.point("to");
    const double h = f.number("height", 2.5, 0.05, 20), t = f.number("thickness", 0.15, 0.01, 3);
    const Vector3d d = b - a;
    const double len = std::hypot(d.x(), d.y());
    if (len < 0.05 || len > 100) f.fail("to", "a wall must be 0.05 to 100 m long, got " + std::to_string(len));
    const Eigen::Isometry3d inv = out.pose().inverse();
    TriangleMesh m = at(makeBox({len, t, h}), {0, 0, h / 2});
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = 0.5 * (a + b);
    m.transform(inv * T);  // the sink moves it back by pose: world placement as given
    out.add(std::move(m), f.color("color", Vector3f(0.86f, 0.85f, 0.80f)));
}

void buildTable(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d s = f.size3("size", 0.2, 6);
    const Vector3f c = f.color("color", Vector3f(0.55f, 0.38f, 0.22f));
    out.add(at(makeBox({s.x(), s.y(), 0.04}), {0, 0, s.z() - 0.02}), c);
    for (int i = 0; i < 4; ++i) {
        const double x = (i & 1 ? 0.5 : -0.5) * (s.x() - 0.08), y = (i & 2 ? 0.5 : -0.5) * (s.y() - 0.08);
        out.add(at(makeBox({0.05, 0.05, s.z() - 0.04}), {x, y, (s.z() - 0.04) / 2}), kDark);
    }
}

// Pallet racking: orange-blue uprights, shelves with cardboard boxes.
void buildRack(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d s = f.size3("size", 0.3, 12);
    const int levels = f.integer("levels", 3, 1, 8);
    const Vector3f frame = f.color("color", Vector3f(0.1f, 0.25f, 0.6f));
    for (int i = 0; i < 4; ++i) {
        const double x = (i & 1 ? 0.5 : -0.5) * s.x(), y = (i & 2 ? 0.5 : -0.5) * s.y();
        out.add(at(makeBox({0.08, 0.08, s.z()}), {x, y, s.z() / 2}), frame);
    }
    for (int l = 0; l < levels; ++l) {
        const double z = 0.15 + l * (s.z() - 0.2) / levels;
        out.add(at(makeBox({s.x(), s.y(), 0.04}), {0, 0, z}), Vector3f(0.85f, 0.45f, 0.1f));
        for (int b = 0; b < 3; ++b) {
            const double bx = (b - 1) * s.x() / 3.2;
            out.add(at(makeBox({s.x() / 4, s.y() * 0.7, 0.3}), {bx, 0, z + 0.17}), Vector3f(0.72f, 0.56f, 0.36f));
        }
    }
}

// A large machine (CNC mill, generator): a body, a base skirt, a control panel on +x, a
// roof edge. Size is [length, width, height].
void buildMachine(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d s = f.size3("size", 0.3, 15);
    const Vector3f c = f.color("color", Vector3f(0.25f, 0.45f, 0.35f));
    out.add(at(makeBox({s.x(), s.y(), 0.12}), {0, 0, 0.06}), kDark);
    out.add(at(makeBox({s.x() - 0.06, s.y() - 0.06, s.z() - 0.12}), {0, 0, 0.12 + (s.z() - 0.12) / 2}), c);
    out.add(at(makeBox({0.06, s.y() * 0.4, s.z() * 0.35}), {s.x() / 2, 0, s.z() * 0.55}), Vector3f(0.15f, 0.15f, 0.17f));
    out.add(at(makeBox({0.02, s.y() * 0.3, s.z() * 0.15}), {s.x() / 2 + 0.04, 0, s.z() * 0.6}), Vector3f(0.3f, 0.6f, 0.9f));
    out.add(at(makeBox({s.x() * 0.6, s.y() * 0.5, 0.02}), {0, 0, s.z() + 0.01}), Vector3f(0.9f, 0.75f, 0.1f));
}

// A guardrail from `from` to `to`: posts, a top rail at 1.07 m, a mid rail, a toe board.
void buildGuardrail(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3d a = f.point("from", out.pose().translation().z()), b = f.point("to", a.z());
    const double len = (b - a).head<2>().norm();
    if (len < 0.2 || len > 50) f.fail("to", "a guardrail must be 0.2 to 50 m long");
    const Eigen::Isometry3d inv = out.pose().inverse();
    const Vector3f yellow(0.95f, 0.8f, 0.1f);
    const int posts = std::max(2, int(std::ceil(len / 1.8)) + 1);
    for (int i = 0; i < posts; ++i) {
        const Vector3d p = a + (b - a) * (double(i) / (posts - 1));
        TriangleMesh post = makeRod(p, p + Vector3d(0, 0, 1.07), 0.025, 8);
        post.transform(inv);
        out.add(std::move(post), yellow);
    }
    for (double z : {1.07, 0.55}) {
        TriangleMesh rail = makeRod(a + Vector3d(0, 0, z), b + Vector3d(0, 0, z), 0.02, 8);
        rail.transform(inv);
        out.add(std::move(rail), yellow);
    }
}

// A traffic cone, orange with a white band.
void buildCone(const Fields& f, PartSink& out, const BuildContext&) {
    const double h = f.number("height", 0.7, 0.2, 1.5);
    out.add(at(makeBox({0.36, 0.36, 0.03}), {0, 0, 0.015}), Vector3f(0.9f, 0.35f, 0.05f));
    const int n = 6;
    for (int i = 0; i < n; ++i) {
        const double z0 = 0.03 + (h - 0.03) * i / n, r = 0.15 * (1.0 - double(i) / n) + 0.02;
        out.add(at(makeCylinder(r, (h - 0.03) / n, 16), {0, 0, z0}),
                i == 3 ? Vector3f(0.95f, 0.95f, 0.95f) : Vector3f(0.95f, 0.4f, 0.05f));
    }
}

}  // namespace sitewalk::robot::sim
