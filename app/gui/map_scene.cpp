#include "app/gui/map_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace sitewalk::gui {

namespace {

// The height ramp: a cividis-like ramp worked out here in CIELAB, navy blue to a pale
// yellow with lightness rising evenly (L* 18 to 94) and chroma kept moderate, so equal
// steps of height look like equal steps, the order reads without a legend, and it survives
// red-green colour blindness (no red-green axis: a* stays near 0, the hue runs along b*).
Rgb labToRgb(double l, double a, double b) {
    // CIELAB (D65) -> XYZ -> linear sRGB -> sRGB, clamped into the gamut.
    const double fy = (l + 16) / 116, fx = fy + a / 500, fz = fy - b / 200;
    auto inv = [](double f) { return f * f * f > 0.008856 ? f * f * f : (f - 16.0 / 116) / 7.787; };
    const double x = 0.95047 * inv(fx), y = 1.0 * inv(fy), z = 1.08883 * inv(fz);
    const double lin[3] = {3.2406 * x - 1.5372 * y - 0.4986 * z, -0.9689 * x + 1.8758 * y + 0.0415 * z,
                           0.0557 * x - 0.2040 * y + 1.0570 * z};
    unsigned char out[3];
    for (int i = 0; i < 3; ++i) {
        const double c = std::clamp(lin[i], 0.0, 1.0);
        const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
        out[i] = static_cast<unsigned char>(std::lround(std::clamp(s, 0.0, 1.0) * 255));
    }
    return {out[0], out[1], out[2]};
}

const std::array<Rgb, 256>& heightRamp() {
    static const std::array<Rgb, 256> ramp = [] {
        std::array<Rgb, 256> r{};
        for (int i = 0; i < 256; ++i) {
            const double t = i / 255.0;
            // b* from blue (-45) to yellow (+75), staying blue a little longer than linear so
            // both themes' parts of the ramp start bluish; a* a touch warm, near zero throughout.
            r[static_cast<std::size_t>(i)] = labToRgb(18 + 76 * t, 4 - 2 * t, -45 + 120 * std::pow(t, 1.4));
        }
        return r;
    }();
    return ramp;
}

}  // namespace

namespace {
constexpr float kDaylightRampTop = 0.55f, kDarkRampBottom = 0.35f;
}  // namespace

Rgb heightRampColour(float t) {
    const float c = std::clamp(t, 0.0f, 1.0f);
    return heightRamp()[static_cast<std::size_t>(std::lround(c * 255.0f))];
}

Rgb heightColour(float z, float z_min, float z_max, bool daylight) {
    const float span = std::max(1e-3f, z_max - z_min);
    const float t = std::clamp((z - z_min) / span, 0.0f, 1.0f);
    // Only the part of the ramp that stands out from the background (a contrast of at least
    // 2.5:1, tests/app/gui/console_layout_test.cpp): navy to olive grey on the daylight
    // theme's pale grey, slate blue to pale yellow on the dark one.
    return daylight ? heightRampColour(kDaylightRampTop * t)
                    : heightRampColour(kDarkRampBottom + (1.0f - kDarkRampBottom) * t);
}

DisplayCloud displayCloud(const std::vector<Eigen::Vector3f>& cloud, float voxel, float floor_band, bool daylight) {
    DisplayCloud out;
    if (cloud.empty()) return out;
    // The floor level: a low percentile, so a few points under the floor (noise, a pit) don't set it.
    {
        std::vector<float> z;
        const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
        for (std::size_t i = 0; i < cloud.size(); i += step) z.push_back(cloud[i].z());
        const auto nth = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 20);
        std::nth_element(z.begin(), nth, z.end());
        out.floor_z = *nth;
    }
    const float inv = 1.0f / std::max(voxel, 1e-3f);
    std::unordered_map<std::uint64_t, std::uint32_t> seen;
    seen.reserve(cloud.size() / 4 + 16);
    out.points.reserve(cloud.size() / 4 + 16);
    for (const auto& p : cloud) {
        if (!p.allFinite()) continue;
        // 21 bits a coordinate: ±84 km at 8 cm, more than any site.
        auto cell = [inv](float v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) & 0x1FFFFF); };
        const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
        if (!seen.emplace(key, 0).second) continue;
        out.points.push_back(p);
    }
    out.colours.reserve(out.points.size());
    const float top = out.floor_z + 2.5f;
    for (const auto& p : out.points) {
        if (p.z() <= out.floor_z + floor_band) {
            out.colours.push_back(kFloorColour);
            ++out.floor_points;
        } else {
            out.colours.push_back(heightColour(p.z(), out.floor_z + floor_band, top, daylight));
        }
    }
    return out;
}

Rgb severityColour(int severity) {
    switch (severity) {
        case 1: return {250, 230, 120};
        case 2: return {250, 190, 80};
        case 3: return {245, 140, 50};
        case 4: return {225, 70, 40};
        case 5: return {160, 20, 30};
        default: return {150, 150, 150};
    }
}

std::vector<FindingMarker> findingMarkers(const std::vector<core::FindingRecord>& findings,
                                          const std::vector<core::FrameRecord>& frames,
                                          const SiteRegisterView* site_register) {
    std::unordered_map<core::Id, Eigen::Vector3d> where;
    for (const auto& f : frames)
        if (f.pose) where[f.id] = f.pose->translation();
    std::vector<FindingMarker> markers;
    for (const auto& f : findings) {
        std::optional<HazardState> state;
        if (site_register)
            if (const auto* m = site_register->forFinding(f.id)) state = m->state;
        if (f.place && f.place->kind != core::PlacementKind::Bearing) {
            markers.push_back({f.place->position, f.severity, false, f.id, state});
            continue;
        }
        for (core::Id id : f.frame_ids)
            if (auto it = where.find(id); it != where.end())
                markers.push_back({it->second, f.severity, false, f.id, state});
    }
    if (site_register) {
        std::unordered_map<core::Id, bool> shown;
        for (const auto& f : findings) shown[f.id] = true;
        for (const auto& m : site_register->marks)
            if (m.finding_id == 0 || !shown.count(m.finding_id)) markers.push_back({m.position, 0, false, 0, m.state});
    }
    return markers;
}

}  // namespace sitewalk::gui
