#pragma once
// Everything an export shows, read from the store in one pass, so an exporter formats
// without touching the database. Built on the thread that owns the store.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/review/site_standing.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::core::review {

// Progress of a long job: (done, total); return false to cancel.
using ProgressFn = std::function<bool(int done, int total)>;

struct InspectionSnapshot {
    std::filesystem::path dir;
    InspectionInfo info;
    int schema_version = 0;
    std::vector<FrameTrace> frames;                 // capture order
    std::map<std::string, ClauseRecord> clauses;    // every clause anything cites
    std::map<Id, ModelCallRecord> calls;            // the calls behind the artifacts
    std::optional<ReportRecord> report;             // the latest B4 report
    std::vector<FindingRecord> findings;            // id order
    std::vector<AuditEntry> audit;                  // log order
    std::vector<MapFileRecord> map_files;
    std::vector<FrameTruth> truths;                 // frame order; only the JSON export writes it out
    std::optional<SiteStanding> site;               // a site's visit: the register (set by the exporter's caller)

    const FrameTrace* frameById(Id id) const;
    // Reads a frame's image file; empty when it is missing.
    std::vector<std::uint8_t> readImage(const FrameRecord& f) const;
};

InspectionSnapshot loadSnapshot(const InspectionStore& store, const ProgressFn& progress = {});

// The verdict that counts: the inspector's override when there is one, else the model's.
std::optional<SafetyLabel> effectiveLabel(const FrameTrace& t);
// The model's side of a frame for the reports' frame tables: "unsafe (4)", "failed",
// "skipped" (the frame selection left it out as a near-duplicate) or "-" (not analysed).
std::string modelText(const FrameTrace& t);
// How far the AI analysis got, by each frame's latest assessment.
struct AnalysisCounts {
    int assessed = 0;      // a verdict (ok or held for review)
    int failed = 0;        // the models gave none
    int not_analysed = 0;  // never sent, or skipped as a near-duplicate
    // Frames were sent and none could be assessed: no findings then means nothing was checked.
    bool failedEntirely() const { return failed > 0 && assessed == 0; }
};
AnalysisCounts analysisCounts(const InspectionSnapshot& s);
// What the reports say where a list of findings is empty: `otherwise`, or, when the analysis
// failed on every frame, that nothing is known.
std::string emptyFindingsText(const InspectionSnapshot& s, const std::string& otherwise = "No finding needs action.");
// Seconds from the first frame's capture to this one's.
double frameOffset(const InspectionSnapshot& s, const FrameRecord& f);
// Trace labels as in the paper (section 7.1) and the trace panel: "B16-1" caption,
// "B16-2A" rules written from caption A, "B16-3AB" assessment from caption A and rules B.
std::string traceLabel(const FrameTrace& t, int stage);
// "4.3": the n-th finding (1-based, export order), in section 4 (Findings) of the reports.
std::string findingLabel(int number);

// Findings per category and severity (false alarms left out), for the summary table.
struct SeveritySummary {
    std::map<std::string, std::array<int, 6>> by_category;  // [0] unknown, [1..5]
    int false_alarms = 0;
    int total = 0;
};
SeveritySummary summarize(const std::vector<FindingRecord>& findings);

// Human words for a finding status / category (FalseAlarm -> "False alarm"); a category
// that is not a HazardCategory's word (the inspector's own) is shown as written.
std::string statusText(FindingStatus status);
std::string categoryText(const std::string& category);

}  // namespace sitewalk::core::review
