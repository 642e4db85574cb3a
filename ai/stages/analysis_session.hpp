#pragma once
// Everything one analysis run needs, wired together: each stage's pool of model servers
// (ai/serving StagePools: the servers file, or the one configured endpoint), the regulation
// corpus with BM25 retrieval, the prompt library, frame selection and the pipeline.
// Used by the CLI (analyze, mission) and the GUI's AI worker.
//
// Threads: construct, use and destroy it on one thread (the AI worker); the store given
// must belong to that thread too.
#include <QObject>
#include <QString>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "ai/ollama/ollama_client.hpp"
#include "ai/serving/server_list.hpp"
#include "ai/serving/stage_pools.hpp"
#include "ai/stages/analysis_pipeline.hpp"
#include "ai/stages/ollama_embedder.hpp"
#include "ai/stages/stage_settings.hpp"

namespace sitewalk::ai::retrieval {
class Corpus;
class Bm25Index;
class Retriever;
class EmbeddingIndex;
}  // namespace sitewalk::ai::retrieval

namespace sitewalk::ai::stages {

class RegulationRetriever;
class SelectorFrameFilter;
class OllamaEmbedder;

struct SessionOptions {
    // The one server of a run without a servers file; with one, the patience settings
    // (time-outs, retries) every server gets.
    ollama::OllamaConfig ollama;
    // Each stage's servers (see server_list.hpp); none: `ollama` serves every stage.
    std::optional<serving::ServerList> servers;
    // Without `servers`: a servers file read when the session starts, if it exists (the
    // console's); its servers' slots then set how many frames are in flight.
    std::filesystem::path servers_file;
    std::filesystem::path keys_dir;      // where the servers' API keys are kept
    serving::PoolConfig patience;        // probe and fail-over settings of the pools
    StageSettings settings;
    std::filesystem::path regulations;   // empty: the installed regulations/
    std::filesystem::path prompts;       // empty: the installed resources/prompts/
    // Keywords only (BM25), or hybrid: keywords and embeddings from Ollama's /api/embed.
    // Hybrid falls back to BM25 when the embedding index cannot be built (see retrievalNote()).
    core::RetrievalMode retrieval_mode = core::RetrievalMode::Bm25;
    std::string embedding_model = kDefaultEmbeddingModel;
    std::filesystem::path embedding_cache;  // empty: built each run, not cached
    // Called on the session's thread while hybrid retrieval embeds the corpus (not when
    // the cache is used): clauses done so far, and in all.
    std::function<void(int done, int total)> embedding_progress;
};

struct SessionOutcome {
    bool ok = false;
    QString message;
    PipelineStats stats;
    std::optional<core::Id> report_id;
};

class AnalysisSession {
public:
    // Throws std::runtime_error (CorpusError, PromptError, a bad servers file) with a message a
    // user can act on.
    AnalysisSession(core::InspectionStore& store, SessionOptions options);
    ~AnalysisSession();

    AnalysisPipeline& pipeline() { return *pipeline_; }
    // The embedding client (hybrid retrieval): the first server of the embed stage.
    ollama::OllamaClient& client() { return *client_; }
    serving::StagePools& pools() { return *pools_; }
    // What the retrieval really uses.
    core::RetrievalMode retrievalMode() const;
    // Empty, or why hybrid retrieval fell back to keywords and what to do about it; also
    // sent as the first progress line and appended to the outcome message.
    const QString& retrievalNote() const { return retrieval_note_; }
    // Just the reason of that fall-back (e.g. the server's error), for callers that word
    // the note themselves (the console, translated).
    const QString& retrievalFallbackReason() const { return retrieval_reason_; }

    // Analyses every frame in the store, then writes the report, running a local event
    // loop until done. `on_line` gets one line of progress per frame.
    SessionOutcome runAll(const std::function<void(const QString&)>& on_line = {});

    // For live runs (a mission): start(), then pipeline().enqueueFrame(id) for each frame
    // as it is stored, then finishAndWait() once the last frame is in.
    void start(const std::function<void(const QString&)>& on_line = {});
    SessionOutcome finishAndWait();

private:
    std::unique_ptr<ollama::OllamaClient> client_;
    std::unique_ptr<serving::StagePools> pools_;
    std::unique_ptr<retrieval::Corpus> corpus_;
    std::unique_ptr<retrieval::Bm25Index> bm25_;
    std::unique_ptr<OllamaEmbedder> embedder_;
    std::unique_ptr<retrieval::EmbeddingIndex> dense_;
    std::unique_ptr<retrieval::Retriever> retriever_;
    std::unique_ptr<RegulationRetriever> adapter_;
    std::unique_ptr<PromptLibrary> prompts_;
    std::unique_ptr<SelectorFrameFilter> filter_;
    std::unique_ptr<AnalysisPipeline> pipeline_;
    std::unique_ptr<QObject> context_;   // owns the progress connections
    std::function<void(const QString&)> on_line_;
    SessionOutcome outcome_;
    QString retrieval_note_;
    QString retrieval_reason_;
    bool done_ = false;
};

}  // namespace sitewalk::ai::stages
