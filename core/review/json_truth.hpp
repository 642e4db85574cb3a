#pragma once
// The simulator's truth about a frame in the JSON export: the one mapping the export and the
// import both use. It is written apart from the frame records, as the top-level array
// "frame_truth" (schema version 2), one entry per frame that has a truth row, in frame order:
//   {"frame": <frame index>, "label": "safe" | "unsafe" | null, "hazards": [<hazard id>...],
//    "pose": null | <pose as in frames[].pose>}
// Exports of schema version 1 kept the label and hazards in the frame record (frames[].gt_label,
// frames[].gt_hazards); oldFrameTruthEntry turns those into an entry of the new form.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/store/records.hpp"

namespace sitewalk::core::review {

struct IndexedTruth {
    int frame_index = -1;
    FrameTruth truth;  // frame_id is left 0: the importer knows the new id
};

nlohmann::ordered_json truthToJson(const FrameTruth& truth, int frame_index);
// nullopt when the entry is malformed; `error` then says what is wrong, in words for the user.
std::optional<IndexedTruth> truthFromJson(const nlohmann::ordered_json& entry, std::string& error);
// The entry a schema-1 frame record's gt_label / gt_hazards stand for, or null when they say
// nothing (no label, no hazards: the same rule the store's upgrade applies).
nlohmann::ordered_json oldFrameTruthEntry(const nlohmann::ordered_json& frame);

}  // namespace sitewalk::core::review
