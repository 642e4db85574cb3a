#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/review/hazard_box.hpp"
#include "core/review/report_exporters.hpp"
#include "core/review/report_text.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

std::string severityWord(int severity) {
    switch (severity) {
        case 5: return "Critical";
        case 4: return "High";
        case 3: return "Medium";
        case 2: return "Low";
        case 1: return "Minimal";
        default: return "Unrated";
    }
}

std::vector<const FindingView*> riskRanked(const std::vector<FindingView>& views) {
    std::vector<const FindingView*> out;
    for (const auto& v : views)
        if (v.finding->status != FindingStatus::FalseAlarm) out.push_back(&v);
    const auto urgency = [](FindingStatus s) {
        return s == FindingStatus::Open ? 0 : s == FindingStatus::Confirmed ? 1 : 2;
    };
    std::stable_sort(out.begin(), out.end(), [&](const FindingView* a, const FindingView* b) {
        if (a->finding->severity != b->finding->severity) return a->finding->severity > b->finding->severity;
        if (urgency(a->finding->status) != urgency(b->finding->status))
            return urgency(a->finding->status) < urgency(b->finding->status);
        if (a->frames.size() != b->frames.size()) return a->frames.size() > b->frames.size();
        return a->number < b->number;
    });
    return out;
}

std::vector<const FrameTrace*> photoOrder(const FindingView& v) {
    std::vector<const FrameTrace*> out = v.frames;
    const auto key = [](const FrameTrace* t) {
        const auto hb = hazardBox(*t);
        const int sev = t->assessment ? t->assessment->severity : 0;
        const double area = hb ? hb->box.width() * hb->box.height() : 0;
        return std::tuple{hb.has_value(), sev, area};
    };
    std::stable_sort(out.begin(), out.end(), [&](const FrameTrace* a, const FrameTrace* b) { return key(a) > key(b); });
    return out;
}

std::vector<ReasonFrames> distinctReasons(const FindingView& v) {
    std::vector<ReasonFrames> out;
    for (const auto* t : v.frames) {
        if (!t->assessment || t->assessment->reason.empty()) continue;
        const auto& r = t->assessment->reason;
        auto it = std::find_if(out.begin(), out.end(), [&](const ReasonFrames& x) { return x.reason == r; });
        if (it == out.end()) {
            out.push_back({r, {}});
            it = out.end() - 1;
        }
        it->frames.push_back(t->frame.index);
    }
    return out;
}

std::string placeText(const FindingView& v) {
    const auto& place = v.finding->place;
    if (place && place->kind != PlacementKind::Bearing) return describePlace(*place) + ", on the map SLAM built";
    for (const auto* t : v.frames) {
        if (!t->frame.pose) continue;
        const auto p = t->frame.pose->translation();
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
        std::string s = "not placed on the map; first seen from where the robot stood " + fixed(std::abs(p.x()), 1) +
                        " m " + (p.x() >= 0 ? "ahead" : "behind") + " and " + fixed(std::abs(p.y()), 1) + " m to the " +
                        (p.y() >= 0 ? "left" : "right") + " of the start";
        if (place) s += ", looking " + describePlace(*place);
        return s;
    }
    if (place) return describePlace(*place);
    return "no place recorded (its frames have no pose)";
}

std::string frameNumbers(const std::vector<int>& frames, std::size_t max) {
    std::string s;
    for (std::size_t i = 0; i < frames.size() && i < max; ++i) s += (i ? ", " : "") + std::to_string(frames[i]);
    if (frames.size() > max) s += " and " + std::to_string(frames.size() - max) + " more";
    return s;
}

}  // namespace sitewalk::core::review
