#include "ai/retrieval/corpus.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "ai/retrieval/citation.hpp"
#include "ai/retrieval/regulation_markdown.hpp"
#include "core/types/data_paths.hpp"

namespace sitewalk::ai::retrieval {

namespace fs = std::filesystem;

static std::vector<fs::path> markdownFiles(const fs::path& dir) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const auto& p = entry.path();
        if (!entry.is_regular_file() || p.extension() != ".md") continue;
        const auto name = p.filename().string();
        if (name == "README.md" || name == "SOURCES.md") continue;  // documentation, not rules
        files.push_back(p);
    }
    // Section order, not string order: 1926.20 before 1926.100.
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
        auto key = [](const fs::path& p) {
            const std::string s = p.stem().string();
            const auto dot = s.find('.');
            long n = 0;
            if (dot != std::string::npos) n = std::strtol(s.c_str() + dot + 1, nullptr, 10);
            return std::make_pair(n, s);
        };
        return key(a) < key(b);
    });
    return files;
}

Corpus Corpus::loadDirectory(const fs::path& regulations_dir) {
    Corpus corpus;
    int dirs = 0;
    for (const char* source : {"osha-1926", "site-policies"}) {
        const fs::path dir = regulations_dir / source;
        if (!fs::is_directory(dir)) continue;
        ++dirs;
        for (const auto& file : markdownFiles(dir)) {
            std::ifstream in(file, std::ios::binary);
            if (!in)
                throw CorpusError("Cannot read " + file.string() + ": check that the file is readable.");
            std::ostringstream text;
            text << in.rdbuf();
            corpus.addMarkdown(text.str(), source, file.filename().string());
        }
    }
    if (dirs == 0)
        throw CorpusError("No regulations found in " + regulations_dir.string() +
                          ": expected the folders osha-1926/ and site-policies/ there. Set "
                          "SITEWALK_DATA_DIR to the folder that holds regulations/.");
    if (corpus.size() == 0)
        throw CorpusError("The regulation folders in " + regulations_dir.string() + " hold no paragraphs.");
    return corpus;
}

Corpus Corpus::loadDefault() { return loadDirectory(core::dataPath("regulations")); }

void Corpus::addMarkdown(std::string_view markdown, const std::string& source, const std::string& file) {
    std::vector<Clause> parsed;
    try {
        parsed = parseRegulationMarkdown(markdown, source, file);
    } catch (const RegulationFormatError& e) {
        throw CorpusError(std::string("Malformed regulation file ") + e.what());
    }
    for (auto& c : parsed) {
        auto it = by_citation_.find(c.citation);
        if (it != by_citation_.end()) {
            Clause& existing = clauses_[it->second];
            if (existing.file != c.file)
                throw CorpusError(file + ":" + std::to_string(c.line) + ": citation " + c.citation +
                                  " is already defined in " + existing.file +
                                  "; give the site policy section another id.");
            existing.text += "\n" + c.text;  // a paragraph the source repeats: keep both texts
            continue;
        }
        by_citation_.emplace(c.citation, clauses_.size());
        clauses_.push_back(std::move(c));
    }
}

const Clause* Corpus::find(std::string_view citation) const {
    const auto norm = normalizeCitation(citation);
    if (!norm) return nullptr;
    auto it = by_citation_.find(*norm);
    return it == by_citation_.end() ? nullptr : &clauses_[it->second];
}

std::vector<const Clause*> Corpus::findUnder(std::string_view citation) const {
    std::vector<const Clause*> out;
    const auto norm = normalizeCitation(citation);
    if (!norm) return out;
    for (const auto& c : clauses_)
        if (citationUnder(c.citation, *norm)) out.push_back(&c);
    return out;
}

const Clause* Corpus::resolve(std::string_view citation) const {
    if (const Clause* c = find(citation)) return c;
    const auto under = findUnder(citation);
    return under.empty() ? nullptr : under.front();
}

std::vector<std::pair<std::string, std::string>> Corpus::sections() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& c : clauses_)
        if (out.empty() || out.back().first != c.section) out.emplace_back(c.section, c.section_title);
    return out;
}

std::string Corpus::fingerprint() const {
    // FNV-1a 64 over citation and text of every clause, printed as hex.
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&h](std::string_view s) {
        for (unsigned char ch : s) {
            h ^= ch;
            h *= 1099511628211ull;
        }
        h ^= 0xff;
        h *= 1099511628211ull;
    };
    for (const auto& c : clauses_) {
        mix(c.citation);
        mix(c.displayText());
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

}  // namespace sitewalk::ai::retrieval
