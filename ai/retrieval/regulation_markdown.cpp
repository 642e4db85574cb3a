#include "ai/retrieval/regulation_markdown.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <sstream>

namespace sitewalk::ai::retrieval {
namespace {

// CFR paragraph levels: (a) (1) (i) (A) (*1*) (*i*).
enum Level { kLetter = 1, kNumber = 2, kRoman = 3, kUpper = 4, kItalicNumber = 5, kItalicRoman = 6 };

struct Marker {
    std::string token;
    bool italic = false;
    std::size_t end = 0;  // position after ')'
};

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return std::string(s.substr(b, e - b));
}

std::optional<Marker> parseMarker(std::string_view line, std::size_t pos) {
    if (pos >= line.size() || line[pos] != '(') return std::nullopt;
    std::size_t p = pos + 1;
    Marker m;
    if (p < line.size() && line[p] == '*') {
        m.italic = true;
        ++p;
    }
    const std::size_t start = p;
    while (p < line.size() && std::isalnum(static_cast<unsigned char>(line[p]))) ++p;
    m.token = std::string(line.substr(start, p - start));
    if (m.token.empty() || m.token.size() > 5) return std::nullopt;
    const bool digits = std::all_of(m.token.begin(), m.token.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    const bool lower = std::all_of(m.token.begin(), m.token.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
    const bool upper = std::all_of(m.token.begin(), m.token.end(), [](char c) { return std::isupper(static_cast<unsigned char>(c)); });
    if (!digits && !lower && !upper) return std::nullopt;
    if (digits && m.token.size() > 3) return std::nullopt;
    if (m.italic) {
        if (p >= line.size() || line[p] != '*') return std::nullopt;
        ++p;
    }
    if (p >= line.size() || line[p] != ')') return std::nullopt;
    m.end = p + 1;
    return m;
}

int romanValue(std::string_view s) {
    static constexpr std::array<std::pair<char, int>, 7> kDigits{
        {{'i', 1}, {'v', 5}, {'x', 10}, {'l', 50}, {'c', 100}, {'d', 500}, {'m', 1000}}};
    auto value = [](char c) {
        for (auto [ch, v] : kDigits)
            if (ch == c) return v;
        return 0;
    };
    int total = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const int v = value(s[i]);
        if (v == 0) return 0;
        const int next = i + 1 < s.size() ? value(s[i + 1]) : 0;
        total += next > v ? -v : v;
    }
    return total;
}

int ordinal(const std::string& token, int level) {
    switch (level) {
    case kLetter: return token.size() == 1 ? token[0] - 'a' + 1 : 0;
    case kUpper: return token.size() == 1 ? token[0] - 'A' + 1 : 0;
    case kRoman:
    case kItalicRoman: return romanValue(token);
    default: return std::atoi(token.c_str());
    }
}

class Parser {
public:
    Parser(std::string_view text, std::string source, std::string file)
        : source_(std::move(source)), file_(std::move(file)) {
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t nl = text.find('\n', start);
            const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
            lines_.push_back(trim(text.substr(start, end - start)));
            if (nl == std::string_view::npos) break;
            start = nl + 1;
        }
    }

    std::vector<Clause> run() {
        for (std::size_t i = 0; i < lines_.size(); ++i) {
            line_no_ = static_cast<int>(i) + 1;
            const std::string& line = lines_[i];
            if (line.empty()) continue;
            if (line.rfind("#", 0) == 0) {
                heading(line);
            } else if (line.rfind("[", 0) == 0 && line.find(" FR ") != std::string::npos) {
                continue;  // Federal Register history
            } else if (line.rfind("Link to an amendment", 0) == 0) {
                continue;
            } else if (auto m = parseMarker(line, 0)) {
                paragraph(line, i);
            } else {
                continuation(line);
            }
        }
        std::vector<Clause> out;
        for (auto& c : clauses_)
            if (!trim(c.text).empty() || !c.heading.empty()) out.push_back(std::move(c));
        return out;
    }

private:
    struct Entry {
        int level;
        std::string token;
        std::string leadin;
    };

    [[noreturn]] void fail(const std::string& what) const {
        throw RegulationFormatError(file_ + ":" + std::to_string(line_no_) + ": " + what);
    }

    void heading(const std::string& line) {
        const std::size_t s = line.find("§");
        if (s == std::string::npos) return;  // a plain markdown title: not a section
        std::string rest = trim(std::string_view(line).substr(s + std::string("§").size()));
        while (!rest.empty() && rest.back() == '#') rest.pop_back();
        rest = trim(rest);
        const std::size_t sp = rest.find(' ');
        section_ = rest.substr(0, sp);
        title_ = sp == std::string::npos ? "" : trim(rest.substr(sp + 1));
        if (section_.empty()) fail("a section heading needs an id after '§', e.g. '##### § SITE-1 Title. #####'");
        stack_.clear();
        last_at_level_.fill("");
        current_ = -1;
    }

    void requireSection() const {
        if (section_.empty())
            fail("text before the first section heading; start the file with a line like "
                 "'##### § SITE-1 Site rules. #####'");
    }

    // Which level a marker at the start of a line is, given the paragraphs above it.
    int levelOf(const Marker& m, std::size_t line_index) const {
        const char c = m.token[0];
        if (m.italic) return std::isdigit(static_cast<unsigned char>(c)) ? kItalicNumber : kItalicRoman;
        if (std::isdigit(static_cast<unsigned char>(c))) {
            // The source sometimes drops the italics of a level-5 number: "(*1*) ... (2) ... (*3*)".
            const std::string& italic = last_at_level_[kItalicNumber];
            const std::string& number = last_at_level_[kNumber];
            const int v = std::atoi(m.token.c_str());
            if (!italic.empty() && v == std::atoi(italic.c_str()) + 1 &&
                (number.empty() || v != std::atoi(number.c_str()) + 1))
                return kItalicNumber;
            return kNumber;
        }
        if (std::isupper(static_cast<unsigned char>(c))) return kUpper;
        if (romanValue(m.token) == 0) return kLetter;
        if (m.token.size() > 1) return kRoman;
        const std::string& letter = last_at_level_[kLetter];
        const int roman = last_at_level_[kRoman].empty() ? 0 : romanValue(last_at_level_[kRoman]);
        switch (c) {
        case 'i':
            // After (h) an (i) is the next letter unless an (ii) follows it.
            if (letter == "h") return nextMarkerIs(line_index, "ii") ? kRoman : kLetter;
            return kRoman;
        case 'v':
            if (roman == 4) return kRoman;
            return letter == "u" ? kLetter : kRoman;
        case 'x':
            if (roman == 9) return kRoman;
            return letter == "w" ? kLetter : kRoman;
        default: return kLetter;  // c, d, l, m are letters in practice
        }
    }

    bool nextMarkerIs(std::size_t line_index, const std::string& token) const {
        for (std::size_t j = line_index + 1; j < lines_.size(); ++j) {
            if (lines_[j].empty()) continue;
            auto m = parseMarker(lines_[j], 0);
            if (m) return m->token == token;
        }
        return false;
    }

    // A marker inside a line continues the nesting only as the first child of the one before.
    static std::optional<int> nestedLevel(const Marker& m, int parent_level) {
        const int want = parent_level + 1;
        if (want > kItalicRoman) return std::nullopt;
        if (m.italic != (want >= kItalicNumber)) return std::nullopt;
        if (ordinal(m.token, want) != 1) return std::nullopt;
        const char c = m.token[0];
        const bool ok = (want == kNumber && std::isdigit(static_cast<unsigned char>(c))) ||
                        (want == kRoman && m.token == "i") ||
                        (want == kUpper && m.token == "A") ||
                        (want == kItalicNumber && m.token == "1") ||
                        (want == kItalicRoman && m.token == "i");
        return ok ? std::optional<int>(want) : std::nullopt;
    }

    static std::size_t skipSpaces(std::string_view s, std::size_t p) {
        while (p < s.size() && s[p] == ' ') ++p;
        return p;
    }

    void paragraph(const std::string& line, std::size_t line_index) {
        requireSection();
        struct Part {
            Marker marker;
            int level;
            std::string heading;
        };
        std::vector<Part> parts;
        auto first = parseMarker(line, 0);
        parts.push_back({*first, levelOf(*first, line_index), ""});
        std::size_t pos = first->end;
        for (;;) {
            pos = skipSpaces(line, pos);
            // "(b) *(1) Unprotected sides and edges.* text"
            if (pos + 1 < line.size() && line[pos] == '*' && line[pos + 1] == '(') {
                auto inner = parseMarker(line, pos + 1);
                auto lvl = inner ? nestedLevel(*inner, parts.back().level) : std::nullopt;
                if (lvl) {
                    parts.push_back({*inner, *lvl, ""});
                    pos = skipSpaces(line, inner->end);
                    const std::size_t close = line.find('*', pos);
                    if (close != std::string::npos) {
                        parts.back().heading = trim(std::string_view(line).substr(pos, close - pos));
                        pos = close + 1;
                    }
                    continue;
                }
            }
            if (pos < line.size() && line[pos] == '*' && parts.back().heading.empty()) {
                const std::size_t close = line.find('*', pos + 1);
                if (close != std::string::npos) {
                    parts.back().heading = trim(std::string_view(line).substr(pos + 1, close - pos - 1));
                    pos = skipSpaces(line, close + 1);
                }
            }
            // Separators between a heading and the next marker: "- ", "- -", "— ".
            std::size_t q = pos;
            for (;;) {
                if (q < line.size() && (line[q] == '-' || line[q] == ' ')) ++q;
                else if (line.compare(q, std::string("—").size(), "—") == 0) q += std::string("—").size();
                else break;
            }
            auto next = parseMarker(line, q);
            auto lvl = next ? nestedLevel(*next, parts.back().level) : std::nullopt;
            if (!lvl && parts.back().heading.empty()) {
                // A plain heading: "(14) Ropes: (i) The minimum ...", "(5) Ramps and walkways. (i) ..."
                const std::size_t open = line.find(" (", pos);
                if (open != std::string::npos && open > pos && open - pos <= 60 &&
                    (line[open - 1] == '.' || line[open - 1] == ':') &&
                    line.substr(pos, open - pos).find('(') == std::string::npos) {
                    next = parseMarker(line, open + 1);
                    lvl = next ? nestedLevel(*next, parts.back().level) : std::nullopt;
                    if (lvl) parts.back().heading = trim(std::string_view(line).substr(pos, open - pos));
                }
            }
            if (!lvl) break;
            parts.push_back({*next, *lvl, ""});
            pos = next->end;
        }
        const std::string body = trim(std::string_view(line).substr(std::min(pos, line.size())));

        for (std::size_t k = 0; k < parts.size(); ++k) {
            const Part& p = parts[k];
            while (!stack_.empty() && stack_.back().level >= p.level) stack_.pop_back();
            for (int l = p.level + 1; l <= kItalicRoman; ++l) last_at_level_[l].clear();
            last_at_level_[p.level] = p.marker.token;
            const bool last = k + 1 == parts.size();
            std::string leadin = p.heading;
            if (last && leadin.empty()) leadin = firstWords(body, 24);
            std::string context;
            for (const auto& e : stack_)
                if (!e.leadin.empty()) context += (context.empty() ? "" : " ") + e.leadin;
            stack_.push_back({p.level, p.marker.token, leadin});
            if (!last) continue;
            Clause c;
            c.section = section_;
            c.section_title = title_;
            c.citation = section_;
            for (const auto& e : stack_) c.citation += "(" + e.token + ")";
            c.heading = p.heading;
            c.context = context;
            c.text = body;
            c.source = source_;
            c.file = file_;
            c.line = line_no_;
            clauses_.push_back(std::move(c));
            current_ = static_cast<int>(clauses_.size()) - 1;
        }
    }

    static std::string firstWords(const std::string& text, int n) {
        std::istringstream in(text);
        std::string w, out;
        int count = 0;
        while (in >> w) {
            if (count++ == n) {
                out += " ...";
                break;
            }
            out += (out.empty() ? "" : " ") + w;
        }
        return out;
    }

    void continuation(const std::string& raw) {
        requireSection();
        std::string line = raw;
        if (line.rfind("|", 0) == 0) {
            if (line.find_first_not_of("|-: ") == std::string::npos) return;  // table rule
            std::string cells;
            for (char ch : line) cells += ch == '|' ? ' ' : ch;
            for (std::size_t p; (p = cells.find("<br/>")) != std::string::npos;) cells.replace(p, 5, " ");
            line = trim(cells);
        }
        if (current_ < 0) {
            Clause c;
            c.section = section_;
            c.section_title = title_;
            c.citation = section_;
            c.source = source_;
            c.file = file_;
            c.line = line_no_;
            clauses_.push_back(std::move(c));
            current_ = static_cast<int>(clauses_.size()) - 1;
        }
        std::string& text = clauses_[static_cast<std::size_t>(current_)].text;
        text += (text.empty() ? "" : "\n") + line;
    }

    std::string source_, file_;
    std::vector<std::string> lines_;
    int line_no_ = 0;
    std::string section_, title_;
    std::vector<Entry> stack_;
    std::array<std::string, kItalicRoman + 1> last_at_level_{};
    std::vector<Clause> clauses_;
    int current_ = -1;
};

}  // namespace

std::vector<Clause> parseRegulationMarkdown(std::string_view markdown, const std::string& source,
                                            const std::string& file) {
    return Parser(markdown, source, file).run();
}

}  // namespace sitewalk::ai::retrieval
