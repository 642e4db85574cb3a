#include "core/review/record_json.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "core/review/inspection_snapshot.hpp"
#include "core/review/json_pose.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

[[noreturn]] void fail(const std::string& what) { throw JsonRecordError(what); }

std::string str(const Json& j, const char* key) { return textField(j, key); }

// `v` as a T when it is a whole number a T holds (get<int>() turns 2^32 into 0).
template <class T>
std::optional<T> whole(const Json& v) {
    using L = std::numeric_limits<T>;
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u <= static_cast<std::uint64_t>(L::max())) return static_cast<T>(u);
    } else if (v.is_number_integer()) {
        const auto i = v.get<std::int64_t>();
        if (i >= static_cast<std::int64_t>(L::min()) && i <= static_cast<std::int64_t>(L::max()))
            return static_cast<T>(i);
    } else if (v.is_number_float()) {
        const double d = v.get<double>(), limit = std::ldexp(1.0, L::digits);  // 2^31 for int
        if (std::isfinite(d) && d == std::floor(d) && d >= -limit && d < limit) return static_cast<T>(d);
    }
    return std::nullopt;
}

// A number field; `where` names the record for the message ("frame 3").
template <class T>
T num(const Json& j, const char* key, const std::string& where, T fallback = 0) {
    if (!j.contains(key) || j[key].is_null()) return fallback;
    const Json& v = j[key];
    const std::string field = where + "'s \"" + std::string(key) + "\"";
    if constexpr (std::is_same_v<T, bool>) {
        if (!v.is_boolean()) fail(field + " should be true or false");
        return v.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
        if (!v.is_number()) fail(field + " should be a number");
        if (const auto w = whole<T>(v)) return *w;
        fail(field + " is " + v.dump() + ", which is not a whole number from " + std::to_string(std::numeric_limits<T>::min()) +
             " to " + std::to_string(std::numeric_limits<T>::max()));
    } else {
        if (!v.is_number()) fail(field + " should be a number");
        return v.get<T>();
    }
}

const Json& arr(const Json& j, const char* key) { return listField(j, key); }

std::vector<std::string> strings(const Json& j, const char* key) {
    std::vector<std::string> out;
    for (const auto& v : arr(j, key)) {
        if (!v.is_string()) fail(std::string("\"") + key + "\" should hold text");
        out.push_back(v.get<std::string>());
    }
    return out;
}

Timestamp at(const Json& j, const char* key, const std::string& where) { return {num<std::int64_t>(j, key, where)}; }

// A vocabulary word (vocabulary.hpp); `where` names the record for the message.
template <VocabularyEnum E>
E word(const Json& j, const char* key, const std::string& where) {
    const std::string text = str(j, key);
    if (const auto v = fromString<E>(text)) return *v;
    fail(where + " has an unknown " + Vocabulary<E>::what + " ('" + text + "'; SiteWalk writes " + spellings<E>() + ")");
}

// The same where "" (or null) means none.
template <VocabularyEnum E>
std::optional<E> optWord(const Json& j, const char* key, const std::string& where) {
    if (str(j, key).empty()) return std::nullopt;
    return word<E>(j, key, where);
}

// JSON embedded as text in a record (settings, call options): parsed when it parses (and
// nests no deeper than an import accepts, so that the export can be imported again).
Json parsedOrText(const std::string& text) {
    if (nestsDeeperThan(text, kMaxJsonDepth - 8)) return Json(text);
    Json j = Json::parse(text, nullptr, false);
    return j.is_discarded() ? Json(text) : j;
}
std::string jsonText(const Json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

Json optionalNs(const std::optional<Timestamp>& t) { return t ? Json(t->ns) : Json(nullptr); }

// Numbers in a list of `n` ("box", "position"): an error when it is not such a list.
std::vector<double> numbers(const Json& a, std::size_t n, const std::string& wrong) {
    if (!a.is_array() || a.size() != n) fail(wrong);
    std::vector<double> v;
    for (const auto& x : a) {
        if (!x.is_number()) fail(wrong);
        v.push_back(x.get<double>());
        if (!std::isfinite(v.back())) fail(wrong);
    }
    return v;
}

Json vec3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json boxJson(const std::optional<ImageBox>& b) {
    return b ? Json::array({b->x0, b->y0, b->x1, b->y1}) : Json(nullptr);
}

// A box that is not a box inside the image is an error: the file was changed by hand.
std::optional<ImageBox> boxFromJson(const Json& j, const char* key, const std::string& where) {
    if (!j.contains(key) || j[key].is_null()) return std::nullopt;
    const auto v = numbers(j[key], 4, where + " has a box that is not four numbers [x0, y0, x1, y1]");
    std::string why;
    auto box = ImageBox::checked(v[0], v[1], v[2], v[3], &why);
    if (!box) fail(where + " has a box that is not inside the image (" + why + ")");
    return box;
}

Json placeJson(const std::optional<HazardPlace>& p) {
    if (!p) return nullptr;
    return {{"kind", toString(p->kind)}, {"position", vec3(p->position)}, {"bearing", vec3(p->bearing)},
            {"uncertainty_m", p->uncertainty_m}};
}

std::optional<HazardPlace> placeFromJson(const Json& j, const std::string& where) {
    if (!j.contains("place") || j["place"].is_null()) return std::nullopt;
    const Json& p = j["place"];
    if (!p.is_object()) fail(where + " has a place that is not an object");
    HazardPlace out;
    out.kind = word<PlacementKind>(p, "kind", where);
    const auto pos = numbers(p.value("position", Json()), 3, where + " has a place whose position is not three numbers");
    const auto dir = numbers(p.value("bearing", Json()), 3, where + " has a place whose bearing is not three numbers");
    out.position = {pos[0], pos[1], pos[2]};
    out.bearing = Eigen::Vector3d(dir[0], dir[1], dir[2]);
    if (out.bearing.norm() < 1e-9) fail(where + " has a place with no bearing");
    out.bearing.normalize();
    out.uncertainty_m = num<double>(p, "uncertainty_m", where);
    if (!std::isfinite(out.uncertainty_m) || out.uncertainty_m < 0) fail(where + " has a place with a wrong uncertainty");
    return out;
}

std::string frameWhere(FrameRow frame, const char* what) { return "the " + std::string(what) + " of frame " + std::to_string(frame.index); }

template <class Map>
Json lookup(const Map& m, std::optional<Id> id) {
    if (!id) return nullptr;
    auto it = m.find(*id);
    return it == m.end() ? Json(nullptr) : Json(it->second);
}

}  // namespace

bool nestsDeeperThan(std::string_view text, int limit) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) return true;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

std::string textField(const Json& j, const char* key) {
    if (!j.contains(key) || j[key].is_null()) return {};
    if (!j[key].is_string()) fail(std::string("\"") + key + "\" should be text");
    return j[key].get<std::string>();
}

int intField(const Json& j, const char* key, const std::string& where, int fallback) {
    return num<int>(j, key, where, fallback);
}

const Json& listField(const Json& j, const char* key) {
    static const Json empty = Json::array();
    if (!j.contains(key) || j[key].is_null()) return empty;
    if (!j[key].is_array()) fail(std::string("\"") + key + "\" should be a list");
    return j[key];
}

Json JsonRefs::frame(std::optional<Id> id) const { return lookup(frame_index, id); }
Json JsonRefs::call(std::optional<Id> id) const { return lookup(call_ref, id); }
Json JsonRefs::finding(Id id) const { return lookup(finding_number, id); }

std::optional<Id> JsonIds::frame(const Json& ref, const std::string& where) const {
    if (!ref.is_number_integer()) return std::nullopt;
    const auto index = whole<int>(ref);
    const auto it = index ? frame_id.find(*index) : frame_id.end();
    if (it == frame_id.end()) fail(where + " refers to frame " + ref.dump() + ", which the file does not hold");
    return it->second;
}

std::optional<Id> JsonIds::call(const Json& j, const char* key, const std::string& where) const {
    if (!j.contains(key) || !j[key].is_number_integer()) return std::nullopt;
    const auto ref = whole<int>(j[key]);
    const auto it = ref ? call_id.find(*ref) : call_id.end();
    if (it == call_id.end()) fail(where + " refers to model call " + j[key].dump() + ", which the file does not hold");
    return it->second;
}

// ---- the inspection and its clauses ----

Json toJson(const CameraModel& camera) {
    return {{"width", camera.width}, {"height", camera.height}, {"hfov_deg", camera.hfov_deg},
            {"mount", poseToJson(camera.base_T_camera)}};
}

std::optional<CameraModel> cameraFromSettings(const std::string& settings_json) {
    const Json settings = Json::parse(settings_json, nullptr, false);
    if (!settings.is_object() || !settings.contains("camera") || !settings["camera"].is_object()) return std::nullopt;
    const Json& c = settings["camera"];
    if (!c.contains("mount")) return std::nullopt;
    const auto mount = poseFromJson(c["mount"]);
    if (!mount) return std::nullopt;
    CameraModel camera;
    camera.base_T_camera = *mount;
    const Json w = c.value("width", Json()), h = c.value("height", Json()), f = c.value("hfov_deg", Json());
    if (!w.is_number_integer() || !h.is_number_integer() || !f.is_number()) return std::nullopt;
    camera.width = w.get<int>();
    camera.height = h.get<int>();
    camera.hfov_deg = f.get<double>();
    if (camera.width <= 0 || camera.height <= 0 || camera.width > 100000 || camera.height > 100000 ||
        !(camera.hfov_deg > 1 && camera.hfov_deg < 179))
        return std::nullopt;
    return camera;
}

Json toJson(const InspectionInfo& info) {
    return {{"uuid", info.uuid},
            {"site", info.site},
            {"source_kind", toString(info.source_kind)},
            {"source", info.source},
            {"robot", info.robot},
            {"inspector", info.inspector},
            {"started_at_ns", info.started_at.ns},
            {"started_at", isoTime(info.started_at)},
            {"ended_at_ns", optionalNs(info.ended_at)},
            {"settings", parsedOrText(info.settings_json)}};
}

InspectionInfo inspectionFromJson(const Json& j) {
    InspectionInfo info;
    info.uuid = str(j, "uuid");
    info.site = str(j, "site");
    info.source_kind = word<SourceKind>(j, "source_kind", "the inspection");
    info.source = str(j, "source");
    info.robot = str(j, "robot");
    info.inspector = str(j, "inspector");
    info.started_at = at(j, "started_at_ns", "the inspection");
    if (j.contains("ended_at_ns") && j["ended_at_ns"].is_number_integer())
        info.ended_at = Timestamp{num<std::int64_t>(j, "ended_at_ns", "the inspection")};
    info.settings_json = j.contains("settings") ? jsonText(j["settings"]) : "{}";
    return info;
}

Json toJson(const ClauseRecord& c) {
    return {{"clause_id", c.clause_id}, {"section", c.section}, {"title", c.title}, {"text", c.text}};
}

ClauseRecord clauseFromJson(const Json& j) {
    return {str(j, "clause_id"), str(j, "section"), str(j, "title"), str(j, "text")};
}

// ---- model calls ----

Json toJson(const ModelCallRecord& c, const JsonRefs& refs) {
    return {{"ref", refs.call(c.id)},
            {"frame", refs.frame(c.frame_id)},
            {"stage", toString(c.stage)},
            {"model", c.model},
            {"model_digest", c.model_digest},
            {"template_id", c.template_id},
            {"template_version", c.template_version},
            {"prompt_hash", c.prompt_hash},
            {"options", parsedOrText(c.options_json)},
            {"started_at_ns", c.started_at.ns},
            {"duration_ms", c.duration_ms},
            {"load_ms", c.load_ms},
            {"prompt_tokens", c.prompt_tokens},
            {"eval_tokens", c.eval_tokens},
            {"raw_reply", c.raw_reply},
            {"thinking", c.thinking},
            {"error", c.error}};
}

ModelCallRecord callFromJson(const Json& j, const JsonIds& ids, int& ref) {
    ref = num<int>(j, "ref", "a model call");
    const std::string where = "model call " + std::to_string(ref);
    ModelCallRecord m;
    m.frame_id = j.contains("frame") ? ids.frame(j["frame"], where) : std::nullopt;
    m.stage = word<ModelStage>(j, "stage", where);
    m.model = str(j, "model");
    m.model_digest = str(j, "model_digest");
    m.template_id = str(j, "template_id");
    m.template_version = num<int>(j, "template_version", where);
    m.prompt_hash = str(j, "prompt_hash");
    m.options_json = j.contains("options") ? jsonText(j["options"]) : "{}";
    m.started_at = at(j, "started_at_ns", where);
    m.duration_ms = num<double>(j, "duration_ms", where);
    m.load_ms = num<double>(j, "load_ms", where);
    m.prompt_tokens = num<int>(j, "prompt_tokens", where);
    m.eval_tokens = num<int>(j, "eval_tokens", where);
    m.raw_reply = str(j, "raw_reply");
    m.thinking = str(j, "thinking");
    m.error = str(j, "error");
    return m;
}

// ---- frames ----

Json toJson(const FrameRecord& f, double offset_s) {
    return {{"index", f.index},
            {"stamp_ns", f.stamp.ns},
            {"offset_s", std::round(offset_s * 1000.0) / 1000.0},
            {"width", f.width},
            {"height", f.height},
            {"source", f.source},
            {"pose", f.pose ? poseToJson(*f.pose) : Json(nullptr)}};
}

FrameRecord frameFromJson(const Json& j) {
    FrameRecord f;
    f.index = num<int>(j, "index", "a frame", -1);
    if (f.index < 0) fail("a frame has no index");
    const std::string where = "frame " + std::to_string(f.index);
    f.stamp = at(j, "stamp_ns", where);
    f.width = num<int>(j, "width", where);
    f.height = num<int>(j, "height", where);
    f.source = str(j, "source");
    if (j.contains("pose") && !j["pose"].is_null()) {
        f.pose = poseFromJson(j["pose"]);
        if (!f.pose) fail("frame " + std::to_string(f.index) + " has a malformed pose");
    }
    return f;
}

std::vector<std::uint8_t> frameImageFromJson(const Json& j) {
    std::vector<std::uint8_t> image;
    if (j.contains("image") && j["image"].is_object() && !base64Decode(str(j["image"], "base64"), image))
        fail("the image of frame " + std::to_string(num<int>(j, "index", "a frame", -1)) + " is not valid base64");
    return image;
}

// ---- what the stages made of a frame ----

Json toJson(const CaptionRecord& c, const JsonRefs& refs) {
    return {{"text", c.text}, {"model_call", refs.call(c.model_call_id)}};
}

CaptionRecord captionFromJson(const Json& j, FrameRow frame, const JsonIds& ids) {
    return {0, frame.id, str(j, "text"), ids.call(j, "model_call", frameWhere(frame, "caption"))};
}

Json toJson(const RetrievalRecord& r, bool uses_caption) {
    Json clauses = Json::array();
    for (const auto& c : r.clauses) clauses.push_back({{"clause_id", c.clause_id}, {"score", c.score}});
    return {{"query", r.query}, {"mode", toString(r.mode)}, {"uses_caption", uses_caption}, {"clauses", std::move(clauses)}};
}

RetrievalRecord retrievalFromJson(const Json& j, FrameRow frame, std::optional<Id> caption_id) {
    RetrievalRecord r;
    r.frame_id = frame.id;
    const std::string where = frameWhere(frame, "retrieval");
    if (num<bool>(j, "uses_caption", where, false)) r.caption_id = caption_id;
    r.query = str(j, "query");
    r.mode = word<RetrievalMode>(j, "mode", where);
    for (const auto& c : arr(j, "clauses"))
        r.clauses.push_back({str(c, "clause_id"), num<double>(c, "score", "a clause of " + where)});
    return r;
}

Json toJson(const RuleRecord& r) {
    return {{"kind", toString(r.kind)},
            {"position", r.position},
            {"principle", r.principle},
            {"criterion", r.criterion},
            {"clause_ids", r.clause_ids},
            {"flags", r.flags}};
}

Json toJson(const RuleSetRecord& rs, const JsonRefs& refs, bool uses_caption, bool uses_retrieval) {
    Json rules = Json::array();
    for (const auto& r : rs.rules) rules.push_back(toJson(r));
    return {{"uses_caption", uses_caption},
            {"uses_retrieval", uses_retrieval},
            {"model_call", refs.call(rs.model_call_id)},
            {"rules", std::move(rules)}};
}

RuleSetRecord ruleSetFromJson(const Json& j, FrameRow frame, std::optional<Id> caption_id,
                              std::optional<Id> retrieval_id, const JsonIds& ids) {
    RuleSetRecord rs;
    rs.frame_id = frame.id;
    const std::string where = frameWhere(frame, "rules");
    if (num<bool>(j, "uses_caption", where, false)) rs.caption_id = caption_id;
    if (num<bool>(j, "uses_retrieval", where, false)) rs.retrieval_id = retrieval_id;
    rs.model_call_id = ids.call(j, "model_call", frameWhere(frame, "rule set"));
    for (const auto& r : arr(j, "rules"))
        rs.rules.push_back({0, word<SafetyLabel>(r, "kind", "a rule of " + where),
                            num<int>(r, "position", "a rule of " + where), str(r, "principle"), str(r, "criterion"),
                            strings(r, "clause_ids"), str(r, "flags")});
    return rs;
}

Json toJson(const AssessmentRecord& a, const JsonRefs& refs, const Json& cited_rule, bool uses_rules) {
    return {{"status", toString(a.status)},
            {"severity", a.severity},
            {"label", toString(a.label)},
            {"reason", a.reason},
            {"category", toString(a.category)},
            {"cited_rule", cited_rule},
            {"uses_rules", uses_rules},
            {"model_call", refs.call(a.model_call_id)},
            {"box", boxJson(a.box)},
            {"place", placeJson(a.place)}};
}

AssessmentRecord assessmentFromJson(const Json& j, FrameRow frame, std::optional<Id> rule_set_id,
                                    const std::vector<Id>& rule_ids, const JsonIds& ids) {
    const std::string where = frameWhere(frame, "assessment");
    AssessmentRecord a;
    a.frame_id = frame.id;
    if (num<bool>(j, "uses_rules", where, false)) a.rule_set_id = rule_set_id;
    a.status = word<AssessmentStatus>(j, "status", where);
    a.severity = num<int>(j, "severity", where);
    a.label = optWord<SafetyLabel>(j, "label", where);
    a.reason = str(j, "reason");
    a.category = optWord<HazardCategory>(j, "category", where);
    a.model_call_id = ids.call(j, "model_call", where);
    if (j.contains("cited_rule") && j["cited_rule"].is_number_integer()) {
        const auto k = j["cited_rule"].get<std::size_t>();
        if (k >= rule_ids.size()) fail("an assessment cites a rule its frame does not have");
        a.cited_rule_id = rule_ids[k];
    }
    a.box = boxFromJson(j, "box", where);
    a.place = placeFromJson(j, where);
    return a;
}

Json toJson(const FrameOverride& o) {
    return {{"label", toString(o.label)}, {"reason", o.reason}, {"who", o.who}, {"at_ns", o.at.ns}};
}

FrameOverride overrideFromJson(const Json& j, FrameRow frame) {
    const std::string where = frameWhere(frame, "override");
    return {frame.id, word<SafetyLabel>(j, "label", where), str(j, "reason"), str(j, "who"), at(j, "at_ns", where)};
}

Json toJson(const FrameSkip& s) { return {{"reason", s.reason}, {"at_ns", s.at.ns}}; }

FrameSkip skipFromJson(const Json& j, FrameRow frame) {
    return {frame.id, str(j, "reason"), at(j, "at_ns", frameWhere(frame, "skip"))};
}

// ---- the simulator's truth ----

Json toJson(const FrameTruth& truth, int frame_index) {
    return {{"frame", frame_index},
            {"label", truth.label ? Json(toString(*truth.label)) : Json(nullptr)},
            {"hazards", truth.hazards},
            {"pose", truth.pose ? poseToJson(*truth.pose) : Json(nullptr)},
            {"views", [&] {
                 Json views = Json::array();
                 for (const auto& v : truth.views)
                     views.push_back({{"hazard", v.hazard_id}, {"box", boxJson(v.box)},
                                      {"position", v.position ? vec3(*v.position) : Json(nullptr)}});
                 return views;
             }()}};
}

FrameTruth truthFromJson(const Json& entry, const JsonIds& ids, int& frame_index) {
    if (!entry.is_object() || !entry.contains("frame") || !entry["frame"].is_number_integer())
        fail("an entry of \"frame_truth\" has no frame index");
    FrameTruth out;
    out.frame_id = ids.frame(entry["frame"], "an entry of \"frame_truth\"").value_or(0);
    frame_index = *whole<int>(entry["frame"]);  // ids.frame found it, so it is an int
    const std::string where = "the ground truth of frame " + std::to_string(frame_index);
    if (entry.contains("label") && !entry["label"].is_null()) {
        if (entry["label"].is_string()) out.label = fromString<SafetyLabel>(entry["label"].get<std::string>());
        if (!out.label) fail(where + " has a label that is not " + spellings<SafetyLabel>());
    }
    if (entry.contains("hazards") && !entry["hazards"].is_null()) {
        const std::string wrong = where + " lists its hazards wrongly (\"hazards\" should be a list of text)";
        if (!entry["hazards"].is_array()) fail(wrong);
        for (const auto& h : entry["hazards"]) {
            if (!h.is_string()) fail(wrong);
            out.hazards.push_back(h.get<std::string>());
        }
    }
    if (entry.contains("pose") && !entry["pose"].is_null()) {
        out.pose = poseFromJson(entry["pose"]);
        if (!out.pose) fail(where + " has a malformed pose");
    }
    for (const auto& v : arr(entry, "views")) {
        if (!v.is_object()) fail(where + " lists a hazard view that is not an object");
        TrueHazardView view;
        view.hazard_id = str(v, "hazard");
        view.box = boxFromJson(v, "box", where);
        if (v.contains("position") && !v["position"].is_null()) {
            const auto p = numbers(v["position"], 3, where + " has a hazard position that is not three numbers");
            view.position = Eigen::Vector3d(p[0], p[1], p[2]);
        }
        out.views.push_back(std::move(view));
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

// ---- the report, its findings, the audit log ----

Json toJson(const ReportRecord& r, const JsonRefs& refs) {
    return {{"format", toString(r.format)},
            {"rendered_text", r.rendered_text},
            {"model_call", refs.call(r.model_call_id)},
            {"created_at_ns", r.created_at.ns}};
}

ReportRecord reportFromJson(const Json& j, const JsonIds& ids) {
    return {0, word<ReportFormat>(j, "format", "the report"), str(j, "rendered_text"),
            ids.call(j, "model_call", "the report"), at(j, "created_at_ns", "the report")};
}

Json toJson(const FindingRecord& f, const JsonRefs& refs) {
    Json frames = Json::array();
    for (Id id : f.frame_ids)
        if (const Json index = refs.frame(id); !index.is_null()) frames.push_back(index);
    const Json number = refs.finding(f.id);
    return {{"number", number},
            {"label", number.is_number() ? Json(findingLabel(number.get<int>())) : Json(nullptr)},
            {"status", toString(f.status)},
            {"title", f.title},
            {"text", f.text},
            {"severity", f.severity},
            {"category", f.category},
            {"corrective_action", f.corrective_action},
            {"responsible", f.responsible},
            {"due_date", f.due_date},
            {"notes", f.notes},
            {"origin", toString(f.origin)},
            {"locked", f.locked},
            {"in_report", refs.report_id && f.report_id == refs.report_id},
            {"frames", std::move(frames)},
            {"clause_ids", f.clause_ids},
            {"flags", f.flags},
            {"place", placeJson(f.place)}};
}

FindingRecord findingFromJson(const Json& j, const JsonIds& ids, int& number) {
    number = num<int>(j, "number", "a finding");
    const std::string where = "finding " + std::to_string(number);
    FindingRecord f;
    if (num<bool>(j, "in_report", where, false)) f.report_id = ids.report_id;
    f.status = word<FindingStatus>(j, "status", where);
    f.title = str(j, "title");
    f.text = str(j, "text");
    f.severity = num<int>(j, "severity", where);
    f.category = str(j, "category");
    f.corrective_action = str(j, "corrective_action");
    f.responsible = str(j, "responsible");
    f.due_date = str(j, "due_date");
    f.notes = str(j, "notes");  // absent before export version 2's notes: ""
    f.origin = word<FindingOrigin>(j, "origin", where);
    f.locked = num<bool>(j, "locked", where, false);
    for (const auto& r : arr(j, "frames"))
        if (auto id = ids.frame(r, where)) f.frame_ids.push_back(*id);
    f.clause_ids = strings(j, "clause_ids");
    f.flags = str(j, "flags");
    f.place = placeFromJson(j, where);
    return f;
}

Json toJson(const AuditEntry& e, const JsonRefs& refs) {
    Json ref = e.entity_id;
    if (e.entity == AuditEntity::Finding) ref = refs.finding(e.entity_id);
    else if (e.entity == AuditEntity::Frame) ref = refs.frame(e.entity_id);
    return {{"entity", toString(e.entity)},
            {"ref", ref},
            {"field", e.field},
            {"old", e.old_value},
            {"new", e.new_value},
            {"who", e.who},
            {"at_ns", e.at.ns},
            {"at", isoTime(e.at)}};
}

AuditEntry auditFromJson(const Json& j, const JsonIds& ids) {
    AuditEntry a;
    const std::string where = "an entry of the audit log";
    a.entity = word<AuditEntity>(j, "entity", where);
    a.field = str(j, "field");
    a.old_value = str(j, "old");
    a.new_value = str(j, "new");
    a.who = str(j, "who");
    a.at = at(j, "at_ns", where);
    const Json ref = j.contains("ref") ? j["ref"] : Json(nullptr);
    if (ref.is_number_integer()) {
        // A finding or frame the file does not hold (deleted since) keeps no reference.
        auto find = [&](const std::map<int, Id>& m) {
            const auto number = whole<int>(ref);
            const auto it = number ? m.find(*number) : m.end();
            return it == m.end() ? Id{0} : it->second;
        };
        if (a.entity == AuditEntity::Finding) a.entity_id = find(ids.finding_id);
        else if (a.entity == AuditEntity::Frame) a.entity_id = find(ids.frame_id);
        else a.entity_id = num<Id>(j, "ref", where);
    }
    return a;
}

}  // namespace sitewalk::core::review
