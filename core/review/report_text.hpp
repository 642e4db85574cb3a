#pragma once
// Words the reports and the AI stages share, so a place, a citation or the summary reads
// the same wherever it is shown: a hazard's place relative to the start, a clause labelled by
// its source, the clause's short text, and the summary inside the B4 report text.
// Pure functions, any thread.
#include <cstddef>
#include <string>

#include "core/store/records.hpp"

namespace sitewalk::core::review {

// A place in words, relative to where the walk started (the map frame's origin, the robot
// facing +x): "4.2 m ahead and 1.5 m to the left of the start (within 0.4 m)"; a bearing
// only: "in the direction 30 degrees left of the start's heading, distance unknown".
std::string describePlace(const HazardPlace& place);

// A site policy's citation ("SITE-4(b)": letters, a dash; regulations/site-policies) rather
// than a 29 CFR one ("1926.501(b)(1)").
bool isSitePolicy(const std::string& clause_id);
// The citation as a reader looks it up: "29 CFR 1926.501(b)(1)" for OSHA, "Site policy
// SITE-4(b)" for the site's own rules; an id of neither form as written.
std::string citationLabel(const std::string& clause_id);
// The clause's own words without the "§ 1926.501(b)(1) Title." lead the store keeps, cut at
// a word boundary to at most `max_chars` bytes (with "..." when cut).
std::string clauseShortText(const ClauseRecord& clause, std::size_t max_chars = 420);

// The heading the B4 report text puts its summary under (ai/stages/report_renderer.cpp).
inline constexpr const char* kSummaryHeading = "## Summary";
// The model's summary (references checked) inside a report's rendered text; "" when the text
// has none.
std::string reportSummary(const ReportRecord& report);

}  // namespace sitewalk::core::review
