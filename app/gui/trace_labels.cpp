#include "app/gui/trace_labels.hpp"

namespace sitewalk::gui {

QString stepLabel(int frame_index, int stage, const QString& upstream) {
    return QStringLiteral("B%1-%2%3").arg(frame_index).arg(stage).arg(upstream);
}

FrameStepLabels frameStepLabels(const core::FrameTrace& trace) {
    const int f = trace.frame.index;
    FrameStepLabels labels;
    labels.frame = QStringLiteral("B%1").arg(f);
    labels.caption = stepLabel(f, 1);
    // Rules name the caption they were written from (A) only if they really used it.
    const bool rules_used_caption =
        trace.rules && trace.caption &&
        (!trace.rules->caption_id || *trace.rules->caption_id == trace.caption->id);
    labels.rules = stepLabel(f, 2, rules_used_caption ? QStringLiteral("A") : QString());
    QString inputs;
    if (trace.caption) inputs += QLatin1Char('A');
    if (trace.rules && trace.assessment &&
        (!trace.assessment->rule_set_id || *trace.assessment->rule_set_id == trace.rules->id))
        inputs += QLatin1Char('B');
    labels.assessment = stepLabel(f, 3, inputs);
    return labels;
}

QString reportEntryLabel(int entry_number) { return QStringLiteral("4.%1").arg(entry_number); }

}  // namespace sitewalk::gui
