#include "core/review/json_truth.hpp"

#include "core/review/json_pose.hpp"

namespace sitewalk::core::review {

using Json = nlohmann::ordered_json;

Json truthToJson(const FrameTruth& truth, int frame_index) {
    return {{"frame", frame_index},
            {"label", truth.label ? Json(toString(*truth.label)) : Json(nullptr)},
            {"hazards", truth.hazards},
            {"pose", truth.pose ? poseToJson(*truth.pose) : Json(nullptr)}};
}

std::optional<IndexedTruth> truthFromJson(const Json& entry, std::string& error) {
    if (!entry.is_object() || !entry.contains("frame") || !entry["frame"].is_number_integer()) {
        error = "an entry of \"frame_truth\" has no frame index";
        return std::nullopt;
    }
    IndexedTruth out;
    out.frame_index = entry["frame"].get<int>();
    const std::string where = "the ground truth of frame " + std::to_string(out.frame_index);
    if (entry.contains("label") && !entry["label"].is_null()) {
        if (entry["label"].is_string()) out.truth.label = safetyLabelFromString(entry["label"].get<std::string>());
        if (!out.truth.label) {
            error = where + " has a label that is not \"safe\" or \"unsafe\"";
            return std::nullopt;
        }
    }
    if (entry.contains("hazards") && !entry["hazards"].is_null()) {
        if (!entry["hazards"].is_array()) {
            error = where + " lists its hazards wrongly (\"hazards\" should be a list of text)";
            return std::nullopt;
        }
        for (const auto& h : entry["hazards"]) {
            if (!h.is_string()) {
                error = where + " lists its hazards wrongly (\"hazards\" should be a list of text)";
                return std::nullopt;
            }
            out.truth.hazards.push_back(h.get<std::string>());
        }
    }
    if (entry.contains("pose") && !entry["pose"].is_null()) {
        out.truth.pose = poseFromJson(entry["pose"]);
        if (!out.truth.pose) {
            error = where + " has a malformed pose";
            return std::nullopt;
        }
    }
    return out;
}

Json oldFrameTruthEntry(const Json& frame) {
    const Json label = frame.contains("gt_label") ? frame["gt_label"] : Json(nullptr);
    const Json hazards = frame.contains("gt_hazards") ? frame["gt_hazards"] : Json(nullptr);
    const bool no_hazards = hazards.is_null() || (hazards.is_array() && hazards.empty());
    if (label.is_null() && no_hazards) return nullptr;
    return {{"frame", frame.contains("index") ? frame["index"] : Json(nullptr)}, {"label", label}, {"hazards", hazards}};
}

}  // namespace sitewalk::core::review
