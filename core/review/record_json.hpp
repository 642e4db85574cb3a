#pragma once
// Each inspection record in the JSON export (EXPORT_SCHEMA.md): the one mapping the export
// and the import both use, so a field is named, spelled and checked in one place. Records
// refer to each other by the file's own numbers (frame index, model call ref, finding
// number), never by row ids: toJson takes them from JsonRefs, fromJson turns them back
// into the new rows' ids with JsonIds. Vocabulary words are read with fromString; a word
// SiteWalk does not write is refused.
//
// fromJson throws JsonRecordError saying, in words for the user, what is wrong and where
// ("finding 2 has an unknown finding status ('maybe') ...").
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/store/records.hpp"

namespace sitewalk::core::review {

using Json = nlohmann::ordered_json;

class JsonRecordError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// How deep lists and objects may nest in a document SiteWalk reads. Its exports nest fewer
// than 10 levels; nlohmann copies, compares and dumps recursively, so 100 000 levels (a few
// hundred kB of "[") overflow the stack.
inline constexpr int kMaxJsonDepth = 64;
// True when `text` nests [ and { deeper than `limit` (ignoring those inside strings). A scan
// of the text before it is parsed; it does not check that the text is valid JSON.
bool nestsDeeperThan(std::string_view text, int limit);

// The reading rules every mapping follows: a missing or null field reads as empty ("", 0,
// no items); a field of the wrong type is a JsonRecordError.
std::string textField(const Json& j, const char* key);
// A whole number that fits an int (a larger one is an error, not cut down to one); `where`
// names the record for the message.
int intField(const Json& j, const char* key, const std::string& where, int fallback = 0);
const Json& listField(const Json& j, const char* key);

// Row id -> the file's number for it; null when the record is not in the file.
struct JsonRefs {
    std::map<Id, int> frame_index;
    std::map<Id, int> call_ref;
    std::map<Id, int> finding_number;
    std::optional<Id> report_id;  // the report the file holds

    Json frame(std::optional<Id> id) const;
    Json call(std::optional<Id> id) const;
    Json finding(Id id) const;
};

// The file's number -> the row the import made for it.
struct JsonIds {
    std::map<int, Id> frame_id;   // by index
    std::map<int, Id> call_id;    // by ref
    std::map<int, Id> finding_id; // by number
    std::optional<Id> report_id;

    // A frame index (null: none); an index the file does not hold is an error naming `where`,
    // the record that refers to it.
    std::optional<Id> frame(const Json& ref, const std::string& where) const;
    // j[key] as a model call ref (absent or null: none); a ref the file does not hold is an error.
    std::optional<Id> call(const Json& j, const char* key, const std::string& where) const;
};

// ---- the camera the frames were taken with (in the inspection's settings, key "camera") ----
// {"width", "height", "hfov_deg", "mount": pose as frames[].pose} (base <- camera).
Json toJson(const CameraModel& camera);
// The camera of a settings snapshot (InspectionInfo::settings_json); nullopt when it has none
// or it is not a camera (older inspections kept only width, height and field of view: the
// mount is then unknown and nullopt too).
std::optional<CameraModel> cameraFromSettings(const std::string& settings_json);

// ---- the inspection and its clauses ----
Json toJson(const InspectionInfo& info);
InspectionInfo inspectionFromJson(const Json& j);
Json toJson(const ClauseRecord& c);
ClauseRecord clauseFromJson(const Json& j);

// ---- model calls: {"ref", "frame", "stage", ...} ----
Json toJson(const ModelCallRecord& c, const JsonRefs& refs);
// `ref` is set to the call's number in the file.
ModelCallRecord callFromJson(const Json& j, const JsonIds& ids, int& ref);

// ---- a frame's own fields: {"index", "stamp_ns", "offset_s", "width", "height", "source", "pose"} ----
// offset_s (seconds since the first frame) is written to the millisecond.
Json toJson(const FrameRecord& f, double offset_s);
FrameRecord frameFromJson(const Json& j);
// The frame's image bytes ("image": {"media_type", "base64"}); empty when the file has none.
std::vector<std::uint8_t> frameImageFromJson(const Json& j);

// ---- what the stages made of a frame ----
// The frame an import is restoring: its new row, and its index in the file (for messages).
struct FrameRow {
    Id id = 0;
    int index = -1;
};
Json toJson(const CaptionRecord& c, const JsonRefs& refs);
CaptionRecord captionFromJson(const Json& j, FrameRow frame, const JsonIds& ids);
// uses_caption: the retrieval searched with the frame's caption in the file.
Json toJson(const RetrievalRecord& r, bool uses_caption);
RetrievalRecord retrievalFromJson(const Json& j, FrameRow frame, std::optional<Id> caption_id);
Json toJson(const RuleRecord& r);
Json toJson(const RuleSetRecord& rs, const JsonRefs& refs, bool uses_caption, bool uses_retrieval);
RuleSetRecord ruleSetFromJson(const Json& j, FrameRow frame, std::optional<Id> caption_id,
                              std::optional<Id> retrieval_id, const JsonIds& ids);
// cited_rule: the cited rule's position in the frame's rule list (null: none or not in the file).
Json toJson(const AssessmentRecord& a, const JsonRefs& refs, const Json& cited_rule, bool uses_rules);
// `rule_ids`: the stored rules of the frame's rule set, in file order (cited_rule indexes them).
AssessmentRecord assessmentFromJson(const Json& j, FrameRow frame, std::optional<Id> rule_set_id,
                                    const std::vector<Id>& rule_ids, const JsonIds& ids);
Json toJson(const FrameOverride& o);
FrameOverride overrideFromJson(const Json& j, FrameRow frame);
Json toJson(const FrameSkip& s);
FrameSkip skipFromJson(const Json& j, FrameRow frame);

// ---- the simulator's truth: the top-level "frame_truth" list (schema version 2) ----
//   {"frame": <frame index>, "label": "safe" | "unsafe" | null, "hazards": [<hazard id>...],
//    "pose": null | <pose as in frames[].pose>}
// Exports of schema version 1 kept the label and hazards in the frame record (frames[].gt_label,
// frames[].gt_hazards); oldFrameTruthEntry turns those into an entry of the new form.
Json toJson(const FrameTruth& truth, int frame_index);
// frame_id is resolved through `ids`; `frame_index` is set to the entry's frame.
FrameTruth truthFromJson(const Json& entry, const JsonIds& ids, int& frame_index);
// The entry a schema-1 frame record's gt_label / gt_hazards stand for, or null when they say
// nothing (no label, no hazards: the same rule the store's upgrade applies).
Json oldFrameTruthEntry(const Json& frame);

// ---- the report, its findings, the audit log ----
Json toJson(const ReportRecord& r, const JsonRefs& refs);
ReportRecord reportFromJson(const Json& j, const JsonIds& ids);
Json toJson(const FindingRecord& f, const JsonRefs& refs);
// `number` is set to the finding's number in the file.
FindingRecord findingFromJson(const Json& j, const JsonIds& ids, int& number);
Json toJson(const AuditEntry& e, const JsonRefs& refs);
AuditEntry auditFromJson(const Json& j, const JsonIds& ids);

}  // namespace sitewalk::core::review
