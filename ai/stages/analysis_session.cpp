#include "ai/stages/analysis_session.hpp"

#include <QEventLoop>

#include "ai/retrieval/bm25_index.hpp"
#include "ai/retrieval/corpus.hpp"
#include "ai/retrieval/retriever.hpp"
#include "ai/stages/frame_filter_adapter.hpp"
#include "ai/stages/retrieval_adapter.hpp"

namespace sitewalk::ai::stages {

AnalysisSession::AnalysisSession(core::InspectionStore& store, SessionOptions options) {
    client_ = std::make_unique<ollama::OllamaClient>(options.ollama);
    corpus_ = std::make_unique<retrieval::Corpus>(options.regulations.empty()
                                                      ? retrieval::Corpus::loadDefault()
                                                      : retrieval::Corpus::loadDirectory(options.regulations));
    bm25_ = std::make_unique<retrieval::Bm25Index>(*corpus_);
    retriever_ = std::make_unique<retrieval::Retriever>(*bm25_);
    adapter_ = std::make_unique<RegulationRetriever>(*retriever_);
    prompts_ = std::make_unique<PromptLibrary>(options.prompts.empty() ? PromptLibrary::loadDefault()
                                                                       : PromptLibrary::load(options.prompts));
    pipeline_ = std::make_unique<AnalysisPipeline>(store, *client_, *adapter_, *prompts_, options.settings);
    if (options.settings.frame_selection) {
        filter_ = std::make_unique<SelectorFrameFilter>();
        pipeline_->setFrameFilter(filter_.get());
    }
}

AnalysisSession::~AnalysisSession() {
    pipeline_.reset();  // cancels its requests while the client still exists
}

void AnalysisSession::start(const std::function<void(const QString&)>& on_line) {
    on_line_ = on_line;
    context_ = std::make_unique<QObject>();
    AnalysisPipeline& p = *pipeline_;
    QObject::connect(&p, &AnalysisPipeline::finished, context_.get(), [this](bool ok, const QString& message) {
        outcome_.ok = ok;
        outcome_.message = message;
        done_ = true;
    });
    QObject::connect(&p, &AnalysisPipeline::reportReady, context_.get(), [this](qint64 id) { outcome_.report_id = id; });
    if (on_line_) {
        QObject::connect(&p, &AnalysisPipeline::message, context_.get(), [this](const QString& m) { on_line_(m); });
        QObject::connect(&p, &AnalysisPipeline::frameSkipped, context_.get(), [this](qint64 id, const QString& why) {
            on_line_(QStringLiteral("frame %1: skipped (%2)").arg(id).arg(why));
        });
        QObject::connect(&p, &AnalysisPipeline::frameDone, context_.get(),
                         [this, &p](qint64 id, const QString& status, const QString& label, int severity) {
                             const auto& s = p.stats();
                             const QString head = QStringLiteral("[%1/%2] frame %3: ").arg(s.frames_done + 1).arg(s.frames_queued).arg(id);
                             on_line_(status == QLatin1String("failed")
                                          ? head + QStringLiteral("analysis failed")
                                          : head + QStringLiteral("%1 (severity %2)").arg(label).arg(severity));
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
