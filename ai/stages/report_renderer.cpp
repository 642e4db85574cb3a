#include "ai/stages/report_renderer.hpp"


#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <sstream>

#include "core/review/report_text.hpp"

namespace sitewalk::ai::stages {

static std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
    return s;
}

// Frames by index, as the trace labels and the exported reports number them.
static std::string frameList(const ReportContent& c, const std::vector<core::Id>& ids) {
    std::vector<std::string> s;
    for (auto id : ids) {
        const auto it = c.frame_index.find(id);
        s.push_back(it != c.frame_index.end() ? std::to_string(it->second) : "?");
    }
    return join(s);
}

static std::string span(const ReportContent& c, const std::vector<core::Id>& ids) {
    double lo = 1e300, hi = -1e300;
    for (auto id : ids)
        for (const auto& [fid, t] : c.frame_times)
            if (fid == id) { lo = std::min(lo, t); hi = std::max(hi, t); }
    if (lo > hi) return "";
    char buf[64];
    std::snprintf(buf, sizeof buf, lo == hi ? "t=%.1f s" : "t=%.1f-%.1f s", lo, hi);
    return buf;
}

std::string renderReport(const ReportContent& c) {
    std::ostringstream out;
    const std::string title = c.format == core::ReportFormat::Checklist ? "Compliance checklist"
                              : c.format == core::ReportFormat::Log     ? "Inspection log"
                                                                        : "Safety inspection report";
    out << "# " << title << (c.failure.empty() ? "" : ": the analysis failed") << "\n\n";
    out << "Site: " << c.info.site << "\nSource: " << core::toString(c.info.source_kind) << " " << c.info.source << "\n";
    if (!c.info.robot.empty()) out << "Robot: " << c.info.robot << "\n";
    out << "Frames assessed: " << c.frames_assessed << " (unsafe " << c.frames_unsafe << ", analysis failed "
        << c.frames_failed << ")\n\n";
    out << core::review::kSummaryHeading << "\n\n" << c.summary << "\n\n";
    if (!c.failure.empty()) {
        out << "## The analysis failed\n\n" << c.failure
            << "\n\nNo frame was assessed, so this report draws no conclusion about the site's safety: the "
               "absence of findings here means nothing was checked, not that nothing is wrong.\n\n"
               "What to do: fix the cause above (often the model server or a model setting), then run the "
               "analysis again on this inspection; the frames are kept.\n";
    } else if (c.format == core::ReportFormat::Checklist) {
        out << "## Checklist\n\n";
        if (c.findings.empty()) out << "- [x] No requirement found unmet in the analysed frames.\n";
        for (const auto& f : c.findings)
            out << "- [ ] " << f.title << " — severity " << f.severity << "; clauses " << join(f.clause_ids)
                << "; frames " << frameList(c, f.frame_ids) << "\n      Action: " << f.corrective_action << "\n";
    } else if (c.format == core::ReportFormat::Log) {
        out << "## Log\n\n| time | category | severity | finding | frames | clauses |\n|---|---|---|---|---|---|\n";
        for (const auto& f : c.findings)
            out << "| " << span(c, f.frame_ids) << " | " << f.category << " | " << f.severity << " | " << f.title
                << " | " << frameList(c, f.frame_ids) << " | " << join(f.clause_ids) << " |\n";
    } else {
        out << "## Findings\n\n";
        if (c.findings.empty()) out << "No unsafe condition was found.\n\n";
        int n = 0;
        for (const auto& f : c.findings) {
            out << "### " << ++n << ". " << f.title << " (severity " << f.severity << ", " << f.category << ")\n\n"
                << f.text << "\n\n- Seen in frames " << frameList(c, f.frame_ids) << " (" << span(c, f.frame_ids)
                << ")\n- Regulations: " << (f.clause_ids.empty() ? "none verified" : join(f.clause_ids))
                << "\n- Recommendation: " << f.corrective_action << "\n";
            if (!f.flags.empty()) out << "- Checked by SiteWalk: " << f.flags << "\n";
            out << "\n";
        }
    }
    if (!c.held.empty())
        out << "\n## Held for review\n\nIsolated unsafe verdicts not reported as findings: frames "
            << frameList(c, c.held) << ".\n";
    if (!c.validation_notes.empty()) {
        out << "\n## Validation notes\n\n";
        for (const auto& n : c.validation_notes) out << "- " << n << "\n";
    }
    return out.str();
}

namespace {

// One reference in a summary: "frame 12", "Frames #3", or "1926.501(b)(1)". A scanner, not a
// std::regex: a reply of 300,000 digits would overflow the regex engine's recursion.
struct Reference {
    std::size_t begin = 0, end = 0;
    std::optional<std::string> frame_digits;  // set for a frame reference
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isAlnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }

std::optional<Reference> referenceAt(const std::string& s, std::size_t i) {
    if (i > 0 && isAlnum(s[i - 1])) return std::nullopt;  // starts a word
    auto lower = [&](std::size_t k) { return static_cast<char>(std::tolower(static_cast<unsigned char>(s[k]))); };
    if (s.compare(i, 5, "1926.") == 0 && i + 5 < s.size() && isDigit(s[i + 5])) {
        std::size_t k = i + 5;
        while (k < s.size() && isDigit(s[k])) ++k;
        for (;;) {  // (a)(1)(ii) ...
            std::size_t j = k;
            if (j >= s.size() || s[j] != '(') break;
            ++j;
            const std::size_t start = j;
            while (j < s.size() && (isDigit(s[j]) || (lower(j) >= 'a' && lower(j) <= 'z'))) ++j;
            if (j == start || j >= s.size() || s[j] != ')') break;
            k = j + 1;
        }
        return Reference{i, k, std::nullopt};
    }
    static const char word[] = "frame";
    for (std::size_t k = 0; k < 5; ++k)
        if (i + k >= s.size() || lower(i + k) != word[k]) return std::nullopt;
    std::size_t k = i + 5;
    if (k < s.size() && lower(k) == 's') ++k;
    const std::size_t space = k;
    while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
    if (k == space) return std::nullopt;
    if (k < s.size() && s[k] == '#') ++k;
    const std::size_t digits = k;
    while (k < s.size() && isDigit(s[k])) ++k;
    if (k == digits) return std::nullopt;
    return Reference{i, k, s.substr(digits, k - digits)};
}

}  // namespace

std::string checkSummaryReferences(const std::string& summary, const std::vector<core::Id>& known,
                                   const std::vector<std::string>& clauses, std::vector<std::string>* notes) {
    std::string out;
    std::size_t last = 0;
    for (std::size_t i = 0; i < summary.size();) {
        const auto ref = referenceAt(summary, i);
        if (!ref) {
            ++i;
            continue;
        }
        out.append(summary, last, ref->begin - last);
        const std::string text = summary.substr(ref->begin, ref->end - ref->begin);
        bool ok = true;
        if (ref->frame_digits) {
            // More digits than a row id has is no frame of this inspection.
            const std::string& d = *ref->frame_digits;
            ok = d.size() <= 18 && std::find(known.begin(), known.end(), std::stoll(d)) != known.end();
        } else {
            ok = std::any_of(clauses.begin(), clauses.end(), [&](const std::string& k) {
                return k == text || k.rfind(text + "(", 0) == 0 || text.rfind(k + "(", 0) == 0;
            });
        }
        if (ok) {
            out += text;
        } else {
            const std::string shown = text.size() > 40 ? text.substr(0, 40) + "..." : text;
            out += "[unverified: " + shown + "]";
            if (notes) notes->push_back("the summary mentioned " + shown + ", which the inspection does not contain");
        }
        last = i = ref->end;
    }
    out.append(summary, last, std::string::npos);
    return out;
}

}  // namespace sitewalk::ai::stages
