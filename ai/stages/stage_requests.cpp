#include "ai/stages/stage_requests.hpp"

#include <QCryptographicHash>
#include <cstdio>
#include <map>

#include "ai/ollama/ollama_json.hpp"
#include "core/review/report_text.hpp"

namespace sitewalk::ai::stages {

using nlohmann::json;

static std::string seconds(double t) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", t);
    return buf;
}

static ollama::ChatOptions options(const StageSettings& s, int num_ctx, int num_predict) {
    ollama::ChatOptions o;
    o.temperature = s.temperature;
    o.seed = s.seed;
    o.num_ctx = num_ctx;
    o.num_predict = num_predict;
    return o;
}

static ollama::ChatRequest base(const std::string& model, const RenderedPrompt& p, const StageSettings& s,
                                int num_ctx, int num_predict) {
    ollama::ChatRequest r;
    r.model = model;
    r.messages.push_back({"system", p.system, {}});
    r.messages.push_back({"user", p.user, {}});
    r.options = options(s, num_ctx, num_predict);
    r.keep_alive = s.keep_alive;
    return r;
}

static json stringProp() { return json{{"type", "string"}}; }

ollama::ChatRequest captionRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                   std::vector<std::uint8_t> image, const StageSettings& s) {
    const auto p = tpl.render({{"frame_index", std::to_string(frame.index)}, {"time_s", seconds(frame.stamp.seconds())}});
    auto r = base(s.models.caption, p, s, s.num_ctx, s.num_predict);
    r.messages.back().images.push_back(std::move(image));
    r.format = json{{"type", "object"},
                    {"properties", {{"description", stringProp()}, {"sign_text", stringProp()}}},
                    {"required", {"description", "sign_text"}}};
    return r;
}

ollama::ChatRequest rulesRequest(const PromptTemplate& tpl, const std::string& caption,
                                 const std::vector<RetrievedText>& clauses, const StageSettings& s) {
    json list = json::array();
    for (const auto& c : clauses) list.push_back({{"clause_id", c.clause_id}, {"title", c.title}, {"text", c.text}});
    const auto p = tpl.render({{"caption", asData(caption)}, {"clauses", asData(list.dump(1))}});
    auto r = base(s.models.rules, p, s, s.num_ctx, s.num_predict);
    const json rule{{"type", "object"},
                    {"properties", {{"principle", stringProp()}, {"criterion", stringProp()},
                                    {"clause_ids", {{"type", "array"}, {"items", stringProp()}}}}},
                    {"required", {"principle", "criterion", "clause_ids"}}};
    const json pair{{"type", "array"}, {"items", rule}, {"minItems", 2}, {"maxItems", 2}};
    r.format = json{{"type", "object"}, {"properties", {{"safe_rules", pair}, {"unsafe_rules", pair}}},
                    {"required", {"safe_rules", "unsafe_rules"}}};
    return r;
}

ollama::ChatRequest assessRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                  std::vector<std::uint8_t> image, const std::vector<core::RuleRecord>& rules,
                                  const StageSettings& s) {
    json list = json::array();
    for (const auto& rule : rules)
        list.push_back({{"rule_id", ruleLabel(rule.kind, rule.position)},
                        {"kind", core::toString(rule.kind)}, {"principle", rule.principle}, {"criterion", rule.criterion},
                        {"clause_ids", rule.clause_ids}});
    const auto p = tpl.render({{"frame_index", std::to_string(frame.index)},
                               {"time_s", seconds(frame.stamp.seconds())},
                               {"rules", asData(list.dump(1))}});
    auto r = base(s.models.assess, p, s, s.num_ctx, s.num_predict);
    r.messages.back().images.push_back(std::move(image));
    json categories = json::array();
    for (const auto c : core::allValues<core::HazardCategory>()) categories.push_back(core::toString(c));
    const json fraction{{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
    const json box{{"anyOf", {json{{"type", "object"},
                                   {"properties", {{"x_min", fraction}, {"y_min", fraction},
                                                   {"x_max", fraction}, {"y_max", fraction}}},
                                   {"required", {"x_min", "y_min", "x_max", "y_max"}}},
                              json{{"type", "null"}}}}};
    r.format = json{{"type", "object"},
                    {"properties", {{"severity", {{"type", "integer"}, {"minimum", 1}, {"maximum", 5}}},
                                    {"category", {{"type", "string"}, {"enum", categories}}},
                                    {"rule_id", {{"type", "string"}, {"enum", {"S1", "S2", "U1", "U2"}}}},
                                    {"reason", stringProp()},
                                    {"box", box}}},
                    {"required", {"severity", "category", "rule_id", "reason", "box"}}};
    return r;
}

ollama::ChatRequest reportRequest(const PromptTemplate& tpl, const core::InspectionInfo& info,
                                  const std::vector<ReportRow>& rows, const std::vector<HazardInstance>& hazards,
                                  const StageSettings& s) {
    json a = json::array();
    std::map<core::Id, int> index_of;
    for (const auto& row : rows) index_of[row.frame_id] = row.frame_index;
    int assessed = 0;
    for (const auto& row : rows) {
        assessed += row.status != core::AssessmentStatus::Failed;
        const std::string label = row.status == core::AssessmentStatus::Failed ? "analysis_failed"
                                  : row.status == core::AssessmentStatus::Held ? "held_for_review"
                                                                               : core::toString(row.label);
        a.push_back({{"frame_id", row.frame_index}, {"t_s", std::stod(seconds(row.t_s))}, {"label", label},
                     {"severity", row.severity}, {"category", core::toString(row.category)}, {"reason", row.reason},
                     {"clause_ids", row.clause_ids}});
    }
    json h = json::array();
    json ids = json::array();
    for (const auto& hz : hazards) {
        ids.push_back(hz.id());
        json frames = json::array();
        for (const core::Id id : hz.frame_ids) {
            const auto it = index_of.find(id);
            frames.push_back(it != index_of.end() ? it->second : -1);
        }
        h.push_back({{"hazard_id", hz.id()}, {"category", core::toString(hz.category)}, {"frame_ids", frames},
                     {"t_begin_s", std::stod(seconds(hz.t_begin))}, {"t_end_s", std::stod(seconds(hz.t_end))},
                     {"max_severity", hz.max_severity}, {"clause_ids", hz.clause_ids},
                     {"place", hz.place ? core::review::describePlace(*hz.place) : "not placed on the map"},
                     {"reasons", hz.reasons}});
    }
    const auto p = tpl.render({{"site", asData(info.site)},
                               {"started", std::to_string(info.started_at.seconds())},
                               {"frame_count", std::to_string(assessed)},
                               {"hazards", asData(h.dump(1))},
                               {"assessments", asData(a.dump(1))}});
    auto r = base(s.models.report, p, s, s.report_num_ctx, s.report_num_predict);
    const json finding{{"type", "object"},
                       {"properties", {{"hazard_id", ids.empty() ? stringProp() : json{{"type", "string"}, {"enum", ids}}},
                                       {"title", stringProp()}, {"description", stringProp()},
                                       {"severity", {{"type", "integer"}}}, {"category", stringProp()},
                                       {"clause_ids", {{"type", "array"}, {"items", stringProp()}}},
                                       {"recommendation", stringProp()}}},
                       {"required", {"hazard_id", "title", "description", "severity", "category", "clause_ids",
                                     "recommendation"}}};
    // No schema for reasoning models' replies: Ollama's grammar would also forbid their
    // <think> preamble on older servers. The prompt states the format; the parser checks it.
    if (s.models.report.find("deepseek-r1") == std::string::npos)
        r.format = json{{"type", "object"},
                        {"properties", {{"summary", stringProp()}, {"findings", {{"type", "array"}, {"items", finding}}}}},
                        {"required", {"summary", "findings"}}};
    return r;
}

ollama::ChatRequest repairRequest(const ollama::ChatRequest& original, const std::string& bad_reply,
                                  const std::string& problem, const PromptTemplate& repair) {
    ollama::ChatRequest r = original;
    r.messages.push_back({"assistant", bad_reply.substr(0, 4000), {}});
    r.messages.push_back({"user", repair.render({{"problem", problem}}).user, {}});
    return r;
}

std::string requestBody(const ollama::ChatRequest& request) { return ollama::chatBody(request, ""); }

std::string promptHash(const ollama::ChatRequest& request) {
    const std::string body = requestBody(request);
    return QCryptographicHash::hash(QByteArrayView(body.data(), static_cast<qsizetype>(body.size())),
                                    QCryptographicHash::Sha256).toHex().toStdString();
}

std::string optionsJson(const ollama::ChatRequest& request) {
    json o = request.options.toJson();
    o["stream"] = request.stream;
    o["structured"] = !request.format.is_null();
    if (!request.keep_alive.empty()) o["keep_alive"] = request.keep_alive;
    return o.dump();
}

}  // namespace sitewalk::ai::stages
