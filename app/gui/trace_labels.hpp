#pragma once
// Citable labels for the steps of a trace, after the paper's section 7.1: "B16-3AB" is
// frame 16, stage 3 (safety assessment), computed from upstream outputs A and B. Within a
// frame A is the caption (stage 1) and B the rule set (stage 2), C the assessment (stage 3);
// report entries are "4.n". Plain functions, any thread.
#include <QString>

#include "core/store/records.hpp"

namespace sitewalk::gui {

// "B<frame>-<stage><upstream letters>".
QString stepLabel(int frame_index, int stage, const QString& upstream = {});

struct FrameStepLabels {
    QString frame;       // "B16"
    QString caption;     // "B16-1"   (output A)
    QString rules;       // "B16-2A"  (output B; A when a caption fed it)
    QString assessment;  // "B16-3AB" (output C; letters of the inputs it had)
};
FrameStepLabels frameStepLabels(const core::FrameTrace& trace);

// "4.<n>": the n-th entry (1-based) of the report.
QString reportEntryLabel(int entry_number);

}  // namespace sitewalk::gui
