#include "ai/stages/analysis_session.hpp"

#include <QEventLoop>
#include <algorithm>
#include <stdexcept>

#include "ai/retrieval/bm25_index.hpp"
#include "ai/retrieval/corpus.hpp"
#include "ai/retrieval/embedding_index.hpp"
#include "ai/retrieval/retriever.hpp"
#include "ai/ollama/ollama_sync.hpp"
#include "ai/stages/frame_filter_adapter.hpp"
#include "ai/stages/retrieval_adapter.hpp"

namespace sitewalk::ai::stages {

AnalysisSession::AnalysisSession(core::InspectionStore& store, SessionOptions options) {
    if (!options.servers && !options.servers_file.empty() && std::filesystem::exists(options.servers_file)) {
        auto read = serving::ServerList::fromFile(options.servers_file);
        if (const auto* problem = std::get_if<QString>(&read)) throw std::runtime_error(problem->toStdString());
        options.servers = std::get<serving::ServerList>(std::move(read));
        int capacity = 0;
        for (const auto& s : options.servers->servers) capacity += s.capacity;
        options.settings.max_frames_in_flight = std::clamp(capacity, 1, serving::kMaxServerCapacity);
    }
    ollama::OllamaConfig embed = options.ollama;
    if (options.servers) {
        pools_ = std::make_unique<serving::StagePools>(*options.servers, options.ollama, options.keys_dir, options.patience);
        const serving::PoolConfig embedders = serving::poolFor(*options.servers, core::ModelStage::Embed, options.ollama,
                                                               options.keys_dir);
        if (!embedders.endpoints.empty()) embed = embedders.endpoints.front().config;
    } else {
        pools_ = std::make_unique<serving::StagePools>(options.ollama);
    }
    client_ = std::make_unique<ollama::OllamaClient>(embed);
    corpus_ = std::make_unique<retrieval::Corpus>(options.regulations.empty()
                                                      ? retrieval::Corpus::loadDefault()
                                                      : retrieval::Corpus::loadDirectory(options.regulations));
    bm25_ = std::make_unique<retrieval::Bm25Index>(*corpus_);
    if (options.retrieval_mode == core::RetrievalMode::Hybrid) {
        const std::string model = options.embedding_model.empty() ? kDefaultEmbeddingModel : options.embedding_model;
        embedder_ = std::make_unique<OllamaEmbedder>(*client_, model);
        try {
            // Learns the digest that keys the cache, and tells a missing model before embedding.
            const ollama::ModelCheck check =
                ollama::checkModelsAndWait(*client_, std::vector<ollama::ModelNeed>{{model, {"embedding"}, "hybrid retrieval"}});
            if (!check.status.ok()) throw retrieval::EmbedError(check.status.error);
            if (!check.missing.empty())
                throw retrieval::EmbedError("the embedding model " + model + " is not installed in Ollama");
            if (!check.incapable.empty())
                throw retrieval::EmbedError("the model " + model +
                                            " does not make embeddings; choose an embedding model such as nomic-embed-text");
            dense_ = std::make_unique<retrieval::EmbeddingIndex>(
                options.embedding_cache.empty()
                    ? retrieval::EmbeddingIndex::build(*corpus_, *embedder_, 32, options.embedding_progress)
                    : retrieval::EmbeddingIndex::loadOrBuild(*corpus_, *embedder_, options.embedding_cache, nullptr,
                                                             options.embedding_progress));
        } catch (const std::exception& e) {
            dense_.reset();
            const QString m = QString::fromStdString(model);
            retrieval_reason_ = QString::fromUtf8(e.what()).trimmed();
            retrieval_note_ =
                QStringLiteral("Hybrid retrieval is not available (%1), so regulations are found by keywords "
                               "(BM25) only; the analysis goes on. To use hybrid retrieval, pull the embedding "
                               "model with `ollama pull %2` and check that Ollama is running, or choose "
                               "Keywords in Settings.")
                    .arg(retrieval_reason_, m);
        }
    }
    retriever_ = dense_ ? std::make_unique<retrieval::Retriever>(*bm25_, *dense_, *embedder_)
                        : std::make_unique<retrieval::Retriever>(*bm25_);
    adapter_ = std::make_unique<RegulationRetriever>(*retriever_);
    prompts_ = std::make_unique<PromptLibrary>(options.prompts.empty() ? PromptLibrary::loadDefault()
                                                                       : PromptLibrary::load(options.prompts));
    pipeline_ = std::make_unique<AnalysisPipeline>(store, *pools_, *adapter_, *prompts_, options.settings);
    if (options.settings.frame_selection) {
        filter_ = std::make_unique<SelectorFrameFilter>();
        pipeline_->setFrameFilter(filter_.get());
    }
}

AnalysisSession::~AnalysisSession() {
    pipeline_.reset();  // cancels its requests while the pools still exist
    adapter_.reset();
    retriever_.reset();
    dense_.reset();
    embedder_.reset();
}

core::RetrievalMode AnalysisSession::retrievalMode() const { return retriever_->mode(); }

void AnalysisSession::start(const std::function<void(const QString&)>& on_line) {
    on_line_ = on_line;
    context_ = std::make_unique<QObject>();
    AnalysisPipeline& p = *pipeline_;
    QObject::connect(&p, &AnalysisPipeline::finished, context_.get(), [this](bool ok, const QString& message) {
        outcome_.ok = ok;
        outcome_.message = retrieval_note_.isEmpty() ? message : message + QLatin1Char(' ') + retrieval_note_;
        done_ = true;
    });
    QObject::connect(&p, &AnalysisPipeline::reportReady, context_.get(), [this](qint64 id) { outcome_.report_id = id; });
    if (on_line_) {
        if (!retrieval_note_.isEmpty()) on_line_(retrieval_note_);
        QObject::connect(&p, &AnalysisPipeline::message, context_.get(), [this](const QString& m) { on_line_(m); });
        QObject::connect(&p, &AnalysisPipeline::frameSkipped, context_.get(), [this](qint64 id, const QString& why) {
            on_line_(QStringLiteral("frame %1: skipped (%2)").arg(id).arg(why));
        });
        QObject::connect(&p, &AnalysisPipeline::frameDone, context_.get(),
                         [this, &p](qint64 id, core::AssessmentStatus status, std::optional<core::SafetyLabel> label,
                                    int severity) {
                             const auto& s = p.stats();
                             const QString head = QStringLiteral("[%1/%2] frame %3: ").arg(s.frames_done + 1).arg(s.frames_queued).arg(id);
                             on_line_(status == core::AssessmentStatus::Failed
                                          ? head + QStringLiteral("analysis failed")
                                          : head + QStringLiteral("%1 (severity %2)")
                                                       .arg(QLatin1String(core::toString(label)))
                                                       .arg(severity));
                         });
    }
    p.start();
}

SessionOutcome AnalysisSession::finishAndWait() {
    if (!context_) start();
    pipeline_->finish();
    while (!done_) {
        QEventLoop loop;
        QObject::connect(pipeline_.get(), &AnalysisPipeline::finished, &loop, &QEventLoop::quit);
        if (!done_) loop.exec();
    }
    outcome_.stats = pipeline_->stats();
    return outcome_;
}

SessionOutcome AnalysisSession::runAll(const std::function<void(const QString&)>& on_line) {
    start(on_line);
    pipeline_->enqueueAll();
    if (on_line && !done_) on_line(QStringLiteral("Analysing %1 frame(s)...").arg(pipeline_->stats().frames_queued));
    return finishAndWait();
}

}  // namespace sitewalk::ai::stages
