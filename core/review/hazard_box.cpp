#include "core/review/hazard_box.hpp"

#include "core/review/inspection_snapshot.hpp"

namespace sitewalk::core::review {

std::optional<HazardBox> hazardBox(const FrameTrace& t) {
    if (!t.assessment || !t.assessment->box || t.assessment->status == AssessmentStatus::Failed) return std::nullopt;
    const auto& a = *t.assessment;
    HazardBox out{*a.box, BoxTone::Unsafe, a.category};
    if (t.override_) {
        // The inspector's word counts: their "safe" removes the box, their "unsafe" confirms it.
        if (t.override_->label != SafetyLabel::Unsafe) return std::nullopt;
        return out;
    }
    if (a.status == AssessmentStatus::Held) {
        out.tone = BoxTone::Held;
        return out;
    }
    if (a.label != SafetyLabel::Unsafe) return std::nullopt;
    return out;
}

BoxColour boxColour(BoxTone tone) {
    return tone == BoxTone::Held ? BoxColour{255, 176, 0} : BoxColour{230, 25, 25};
}

BoxColour boxTextColour(BoxTone tone) {
    return tone == BoxTone::Held ? BoxColour{0, 0, 0} : BoxColour{255, 255, 255};
}

std::string boxLabel(const HazardBox& box) {
    const std::string what = box.category ? categoryText(toString(*box.category)) : std::string("Hazard");
    return box.tone == BoxTone::Held ? what + ", held for review" : what;
}

std::string boxLegend(bool any_unsafe, bool any_held) {
    std::string s;
    if (any_unsafe) s = "Red box: where the assessment saw the hazard in the frame.";
    if (any_held) s += std::string(s.empty() ? "" : " ") + "Amber box: a hazard the assessment saw, held for the inspector's review.";
    return s;
}

}  // namespace sitewalk::core::review
