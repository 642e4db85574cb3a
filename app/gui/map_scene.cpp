#include "app/gui/map_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

}  // namespace sitewalk::gui
