#include "ai/stages/hazard_instances.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace sitewalk::ai::stages {

std::string clauseSection(const std::string& clause_id) { return clause_id.substr(0, clause_id.find('(')); }

namespace {

bool placed(const std::optional<core::HazardPlace>& p) {
    return p && (p->kind == core::PlacementKind::Map || p->kind == core::PlacementKind::Floor);
}

bool clausesCompatible(const std::vector<std::string>& a, const std::vector<std::string>& b) {
    if (a.empty() || b.empty()) return true;
    std::set<std::string> sections;
    for (const auto& c : a) sections.insert(clauseSection(c));
    return std::any_of(b.begin(), b.end(), [&](const std::string& c) { return sections.count(clauseSection(c)) > 0; });
}

// Running sums for the weighted mean place of an instance.
struct PlaceSum {
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    Eigen::Vector3d bearing = Eigen::Vector3d::Zero();
    double weight = 0;
    bool any_map = false;
};

double weightOf(const core::HazardPlace& p) {
    const double u = std::max(p.uncertainty_m, 0.05);
    return 1.0 / (u * u);
}

void addUnique(std::vector<std::string>& to, const std::vector<std::string>& from) {
    for (const auto& x : from)
        if (std::find(to.begin(), to.end(), x) == to.end()) to.push_back(x);
}

}  // namespace

std::vector<HazardInstance> clusterObservations(const std::vector<Observation>& observations,
                                                const InstanceConfig& config) {
    std::vector<HazardInstance> out;
    std::vector<PlaceSum> sums;
    auto join = [&](std::size_t i, const Observation& o) {
        HazardInstance& h = out[i];
        h.frame_ids.push_back(o.frame_id);
        addUnique(h.clause_ids, o.clause_ids);
        if (!o.reason.empty()) addUnique(h.reasons, {o.reason});
        h.t_end = std::max(h.t_end, o.t_s);
        h.max_severity = std::max(h.max_severity, o.severity);
        if (!placed(o.place)) return;
        PlaceSum& s = sums[i];
        const double w = weightOf(*o.place);
        s.weighted += w * o.place->position;
        s.bearing += o.place->bearing;
        s.weight += w;
        s.any_map = s.any_map || o.place->kind == core::PlacementKind::Map;
        ++h.placed_observations;
        core::HazardPlace p;
        p.kind = s.any_map ? core::PlacementKind::Map : core::PlacementKind::Floor;
        p.position = s.weighted / s.weight;
        p.bearing = s.bearing.norm() > 1e-9 ? Eigen::Vector3d(s.bearing.normalized()) : Eigen::Vector3d::UnitX();
        p.uncertainty_m = 1.0 / std::sqrt(s.weight);  // of the weighted mean
        h.place = p;
    };

    for (const Observation& o : observations) {
        std::optional<std::size_t> best;
        double best_d = 0;
        if (placed(o.place)) {
            for (std::size_t i = 0; i < out.size(); ++i) {
                const HazardInstance& h = out[i];
                if (h.category != o.category || !h.place || !clausesCompatible(h.clause_ids, o.clause_ids)) continue;
                const double d = (h.place->position - o.place->position).head<2>().norm();
                const double reach =
                    std::min(config.max_radius_m, config.radius_m + o.place->uncertainty_m + h.place->uncertainty_m);
                if (d <= reach && (!best || d < best_d)) {
                    best = i;
                    best_d = d;
                }
            }
            // An instance with no place yet (seen only without one, just before) takes it.
            if (!best && !out.empty()) {
                for (std::size_t i = out.size(); i-- > 0;) {
                    const HazardInstance& h = out[i];
                    if (h.category == o.category && !h.place && o.t_s - h.t_end <= config.max_gap_s &&
                        clausesCompatible(h.clause_ids, o.clause_ids)) {
                        best = i;
                        break;
                    }
                }
            }
        } else {
            for (std::size_t i = out.size(); i-- > 0;) {
                const HazardInstance& h = out[i];
                if (h.category != o.category) continue;
                if (o.t_s - h.t_end <= config.max_gap_s && clausesCompatible(h.clause_ids, o.clause_ids)) best = i;
                break;  // only the instance of its category seen last
            }
        }
        if (!best) {
            HazardInstance h;
            h.number = static_cast<int>(out.size()) + 1;
            h.category = o.category;
            h.t_begin = h.t_end = o.t_s;
            out.push_back(std::move(h));
            sums.emplace_back();
            best = out.size() - 1;
        }
        join(*best, o);
    }
    return out;
}

}  // namespace sitewalk::ai::stages
