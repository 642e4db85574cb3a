#pragma once
// The analysis queue: B1 caption -> B2 retrieval + rules -> B3 assessment per frame as
// frames arrive, then B4 report over all of them when told the input is complete.
//
// Threads: a QObject living on the AI worker thread together with the chat service (each
// stage's pool of model servers, ai/serving) and the InspectionStore it is given (one store instance per thread). Other threads talk to
// it with queued calls (QMetaObject::invokeMethod) and listen to its signals.
//
// Every model call is recorded in the store, naming the server that answered it
// ("endpoint" in its options). A frame whose inputs, model and prompt are
// unchanged since an earlier run reuses the stored artifacts (cache keyed by prompt hash).
// An invalid reply gets one repair request; then the frame is marked "failed" (raw reply
// kept in its model call) and the run goes on. No prompt is sent that would not fit its
// model's context (TokenBudget, with each model's context from /api/show); a reply cut by
// num_predict is asked again with more room, one cut by the context with a smaller input
// where the stage has one (B4), else the call fails saying so.
//
// B4 is hierarchical: one call per hazard instance, with only that hazard's frames, then one
// summary call over the findings, so a day's walk fits the report model's context.
#include <QObject>
#include <QString>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <set>

#include "ai/ollama/ollama_types.hpp"
#include "ai/serving/chat_service.hpp"
#include "ai/stages/clause_retriever.hpp"
#include "ai/stages/hazard_instances.hpp"
#include "ai/stages/prompt_template.hpp"
#include "ai/stages/stage_requests.hpp"
#include "ai/stages/stage_settings.hpp"
#include "ai/stages/token_budget.hpp"
#include "core/store/inspection_store.hpp"

namespace sitewalk::ai::stages {

// frames_done counts every frame whose job ended: analysed (an assessment, fresh or reused),
// skipped, failed, or interrupted (cancelled, or stopped with the run, before its answer).
struct PipelineStats {
    int frames_queued = 0, frames_skipped = 0, frames_done = 0, frames_failed = 0, frames_unsafe = 0;
    int frames_analysed = 0, frames_interrupted = 0;
    int model_calls = 0, repairs = 0, cached_artifacts = 0;
    std::int64_t overhead_ns = 0;   // time in our own code (requests, parsing, store), model time excluded
    int prompts_refused = 0;        // not sent: they would not fit their model's context
    int prompts_over_estimate = 0;  // the server counted more prompt tokens than we estimated
    int replies_cut = 0;            // cut by num_predict or the context, then retried or failed
    // B4: calls (per hazard, then the summary; reused ones included), the largest prompt in
    // tokens (the server's prompt_eval_count or our estimate, whichever is larger) and the
    // context the report model runs with.
    int b4_calls = 0, b4_max_prompt_tokens = 0, b4_context_tokens = 0;
    int b4_rows_thinned = 0;        // frame rows left out of per-hazard prompts to fit
};

class AnalysisPipeline : public QObject {
    Q_OBJECT
public:
    AnalysisPipeline(core::InspectionStore& store, serving::ChatService& chat, ClauseRetriever& retriever,
                     const PromptLibrary& prompts, StageSettings settings, QObject* parent = nullptr);
    ~AnalysisPipeline() override;

    void setFrameFilter(FrameFilter* filter) { filter_ = filter; }   // not owned; null = analyse all
    const StageSettings& settings() const { return settings_; }
    const PipelineStats& stats() const { return stats_; }

public slots:
    // Checks that every server is reachable and has its stages' models; frames
    // queued meanwhile wait. Without start(), the check runs on the first frame.
    void start();
    void enqueueFrame(qint64 frame_id);
    void enqueueAll();          // every frame already in the store, in capture order
    void finish();              // no more frames: run B4 once the queue is empty
    void cancel();

signals:
    void stageStarted(qint64 frame_id, const QString& stage);
    void frameSkipped(qint64 frame_id, const QString& reason);  // already stored (markSkipped)
    void frameDone(qint64 frame_id, sitewalk::core::AssessmentStatus status,
                   std::optional<sitewalk::core::SafetyLabel> label, int severity);
    void progress(int done, int total);
    void reportReady(qint64 report_id);
    void message(const QString& text);          // warnings a user should see
    void finished(bool ok, const QString& message);

private:
    struct FrameJob;
    struct Call;
    void pump();
    void startJob(std::shared_ptr<FrameJob> job);
    void runCaption(std::shared_ptr<FrameJob> job);
    void runRules(std::shared_ptr<FrameJob> job);
    void runAssess(std::shared_ptr<FrameJob> job);
    void failFrame(std::shared_ptr<FrameJob> job, const std::string& why, std::optional<core::Id> call_id);
    void endJob(std::shared_ptr<FrameJob> job);
    bool allFailed();
    void measureContexts(const std::vector<serving::StageNeed>& needs);
    void runReport();
    struct ReportRun;
    void nextFinding(std::shared_ptr<ReportRun> run);
    void runSummary(std::shared_ptr<ReportRun> run);
    void completeReport(std::shared_ptr<ReportRun> run, core::Id call_id, const std::string& summary);
    void call(std::shared_ptr<Call> c);
    bool retryCut(const std::shared_ptr<Call>& c, const std::string& cut);
    void noteB4(const ollama::ChatRequest& request, int prompt_eval_count);
    core::Id record(const Call& c, const ollama::ChatResult& r, const serving::ServedBy& served);
    std::optional<core::ModelCallRecord> reusable(const std::optional<core::Id>& call_id, const std::string& hash) const;
    void end(bool ok, const QString& text);

    core::InspectionStore& store_;
    serving::ChatService& chat_;
    ClauseRetriever& retriever_;
    const PromptLibrary& prompts_;
    StageSettings settings_;
    FrameFilter* filter_ = nullptr;

    enum class Preflight { NotStarted, Running, Ok, Failed } preflight_ = Preflight::NotStarted;
    std::deque<core::Id> waiting_;
    std::set<core::Id> seen_;
    int active_ = 0;
    bool finishing_ = false, report_started_ = false, ended_ = false, cancelled_ = false;
    std::set<serving::ChatId> requests_;
    QString stop_reason_;
    std::string last_failure_;
    PipelineStats stats_;
    TokenBudget budget_;
};

}  // namespace sitewalk::ai::stages
