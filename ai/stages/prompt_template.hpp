#pragma once
// Versioned prompt templates from resources/prompts/<id>.v<N>.txt (format in the README
// there). Rendering replaces {{name}} in one pass: inserted text is never scanned again,
// so a caption containing "{{rules}}" stays literal.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sitewalk::ai::stages {

class PromptError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct RenderedPrompt {
    std::string system;
    std::string user;
};

struct PromptTemplate {
    std::string id;
    int version = 0;
    std::string stage;
    std::string system;   // before the "@@user" line
    std::string user;     // after it

    // Throws PromptError naming a placeholder that has no value.
    RenderedPrompt render(const std::map<std::string, std::string>& values) const;
    static PromptTemplate parse(std::string_view text, const std::string& origin);
};

// Text for a <data> block: cannot close the block early or open a new one.
std::string asData(std::string_view text);

class PromptLibrary {
public:
    // Every <id>.v<N>.txt in `dir`; throws PromptError if the folder has none.
    static PromptLibrary load(const std::filesystem::path& dir);
    static PromptLibrary loadDefault();   // core::dataPath("resources/prompts")

    // The newest version of `id`; throws PromptError if there is none.
    const PromptTemplate& get(const std::string& id) const;
    std::vector<std::string> ids() const;

private:
    std::map<std::string, PromptTemplate> newest_;
};

}  // namespace sitewalk::ai::stages
