#pragma once
// The regulation corpus: every paragraph of regulations/osha-1926/*.md and
// regulations/site-policies/*.md as a Clause, with exact and prefix citation lookup.
// Immutable after loading; safe to read from any thread.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ai/retrieval/clause.hpp"

namespace sitewalk::ai::retrieval {

class CorpusError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Corpus {
public:
    Corpus() = default;

    // Reads <dir>/osha-1926/*.md and <dir>/site-policies/*.md (either may be missing,
    // not both). Throws CorpusError with a message saying what to fix.
    static Corpus loadDirectory(const std::filesystem::path& regulations_dir);
    // loadDirectory(core::dataPath("regulations")).
    static Corpus loadDefault();

    // Parses one markdown file's text (the format of regulations/site-policies/README.md)
    // and appends its clauses. Throws CorpusError on a malformed file or a duplicate citation.
    void addMarkdown(std::string_view markdown, const std::string& source, const std::string& file);

    const std::vector<Clause>& clauses() const { return clauses_; }
    std::size_t size() const { return clauses_.size(); }

    // Exact lookup after normalisation ("§ 1926.1053(b)(1)" finds "1926.1053(b)(1)").
    const Clause* find(std::string_view citation) const;
    // Every clause equal to or under `citation`, in document order: "1926.25" gives the
    // whole section, "1926.1053(b)" its paragraph (b) and all sub-paragraphs.
    std::vector<const Clause*> findUnder(std::string_view citation) const;
    // find(), else the first clause under it (a section cited as a whole), else nullptr.
    const Clause* resolve(std::string_view citation) const;
    // The sections, in load order, each with its title.
    std::vector<std::pair<std::string, std::string>> sections() const;

    // A hash of every clause's citation and text: changes whenever the corpus does
    // (embedding caches are keyed by it).
    std::string fingerprint() const;

private:
    std::vector<Clause> clauses_;
    std::unordered_map<std::string, std::size_t> by_citation_;
};

}  // namespace sitewalk::ai::retrieval
