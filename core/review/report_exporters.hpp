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
// The formal PDF inspection report (PDF 1.4, base-14 fonts, JPEG frames embedded, an
// outline and a table of contents). The per-frame table is an appendix only when
// `frame_table` is set (it is always in the JSON export).
std::string exportPdf(const InspectionSnapshot& s, const ProgressFn& progress = {}, bool frame_table = false);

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

// The parts of a finding the human-readable reports share (report_parts.cpp).
// "Critical" (5), "High" (4), "Medium" (3), "Low" (2), "Minimal" (1), else "Unrated".
std::string severityWord(int severity);
// The findings that need action (not false alarms), highest risk first: severity, then
// open before confirmed before resolved, then more frames, then number.
std::vector<const FindingView*> riskRanked(const std::vector<FindingView>& views);
// The finding's frames for its photos, best first: a frame with the hazard's box before one
// without, then the higher model severity, then the larger box, then capture order.
std::vector<const FrameTrace*> photoOrder(const FindingView& v);
// The model's reasons for the finding's frames, each once, with the frames (indices) that
// gave it, in order of first appearance.
struct ReasonFrames {
    std::string reason;
    std::vector<int> frames;
};
std::vector<ReasonFrames> distinctReasons(const FindingView& v);
// Where the finding is, in words: its hazard's place on the map (describePlace), or where
// the robot was when it first saw it, or that it has no place.
std::string placeText(const FindingView& v);
// "3, 4, 5" (at most `max` listed, then "and 12 more").
std::string frameNumbers(const std::vector<int>& frames, std::size_t max = 12);

}  // namespace sitewalk::core::review
