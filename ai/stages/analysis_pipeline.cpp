#include "ai/stages/analysis_pipeline.hpp"
#include "ai/stages/analysis_jobs.hpp"

#include <QElapsedTimer>
#include <QLoggingCategory>
#include <algorithm>
#include <fstream>
#include <iterator>

#include "ai/ollama/ollama_config.hpp"
#include "ai/ollama/ollama_json.hpp"
#include "ai/stages/report_renderer.hpp"
#include "ai/stages/stage_requests.hpp"

Q_LOGGING_CATEGORY(lcStages, "sitewalk.ai.stages")

namespace sitewalk::ai::stages {

using nlohmann::json;

namespace {
// Measures time spent in our own code; nested scopes count once.
class OverheadScope {
public:
    explicit OverheadScope(std::int64_t& sink) : sink_(sink) {
        if (depth()++ == 0) clock_.start();
    }
    ~OverheadScope() {
        if (--depth() == 0) sink_ += clock_.nsecsElapsed();
    }
    OverheadScope(const OverheadScope&) = delete;
    OverheadScope& operator=(const OverheadScope&) = delete;

private:
    static int& depth() {
        thread_local int d = 0;
        return d;
    }
    std::int64_t& sink_;
    QElapsedTimer clock_;
};

std::vector<std::uint8_t> readFile(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    if (!f) return {};
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string ruleLabel(const core::RuleRecord& r) { return stages::ruleLabel(r.kind, r.position); }
}  // namespace

AnalysisPipeline::AnalysisPipeline(core::InspectionStore& store, serving::ChatService& chat,
                                   ClauseRetriever& retriever, const PromptLibrary& prompts,
                                   StageSettings settings, QObject* parent)
    : QObject(parent), store_(store), chat_(chat), retriever_(retriever), prompts_(prompts),
      settings_(std::move(settings)) {
    settings_.max_frames_in_flight = std::max(1, settings_.max_frames_in_flight);
}

AnalysisPipeline::~AnalysisPipeline() {
    for (auto id : std::set<serving::ChatId>(requests_)) chat_.cancel(id);
}

void AnalysisPipeline::start() {
    if (preflight_ != Preflight::NotStarted) return;
    preflight_ = Preflight::Running;
    for (const QUrl& endpoint : chat_.endpoints())
        if (const auto w = ollama::endpointWarning(endpoint)) emit message(*w);
    // Each stage's model with what the stage needs of it: installed on every server the stage
    // may use, writes text, and sees the frames for B1 and B3. Refused here, before any frame
    // is sent, rather than failing every frame.
    const auto need = [](core::ModelStage stage, const std::string& model, bool vision, const std::string& use) {
        return serving::StageNeed{stage, {model, vision ? std::vector<std::string>{"completion", "vision"}
                                                        : std::vector<std::string>{"completion"}, use}};
    };
    const std::vector<serving::StageNeed> needs{
        need(core::ModelStage::Caption, settings_.models.caption, true, "captions (B1)"),
        need(core::ModelStage::Rules, settings_.models.rules, false, "rules (B2)"),
        need(core::ModelStage::Assessment, settings_.models.assess, true, "assessment (B3)"),
        need(core::ModelStage::Report, settings_.models.report, false, "the report (B4)")};
    chat_.checkModels(needs, [this, needs](const ollama::ModelCheck& check) {
        if (!check.ok()) {
            preflight_ = Preflight::Failed;
            std::string text = check.message;
            while (!text.empty() && text.back() == '\n') text.pop_back();
            end(false, QString::fromStdString(text));
            return;
        }
        measureContexts(needs);
    });
}

// Each model's context length, for TokenBudget; a model whose /api/show does not say keeps
// the configured num_ctx as its budget.
void AnalysisPipeline::measureContexts(const std::vector<serving::StageNeed>& needs) {
    // A model two stages use may sit on different servers: its budget is the smallest context.
    auto left = std::make_shared<std::size_t>(needs.size());
    auto smallest = std::make_shared<std::map<std::string, int>>();
    for (const auto& n : needs) {
        const std::string m = n.need.model;
        chat_.contextLength(n.stage, m, [this, m, left, smallest](int context) {
            if (context <= 0)
                qCInfo(lcStages) << "no context length for" << m.c_str() << "from its server; the configured num_ctx is its budget";
            if (context > 0) {
                auto [it, fresh] = smallest->emplace(m, context);
                if (!fresh) it->second = std::min(it->second, context);
            }
            if (--*left > 0 || ended_) return;
            for (const auto& [model, ctx] : *smallest) budget_.setModelContext(model, ctx);
            preflight_ = Preflight::Ok;
            pump();
        });
    }
}

void AnalysisPipeline::enqueueFrame(qint64 frame_id) {
    if (ended_ || cancelled_ || !seen_.insert(frame_id).second) return;
    waiting_.push_back(frame_id);
    ++stats_.frames_queued;
    pump();
}

void AnalysisPipeline::enqueueAll() {
    for (const auto& f : store_.frames()) enqueueFrame(f.id);
}

void AnalysisPipeline::finish() {
    finishing_ = true;
    pump();
}

void AnalysisPipeline::cancel() {
    if (ended_) return;
    cancelled_ = true;
    waiting_.clear();
    for (auto id : std::set<serving::ChatId>(requests_)) chat_.cancel(id);
    if (active_ == 0) end(false, QStringLiteral("Analysis cancelled."));
}

void AnalysisPipeline::end(bool ok, const QString& text) {
    if (ended_) return;
    ended_ = true;
    emit finished(ok, text);
}

void AnalysisPipeline::pump() {
    if (ended_) return;
    if (cancelled_) {
        if (active_ == 0) end(false, stop_reason_.isEmpty() ? QStringLiteral("Analysis cancelled.") : stop_reason_);
        return;
    }
    if (preflight_ == Preflight::NotStarted && (!waiting_.empty() || finishing_)) start();
    if (preflight_ != Preflight::Ok) return;
    while (active_ < settings_.max_frames_in_flight && !waiting_.empty()) {
        const core::Id id = waiting_.front();
        waiting_.pop_front();
        ++active_;
        auto job = std::make_shared<FrameJob>();
        job->frame.id = id;
        startJob(job);
        if (ended_) return;
    }
    if (finishing_ && waiting_.empty() && active_ == 0 && !report_started_) {
        if (allFailed()) return;
        runReport();
    }
}

void AnalysisPipeline::startJob(std::shared_ptr<FrameJob> job) {
    OverheadScope scope(stats_.overhead_ns);
    try {
        const auto frame = store_.frame(job->frame.id);
        if (!frame) {
            emit message(QStringLiteral("Frame %1 is not in the inspection; skipped.").arg(job->frame.id));
            --stats_.frames_queued;
            --active_;
            pump();
            return;
        }
        job->frame = *frame;
        job->image = readFile(store_.absolute(frame->image_path));
        if (job->image.empty()) {
            failFrame(job, "the frame's image file " + frame->image_path + " is missing or empty", std::nullopt);
            return;
        }
        std::string reason;
        if (filter_ && !filter_->keep(job->frame, job->image, &reason)) {
            ++stats_.frames_skipped;
            // Stored, so a reopened or exported inspection tells a skipped near-duplicate from
            // a frame still waiting. Losing the note loses no analysis: go on.
            try {
                store_.markSkipped(job->frame.id, reason);
            } catch (const std::exception& e) {
                emit message(QStringLiteral("Frame %1 was skipped as a near-duplicate, but that could not be saved: %2")
                                 .arg(job->frame.id)
                                 .arg(QString::fromUtf8(e.what())));
            }
            emit frameSkipped(job->frame.id, QString::fromStdString(reason));
            endJob(job);
            return;
        }
        runCaption(job);
    } catch (const std::exception& e) {
        end(false, QStringLiteral("Analysis stopped: %1").arg(e.what()));
    }
}

std::optional<core::ModelCallRecord> AnalysisPipeline::reusable(const std::optional<core::Id>& call_id,
                                                                const std::string& hash) const {
    if (!call_id) return std::nullopt;
    auto m = store_.modelCall(*call_id);
    if (!m || !m->error.empty()) return std::nullopt;
    const json options = json::parse(m->options_json, nullptr, false);
    const std::string repair_of = options.is_object() ? options.value("repair_of", "") : "";
    if (m->prompt_hash == hash || repair_of == hash) return m;
    return std::nullopt;
}

void AnalysisPipeline::runCaption(std::shared_ptr<FrameJob> job) {
    emit stageStarted(job->frame.id, QStringLiteral("B1"));
    const PromptTemplate& tpl = prompts_.get("b1_caption");
    auto c = std::make_shared<Call>();
    c->request = captionRequest(tpl, job->frame, job->image, settings_);
    c->hash = promptHash(c->request);
    if (auto cached = store_.latestCaption(job->frame.id); cached && reusable(cached->model_call_id, c->hash)) {
        ++stats_.cached_artifacts;
        job->caption = cached;
        runRules(job);
        return;
    }
    c->frame_id = job->frame.id;
    c->stage = core::ModelStage::Caption;
    c->tpl = &tpl;
    c->validate = [](const std::string& reply) { return parseCaption(reply).problem; };
    c->ok = [this, job](core::Id call_id, const std::string& reply) {
        core::CaptionRecord cap{0, job->frame.id, *parseCaption(reply).caption, call_id};
        cap.id = store_.addCaption(cap);
        job->caption = cap;
        runRules(job);
    };
    c->fail = [this, job](const std::string& why, std::optional<core::Id> call_id) {
        failFrame(job, "caption (B1) failed: " + why, call_id);
    };
    call(c);
}

void AnalysisPipeline::runRules(std::shared_ptr<FrameJob> job) {
    emit stageStarted(job->frame.id, QStringLiteral("B2"));
    const std::string& query = job->caption->text;
    const std::vector<RetrievedText> clauses = retriever_.retrieve(query, settings_.retrieval_k);
    for (const auto& rc : clauses) {
        store_.upsertClause({rc.clause_id, rc.section, rc.title, rc.text});
        job->allowed.insert(rc.clause_id);
    }
    const auto last = store_.latestRetrieval(job->frame.id);
    bool same = last && last->query == query && last->caption_id == job->caption->id &&
                last->clauses.size() == clauses.size();
    for (std::size_t i = 0; same && i < clauses.size(); ++i) same = last->clauses[i].clause_id == clauses[i].clause_id;
    if (same) {
        job->retrieval_id = last->id;
    } else {
        core::RetrievalRecord rec{0, job->frame.id, job->caption->id, query, retriever_.mode(), {}};
        for (const auto& rc : clauses) rec.clauses.push_back({rc.clause_id, rc.score});
        job->retrieval_id = store_.addRetrieval(rec);
    }

    const PromptTemplate& tpl = prompts_.get("b2_rules");
    auto c = std::make_shared<Call>();
    c->request = rulesRequest(tpl, query, clauses, settings_);
    c->hash = promptHash(c->request);
    if (auto cached = store_.latestRuleSet(job->frame.id); cached && reusable(cached->model_call_id, c->hash)) {
        ++stats_.cached_artifacts;
        job->rules = cached;
        runAssess(job);
        return;
    }
    c->frame_id = job->frame.id;
    c->stage = core::ModelStage::Rules;
    c->tpl = &tpl;
    const auto allowed = job->allowed;
    c->validate = [allowed](const std::string& reply) { return parseRules(reply, allowed).problem; };
    c->ok = [this, job](core::Id call_id, const std::string& reply) {
        const RulesParse parsed = parseRules(reply, job->allowed);
        core::RuleSetRecord set{0, job->frame.id, job->caption->id, job->retrieval_id, call_id, {}};
        for (const auto& r : *parsed.rules)
            set.rules.push_back({0, r.kind, r.position, r.principle, r.criterion, r.clause_ids, r.flags});
        store_.addRuleSet(set);
        job->rules = store_.latestRuleSet(job->frame.id);
        for (const auto& f : parsed.flags) qCInfo(lcStages) << "frame" << job->frame.id << f.c_str();
        runAssess(job);
    };
    c->fail = [this, job](const std::string& why, std::optional<core::Id> call_id) {
        failFrame(job, "rules (B2) failed: " + why, call_id);
    };
    call(c);
}

void AnalysisPipeline::runAssess(std::shared_ptr<FrameJob> job) {
    emit stageStarted(job->frame.id, QStringLiteral("B3"));
    const PromptTemplate& tpl = prompts_.get("b3_assess");
    auto c = std::make_shared<Call>();
    c->request = assessRequest(tpl, job->frame, job->image, job->rules->rules, settings_);
    c->hash = promptHash(c->request);
    std::set<std::string> labels;
    for (const auto& r : job->rules->rules) labels.insert(ruleLabel(r));
    const auto finishOk = [this, job](core::AssessmentRecord a) {
        ++stats_.frames_analysed;
        stats_.frames_unsafe += a.label == core::SafetyLabel::Unsafe;
        emit frameDone(job->frame.id, a.status, a.label, a.severity);
        endJob(job);
    };
    if (auto cached = store_.latestAssessment(job->frame.id); cached && cached->status != core::AssessmentStatus::Failed) {
        if (auto m = reusable(cached->model_call_id, c->hash)) {
            ++stats_.cached_artifacts;
            const AssessmentParse p = parseAssessment(m->raw_reply, labels, settings_.severity);
            if (p.assessment && p.assessment->label != cached->label) {  // thresholds changed since
                core::AssessmentRecord a = *cached;
                a.label = p.assessment->label;
                a.status = core::AssessmentStatus::Ok;
                a.id = store_.addAssessment(a);
                finishOk(a);
            } else {
                finishOk(*cached);
            }
            return;
        }
    }
    c->frame_id = job->frame.id;
    c->stage = core::ModelStage::Assessment;
    c->tpl = &tpl;
    const SeverityPolicy policy = settings_.severity;
    c->validate = [labels, policy](const std::string& reply) { return parseAssessment(reply, labels, policy).problem; };
    c->ok = [this, job, labels, finishOk](core::Id call_id, const std::string& reply) {
        const ParsedAssessment p = *parseAssessment(reply, labels, settings_.severity).assessment;
        core::AssessmentRecord a;
        a.frame_id = job->frame.id;
        a.rule_set_id = job->rules->id;
        a.severity = p.severity;
        a.label = p.label;
        a.reason = p.reason;
        a.category = p.category;
        a.box = p.box;
        a.model_call_id = call_id;
        for (const auto& r : job->rules->rules)
            if (ruleLabel(r) == p.rule_label) a.cited_rule_id = r.id;
        if (!p.flags.empty()) qCInfo(lcStages) << "frame" << job->frame.id << p.flags.c_str();
        a.id = store_.addAssessment(a);
        finishOk(a);
    };
    c->fail = [this, job](const std::string& why, std::optional<core::Id> call_id) {
        failFrame(job, "assessment (B3) failed: " + why, call_id);
    };
    call(c);
}

// A run in which every frame failed has nothing to report on: B4 would call it a walk without
// hazards. It stores a report that says the analysis failed and why (no model writes it), and
// ends failed.
bool AnalysisPipeline::allFailed() {
    if (stats_.frames_failed == 0 || stats_.frames_analysed > 0) return false;
    const auto latest = store_.latestAssessments();
    if (std::any_of(latest.begin(), latest.end(), [](const auto& a) { return a.status != core::AssessmentStatus::Failed; }))
        return false;
    report_started_ = true;
    const int failed = static_cast<int>(latest.size());
    ReportContent content;
    content.format = settings_.report_format;
    content.info = store_.info();
    content.frames_failed = failed;
    content.failure = "All " + std::to_string(failed) + " frame(s) sent to the models failed. The last error: " +
                      last_failure_;
    content.summary = "The analysis failed: no frame could be assessed, so nothing is known about the site's safety.";
    const core::Id report_id =
        store_.addReport({0, settings_.report_format, renderReport(content), std::nullopt, core::wallNow()});
    emit reportReady(report_id);
    end(false, QStringLiteral("The analysis failed: all %1 frame(s) failed, so the stored report says the analysis "
                              "failed and nothing is known about the site's safety. Last error: %2")
                   .arg(failed)
                   .arg(QString::fromStdString(last_failure_)));
    return true;
}

void AnalysisPipeline::failFrame(std::shared_ptr<FrameJob> job, const std::string& why, std::optional<core::Id> call_id) {
    if (cancelled_) {
        ++stats_.frames_interrupted;   // stopped before its answer: neither analysed nor failed
    } else {
        last_failure_ = why;
        core::AssessmentRecord a;
        a.frame_id = job->frame.id;
        if (job->rules) a.rule_set_id = job->rules->id;
        a.status = core::AssessmentStatus::Failed;
        a.reason = why;
        a.model_call_id = call_id;
        store_.addAssessment(a);
        ++stats_.frames_failed;
        qCWarning(lcStages) << "frame" << job->frame.id << "analysis failed:" << why.c_str();
        emit frameDone(job->frame.id, core::AssessmentStatus::Failed, std::nullopt, 0);
    }
    endJob(job);
}

void AnalysisPipeline::endJob(std::shared_ptr<FrameJob>) {
    --active_;
    ++stats_.frames_done;
    emit progress(stats_.frames_done, stats_.frames_queued);
    pump();
}

core::Id AnalysisPipeline::record(const Call& c, const ollama::ChatResult& r, const serving::ServedBy& served) {
    core::ModelCallRecord m;
    m.frame_id = c.frame_id;
    m.stage = c.stage;
    m.model = c.request.model;
    m.model_digest = served.model_digest;
    m.template_id = c.tpl->id;
    m.template_version = c.tpl->version;
    m.prompt_hash = c.hash;
    json options = json::parse(optionsJson(c.request));
    if (const std::string& of = c.repair_of.empty() ? c.retry_of : c.repair_of; !of.empty()) options["repair_of"] = of;
    if (!served.endpoint.empty()) options["endpoint"] = served.endpoint;
    m.options_json = options.dump();
    m.started_at = c.started;
    m.duration_ms = r.total_duration_ns > 0 ? static_cast<double>(r.total_duration_ns) / 1e6 : r.status.total_ms;
    m.load_ms = static_cast<double>(r.load_duration_ns) / 1e6;
    m.prompt_tokens = r.prompt_eval_count;
    m.eval_tokens = r.eval_count;
    m.raw_reply = r.content;
    const SplitReply split = stripThinking(r.content);
    m.thinking = r.thinking.empty() ? split.thinking : r.thinking + (split.thinking.empty() ? "" : "\n" + split.thinking);
    m.error = r.status.error;
    ++stats_.model_calls;
    return store_.addModelCall(m);
}

static std::string tooLong(const ollama::ChatRequest& r, int need, int context, int margin) {
    return "the prompt needs about " + std::to_string(need) + " tokens, more than model " + r.model +
           " has room for: its context is " + std::to_string(context) + " tokens, less " +
           std::to_string(r.options.num_predict.value_or(0)) + " for the reply and " + std::to_string(margin) +
           " to spare; choose a model with a larger context or raise num_ctx";
}

void AnalysisPipeline::noteB4(const ollama::ChatRequest& request, int prompt_eval_count) {
    ++stats_.b4_calls;
    stats_.b4_max_prompt_tokens = std::max({stats_.b4_max_prompt_tokens, budget_.estimate(request), prompt_eval_count});
    stats_.b4_context_tokens = budget_.contextFor(request.model, request.options.num_ctx.value_or(0));
}

// A reply cut short: once more with twice the room to answer (as far as the context allows),
// or with a smaller input when the prompt filled the context. False: nothing left to try.
bool AnalysisPipeline::retryCut(const std::shared_ptr<Call>& c, const std::string& cut) {
    ++stats_.replies_cut;
    qCWarning(lcStages) << "reply cut:" << cut.c_str() << "(" << c->request.model.c_str() << ")";
    if (c->cut_retries >= 2) return false;
    auto rc = std::make_shared<Call>(*c);
    ++rc->cut_retries;
    // Stored as a retry of the request first built, so a later run reuses its reply.
    if (rc->retry_of.empty()) rc->retry_of = c->hash;
    const int predict = c->request.options.num_predict.value_or(0);
    const bool context_full = cut.find("context") != std::string::npos;
    if (!context_full && predict > 0) {
        const int more = std::min(2 * predict, budget_.roomToPredict(c->request));
        if (more > predict) {
            rc->request.options.num_predict = more;
            rc->hash = promptHash(rc->request);
            call(rc);
            return true;
        }
    }
    if (c->smaller) {
        if (auto smaller = c->smaller()) {
            rc->request = std::move(*smaller);
            rc->hash = promptHash(rc->request);
            call(rc);
            return true;
        }
    }
    return false;
}

void AnalysisPipeline::call(std::shared_ptr<Call> c) {
    c->started = core::wallNow();
    const int need = budget_.estimate(c->request);
    if (need > budget_.limit(c->request)) {
        ++stats_.prompts_refused;
        const int context = budget_.contextFor(c->request.model, c->request.options.num_ctx.value_or(0));
        c->fail(tooLong(c->request, need, context, budget_.config().margin_tokens), std::nullopt);
        return;
    }
    auto id_holder = std::make_shared<serving::ChatId>(0);
    *id_holder = chat_.chat(c->stage, c->request, [this, c, id_holder, need](const ollama::ChatResult& r, const serving::ServedBy& served) {
        OverheadScope scope(stats_.overhead_ns);
        requests_.erase(*id_holder);
        if (ended_) return;
        try {
            if (r.status.kind == ollama::ErrorKind::Cancelled) {
                c->fail("cancelled", std::nullopt);
                return;
            }
            const core::Id call_id = record(*c, r, served);
            if (c->stage == core::ModelStage::Report) noteB4(c->request, r.prompt_eval_count);
            if (r.status.ok() && r.prompt_eval_count > need) ++stats_.prompts_over_estimate;
            budget_.observe(c->request, r);
            if (r.status.kind == ollama::ErrorKind::Connection || r.status.kind == ollama::ErrorKind::ModelMissing) {
                // The server is gone or lost a model: every further frame would fail the same way.
                stop_reason_ = QString::fromStdString(r.status.error) +
                               QStringLiteral(" The frames analysed so far are kept; run the analysis again to continue.");
                cancelled_ = true;
                waiting_.clear();
                c->fail(r.status.error, call_id);
                for (auto id : std::set<serving::ChatId>(requests_)) chat_.cancel(id);
                return;
            }
            if (!r.status.ok()) {
                c->fail(r.status.error, call_id);
                return;
            }
            const int context = budget_.contextFor(c->request.model, c->request.options.num_ctx.value_or(0));
            if (const std::string cut = replyCut(c->request, r, context); !cut.empty()) {
                if (!retryCut(c, cut))
                    c->fail(cut + ", and again with more room for the reply or a smaller prompt; choose a model "
                                  "with a larger context or raise num_predict",
                            call_id);
                return;
            }
            const std::string problem = c->validate(r.content);
            if (problem.empty()) {
                c->ok(call_id, r.content);
            } else if (c->repair_of.empty()) {
                ++stats_.repairs;
                auto rc = std::make_shared<Call>(*c);
                rc->repair_of = c->hash;
                rc->request = repairRequest(c->request, r.content, problem, prompts_.get("repair"));
                rc->hash = promptHash(rc->request);
                call(rc);
            } else {
                c->fail("the reply was still invalid after one repair request (" + problem + ")", call_id);
            }
        } catch (const std::exception& e) {
            end(false, QStringLiteral("Analysis stopped: %1").arg(e.what()));
        }
    });
    requests_.insert(*id_holder);
}

}  // namespace sitewalk::ai::stages
