#include "core/review/json_import.hpp"

#include <map>
#include <nlohmann/json.hpp>

#include "core/review/json_export.hpp"
#include "core/review/json_pose.hpp"
#include "core/review/json_truth.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& what) {
    throw ImportError("This file is not a SiteWalk inspection export we can read: " + what + ".");
}

std::string str(const Json& j, const char* key) {
    if (!j.contains(key) || j[key].is_null()) return {};
    if (!j[key].is_string()) fail(std::string("\"") + key + "\" should be text");
    return j[key].get<std::string>();
}

template <class T>
T num(const Json& j, const char* key, T fallback = 0) {
    if (!j.contains(key) || j[key].is_null()) return fallback;
    if (!j[key].is_number() && !j[key].is_boolean()) fail(std::string("\"") + key + "\" should be a number");
    return j[key].get<T>();
}

const Json& arr(const Json& j, const char* key) {
    static const Json empty = Json::array();
    if (!j.contains(key) || j[key].is_null()) return empty;
    if (!j[key].is_array()) fail(std::string("\"") + key + "\" should be a list");
    return j[key];
}

bool has(const Json& j, const char* key) { return j.contains(key) && j[key].is_object(); }

std::string jsonText(const Json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

std::vector<std::string> strings(const Json& j, const char* key) {
    std::vector<std::string> out;
    for (const auto& v : arr(j, key)) {
        if (!v.is_string()) fail(std::string("\"") + key + "\" should hold text");
        out.push_back(v.get<std::string>());
    }
    return out;
}

// Writes everything the document holds into `store` (inside one transaction).
void restore(InspectionStore& store, const Json& root, const ProgressFn& progress) {
    for (const auto& c : arr(root, "clauses"))
        store.upsertClause({str(c, "clause_id"), str(c, "section"), str(c, "title"), str(c, "text")});

    std::map<int, Id> frame_id;  // index -> new id
    const auto& frames = arr(root, "frames");
    int done = 0;
    for (const auto& jf : frames) {
        FrameRecord f;
        f.index = num<int>(jf, "index", -1);
        if (f.index < 0) fail("a frame has no index");
        if (frame_id.count(f.index)) fail("frame " + std::to_string(f.index) + " appears twice");
        f.stamp = {num<std::int64_t>(jf, "stamp_ns")};
        f.width = num<int>(jf, "width");
        f.height = num<int>(jf, "height");
        f.source = str(jf, "source");
        if (jf.contains("pose") && !jf["pose"].is_null()) {
            f.pose = poseFromJson(jf["pose"]);
            if (!f.pose) fail("frame " + std::to_string(f.index) + " has a malformed pose");
        }
        std::vector<std::uint8_t> image;
        if (has(jf, "image") && !base64Decode(str(jf["image"], "base64"), image))
            fail("the image of frame " + std::to_string(f.index) + " is not valid base64");
        frame_id[f.index] = image.empty() ? store.addFrameRecord(f) : store.addFrame(f, image, "jpg");
        if (progress && !progress(++done, static_cast<int>(frames.size()) + 1))
            throw ImportError("The import was cancelled.");
    }
    auto frameRef = [&](const Json& j) -> std::optional<Id> {
        if (!j.is_number_integer()) return std::nullopt;
        auto it = frame_id.find(j.get<int>());
        if (it == frame_id.end()) fail("a reference to frame " + j.dump() + ", which the file does not hold");
        return it->second;
    };

    // The simulator's truth: the "frame_truth" list, or in exports of schema version 1 the
    // frames' own gt_label / gt_hazards (a file holding both: the list wins).
    std::map<int, FrameTruth> truths;  // frame index -> truth
    auto addTruth = [&](const Json& entry) {
        std::string error;
        auto t = truthFromJson(entry, error);
        if (!t) fail(error);
        t->truth.frame_id = frameRef(entry["frame"]).value_or(0);
        truths[t->frame_index] = std::move(t->truth);
    };
    for (const auto& jf : frames)
        if (const Json old = oldFrameTruthEntry(jf); !old.is_null()) addTruth(old);
    for (const auto& entry : arr(root, "frame_truth")) addTruth(entry);
    for (const auto& kv : truths) store.setFrameTruth(kv.second);

    std::map<int, Id> call_id;
    for (const auto& c : arr(root, "model_calls")) {
        ModelCallRecord m;
        m.frame_id = c.contains("frame") ? frameRef(c["frame"]) : std::nullopt;
        m.stage = str(c, "stage");
        m.model = str(c, "model");
        m.model_digest = str(c, "model_digest");
        m.template_id = str(c, "template_id");
        m.template_version = num<int>(c, "template_version");
        m.prompt_hash = str(c, "prompt_hash");
        m.options_json = c.contains("options") ? jsonText(c["options"]) : "{}";
        m.started_at = {num<std::int64_t>(c, "started_at_ns")};
        m.duration_ms = num<double>(c, "duration_ms");
        m.load_ms = num<double>(c, "load_ms");
        m.prompt_tokens = num<int>(c, "prompt_tokens");
        m.eval_tokens = num<int>(c, "eval_tokens");
        m.raw_reply = str(c, "raw_reply");
        m.thinking = str(c, "thinking");
        m.error = str(c, "error");
        call_id[num<int>(c, "ref")] = store.addModelCall(m);
    }
    auto callRef = [&](const Json& j, const char* key) -> std::optional<Id> {
        if (!j.contains(key) || !j[key].is_number_integer()) return std::nullopt;
        auto it = call_id.find(j[key].get<int>());
        if (it == call_id.end()) fail("a reference to model call " + j[key].dump() + ", which the file does not hold");
        return it->second;
    };

    for (const auto& jf : frames) {
        const Id fid = frame_id.at(num<int>(jf, "index"));
        std::optional<Id> caption_id, retrieval_id, rule_set_id;
        if (has(jf, "caption"))
            caption_id = store.addCaption({0, fid, str(jf["caption"], "text"), callRef(jf["caption"], "model_call")});
        if (has(jf, "retrieval")) {
            const auto& jr = jf["retrieval"];
            RetrievalRecord r;
            r.frame_id = fid;
            if (num<bool>(jr, "uses_caption", false)) r.caption_id = caption_id;
            r.query = str(jr, "query");
            r.mode = str(jr, "mode");
            for (const auto& c : arr(jr, "clauses")) r.clauses.push_back({str(c, "clause_id"), num<double>(c, "score")});
            retrieval_id = store.addRetrieval(r);
        }
        if (has(jf, "rules")) {
            const auto& jr = jf["rules"];
            RuleSetRecord rs;
            rs.frame_id = fid;
            if (num<bool>(jr, "uses_caption", false)) rs.caption_id = caption_id;
            if (num<bool>(jr, "uses_retrieval", false)) rs.retrieval_id = retrieval_id;
            rs.model_call_id = callRef(jr, "model_call");
            for (const auto& r : arr(jr, "rules"))
                rs.rules.push_back({0, str(r, "kind"), num<int>(r, "position"), str(r, "principle"),
                                    str(r, "criterion"), strings(r, "clause_ids"), str(r, "flags")});
            rule_set_id = store.addRuleSet(rs);
        }
        if (has(jf, "assessment")) {
            const auto& ja = jf["assessment"];
            AssessmentRecord a;
            a.frame_id = fid;
            if (num<bool>(ja, "uses_rules", false)) a.rule_set_id = rule_set_id;
            a.status = str(ja, "status");
            a.severity = num<int>(ja, "severity");
            a.label = str(ja, "label");
            a.reason = str(ja, "reason");
            a.category = str(ja, "category");
            a.model_call_id = callRef(ja, "model_call");
            if (ja.contains("cited_rule") && ja["cited_rule"].is_number_integer()) {
                const auto stored = store.latestRuleSet(fid);
                const auto k = ja["cited_rule"].get<std::size_t>();
                if (!stored || k >= stored->rules.size()) fail("an assessment cites a rule its frame does not have");
                a.cited_rule_id = stored->rules[k].id;
            }
            store.addAssessment(a);
        }
        if (has(jf, "override")) {
            const auto& jo = jf["override"];
            // The audit log below already records this override; don't log it twice.
            store.setOverride({fid, str(jo, "label"), str(jo, "reason"), str(jo, "who"),
                               {num<std::int64_t>(jo, "at_ns")}},
                              /*log_edit=*/false);
        }
        if (has(jf, "skip"))
            store.markSkipped(fid, str(jf["skip"], "reason"), Timestamp{num<std::int64_t>(jf["skip"], "at_ns")});
    }

    std::optional<Id> report_id;
    if (has(root, "report")) {
        const auto& jr = root["report"];
        report_id = store.addReport({0, str(jr, "format"), str(jr, "rendered_text"), callRef(jr, "model_call"),
                                     {num<std::int64_t>(jr, "created_at_ns")}});
    }

    std::map<int, Id> finding_id;
    for (const auto& jf : arr(root, "findings")) {
        FindingRecord f;
        if (num<bool>(jf, "in_report", false)) f.report_id = report_id;
        f.status = str(jf, "status");
        f.title = str(jf, "title");
        f.text = str(jf, "text");
        f.severity = num<int>(jf, "severity");
        f.category = str(jf, "category");
        f.corrective_action = str(jf, "corrective_action");
        f.responsible = str(jf, "responsible");
        f.due_date = str(jf, "due_date");
        f.origin = str(jf, "origin");
        f.locked = num<bool>(jf, "locked", false);
        for (const auto& r : arr(jf, "frames"))
            if (auto id = frameRef(r)) f.frame_ids.push_back(*id);
        f.clause_ids = strings(jf, "clause_ids");
        f.flags = str(jf, "flags");
        finding_id[num<int>(jf, "number")] = store.addFinding(f);
    }

    for (const auto& e : arr(root, "audit_log")) {
        AuditEntry a;
        a.entity = str(e, "entity");
        a.field = str(e, "field");
        a.old_value = str(e, "old");
        a.new_value = str(e, "new");
        a.who = str(e, "who");
        a.at = {num<std::int64_t>(e, "at_ns")};
        const Json ref = e.contains("ref") ? e["ref"] : Json(nullptr);
        if (ref.is_number_integer()) {
            if (a.entity == "finding") {
                auto it = finding_id.find(ref.get<int>());
                a.entity_id = it == finding_id.end() ? 0 : it->second;
            } else if (a.entity == "frame") {
                auto it = frame_id.find(ref.get<int>());
                a.entity_id = it == frame_id.end() ? 0 : it->second;
            } else {
                a.entity_id = ref.get<Id>();
            }
        }
        store.logEdit(a);
    }
    if (progress) progress(static_cast<int>(frames.size()) + 1, static_cast<int>(frames.size()) + 1);
}

}  // namespace

std::unique_ptr<InspectionStore> importJson(const std::string& json_text, const std::filesystem::path& dir,
                                            const ProgressFn& progress) {
    const Json root = Json::parse(json_text, nullptr, false);
    if (root.is_discarded() || !root.is_object()) fail("it is not valid JSON");
    if (str(root, "schema") != kJsonSchemaName) fail("\"schema\" is not \"sitewalk.inspection\"");
    const int version = num<int>(root, "schema_version");
    if (version > kJsonSchemaVersion)
        throw ImportError("This export was written by a newer SiteWalk (schema version " + std::to_string(version) +
                          "). Update SiteWalk to import it.");
    if (version < 1) fail("it has no schema version");
    if (!has(root, "inspection")) fail("it has no \"inspection\"");
    const auto& ji = root["inspection"];

    InspectionInfo info;
    info.uuid = str(ji, "uuid");
    info.site = str(ji, "site");
    const std::string kind = str(ji, "source_kind");
    if (const auto k = sourceKindFromString(kind)) info.source_kind = *k;
    else fail("the inspection's source kind '" + kind + "' is not one SiteWalk writes");
    info.source = str(ji, "source");
    info.robot = str(ji, "robot");
    info.inspector = str(ji, "inspector");
    info.started_at = {num<std::int64_t>(ji, "started_at_ns")};
    info.settings_json = ji.contains("settings") ? jsonText(ji["settings"]) : "{}";

    namespace fs = std::filesystem;
    const bool existed = fs::exists(dir);
    auto store = InspectionStore::create(dir, info);
    try {
        store->transaction([&] {
            if (ji.contains("ended_at_ns") && ji["ended_at_ns"].is_number_integer())
                store->setEnded({ji["ended_at_ns"].get<std::int64_t>()});
            restore(*store, root, progress);
        });
    } catch (...) {
        store.reset();
        std::error_code ec;
        if (existed) {
            for (const auto& entry : fs::directory_iterator(dir, ec)) fs::remove_all(entry.path(), ec);
        } else {
            fs::remove_all(dir, ec);
        }
        throw;
    }
    return store;
}

}  // namespace sitewalk::core::review
