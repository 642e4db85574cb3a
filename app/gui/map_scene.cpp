#include "app/gui/map_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace sitewalk::gui {

Rgb heightColour(float z, float z_min, float z_max) {
    const float span = std::max(1e-3f, z_max - z_min);
    const float t = std::clamp((z - z_min) / span, 0.0f, 1.0f);
    // Four stops: blue, cyan-green, yellow, red.
    static constexpr std::array<std::array<float, 3>, 4> kStops{
        {{40, 90, 220}, {40, 200, 120}, {240, 220, 40}, {220, 50, 40}}};
    const float s = t * 3.0f;
    const int i = std::min(2, static_cast<int>(s));
    const float f = s - static_cast<float>(i);
    auto mix = [&](int c) {
        return static_cast<unsigned char>(kStops[i][c] + (kStops[i + 1][c] - kStops[i][c]) * f);
    };
    return {mix(0), mix(1), mix(2)};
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
                                          const std::vector<core::FrameRecord>& frames) {
    std::unordered_map<core::Id, Eigen::Vector3d> where;
    for (const auto& f : frames)
        if (f.pose) where[f.id] = f.pose->translation();
    std::vector<FindingMarker> markers;
    for (const auto& f : findings) {
        if (f.place && f.place->kind != core::PlacementKind::Bearing) {
            markers.push_back({f.place->position, f.severity, false, f.id});
            continue;
        }
        for (core::Id id : f.frame_ids)
            if (auto it = where.find(id); it != where.end()) markers.push_back({it->second, f.severity, false, f.id});
    }
    return markers;
}

}  // namespace sitewalk::gui
