#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

const char* toString(HazardCategory c) {
    switch (c) {
        case HazardCategory::Falls: return "falls";
        case HazardCategory::Housekeeping: return "housekeeping";
        case HazardCategory::Ppe: return "ppe";
        case HazardCategory::Electrical: return "electrical";
        case HazardCategory::StruckBy: return "struck_by";
    }
    return "falls";
}

std::optional<HazardCategory> hazardCategoryFromString(const std::string& s) {
    for (auto c : {HazardCategory::Falls, HazardCategory::Housekeeping, HazardCategory::Ppe,
                   HazardCategory::Electrical, HazardCategory::StruckBy})
        if (s == toString(c)) return c;
    return std::nullopt;
}

const Hazard* Scene::hazard(const std::string& id) const {
    for (const auto& h : hazards)
        if (h.id == id) return &h;
    return nullptr;
}

const SceneObject* Scene::object(const std::string& id) const {
    for (const auto& o : objects)
        if (o.id == id) return &o;
    return nullptr;
}

std::size_t Scene::triangleCount() const {
    std::size_t n = 0;
    for (const auto& o : objects)
        for (const auto& p : o.parts) n += p.mesh.triangles.size();
    return n;
}

}  // namespace sitewalk::robot::sim
