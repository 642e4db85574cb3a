#include "ai/stages/stage_requests.hpp"

#include <QCryptographicHash>
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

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

// Schemas and prompt data are insertion-ordered: constrained decoding writes an object's keys
// in the schema's order, so each schema lists them in the order its prompt asks for, the
// reasoning before the verdict it supports.
using ojson = nlohmann::ordered_json;

static ojson stringProp() { return ojson{{"type", "string"}}; }
static ojson stringList() { return ojson{{"type", "array"}, {"items", stringProp()}}; }
static ojson objectOf(ojson properties) {
    ojson required = ojson::array();
    for (const auto& [key, value] : properties.items()) required.push_back(key);
    return ojson{{"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)}};
}

ollama::ChatRequest captionRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                   std::vector<std::uint8_t> image, const StageSettings& s) {
    const auto p = tpl.render({{"frame_index", std::to_string(frame.index)}, {"time_s", seconds(frame.stamp.seconds())}});
    auto r = base(s.models.caption, p, s, s.num_ctx, s.num_predict);
    r.messages.back().images.push_back(std::move(image));
    r.format = objectOf({{"description", stringProp()}, {"sign_text", stringProp()}});
    return r;
}

ollama::ChatRequest rulesRequest(const PromptTemplate& tpl, const std::string& caption,
                                 const std::vector<RetrievedText>& clauses, const StageSettings& s) {
    ojson list = ojson::array();
    for (const auto& c : clauses) list.push_back({{"clause_id", c.clause_id}, {"title", c.title}, {"text", c.text}});
    const auto p = tpl.render({{"caption", asData(caption)}, {"clauses", asData(list.dump(1))}});
    auto r = base(s.models.rules, p, s, s.num_ctx, s.num_predict);
    const ojson rule = objectOf({{"principle", stringProp()}, {"criterion", stringProp()}, {"clause_ids", stringList()}});
    const ojson pair{{"type", "array"}, {"items", rule}, {"minItems", 2}, {"maxItems", 2}};
    r.format = objectOf({{"safe_rules", pair}, {"unsafe_rules", pair}});
    return r;
}

ollama::ChatRequest assessRequest(const PromptTemplate& tpl, const core::FrameRecord& frame,
                                  std::vector<std::uint8_t> image, const std::vector<core::RuleRecord>& rules,
                                  const StageSettings& s) {
    ojson list = ojson::array();
    for (const auto& rule : rules)
        list.push_back({{"rule_id", ruleLabel(rule.kind, rule.position)},
                        {"kind", core::toString(rule.kind)}, {"principle", rule.principle}, {"criterion", rule.criterion},
                        {"clause_ids", rule.clause_ids}});
    const auto p = tpl.render({{"frame_index", std::to_string(frame.index)},
                               {"time_s", seconds(frame.stamp.seconds())},
                               {"rules", asData(list.dump(1))}});
    auto r = base(s.models.assess, p, s, s.num_ctx, s.num_predict);
    r.messages.back().images.push_back(std::move(image));
    ojson categories = ojson::array();
    for (const auto c : core::allValues<core::HazardCategory>()) categories.push_back(core::toString(c));
    const ojson fraction{{"type", "number"}, {"minimum", 0}, {"maximum", 1}};
    const ojson box{{"anyOf", {objectOf({{"x_min", fraction}, {"y_min", fraction}, {"x_max", fraction}, {"y_max", fraction}}),
                               ojson{{"type", "null"}}}}};
    r.format = objectOf({{"reason", stringProp()},
                         {"rule_id", {{"type", "string"}, {"enum", {"S1", "S2", "U1", "U2"}}}},
                         {"category", {{"type", "string"}, {"enum", categories}}},
                         {"severity", {{"type", "integer"}, {"minimum", 1}, {"maximum", 5}}},
                         {"box", box}});
    return r;
}

// An even sample of about `k` of `n` rows, always with the first, the last and `keep` (the
// most severe), in time order.
static std::vector<std::size_t> evenSample(std::size_t n, std::size_t k, std::size_t keep) {
    if (n == 0) return {};
    k = std::clamp<std::size_t>(k, 1, n);
    if (k == 1) return {keep};
    std::set<std::size_t> pick{0, n - 1, keep};
    for (std::size_t i = 0; pick.size() < k && i < k; ++i) pick.insert(i * (n - 1) / (k - 1));
    for (std::size_t i = 0; pick.size() < k && i < n; ++i) pick.insert(i);
    return {pick.begin(), pick.end()};
}

static std::string placeWords(const HazardInstance& hz) {
    return hz.place ? core::review::describePlace(*hz.place) : "not placed on the map";
}

static ojson findingSchema(const HazardInstance& hz) {
    ojson clause = stringProp();
    if (!hz.clause_ids.empty()) clause = ojson{{"type", "string"}, {"enum", hz.clause_ids}};
    return objectOf({{"title", stringProp()},
                     {"description", stringProp()},
                     {"category", stringProp()},
                     {"severity", {{"type", "integer"}, {"minimum", 1}, {"maximum", 5}}},
                     {"clause_ids", {{"type", "array"}, {"items", clause}}},
                     {"recommendation", stringProp()}});
}

// No schema for reasoning models' replies: Ollama's grammar would also forbid their
// <think> preamble on older servers. The prompt states the format; the parser checks it.
static bool schemaFor(const std::string& model) { return model.find("deepseek-r1") == std::string::npos; }

// The request with as many of its items as fit: `build(k)` makes it with k items (lo <= k <=
// hi), and fewer items never fit worse. All of them when they fit; else the largest k that
// fits, found by halving; else the one with lo items, which does not fit either.
template <class Request, class Build>
static Request largestThatFits(std::size_t lo, std::size_t hi, const Build& build) {
    Request all = build(hi);
    if (all.fits || hi <= lo) return all;
    Request best = build(lo);
    if (!best.fits) return best;
    while (hi - lo > 1) {   // lo fits, hi does not
        const std::size_t mid = lo + (hi - lo) / 2;
        Request m = build(mid);
        if (m.fits) {
            lo = mid;
            best = std::move(m);
        } else {
            hi = mid;
        }
    }
    return best;
}

FindingRequest findingRequest(const PromptTemplate& tpl, const core::InspectionInfo& info,
                              const HazardInstance& hazard, const std::vector<ReportRow>& rows,
                              const StageSettings& s, const PromptFits& fits, int max_rows) {
    const int rows_total = static_cast<int>(rows.size());
    std::size_t worst = 0;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].severity > rows[worst].severity) worst = i;
    ojson reasons = ojson::array();
    for (std::size_t i = 0; i < hazard.reasons.size() && i < 5; ++i) reasons.push_back(hazard.reasons[i]);
    const int first = rows.empty() ? -1 : rows.front().frame_index, last = rows.empty() ? -1 : rows.back().frame_index;
    const ojson h{{"hazard_id", hazard.id()}, {"category", core::toString(hazard.category)},
                  {"frames", static_cast<int>(hazard.frame_ids.size())}, {"first_frame", first}, {"last_frame", last},
                  {"t_begin_s", std::stod(seconds(hazard.t_begin))}, {"t_end_s", std::stod(seconds(hazard.t_end))},
                  {"max_severity", hazard.max_severity}, {"clause_ids", hazard.clause_ids},
                  {"place", placeWords(hazard)}, {"reasons", reasons}};
    // All rows when they fit; else the largest sample that does (a binary search on its size).
    const auto build = [&](std::size_t k) {
        FindingRequest b;
        b.rows_total = rows_total;
        ojson a = ojson::array();
        const auto picked = evenSample(rows.size(), k, worst);
        for (const std::size_t i : picked) {
            const ReportRow& row = rows[i];
            a.push_back({{"frame", row.frame_index}, {"t_s", std::stod(seconds(row.t_s))}, {"reason", row.reason},
                         {"severity", row.severity}, {"clause_ids", row.clause_ids}});
        }
        const std::string sample = picked.size() == rows.size()
                                       ? "all " + std::to_string(rows.size()) + " frame assessments that saw it"
                                       : "an even sample of " + std::to_string(picked.size()) + " of the " +
                                             std::to_string(rows.size()) + " frame assessments that saw it";
        const auto p = tpl.render({{"site", asData(info.site)},
                                   {"started", std::to_string(info.started_at.seconds())},
                                   {"hazard_id", hazard.id()},
                                   {"sample", sample},
                                   {"hazard", asData(h.dump(1))},
                                   {"assessments", asData(a.dump(1))}});
        b.request = base(s.models.report, p, s, s.report_num_ctx, s.report_num_predict);
        if (schemaFor(s.models.report)) b.request.format = findingSchema(hazard);
        b.rows_sent = static_cast<int>(picked.size());
        b.fits = !fits || fits(b.request);
        return b;
    };
    std::size_t hi = std::max<std::size_t>(1, rows.size());
    if (max_rows > 0) hi = std::min<std::size_t>(hi, static_cast<std::size_t>(max_rows));
    return largestThatFits<FindingRequest>(1, hi, build);
}

SummaryRequest summaryRequest(const PromptTemplate& tpl, const core::InspectionInfo& info, const WalkFigures& walk,
                              const std::vector<SummaryItem>& items, const StageSettings& s, const PromptFits& fits) {
    // The most severe first when not all fit; shown in hazard order.
    std::vector<std::size_t> order(items.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return items[a].severity > items[b].severity; });
    const auto build = [&](std::size_t k) {
        SummaryRequest b;
        b.findings_total = static_cast<int>(items.size());
        std::vector<std::size_t> shown(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
        std::sort(shown.begin(), shown.end());
        ojson f = ojson::array();
        for (const std::size_t i : shown) {
            const SummaryItem& it = items[i];
            f.push_back({{"hazard_id", it.hazard_id}, {"title", it.title}, {"category", it.category},
                         {"severity", it.severity}, {"clause_ids", it.clause_ids}, {"frames", it.frame_count},
                         {"first_frame", it.first_frame}, {"last_frame", it.last_frame},
                         {"t_begin_s", std::stod(seconds(it.t_begin_s))}, {"t_end_s", std::stod(seconds(it.t_end_s))},
                         {"place", it.place}});
        }
        const ojson w{{"frames_assessed", walk.frames_assessed}, {"frames_unsafe", walk.frames_unsafe},
                      {"frames_failed", walk.frames_failed}, {"frames_held_for_review", walk.frames_held},
                      {"t_begin_s", std::stod(seconds(walk.t_begin_s))}, {"t_end_s", std::stod(seconds(walk.t_end_s))},
                      {"findings", static_cast<int>(items.size())},
                      {"findings_not_listed", static_cast<int>(items.size() - k)}};
        const auto p = tpl.render({{"site", asData(info.site)},
                                   {"started", std::to_string(info.started_at.seconds())},
                                   {"frame_count", std::to_string(walk.frames_assessed)},
                                   {"walk", asData(w.dump(1))},
                                   {"findings", asData(f.dump(1))}});
        b.request = base(s.models.report, p, s, s.report_num_ctx, s.report_num_predict);
        if (schemaFor(s.models.report)) b.request.format = objectOf({{"summary", stringProp()}});
        b.findings_sent = static_cast<int>(k);
        b.fits = !fits || fits(b.request);
        return b;
    };
    return largestThatFits<SummaryRequest>(0, items.size(), build);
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
