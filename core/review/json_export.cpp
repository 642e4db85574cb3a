#include "core/review/json_export.hpp"

#include "core/review/record_json.hpp"
#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

std::string exportJson(const InspectionSnapshot& s, const JsonExportOptions& options,
                       const ProgressFn& progress) {
    // The file's own numbers: model calls and findings in id order, frames by index.
    JsonRefs refs;
    for (const auto& [id, call] : s.calls) refs.call_ref.emplace(id, static_cast<int>(refs.call_ref.size()) + 1);
    for (const auto& t : s.frames) refs.frame_index.emplace(t.frame.id, t.frame.index);
    for (const auto& f : s.findings)
        refs.finding_number.emplace(f.id, static_cast<int>(refs.finding_number.size()) + 1);
    if (s.report) refs.report_id = s.report->id;

    Json root;
    root["schema"] = kJsonSchemaName;
    root["schema_version"] = kJsonSchemaVersion;
    root["inspection"] = toJson(s.info);

    Json clauses = Json::array();
    for (const auto& [id, c] : s.clauses) clauses.push_back(toJson(c));
    root["clauses"] = std::move(clauses);

    Json calls = Json::array();
    for (const auto& [id, c] : s.calls) calls.push_back(toJson(c, refs));
    root["model_calls"] = std::move(calls);

    Json frames = Json::array();
    int done = 0;
    for (const auto& t : s.frames) {
        Json jf = toJson(t.frame, frameOffset(s, t.frame));
        if (options.embed_images) {
            const auto bytes = s.readImage(t.frame);
            jf["image"] = bytes.empty() ? Json(nullptr)
                                        : Json{{"media_type", "image/jpeg"}, {"base64", base64Encode(bytes)}};
        } else {
            jf["image"] = nullptr;
        }
        jf["labels"] = {{"caption", traceLabel(t, 1)}, {"rules", traceLabel(t, 2)}, {"assessment", traceLabel(t, 3)}};
        jf["caption"] = t.caption ? toJson(*t.caption, refs) : Json(nullptr);
        jf["retrieval"] = t.retrieval ? toJson(*t.retrieval, t.caption && t.retrieval->caption_id == t.caption->id)
                                      : Json(nullptr);
        jf["rules"] = t.rules ? toJson(*t.rules, refs, t.caption && t.rules->caption_id == t.caption->id,
                                       t.retrieval && t.rules->retrieval_id == t.retrieval->id)
                              : Json(nullptr);
        if (t.assessment) {
            Json cited = nullptr;  // the cited rule's position in the frame's rule list
            if (t.rules)
                for (std::size_t i = 0; i < t.rules->rules.size(); ++i)
                    if (t.assessment->cited_rule_id == t.rules->rules[i].id) cited = static_cast<int>(i);
            jf["assessment"] = toJson(*t.assessment, refs, cited, t.rules && t.assessment->rule_set_id == t.rules->id);
        } else {
            jf["assessment"] = nullptr;
        }
        jf["override"] = t.override_ ? toJson(*t.override_) : Json(nullptr);
        jf["skip"] = t.skip ? toJson(*t.skip) : Json(nullptr);
        jf["verdict"] = toString(effectiveLabel(t));
        frames.push_back(std::move(jf));
        if (progress && !progress(++done, static_cast<int>(s.frames.size()))) return {};
    }
    root["frames"] = std::move(frames);

    // The simulator's truth, apart from the frames it describes.
    Json truths = Json::array();
    for (const auto& t : s.truths)
        if (const Json index = refs.frame(t.frame_id); !index.is_null()) truths.push_back(toJson(t, index.get<int>()));
    root["frame_truth"] = std::move(truths);

    root["report"] = s.report ? toJson(*s.report, refs) : Json(nullptr);
    if (s.site)
        root["site_register"] = {{"site", s.site->site}, {"visit_number", s.site->visit_number}, {"visits", s.site->visits},
                                 {"registered", s.site->registered}, {"new", s.site->created},
                                 {"still_open", s.site->still_open}, {"not_seen", s.site->not_seen},
                                 {"not_covered", s.site->not_covered}, {"suppressed", s.site->suppressed},
                                 {"resolved_since", s.site->resolved_since},
                                 {"since", s.site->since ? Json(isoTime(*s.site->since)) : Json(nullptr)},
                                 {"summary", siteStandingLine(*s.site)}};

    Json findings = Json::array();
    for (const auto& f : s.findings) findings.push_back(toJson(f, refs));
    root["findings"] = std::move(findings);

    Json audit = Json::array();
    for (const auto& e : s.audit) audit.push_back(toJson(e, refs));
    root["audit_log"] = std::move(audit);
    return root.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace sitewalk::core::review
