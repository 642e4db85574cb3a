#pragma once
// Parses one regulation markdown file into paragraph clauses. The format (also used for
// site policies, see regulations/site-policies/README.md):
//   ##### § 1926.1053 Ladders. #####          a section heading (id, then title)
//   (a) *General.* text ...                   a paragraph; markers nest as in the CFR:
//   (1) text ...                              (a) > (1) > (i) > (A) > (*1*) > (*i*)
//   (3)(i) text / (b) *Heading* - (1) text    several markers on one line
// Lines that are not paragraphs (notes, tables, definitions) join the paragraph above;
// Federal Register history lines ("[44 FR ...]") and amendment links are dropped.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ai/retrieval/clause.hpp"

namespace sitewalk::ai::retrieval {

class RegulationFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Clauses in document order. Throws RegulationFormatError ("<file>:<line>: ...").
std::vector<Clause> parseRegulationMarkdown(std::string_view markdown, const std::string& source,
                                            const std::string& file);

}  // namespace sitewalk::ai::retrieval
