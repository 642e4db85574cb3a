// Builders for site equipment and materials: ladder, bricks, forklift, lift table, cart.
#include <cmath>
#include <numbers>
#include <random>

#include "robot/sim/scene_builders.hpp"

namespace sitewalk::robot::sim {

using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

TriangleMesh placed(TriangleMesh m, const Vector3d& t, double yaw = 0, double pitch = 0) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = (Eigen::AngleAxisd(yaw, Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3d::UnitY()))
                     .toRotationMatrix();
    T.translation() = t;
    m.transform(T);
    return m;
}

const Vector3f kBlack(0.08f, 0.08f, 0.08f);
const Vector3f kSteel(0.55f, 0.56f, 0.58f);
const Vector3f kBrick(0.63f, 0.2f, 0.12f);
const Vector3f kWood(0.72f, 0.55f, 0.33f);
constexpr double kBrickL = 0.215, kBrickW = 0.1025, kBrickH = 0.065;

Vector3f brickColor(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-0.06f, 0.06f);
    const float d = u(rng);
    return Vector3f(kBrick.x() + d, kBrick.y() + d * 0.5f, kBrick.z() + d * 0.3f);
}

void addPallet(PartSink& out, const Vector3d& base, double yaw) {
    const Eigen::Rotation2Dd R(yaw);
    out.add(placed(makeBox({1.2, 0.8, 0.03}), base + Vector3d(0, 0, 0.125), yaw), kWood);
    for (int i = -1; i <= 1; ++i) {
        const Eigen::Vector2d o = R * Eigen::Vector2d(0, i * 0.35);
        out.add(placed(makeBox({1.2, 0.1, 0.11}), base + Vector3d(o.x(), o.y(), 0.055), yaw), kWood);
    }
}

}  // namespace

void addBrickStack(PartSink& out, const Vector3d& base, int cols, int rows, int layers, double yaw) {
    std::mt19937 rng(static_cast<unsigned>(cols * 131 + rows * 17 + layers));
    const Eigen::Rotation2Dd R(yaw);
    const double gap = 0.008;
    for (int l = 0; l < layers; ++l) {
        const double shift = (l % 2) ? kBrickL / 2 : 0;  // running bond
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                const double x = (c - (cols - 1) / 2.0) * (kBrickL + gap) + shift - kBrickL / 4;
                const double y = (r - (rows - 1) / 2.0) * (kBrickW + gap);
                const Eigen::Vector2d o = R * Eigen::Vector2d(x, y);
                out.add(placed(makeBox({kBrickL, kBrickW, kBrickH}),
                               base + Vector3d(o.x(), o.y(), kBrickH / 2 + l * (kBrickH + 0.004)), yaw),
                        brickColor(rng), 0.35f);
            }
    }
}

// An extension ladder leaning forward (+x) at `lean_deg` from vertical, or a step ladder.
void buildLadder(const Fields& f, PartSink& out, const BuildContext&) {
    const std::string type = f.string("type", "extension");
    const double L = f.number("length", 3.0, 0.8, 12);
    const double w = f.number("width", 0.45, 0.25, 1.0);
    const Vector3f rail = f.color("color", Vector3f(0.95f, 0.75f, 0.1f));  // fibreglass yellow
    const Vector3f rung(0.7f, 0.72f, 0.75f);
    if (type == "extension") {
        const double a = f.number("lean_deg", 14.0, 0, 60) * std::numbers::pi / 180;
        const Vector3d up(std::sin(a), 0, std::cos(a));
        for (double y : {-w / 2, w / 2})
            out.add(placed(makeBox({0.075, 0.03, L}), up * (L / 2) + Vector3d(0, y, 0), 0, a), rail, 0.7f);
        for (double s = 0.3; s < L - 0.05; s += 0.3)
            out.add(makeRod(up * s + Vector3d(0, -w / 2, 0), up * s + Vector3d(0, w / 2, 0), 0.017, 8), rung, 0.7f);
        for (double y : {-w / 2, w / 2})
            out.add(placed(makeBox({0.12, 0.06, 0.05}), {0, y, 0.025}), kBlack, 0.2f);
    } else if (type == "step") {
        const double spread = f.number("spread_deg", 12.0, 0, 30) * std::numbers::pi / 180;
        const double h = L * std::cos(spread);
        const Vector3d front(-std::sin(spread), 0, std::cos(spread)), back(std::sin(spread), 0, std::cos(spread));
        for (double y : {-w / 2, w / 2}) {
            out.add(placed(makeBox({0.075, 0.03, L}), front * (L / 2) + Vector3d(0, y, 0), 0, -spread), rail, 0.7f);
            out.add(placed(makeBox({0.05, 0.03, L}), back * (L / 2) + Vector3d(0, y, 0), 0, spread), rail, 0.7f);
        }
        for (double s = 0.28; s < L - 0.2; s += 0.28)
            out.add(placed(makeBox({0.09, w, 0.025}), front * s), rung, 0.7f);
        out.add(placed(makeBox({0.25, w + 0.04, 0.04}), {0, 0, h + 0.02}), Vector3f(0.2f, 0.2f, 0.22f), 0.5f);
        out.add(makeRod(front * (L * 0.45), back * (L * 0.45), 0.008, 6), kSteel);  // spreader
    } else {
        f.fail("type", "must be \"extension\" or \"step\", got \"" + type + "\"");
    }
}

// Bricks: "scatter" (loose bricks over an area), "pile" (a cluttered heap) or "stack"
// (a neat running-bond stack, optionally on a pallet).
void buildBricks(const Fields& f, PartSink& out, const BuildContext&) {
    const std::string layout = f.string("layout", "scatter");
    const unsigned seed = static_cast<unsigned>(f.integer("seed", 1, 0, 1 << 30));
    std::mt19937 rng(seed);
    if (layout == "stack") {
        const bool pallet = f.boolean("pallet", false);
        const double z0 = pallet ? 0.14 : 0.0;
        if (pallet) addPallet(out, {0, 0, 0}, 0);
        addBrickStack(out, {0, 0, z0}, f.integer("cols", 4, 1, 20), f.integer("rows", 5, 1, 20),
                      f.integer("layers", 5, 1, 30), 0);
        return;
    }
    if (layout != "scatter" && layout != "pile") f.fail("layout", "must be \"scatter\", \"pile\" or \"stack\"");
    const int count = f.integer("count", 20, 1, 2000);
    double ax = 1.5, ay = 1.0;
    if (f.has("area")) {
        const Eigen::Vector2d s = f.size2("area", 0.1, 30);
        ax = s.x();
        ay = s.y();
    }
    std::uniform_real_distribution<double> ux(-ax / 2, ax / 2), uy(-ay / 2, ay / 2), uyaw(0, std::numbers::pi);
    std::uniform_real_distribution<double> u01(0, 1);
    // A coarse height map so bricks in a pile rest on each other.
    const double cell = 0.12;
    const int nx = int(ax / cell) + 1, ny = int(ay / cell) + 1;
    std::vector<double> height(std::size_t(nx * ny), 0.0);
    for (int i = 0; i < count; ++i) {
        double x = ux(rng), y = uy(rng);
        if (layout == "pile") {  // bunch towards the middle
            x *= 0.5 + 0.5 * u01(rng);
            y *= 0.5 + 0.5 * u01(rng);
        }
        const bool broken = u01(rng) < 0.2;
        const double len = broken ? kBrickL * (0.4 + 0.3 * u01(rng)) : kBrickL;
        const int cx = std::clamp(int((x + ax / 2) / cell), 0, nx - 1), cy = std::clamp(int((y + ay / 2) / cell), 0, ny - 1);
        double& h = height[std::size_t(cy * nx + cx)];
        const double z = h + kBrickH / 2;
        if (layout == "pile") h += kBrickH;
        const bool on_edge = layout == "scatter" && u01(rng) < 0.15;
        Vector3d size(len, kBrickW, kBrickH);
        if (on_edge) size = Vector3d(len, kBrickH, kBrickW);
        out.add(placed(makeBox(size), {x, y, on_edge ? kBrickW / 2 : z}, uyaw(rng)), brickColor(rng), 0.35f);
    }
}

// A counterbalance forklift facing +x, forks at `fork_height`, optionally loaded.
void buildForklift(const Fields& f, PartSink& out, const BuildContext&) {
    const double fh = f.number("fork_height", 0.1, 0.0, 4.0);
    const std::string load = f.string("load", "none");
    const Vector3f body = f.color("color", Vector3f(0.95f, 0.6f, 0.05f));
    // Chassis, counterweight, seat, steering.
    out.add(placed(makeBox({1.5, 1.05, 0.55}), {0.1, 0, 0.5}), body);
    out.add(placed(makeBox({0.45, 1.05, 0.75}), {-0.75, 0, 0.6}), Vector3f(0.25f, 0.25f, 0.27f));
    out.add(placed(makeBox({0.45, 0.5, 0.12}), {-0.2, 0, 0.85}), kBlack);
    out.add(placed(makeBox({0.1, 0.5, 0.45}), {-0.45, 0, 1.1}), kBlack);
    out.add(makeRod({0.35, 0, 0.8}, {0.3, 0, 1.15}, 0.025, 8), kBlack);
    out.add(placed(makeCylinder(0.16, 0.03, 16), {0.3, 0, 1.15}, 0, 0.4), kBlack);
    // Wheels (axis along y).
    for (double x : {0.55, -0.55})
        for (double y : {-0.45, 0.45}) {
            TriangleMesh wheel = makeCylinder(x > 0 ? 0.3 : 0.24, 0.22, 18);
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()).toRotationMatrix();
            T.translation() = Vector3d(x, y + 0.11, x > 0 ? 0.3 : 0.24);  // rotated axis runs to -y
            wheel.transform(T);
            out.add(std::move(wheel), kBlack, 0.1f);
        }
    // Overhead guard.
    for (double x : {0.45, -0.55})
        for (double y : {-0.45, 0.45}) out.add(makeRod({x, y, 0.75}, {x, y, 2.1}, 0.035, 8), kBlack);
    for (double y = -0.45; y <= 0.46; y += 0.15) out.add(placed(makeBox({1.05, 0.04, 0.04}), {-0.05, y, 2.1}), kBlack);
    // Mast, carriage, forks.
    const double mast_h = std::max(2.2, fh + 1.0);
    for (double y : {-0.38, 0.38}) out.add(placed(makeBox({0.1, 0.09, mast_h}), {0.95, y, 0.1 + mast_h / 2}), kSteel);
    out.add(placed(makeBox({0.08, 0.85, 0.08}), {0.95, 0, mast_h + 0.06}), kSteel);
    out.add(placed(makeBox({0.06, 0.9, 0.45}), {1.03, 0, fh + 0.25}), kSteel);
    for (double y : {-0.3, 0.3}) {
        out.add(placed(makeBox({1.1, 0.12, 0.05}), {1.6, y, fh + 0.025}), Vector3f(0.2f, 0.2f, 0.2f));
        out.add(placed(makeBox({0.05, 0.12, 0.5}), {1.06, y, fh + 0.25}), Vector3f(0.2f, 0.2f, 0.2f));
    }
    if (load == "bricks") {
        addPallet(out, {1.6, 0, fh + 0.05}, 0);
        addBrickStack(out, {1.6, 0, fh + 0.19}, 5, 7, f.integer("load_layers", 6, 1, 20), 0);
    } else if (load == "pallet") {
        addPallet(out, {1.6, 0, fh + 0.05}, 0);
    } else if (load != "none") {
        f.fail("load", "must be \"none\", \"pallet\" or \"bricks\"");
    }
}

// A scissor material lift table: base frame, crossed arms, platform at `platform_height`,
// a push handle; optionally bricks near the edge of the platform.
void buildLiftTable(const Fields& f, PartSink& out, const BuildContext&) {
    const double h = f.number("platform_height", 1.0, 0.3, 5.0);
    const double lx = f.number("length", 1.3, 0.6, 4.0), ly = f.number("width", 0.8, 0.4, 3.0);
    const Vector3f blue = f.color("color", Vector3f(0.1f, 0.3f, 0.75f));
    out.add(placed(makeBox({lx, ly, 0.1}), {0, 0, 0.1}), blue);
    for (double x : {-lx / 2 + 0.1, lx / 2 - 0.1})
        for (double y : {-ly / 2 + 0.1, ly / 2 - 0.1}) {
            TriangleMesh w = makeCylinder(0.06, 0.05, 12);
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()).toRotationMatrix();
            T.translation() = Vector3d(x, y + 0.025, 0.06);
            w.transform(T);
            out.add(std::move(w), kBlack);
        }
    for (double y : {-ly / 2 + 0.06, ly / 2 - 0.06}) {
        out.add(makeRod({-lx / 2 + 0.1, y, 0.15}, {lx / 2 - 0.1, y, h - 0.05}, 0.03, 8), Vector3f(0.2f, 0.2f, 0.22f));
        out.add(makeRod({lx / 2 - 0.1, y, 0.15}, {-lx / 2 + 0.1, y, h - 0.05}, 0.03, 8), Vector3f(0.2f, 0.2f, 0.22f));
    }
    out.add(makeRod({0, 0, 0.15}, {0.2, 0, h * 0.6}, 0.04, 10), kSteel);  // hydraulic ram
    out.add(placed(makeBox({lx, ly, 0.06}), {0, 0, h - 0.03}), blue);
    out.add(makeRod({-lx / 2, -ly / 2 + 0.05, 0.2}, {-lx / 2 - 0.05, -ly / 2 + 0.05, 1.1}, 0.02, 8), kSteel);
    out.add(makeRod({-lx / 2, ly / 2 - 0.05, 0.2}, {-lx / 2 - 0.05, ly / 2 - 0.05, 1.1}, 0.02, 8), kSteel);
    out.add(makeRod({-lx / 2 - 0.05, -ly / 2 + 0.05, 1.1}, {-lx / 2 - 0.05, ly / 2 - 0.05, 1.1}, 0.02, 8), kSteel);
    const int bricks = f.integer("bricks_on_platform", 0, 0, 60);
    if (bricks > 0) {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> ux(lx * 0.05, lx * 0.45), uy(-ly * 0.4, ly * 0.4), uyaw(0, 3.1);
        for (int i = 0; i < bricks; ++i)
            out.add(placed(makeBox({kBrickL, kBrickW, kBrickH}), {ux(rng), uy(rng), h + kBrickH / 2 + (i / 8) * kBrickH}, uyaw(rng)),
                    brickColor(rng), 0.35f);
    }
}

// A platform trolley with a handle and cardboard boxes on it.
void buildCart(const Fields& f, PartSink& out, const BuildContext&) {
    const Vector3f c = f.color("color", Vector3f(0.2f, 0.45f, 0.25f));
    out.add(placed(makeBox({1.0, 0.6, 0.05}), {0, 0, 0.22}), c);
    for (double x : {-0.4, 0.4})
        for (double y : {-0.25, 0.25}) out.add(placed(makeCylinder(0.07, 0.05, 12), {x, y, 0.02}), kBlack);
    out.add(makeRod({-0.5, -0.25, 0.22}, {-0.5, -0.25, 0.95}, 0.015, 8), kSteel);
    out.add(makeRod({-0.5, 0.25, 0.22}, {-0.5, 0.25, 0.95}, 0.015, 8), kSteel);
    out.add(makeRod({-0.5, -0.25, 0.95}, {-0.5, 0.25, 0.95}, 0.015, 8), kSteel);
    if (f.boolean("loaded", true)) {
        out.add(placed(makeBox({0.4, 0.4, 0.3}), {0.2, 0, 0.4}), Vector3f(0.72f, 0.56f, 0.36f));
        out.add(placed(makeBox({0.3, 0.35, 0.25}), {-0.2, 0.05, 0.37}), Vector3f(0.68f, 0.52f, 0.32f));
    }
}

}  // namespace sitewalk::robot::sim
