#pragma once
// The report text shown to people, rendered by us from validated findings (never the
// model's free text with unchecked citations) in one of the paper's three formats.
#include <map>
#include <string>
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::ai::stages {

struct ReportContent {
    core::ReportFormat format = core::ReportFormat::Formal;
    core::InspectionInfo info;
    std::string summary;                     // the model's summary, references checked
    std::vector<core::FindingRecord> findings;
    std::vector<std::pair<core::Id, double>> frame_times;   // frame id -> t (s), for time spans
    std::map<core::Id, int> frame_index;     // frame id -> its index, the number the text shows
    int frames_assessed = 0, frames_unsafe = 0, frames_failed = 0;
    std::vector<core::Id> held;              // held for review
    std::vector<std::string> validation_notes;
    // Set when no frame could be assessed: why, in words. The report then says the analysis
    // failed and draws no conclusion, instead of listing no findings as if the site were clean.
    std::string failure;
};

std::string renderReport(const ReportContent& content);

// Replaces "frame N" mentions of frames not in `known` (frame indices) and 1926.x citations not in
// `clauses` by "[unverified ...]", so the summary states nothing the store cannot back.
std::string checkSummaryReferences(const std::string& summary, const std::vector<core::Id>& known,
                                   const std::vector<std::string>& clauses, std::vector<std::string>* notes);

}  // namespace sitewalk::ai::stages
