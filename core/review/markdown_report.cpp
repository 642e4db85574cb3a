#include "core/review/report_exporters.hpp"
#include "core/review/report_text.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

std::string exportMarkdown(const InspectionSnapshot& s) {
    const auto views = findingViews(s);
    const auto summary = summarize(s.findings);
    auto esc = [](const std::string& t) { return markdownEscape(t); };
    std::string m;
    m += "# Construction site safety inspection\n\n";
    m += "| | |\n|---|---|\n";
    m += "| Site | " + esc(s.info.site) + " |\n";
    m += "| Date | " + esc(isoTime(s.info.started_at)) + " |\n";
    m += "| Robot | " + esc(s.info.robot) + " |\n";
    m += "| Inspector | " + esc(s.info.inspector) + " |\n";
    m += "| Source | " + esc(std::string(toString(s.info.source_kind)) + ": " + s.info.source) + " |\n";
    m += "| Inspection id | " + esc(s.info.uuid) + " |\n";
    m += "| Frames | " + std::to_string(s.frames.size()) + " |\n\n";

    const std::string model_summary = s.report ? reportSummary(*s.report) : std::string();
    m += "## Summary\n\n" + esc(model_summary.empty() ? "The report stage wrote no summary for this inspection." : model_summary) +
         "\n\n";
    if (s.site) m += esc(siteStandingLine(*s.site)) + "\n\n";
    m += "## Summary by category and severity\n\n| Category | 1 | 2 | 3 | 4 | 5 | Total |\n|---|---|---|---|---|---|---|\n";
    for (const auto& [cat, counts] : summary.by_category) {
        int total = counts[0];
        m += "| " + esc(categoryText(cat));
        for (std::size_t sev = 1; sev <= 5; ++sev) {
            m += " | " + std::to_string(counts[sev]);
            total += counts[sev];
        }
        m += " | " + std::to_string(total) + " |\n";
    }
    m += "\n" + std::to_string(summary.total) + " findings; " + std::to_string(summary.false_alarms) +
         " marked false alarm (not counted above).\n\n## Findings\n\n";
    if (views.empty()) m += esc(emptyFindingsText(s, "No findings.")) + "\n\n";
    for (const auto& v : views) {
        const auto& f = *v.finding;
        m += "### " + findingLabel(v.number) + " " + esc(f.title) + "\n\n";
        m += "- **Status:** " + esc(statusText(f.status)) + "\n";
        m += "- **Severity:** " + std::to_string(f.severity) + "\n";
        m += "- **Category:** " + esc(categoryText(f.category)) + "\n";
        if (!timeSpan(s, v).empty()) m += "- **Seen:** " + esc(timeSpan(s, v)) + "\n";
        if (f.origin == FindingOrigin::Human) m += "- **Added by the inspector**\n";
        m += "- **Location:** " + esc(placeText(v)) + "\n";
        m += "\n" + esc(f.text) + "\n\n";
        if (!v.frames.empty()) {
            m += "**What the assessment saw:**\n\n";
            for (const auto& r : distinctReasons(v))
                m += "- " + esc(r.reason) + " (frame" + (r.frames.size() == 1 ? " " : "s ") + frameNumbers(r.frames) + ")\n";
            for (const auto* t : v.frames)
                if (t->override_)
                    m += "- Inspector set frame " + std::to_string(t->frame.index) + " " + esc(toString(t->override_->label)) +
                         ": " + esc(t->override_->reason) + "\n";
            std::string labels;
            for (const auto* t : v.frames) labels += (labels.empty() ? "" : ", ") + esc(traceLabel(*t, 3));
            m += "\nFrames: " + std::to_string(v.frames.size()) + " (trace " + labels + ")\n\n";
        }
        if (!v.clauses.empty() || !v.missing_clauses.empty()) {
            m += "**Requirements cited:**\n\n";
            for (const auto* c : v.clauses)
                m += "- **" + esc(citationLabel(c->clause_id)) + "** " + esc(c->title) + "\n\n  > " + esc(clauseShortText(*c)) + "\n";
            for (const auto& c : v.missing_clauses) m += "- **" + esc(citationLabel(c)) + "** (text not in this inspection)\n";
            m += "\n";
        }
        m += "**Corrective action:** " + esc(f.corrective_action) + "  \n";
        m += "**Responsible:** " + esc(f.responsible) + "  \n";
        m += "**Due:** " + esc(f.due_date) + "  \n";
        m += "**Inspector's notes:** " + esc(f.notes) + "\n\n";
    }

    m += "## Appendix: frames\n\n| Frame | Time | Model | Override | Verdict | Trace | Caption |\n|---|---|---|---|---|---|---|\n";
    for (const auto& t : s.frames) {
        const std::string model = modelText(t);
        m += "| " + std::to_string(t.frame.index) + " | " + esc(offsetText(frameOffset(s, t.frame))) + " | " + esc(model) +
             " | " + esc(t.override_ ? toString(t.override_->label) : "") + " | " + esc(toString(effectiveLabel(t))) + " | " +
             esc(traceLabel(t, 3)) + " | " + esc(t.caption ? t.caption->text : "") + " |\n";
    }
    m += "\nInspector: ______________________  Signature: ______________________  Date: __________\n";
    return m;
}

}  // namespace sitewalk::core::review
