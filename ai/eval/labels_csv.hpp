#pragma once
// A labels file for frames without simulator ground truth: CSV with a header line,
// two columns `frame,label`. `frame` is a 0-based frame index or an image file name
// (matched against the frame's image file name); `label` is safe|unsafe (also 0/1,
// ok/hazard, case-insensitive). Blank lines and lines starting with '#' are skipped.
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/store/records.hpp"

namespace sitewalk::ai::eval {

class LabelsError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LabelsTable {
    std::map<int, core::SafetyLabel> by_index;
    std::map<std::string, core::SafetyLabel> by_file;   // file name (no folder) -> label

    // The label of a frame, by index first, then by the file name of `image_path`.
    std::optional<core::SafetyLabel> lookup(int index, std::string_view image_path) const;
    bool empty() const { return by_index.empty() && by_file.empty(); }
};

// Throws LabelsError naming the line that is wrong.
LabelsTable parseLabelsCsv(std::string_view text);
LabelsTable loadLabelsCsv(const std::filesystem::path& file);

// "unsafe"/"hazard"/"1"/"true"/"yes" -> Unsafe, "safe"/"ok"/"0"/"false"/"no" -> Safe (any case),
// else nullopt.
std::optional<core::SafetyLabel> normalizeLabel(std::string_view label);

}  // namespace sitewalk::ai::eval
