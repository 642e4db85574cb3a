// Builders for people and small site items: worker, PPE on the floor, cord, puddle, sign,
// water container, paint can.
#include <cmath>
#include <numbers>
#include <random>

#include "robot/sim/scene_builders.hpp"

namespace sitewalk::robot::sim {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

TriangleMesh placed(TriangleMesh m, const Vector3d& t, double yaw = 0) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = t;
    m.transform(T);
    return m;
}

const Vector3f kHiVis(0.85f, 1.0f, 0.1f);
const Vector3f kReflective(0.85f, 0.85f, 0.88f);
const Vector3f kSkin(0.85f, 0.65f, 0.5f);
const Vector3f kHatYellow(1.0f, 0.85f, 0.05f);

void addHardHat(PartSink& out, const Vector3d& c, const Vector3f& color, double tilt_yaw = 0) {
    TriangleMesh dome = makeSphere(0.125, 6, 14);
    for (auto& v : dome.vertices) v.z() *= 0.65f;  // a shell, not a ball
    out.add(placed(std::move(dome), c), color, 0.6f);
    out.add(placed(makeDisc(0.17, 0.15, 0.012, 20), c + Vector3d(0.02, 0, -0.06), tilt_yaw), color, 0.6f);
}

// World polyline points resting on a level: cords and rails given in site coordinates.
Eigen::Isometry3d inverse(const PartSink& out) { return out.pose().inverse(); }

}  // namespace

// A worker built from parts, facing +x. Pose "standing", "arms_up" (reaching overhead) or
// "climbing" (one foot raised, hands forward, for a worker on a ladder).
void buildWorker(const Fields& f, PartSink& out, const BuildContext&) {
    const double s = f.number("height", 1.75, 1.3, 2.1) / 1.75;
    const bool hat = f.boolean("hard_hat", true), vest = f.boolean("vest", true);
    const std::string pose = f.string("pose", "standing");
    if (pose != "standing" && pose != "arms_up" && pose != "climbing")
        f.fail("pose", "must be \"standing\", \"arms_up\" or \"climbing\", got \"" + pose + "\"");
    const Vector3f shirt = f.color("shirt_color", Vector3f(0.2f, 0.25f, 0.45f));
    const Vector3f trousers = f.color("trousers_color", Vector3f(0.2f, 0.25f, 0.35f));
    const Vector3f vest_color = f.color("vest_color", kHiVis);
    auto P = [s](double x, double y, double z) { return Vector3d(x * s, y * s, z * s); };
    // Legs and boots.
    for (double y : {-0.1, 0.1}) {
        const bool raised = pose == "climbing" && y > 0;
        const Vector3d hip = P(0, y, 0.92), knee = raised ? P(0.22, y, 0.62) : P(0.02, y, 0.5);
        const Vector3d foot = raised ? P(0.2, y, 0.3) : P(0, y, 0.1);
        out.add(makeRod(hip, knee, 0.075 * s, 10), trousers);
        out.add(makeRod(knee, foot, 0.065 * s, 10), trousers);
        out.add(placed(makeBox(P(0.27, 0.11, 0.1)), foot + P(0.05, 0, -0.05)), Vector3f(0.25f, 0.17f, 0.1f));
    }
    // Hips, torso, vest with reflective bands.
    out.add(placed(makeBox(P(0.22, 0.36, 0.16)), P(0, 0, 0.92)), trousers);
    out.add(placed(makeBox(P(0.24, 0.42, 0.55)), P(0, 0, 1.0)), shirt);
    if (vest) {
        out.add(placed(makeBox(P(0.275, 0.45, 0.42)), P(0, 0, 1.06)), vest_color, 0.9f);
        for (double z : {1.14, 1.34}) out.add(placed(makeBox(P(0.285, 0.46, 0.045)), P(0, 0, z)), kReflective, 1.0f);
    }
    // Arms.
    const bool up = pose == "arms_up" || pose == "climbing";
    for (double y : {-0.25, 0.25}) {
        const Vector3d shoulder = P(0, y, 1.45);
        const Vector3d elbow = up ? P(0.2, y, 1.6) : P(0.02, y * 1.1, 1.15);
        const Vector3d hand = up ? P(0.32, y * 0.9, 1.85) : P(0.08, y * 1.1, 0.88);
        out.add(makeRod(shoulder, elbow, 0.05 * s, 8), shirt);
        out.add(makeRod(elbow, hand, 0.045 * s, 8), shirt);
        out.add(placed(makeSphere(0.05 * s, 4, 8), hand), kSkin);
    }
    // Neck, head, hair or hard hat.
    out.add(makeRod(P(0, 0, 1.54), P(0, 0, 1.6), 0.05 * s, 8), kSkin);
    out.add(placed(makeSphere(0.11 * s, 8, 12), P(0, 0, 1.66)), kSkin);
    if (hat) {
        addHardHat(out, P(0, 0, 1.77), f.color("hat_color", kHatYellow));
    } else {
        out.add(placed(makeCylinder(0.105 * s, 0.05 * s, 14), P(-0.01, 0, 1.71)), Vector3f(0.18f, 0.12f, 0.08f));
    }
}

// A hard hat and a hi-vis vest lying on the floor (PPE taken off).
void buildPpeOnFloor(const Fields& f, PartSink& out, const BuildContext&) {
    if (f.boolean("hard_hat", true)) addHardHat(out, {0, 0, 0.07}, f.color("hat_color", kHatYellow), 0.4);
    if (f.boolean("vest", true)) {
        out.add(placed(makeBox({0.45, 0.55, 0.025}), {0.5, 0.1, 0.0125}, 0.3), kHiVis, 0.9f);
        out.add(placed(makeBox({0.47, 0.06, 0.03}), {0.5, 0.1, 0.015}, 0.3), kReflective, 1.0f);
    }
}

// An extension cord along world points [x, y] lying on the floor, with a plug at each end
// and an optional GFCI box at the start (the safe arrangement).
void buildCord(const Fields& f, PartSink& out, const BuildContext&) {
    const auto pts = f.polyline("points", 2);
    const double r = f.number("radius", 0.009, 0.003, 0.05);
    const double z = f.number("z", r, 0, 5);
    const Vector3f c = f.color("color", Vector3f(1.0f, 0.45f, 0.05f));
    const Eigen::Isometry3d inv = inverse(out);
    auto world = [&](std::size_t i) { return Vector3d(pts[i].x(), pts[i].y(), z); };
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        TriangleMesh seg = makeRod(world(i), world(i + 1), r, 8);
        seg.transform(inv);
        out.add(std::move(seg), c, 0.4f);
        TriangleMesh joint = placed(makeSphere(r, 3, 8), world(i + 1));
        joint.transform(inv);
        out.add(std::move(joint), c, 0.4f);
    }
    for (std::size_t i : {std::size_t(0), pts.size() - 1}) {
        TriangleMesh plug = placed(makeBox({0.07, 0.05, 0.04}), world(i) + Vector3d(0, 0, 0.02 - z + r));
        plug.transform(inv);
        out.add(std::move(plug), Vector3f(0.1f, 0.1f, 0.1f));
    }
    if (f.boolean("gfci", false)) {
        TriangleMesh box = placed(makeBox({0.12, 0.08, 0.1}), world(0) + Vector3d(0, 0, 0.05 - z));
        box.transform(inv);
        out.add(std::move(box), Vector3f(0.92f, 0.92f, 0.9f));
    }
}

// Standing water: a thin, irregular, dark-blue translucent disc.
void buildPuddle(const Fields& f, PartSink& out, const BuildContext&) {
    const double rx = f.number("rx", 0.05, 8), ry = f.number("ry", rx, 0.05, 8);
    std::mt19937 rng(static_cast<unsigned>(f.integer("seed", 3, 0, 1 << 30)));
    std::uniform_real_distribution<double> ph(0, 2 * std::numbers::pi);
    const double p1 = ph(rng), p2 = ph(rng);
    std::vector<Eigen::Vector2d> poly;
    for (int i = 0; i < 36; ++i) {
        const double a = 2 * std::numbers::pi * i / 36;
        const double k = 1 + 0.12 * std::sin(3 * a + p1) + 0.07 * std::sin(5 * a + p2);
        poly.emplace_back(rx * k * std::cos(a), ry * k * std::sin(a));
    }
    out.add(makeExtrusion(poly, 0.004), f.color("color", Vector3f(0.22f, 0.33f, 0.45f)), 0.05f, 0.8f);
}

// A safety sign facing +x: a board with printed text (rendered as a texture), on a post
// ("post"), on a floor stand ("stand") or alone at `board_height` ("wall").
void buildSign(const Fields& f, PartSink& out, const BuildContext&) {
    PrintedFace face;
    face.header = f.string("header", "");
    face.lines = f.strings("lines");
    if (face.lines.empty()) f.fail("lines", "a sign needs at least one line of text");
    face.style = f.string("style", "caution");
    if (face.style != "danger" && face.style != "caution" && face.style != "notice")
        f.fail("style", "must be \"danger\", \"caution\" or \"notice\", got \"" + face.style + "\"");
    const double w = f.number("width", 0.6, 0.1, 4), h = f.number("board_height_m", 0.45, 0.1, 3);
    const std::string mount = f.string("mount", "post");
    const double zc = f.number("board_height", mount == "stand" ? 0.75 : 1.45, 0.2, 6);
    if (mount == "post") {
        out.add(makeRod({-0.03, 0, 0.0}, {-0.03, 0, zc + h / 2}, 0.025, 8), Vector3f(0.5f, 0.5f, 0.52f));
        out.add(placed(makeCylinder(0.2, 0.04, 16), {-0.03, 0, 0}), Vector3f(0.15f, 0.15f, 0.15f));
    } else if (mount == "stand") {
        out.add(makeRod({-0.3, -w / 2, 0}, {-0.01, -w / 2, zc + h / 2}, 0.02, 6), Vector3f(0.3f, 0.3f, 0.3f));
        out.add(makeRod({-0.3, w / 2, 0}, {-0.01, w / 2, zc + h / 2}, 0.02, 6), Vector3f(0.3f, 0.3f, 0.3f));
    } else if (mount != "wall") {
        f.fail("mount", "must be \"post\", \"stand\" or \"wall\", got \"" + mount + "\"");
    }
    out.add(placed(makeBox({0.012, w, h}), {0, 0, zc}), Vector3f(0.95f, 0.95f, 0.95f), 0.9f);
    // Seen from +x the reader's right is +y.
    face.origin = Vector3d(0.0075, -w / 2, zc - h / 2);
    face.u = Vector3d(0, w, 0);
    face.v = Vector3d(0, 0, h);
    out.face(std::move(face));
}

// A blue plastic water container with a cap and a handle: the safe look-alike of a paint can.
void buildWaterContainer(const Fields& f, PartSink& out, const BuildContext&) {
    const double h = f.number("height", 0.45, 0.1, 1.5);
    const Vector3f blue = f.color("color", Vector3f(0.1f, 0.35f, 0.85f));
    out.add(makeCylinder(0.15, h, 20), blue, 0.5f);
    out.add(placed(makeCylinder(0.04, 0.05, 10), {0.07, 0, h}), Vector3f(0.95f, 0.95f, 0.95f));
    out.add(makeRod({-0.08, -0.06, h}, {-0.08, -0.06, h + 0.08}, 0.012, 6), blue);
    out.add(makeRod({-0.08, 0.06, h}, {-0.08, 0.06, h + 0.08}, 0.012, 6), blue);
    out.add(makeRod({-0.08, -0.06, h + 0.08}, {-0.08, 0.06, h + 0.08}, 0.012, 6), blue);
}

// A metal paint can with a wire handle and a coloured label band.
void buildPaintCan(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3f label = f.color("color", Vector3f(0.8f, 0.1f, 0.1f));
    out.add(makeCylinder(0.11, 0.26, 18), Vector3f(0.7f, 0.7f, 0.72f), 0.8f);
    out.add(placed(makeCylinder(0.112, 0.14, 18), {0, 0, 0.06}), label, 0.6f);
    out.add(makeRod({0, -0.11, 0.25}, {0, 0, 0.36}, 0.004, 4), Vector3f(0.5f, 0.5f, 0.5f));
    out.add(makeRod({0, 0, 0.36}, {0, 0.11, 0.25}, 0.004, 4), Vector3f(0.5f, 0.5f, 0.5f));
}

}  // namespace sitewalk::robot::sim
