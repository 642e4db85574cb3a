#include "core/review/inspection_snapshot.hpp"

#include <array>
#include <fstream>
#include <iterator>

#include "core/store/inside_folder.hpp"

namespace sitewalk::core::review {

const FrameTrace* InspectionSnapshot::frameById(Id id) const {
    for (const auto& t : frames)
        if (t.frame.id == id) return &t;
    return nullptr;
}

std::vector<std::uint8_t> InspectionSnapshot::readImage(const FrameRecord& f) const {
    const std::filesystem::path file = insideFolder(dir, f.image_path);  // nothing outside the inspection
    if (file.empty()) return {};
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

InspectionSnapshot loadSnapshot(const InspectionStore& store, const ProgressFn& progress) {
    InspectionSnapshot s;
    s.dir = store.dir();
    s.info = store.info();
    s.schema_version = store.schemaVersion();
    const auto frames = store.frames();
    const int total = static_cast<int>(frames.size());
    int done = 0;
    for (const auto& f : frames) {
        auto t = store.traceFrame(f.id);
        for (const auto& c : t.clauses) s.clauses.emplace(c.clause_id, c);
        for (const auto& c : t.calls) s.calls.emplace(c.id, c);
        s.frames.push_back(std::move(t));
        if (progress && !progress(++done, total)) break;
    }
    s.report = store.latestReport();
    if (s.report && s.report->model_call_id) {
        if (auto call = store.modelCall(*s.report->model_call_id)) s.calls.emplace(call->id, *call);
    }
    s.findings = store.findings();
    for (const auto& f : s.findings) {
        for (const auto& id : f.clause_ids) {
            if (s.clauses.count(id)) continue;
            if (auto c = store.clause(id)) s.clauses.emplace(id, *c);
        }
    }
    s.audit = store.auditLog();
    s.map_files = store.mapFiles();
    s.truths = store.frameTruths();
    return s;
}

std::optional<SafetyLabel> effectiveLabel(const FrameTrace& t) {
    if (t.override_) return t.override_->label;
    if (t.assessment) return t.assessment->label;
    return std::nullopt;
}

std::string modelText(const FrameTrace& t) {
    if (t.assessment)
        return t.assessment->status == AssessmentStatus::Failed
                   ? std::string("failed")
                   : std::string(t.assessment->label ? toString(*t.assessment->label) : "") + " (" +
                         std::to_string(t.assessment->severity) + ")";
    return t.skip ? "skipped" : "-";
}

AnalysisCounts analysisCounts(const InspectionSnapshot& s) {
    AnalysisCounts c;
    for (const auto& t : s.frames) {
        if (!t.assessment) ++c.not_analysed;
        else if (t.assessment->status == AssessmentStatus::Failed) ++c.failed;
        else ++c.assessed;
    }
    return c;
}

std::string emptyFindingsText(const InspectionSnapshot& s, const std::string& otherwise) {
    const AnalysisCounts c = analysisCounts(s);
    if (!c.failedEntirely()) return otherwise;
    return "The analysis failed: none of the " + std::to_string(c.failed) +
           " frames sent to the models could be assessed, so this report says nothing about the site's safety. "
           "Run the analysis again once the model server works.";
}

double frameOffset(const InspectionSnapshot& s, const FrameRecord& f) {
    if (s.frames.empty()) return 0;
    return f.stamp - s.frames.front().frame.stamp;
}

std::string traceLabel(const FrameTrace& t, int stage) {
    // Same letters as the trace panel: A caption, B rule set, C assessment.
    std::string label = "B" + std::to_string(t.frame.index) + "-" + std::to_string(stage);
    if (stage == 2 && t.rules && t.caption &&
        (!t.rules->caption_id || *t.rules->caption_id == t.caption->id))
        label += 'A';
    if (stage == 3) {
        if (t.caption) label += 'A';
        if (t.rules && t.assessment &&
            (!t.assessment->rule_set_id || *t.assessment->rule_set_id == t.rules->id))
            label += 'B';
    }
    return label;
}

std::string findingLabel(int number) { return "4." + std::to_string(number); }

SeveritySummary summarize(const std::vector<FindingRecord>& findings) {
    SeveritySummary s;
    for (const auto& f : findings) {
        if (f.status == FindingStatus::FalseAlarm) {
            ++s.false_alarms;
            continue;
        }
        auto& row = s.by_category.try_emplace(f.category.empty() ? "other" : f.category,
                                              std::array<int, 6>{}).first->second;
        ++row[(f.severity >= 1 && f.severity <= 5) ? static_cast<std::size_t>(f.severity) : 0];
        ++s.total;
    }
    return s;
}

std::string statusText(FindingStatus status) {
    switch (status) {
        case FindingStatus::Open: return "Open";
        case FindingStatus::Confirmed: return "Confirmed";
        case FindingStatus::FalseAlarm: return "False alarm";
        case FindingStatus::Resolved: return "Resolved";
    }
    return "?";
}

std::string categoryText(const std::string& category) {
    if (category.empty()) return "Other";
    const auto known = fromString<HazardCategory>(category);
    if (!known) return category;
    switch (*known) {
        case HazardCategory::Falls: return "Falls";
        case HazardCategory::Housekeeping: return "Housekeeping";
        case HazardCategory::Ppe: return "PPE";
        case HazardCategory::Electrical: return "Electrical";
        case HazardCategory::StruckBy: return "Struck-by";
        case HazardCategory::Other: return "Other";
    }
    return category;
}

}  // namespace sitewalk::core::review
