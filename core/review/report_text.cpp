#include "core/review/report_text.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace sitewalk::core::review {

std::string describePlace(const HazardPlace& place) {
    char buf[160];
    if (place.kind == PlacementKind::Bearing) {
        const double deg = std::atan2(place.bearing.y(), place.bearing.x()) * 180.0 / M_PI;
        std::snprintf(buf, sizeof buf, "in the direction %.0f degrees %s of the start's heading, distance unknown",
                      std::abs(deg), deg >= 0 ? "left" : "right");
        return buf;
    }
    const double x = place.position.x(), y = place.position.y();
    std::snprintf(buf, sizeof buf, "%.1f m %s and %.1f m to the %s of the start (within %.1f m)", std::abs(x),
                  x >= 0 ? "ahead" : "behind", std::abs(y), y >= 0 ? "left" : "right", place.uncertainty_m);
    return buf;
}

bool isSitePolicy(const std::string& clause_id) {
    // Site section ids are letters, a dash, then letters or digits (regulations/site-policies/README.md);
    // an OSHA one starts with its part number.
    std::size_t i = 0;
    while (i < clause_id.size() && std::isalpha(static_cast<unsigned char>(clause_id[i]))) ++i;
    return i > 0 && i < clause_id.size() && clause_id[i] == '-';
}

std::string citationLabel(const std::string& clause_id) {
    if (isSitePolicy(clause_id)) return "Site policy " + clause_id;
    // An OSHA citation starts with its part number; anything else (a hand-typed word, an
    // imported file's oddity) is shown as written, under no source it does not have.
    if (!clause_id.empty() && std::isdigit(static_cast<unsigned char>(clause_id.front()))) return "29 CFR " + clause_id;
    return clause_id;
}

std::string clauseShortText(const ClauseRecord& c, std::size_t max_chars) {
    std::string t = c.text;
    // The retrieval stores "§ <citation> <section title> <text>" (ai/retrieval Clause::displayText).
    const std::string lead = "\xC2\xA7 " + c.clause_id;
    if (t.rfind(lead, 0) == 0) {
        t.erase(0, lead.size());
        while (!t.empty() && t.front() == ' ') t.erase(0, 1);
        if (!c.title.empty() && t.rfind(c.title, 0) == 0) t.erase(0, c.title.size());
        while (!t.empty() && (t.front() == ' ' || t.front() == '-')) t.erase(0, 1);
    }
    if (t.size() <= max_chars) return t;
    std::size_t cut = t.rfind(' ', max_chars);
    if (cut == std::string::npos || cut < max_chars / 2) cut = max_chars;
    // Never inside a UTF-8 sequence.
    while (cut > 0 && (static_cast<unsigned char>(t[cut]) & 0xC0) == 0x80) --cut;
    return t.substr(0, cut) + "...";
}

std::string reportSummary(const ReportRecord& report) {
    const std::string& t = report.rendered_text;
    const std::string head = std::string(kSummaryHeading) + "\n";
    std::size_t a = t.rfind(head, 0) == 0 ? 0 : t.find("\n" + head);
    if (a == std::string::npos) return {};
    a = t.find('\n', a + 1) + 1;
    std::size_t b = t.find("\n## ", a);
    std::string s = t.substr(a, b == std::string::npos ? std::string::npos : b - a);
    while (!s.empty() && (s.front() == '\n' || s.front() == ' ')) s.erase(0, 1);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
}

}  // namespace sitewalk::core::review
