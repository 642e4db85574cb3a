#include "ai/stages/prompt_template.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "core/types/data_paths.hpp"

namespace sitewalk::ai::stages {

static std::string trim(std::string s) {
    const auto b = s.find_first_not_of(" \t\r\n");
    const auto e = s.find_last_not_of(" \t\r\n");
    return b == std::string::npos ? std::string{} : s.substr(b, e - b + 1);
}

static std::string fill(const std::string& text, const std::map<std::string, std::string>& values,
                        const std::string& id) {
    std::string out;
    out.reserve(text.size() * 2);
    std::size_t pos = 0;
    while (true) {
        const auto open = text.find("{{", pos);
        if (open == std::string::npos) break;
        const auto close = text.find("}}", open + 2);
        if (close == std::string::npos) break;
        const std::string name = text.substr(open + 2, close - open - 2);
        const auto it = values.find(name);
        if (it == values.end()) throw PromptError("prompt template " + id + " needs a value for {{" + name + "}}");
        out.append(text, pos, open - pos);
        out += it->second;
        pos = close + 2;
    }
    out.append(text, pos, std::string::npos);
    return out;
}

RenderedPrompt PromptTemplate::render(const std::map<std::string, std::string>& values) const {
    return {trim(fill(system, values, id)), trim(fill(user, values, id))};
}

PromptTemplate PromptTemplate::parse(std::string_view text, const std::string& origin) {
    PromptTemplate t;
    std::istringstream in{std::string(text)};
    std::string line;
    bool header = true, in_user = false;
    while (std::getline(in, line)) {
        if (header) {
            if (trim(line) == "---") { header = false; continue; }
            const auto colon = line.find(':');
            if (colon == std::string::npos) continue;
            const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
            if (key == "id") t.id = value;
            else if (key == "version") t.version = std::atoi(value.c_str());
            else if (key == "stage") t.stage = value;
            continue;
        }
        if (trim(line) == "@@user") { in_user = true; continue; }
        (in_user ? t.user : t.system) += line + "\n";
    }
    if (header || t.id.empty() || t.version <= 0)
        throw PromptError("prompt template " + origin + " has no 'id', 'version' and '---' header");
    return t;
}

std::string asData(std::string_view text) {
    std::string out(text);
    // Break any tag that could end or start a data block inside the inserted text, in any
    // case ("</DATA>", "<Data"): a space after the '<'.
    std::string lower(out);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    std::string fenced;
    fenced.reserve(out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        fenced += out[i];
        if (out[i] == '<' && (lower.compare(i + 1, 4, "data") == 0 || lower.compare(i + 1, 5, "/data") == 0)) fenced += ' ';
    }
    return fenced;
}

PromptLibrary PromptLibrary::load(const std::filesystem::path& dir) {
    PromptLibrary lib;
    static const std::regex name_re(R"(([a-z0-9_]+)\.v([0-9]+)\.txt)");
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        std::smatch m;
        const std::string name = entry.path().filename().string();
        if (!std::regex_match(name, m, name_re)) continue;
        std::ifstream f(entry.path(), std::ios::binary);
        std::stringstream ss;
        ss << f.rdbuf();
        PromptTemplate t = PromptTemplate::parse(ss.str(), name);
        if (t.id != m[1].str() || t.version != std::stoi(m[2].str()))
            throw PromptError("prompt template " + name + " says id " + t.id + " v" + std::to_string(t.version));
        auto it = lib.newest_.find(t.id);
        if (it == lib.newest_.end() || it->second.version < t.version) lib.newest_[t.id] = std::move(t);
    }
    if (lib.newest_.empty())
        throw PromptError("no prompt templates found in " + dir.string() +
                          "; reinstall SiteWalk or set SITEWALK_DATA_DIR to the folder holding resources/");
    return lib;
}

PromptLibrary PromptLibrary::loadDefault() { return load(core::dataPath("resources/prompts")); }

const PromptTemplate& PromptLibrary::get(const std::string& id) const {
    const auto it = newest_.find(id);
    if (it == newest_.end()) throw PromptError("no prompt template named " + id);
    return it->second;
}

std::vector<std::string> PromptLibrary::ids() const {
    std::vector<std::string> out;
    for (const auto& [id, t] : newest_) out.push_back(id);
    return out;
}

}  // namespace sitewalk::ai::stages
