#include "core/review/json_export.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/review/json_pose.hpp"
#include "core/review/json_truth.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

using Json = nlohmann::ordered_json;

Json parsedOrText(const std::string& text) {
    Json j = Json::parse(text, nullptr, false);
    return j.is_discarded() ? Json(text) : j;
}

Json optionalNs(const std::optional<Timestamp>& t) { return t ? Json(t->ns) : Json(nullptr); }

}  // namespace

std::string exportJson(const InspectionSnapshot& s, const JsonExportOptions& options,
                       const ProgressFn& progress) {
    // File-local numbers for the model calls, in id order.
    std::map<Id, int> call_ref;
    for (const auto& [id, call] : s.calls) call_ref.emplace(id, static_cast<int>(call_ref.size()) + 1);
    auto callRef = [&](const std::optional<Id>& id) -> Json {
        if (!id) return nullptr;
        auto it = call_ref.find(*id);
        return it == call_ref.end() ? Json(nullptr) : Json(it->second);
    };
    std::map<Id, int> frame_index;
    for (const auto& t : s.frames) frame_index.emplace(t.frame.id, t.frame.index);
    std::map<Id, int> finding_number;
    for (const auto& f : s.findings) finding_number.emplace(f.id, static_cast<int>(finding_number.size()) + 1);

    Json root;
    root["schema"] = kJsonSchemaName;
    root["schema_version"] = kJsonSchemaVersion;
    root["inspection"] = {{"uuid", s.info.uuid},
                          {"site", s.info.site},
                          {"source_kind", toString(s.info.source_kind)},
                          {"source", s.info.source},
                          {"robot", s.info.robot},
                          {"inspector", s.info.inspector},
                          {"started_at_ns", s.info.started_at.ns},
                          {"started_at", isoTime(s.info.started_at)},
                          {"ended_at_ns", optionalNs(s.info.ended_at)},
                          {"settings", parsedOrText(s.info.settings_json)}};

    Json clauses = Json::array();
    for (const auto& [id, c] : s.clauses)
        clauses.push_back({{"clause_id", c.clause_id}, {"section", c.section}, {"title", c.title}, {"text", c.text}});
    root["clauses"] = std::move(clauses);

    Json calls = Json::array();
    for (const auto& [id, c] : s.calls) {
        Json frame = nullptr;
        if (c.frame_id) {
            auto it = frame_index.find(*c.frame_id);
            if (it != frame_index.end()) frame = it->second;
        }
        calls.push_back({{"ref", call_ref.at(id)},
                         {"frame", frame},
                         {"stage", c.stage},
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
                         {"error", c.error}});
    }
    root["model_calls"] = std::move(calls);

    Json frames = Json::array();
    int done = 0;
    for (const auto& t : s.frames) {
        const auto& f = t.frame;
        Json jf;
        jf["index"] = f.index;
        jf["stamp_ns"] = f.stamp.ns;
        jf["offset_s"] = std::round(frameOffset(s, f) * 1000.0) / 1000.0;
        jf["width"] = f.width;
        jf["height"] = f.height;
        jf["source"] = f.source;
        jf["pose"] = f.pose ? poseToJson(*f.pose) : Json(nullptr);
        if (options.embed_images) {
            const auto bytes = s.readImage(f);
            jf["image"] = bytes.empty() ? Json(nullptr)
                                        : Json{{"media_type", "image/jpeg"}, {"base64", base64Encode(bytes)}};
        } else {
            jf["image"] = nullptr;
        }
        jf["labels"] = {{"caption", traceLabel(t, 1)}, {"rules", traceLabel(t, 2)}, {"assessment", traceLabel(t, 3)}};
        jf["caption"] = t.caption ? Json{{"text", t.caption->text}, {"model_call", callRef(t.caption->model_call_id)}}
                                  : Json(nullptr);
        if (t.retrieval) {
            Json rc = Json::array();
            for (const auto& c : t.retrieval->clauses) rc.push_back({{"clause_id", c.clause_id}, {"score", c.score}});
            jf["retrieval"] = {{"query", t.retrieval->query},
                               {"mode", t.retrieval->mode},
                               {"uses_caption", t.caption && t.retrieval->caption_id == t.caption->id},
                               {"clauses", std::move(rc)}};
        } else {
            jf["retrieval"] = nullptr;
        }
        Json cited = nullptr;
        if (t.rules) {
            Json rules = Json::array();
            for (std::size_t i = 0; i < t.rules->rules.size(); ++i) {
                const auto& r = t.rules->rules[i];
                if (t.assessment && t.assessment->cited_rule_id == r.id) cited = static_cast<int>(i);
                rules.push_back({{"kind", r.kind},
                                 {"position", r.position},
                                 {"principle", r.principle},
                                 {"criterion", r.criterion},
                                 {"clause_ids", r.clause_ids},
                                 {"flags", r.flags}});
            }
            jf["rules"] = {{"uses_caption", t.caption && t.rules->caption_id == t.caption->id},
                           {"uses_retrieval", t.retrieval && t.rules->retrieval_id == t.retrieval->id},
                           {"model_call", callRef(t.rules->model_call_id)},
                           {"rules", std::move(rules)}};
        } else {
            jf["rules"] = nullptr;
        }
        if (t.assessment) {
            const auto& a = *t.assessment;
            jf["assessment"] = {{"status", a.status},
                                {"severity", a.severity},
                                {"label", a.label},
                                {"reason", a.reason},
                                {"category", a.category},
                                {"cited_rule", cited},
                                {"uses_rules", t.rules && a.rule_set_id == t.rules->id},
                                {"model_call", callRef(a.model_call_id)}};
        } else {
            jf["assessment"] = nullptr;
        }
        jf["override"] = t.override_ ? Json{{"label", t.override_->label},
                                             {"reason", t.override_->reason},
                                             {"who", t.override_->who},
                                             {"at_ns", t.override_->at.ns}}
                                      : Json(nullptr);
        jf["skip"] = t.skip ? Json{{"reason", t.skip->reason}, {"at_ns", t.skip->at.ns}} : Json(nullptr);
        jf["verdict"] = effectiveLabel(t);
        frames.push_back(std::move(jf));
        if (progress && !progress(++done, static_cast<int>(s.frames.size()))) return {};
    }
    root["frames"] = std::move(frames);

    // The simulator's truth, apart from the frames it describes (json_truth.hpp).
    Json truths = Json::array();
    for (const auto& t : s.truths)
        if (auto it = frame_index.find(t.frame_id); it != frame_index.end()) truths.push_back(truthToJson(t, it->second));
    root["frame_truth"] = std::move(truths);

    root["report"] = s.report ? Json{{"format", s.report->format},
                                     {"rendered_text", s.report->rendered_text},
                                     {"model_call", callRef(s.report->model_call_id)},
                                     {"created_at_ns", s.report->created_at.ns}}
                              : Json(nullptr);

    Json findings = Json::array();
    for (const auto& f : s.findings) {
        Json frame_refs = Json::array();
        for (Id id : f.frame_ids) {
            auto it = frame_index.find(id);
            if (it != frame_index.end()) frame_refs.push_back(it->second);
        }
        const int number = finding_number.at(f.id);
        findings.push_back({{"number", number},
                            {"label", findingLabel(number)},
                            {"status", f.status},
                            {"title", f.title},
                            {"text", f.text},
                            {"severity", f.severity},
                            {"category", f.category},
                            {"corrective_action", f.corrective_action},
                            {"responsible", f.responsible},
                            {"due_date", f.due_date},
                            {"origin", f.origin},
                            {"locked", f.locked},
                            {"in_report", s.report && f.report_id == s.report->id},
                            {"frames", std::move(frame_refs)},
                            {"clause_ids", f.clause_ids},
                            {"flags", f.flags}});
    }
    root["findings"] = std::move(findings);

    Json audit = Json::array();
    for (const auto& e : s.audit) {
        Json ref = e.entity_id;
        if (e.entity == "finding") {
            auto it = finding_number.find(e.entity_id);
            ref = it == finding_number.end() ? Json(nullptr) : Json(it->second);
        } else if (e.entity == "frame") {
            auto it = frame_index.find(e.entity_id);
            ref = it == frame_index.end() ? Json(nullptr) : Json(it->second);
        }
        audit.push_back({{"entity", e.entity},
                         {"ref", ref},
                         {"field", e.field},
                         {"old", e.old_value},
                         {"new", e.new_value},
                         {"who", e.who},
                         {"at_ns", e.at.ns},
                         {"at", isoTime(e.at)}});
    }
    root["audit_log"] = std::move(audit);
    return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace sitewalk::core::review
