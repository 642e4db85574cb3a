#pragma once
// One retrievable chunk of regulation text: a paragraph of 29 CFR 1926 or of a site
// policy, keyed by its full citation. Plain value; owned by the Corpus that parsed it.
#include <string>

#include "core/store/records.hpp"

namespace sitewalk::ai::retrieval {

struct Clause {
    std::string citation;       // "1926.1053(b)(1)", "SITE-2(a)", or "1926.26" for a whole-section text
    std::string section;        // "1926.1053"
    std::string section_title;  // "Ladders."
    std::string heading;        // the paragraph's own italic heading, e.g. "Use." ("" if none)
    std::string context;        // lead-ins of the parent paragraphs, outermost first ("" if none)
    std::string text;           // the paragraph's own text (notes and tables that follow it included)
    std::string source;         // "osha-1926" | "site-policies"
    std::string file;           // file name it came from, e.g. "1926.1053.md"
    int line = 0;               // 1-based line in that file

    // "§ 1926.1053(b)(1) Ladders. — <context> <text>": what a prompt or the trace view shows.
    std::string displayText() const;

    core::ClauseRecord toRecord() const {
        return {citation, section, section_title, displayText()};
    }
};

}  // namespace sitewalk::ai::retrieval
