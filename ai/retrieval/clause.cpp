#include "ai/retrieval/clause.hpp"

namespace sitewalk::ai::retrieval {

std::string Clause::displayText() const {
    std::string out = "§ " + citation + " " + section_title;
    if (!context.empty()) out += " " + context;
    if (!heading.empty()) out += " " + heading;
    if (!text.empty()) out += " " + text;
    return out;
}

}  // namespace sitewalk::ai::retrieval
