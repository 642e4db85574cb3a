#pragma once
// Which box a frame's photo is drawn with, and in which colour: B3's box of the hazard
// (AssessmentRecord::box), shown while the verdict that counts says there is a hazard.
// One rule for the reports and the console, so a photo shows the same box everywhere.
// Pure functions over a FrameTrace, any thread.
#include <optional>
#include <string>

#include "core/store/records.hpp"

namespace sitewalk::core::review {

// Unsafe: the verdict that counts is unsafe. Held: the model's unsafe verdict waits for the
// inspector (AssessmentStatus::Held) and no one has set the frame since.
enum class BoxTone { Unsafe, Held };

struct HazardBox {
    ImageBox box;
    BoxTone tone = BoxTone::Unsafe;
    std::optional<HazardCategory> category;  // of the assessment, when it said
};

// The box to draw over the frame; none when the assessment gave none, failed, found the
// frame safe, or a person set the frame safe.
std::optional<HazardBox> hazardBox(const FrameTrace& t);

// The box's colour, 0..255 per channel: red for unsafe, amber for held.
struct BoxColour {
    int r = 0, g = 0, b = 0;
};
BoxColour boxColour(BoxTone tone);
// Text that reads on that colour: white on red, black on amber.
BoxColour boxTextColour(BoxTone tone);

// The reports' label on the box, in English: "Electrical", "Electrical, held for review";
// "Hazard" when the assessment named no category.
std::string boxLabel(const HazardBox& box);
// The reports' line under photos with boxes, saying what the colours shown mean.
std::string boxLegend(bool any_unsafe, bool any_held);

}  // namespace sitewalk::core::review
