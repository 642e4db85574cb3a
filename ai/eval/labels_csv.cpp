#include "ai/eval/labels_csv.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace sitewalk::ai::eval {

static std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    std::string out(s.substr(b, e - b));
    if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
    return out;
}

static std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

static std::string baseName(std::string_view path) {
    const std::size_t slash = path.find_last_of("/\\");
    return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

std::optional<core::SafetyLabel> normalizeLabel(std::string_view label) {
    const std::string l = lower(trim(label));
    if (l == "unsafe" || l == "hazard" || l == "1" || l == "true" || l == "yes") return core::SafetyLabel::Unsafe;
    if (l == "safe" || l == "ok" || l == "0" || l == "false" || l == "no") return core::SafetyLabel::Safe;
    return std::nullopt;
}

std::optional<core::SafetyLabel> LabelsTable::lookup(int index, std::string_view image_path) const {
    if (auto it = by_index.find(index); it != by_index.end()) return it->second;
    if (auto it = by_file.find(baseName(image_path)); it != by_file.end()) return it->second;
    return std::nullopt;
}

LabelsTable parseLabelsCsv(std::string_view text) {
    LabelsTable table;
    std::istringstream in{std::string(text)};
    std::string line;
    int line_no = 0;
    bool header_seen = false;
    while (std::getline(in, line)) {
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        const char sep = t.find(',') != std::string::npos ? ',' : (t.find(';') != std::string::npos ? ';' : '\t');
        const std::size_t cut = t.find(sep);
        if (cut == std::string::npos)
            throw LabelsError("labels file line " + std::to_string(line_no) +
                              ": expected two columns 'frame,label' (e.g. '12,unsafe').");
        const std::string frame = trim(std::string_view(t).substr(0, cut));
        std::string rest = t.substr(cut + 1);
        if (const std::size_t more = rest.find(sep); more != std::string::npos) rest = rest.substr(0, more);
        const std::string label_text = trim(rest);
        if (!header_seen) {
            header_seen = true;
            if (!normalizeLabel(label_text)) continue;  // a header line such as "frame,label"
        }
        const auto label = normalizeLabel(label_text);
        if (!label)
            throw LabelsError("labels file line " + std::to_string(line_no) + ": label '" + label_text +
                              "' is not safe or unsafe.");
        if (frame.empty()) throw LabelsError("labels file line " + std::to_string(line_no) + ": the frame column is empty.");
        if (std::all_of(frame.begin(), frame.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
            table.by_index[std::stoi(frame)] = *label;
        else
            table.by_file[baseName(frame)] = *label;
    }
    return table;
}

LabelsTable loadLabelsCsv(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw LabelsError("Cannot read the labels file " + file.string() + ": check the path.");
    std::stringstream text;
    text << in.rdbuf();
    try {
        return parseLabelsCsv(text.str());
    } catch (const LabelsError& e) {
        throw LabelsError(file.string() + ": " + e.what());
    }
}

}  // namespace sitewalk::ai::eval
