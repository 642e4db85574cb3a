#pragma once
// The human-readable exports of an inspection. Each returns the whole file; all model
// and user text is escaped for its format. Pure formatting over a snapshot, any thread.
#include <string>

#include "core/review/inspection_snapshot.hpp"

namespace sitewalk::core::review {

// One self-contained, printable HTML page (frame images embedded as data: URLs).
std::string exportHtml(const InspectionSnapshot& s, const ProgressFn& progress = {});
// A Markdown report (no images; frames are named by index and time).
std::string exportMarkdown(const InspectionSnapshot& s);
// A compliance checklist, one finding per row (RFC 4180, CRLF line ends, UTF-8).
std::string exportCsv(const InspectionSnapshot& s);
// The formal PDF inspection report (PDF 1.4, base-14 fonts, JPEG frames embedded).
std::string exportPdf(const InspectionSnapshot& s, const ProgressFn& progress = {});

// What the report shows about one finding, shared by the formatters.
struct FindingView {
    int number = 0;
    const FindingRecord* finding = nullptr;
    std::vector<const FrameTrace*> frames;        // capture order
    std::vector<const ClauseRecord*> clauses;     // with text, when the store has it
    std::vector<std::string> missing_clauses;     // cited but unknown to the store
};
std::vector<FindingView> findingViews(const InspectionSnapshot& s);

// What an audit entry is about, as the report names it: "finding 4.2", "frame 16".
std::string auditSubject(const InspectionSnapshot& s, const std::vector<FindingView>& views, const AuditEntry& e);
// "12.0 s - 16.5 s" span of a finding's frames ("" when it has none).
std::string timeSpan(const InspectionSnapshot& s, const FindingView& v);

}  // namespace sitewalk::core::review
