#include "runtime/ai_worker.hpp"

#include <QElapsedTimer>
#include <QLoggingCategory>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "ai/ollama/ollama_config.hpp"
#include "runtime/inspection_map.hpp"

Q_LOGGING_CATEGORY(lcAiWorker, "sitewalk.runtime.ai")

namespace sitewalk::runtime {

AiWorker::AiWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<AiWorkerOptions>();
    qRegisterMetaType<FrameVerdict>();
}

AiWorker::~AiWorker() { close(); }

void AiWorker::configure(const AiWorkerOptions& options) { options_ = options; }

void AiWorker::setMapFromOdom(const core::Pose3& map_from_odom, bool tracking) {
    const std::lock_guard lock(intake_mutex_);
    map_from_odom_ = map_from_odom;
    tracking_ = tracking;
}

void AiWorker::offerFrame(std::shared_ptr<const SourceFrame> frame) {
    if (!frame || frame->image.bytes.empty()) return;
    std::optional<core::Pose3> pose;
    {
        const std::lock_guard lock(intake_mutex_);
        const double t = frame->image.stamp.seconds();
        const double period = options_.frame_rate > 0 ? 1.0 / options_.frame_rate : 1.0;
        const bool burst = burst_.load() > 0;
        if (!burst && !(recording_ && t - last_taken_s_ >= period * 0.95)) return;
        if (burst) --burst_;
        last_taken_s_ = t;
        if (tracking_ && frame->odom_base) pose = map_from_odom_ * *frame->odom_base;
    }
    QMetaObject::invokeMethod(this, [this, frame = std::move(frame), pose] { store(frame, pose); }, Qt::QueuedConnection);
}

QString AiWorker::inspectionDir() const {
    return store_ ? QString::fromStdString(store_->dir().string()) : QString();
}

bool AiWorker::ensureStore(const SourceFrame& first) {
    if (store_) return true;
    const std::filesystem::path dir = newInspectionFolder(options_.inspections, options_.label.toStdString());
    InspectionSetup setup = options_.setup;
    if (!setup.camera) setup.camera = first.camera;
    if (setup.settings.empty()) {
        setup.settings = {{"analysis", options_.session.settings.toJson()},
                          {"frame_rate", options_.frame_rate},
                          {"retrieval", core::toString(options_.session.retrieval_mode)},
                          {"ollama", ai::ollama::displayEndpoint(options_.session.ollama.endpoint).toStdString()}};
        if (options_.session.retrieval_mode == core::RetrievalMode::Hybrid) setup.settings["embedding_model"] = options_.session.embedding_model;
    }
    try {
        store_ = createInspection(dir, setup);
    } catch (const std::exception& e) {
        emit problem(tr("The inspection could not be created in %1: %2. Frames are not being recorded; "
                        "check the folder in the settings or free some disk space.")
                         .arg(QString::fromStdString(dir.string()), QString::fromUtf8(e.what())));
        return false;
    }
    recorder_ = std::make_unique<FrameRecorder>(*store_, frameSource(setup.kind, setup.source));
    t0_ = first.image.stamp.seconds();
    emit inspectionCreated(QString::fromStdString(store_->dir().string()));
    return true;
}

std::optional<core::Pose3> AiWorker::poseNow(const SourceFrame& frame) {
    const std::lock_guard lock(intake_mutex_);
    if (!tracking_ || !frame.odom_base) return std::nullopt;
    return map_from_odom_ * *frame.odom_base;
}

void AiWorker::store(std::shared_ptr<const SourceFrame> frame, std::optional<core::Pose3> pose) {
    const auto pose_of = [this](const std::shared_ptr<const SourceFrame>& f) { return poseNow(*f); };
    if (!frame->odom_base) {  // off a robot there is nothing to wait for
        flushWaiting();
        storeNow(frame, pose);
        return;
    }
    for (const auto& [f, p] : gate_.offer(std::move(frame), pose, pose_of)) storeNow(f, p);
}

void AiWorker::flushWaiting() {
    for (const auto& [f, p] : gate_.flush([this](const std::shared_ptr<const SourceFrame>& w) { return poseNow(*w); }))
        storeNow(f, p);
}

void AiWorker::storeNow(const std::shared_ptr<const SourceFrame>& frame, const std::optional<core::Pose3>& pose) {
    if (!ensureStore(*frame)) return;
    core::FrameRecord rec;
    try {
        rec = recorder_->record(frame->image, pose, frame->truth ? std::optional(*frame->truth) : std::nullopt);
    } catch (const std::exception& e) {
        emit problem(tr("A frame could not be saved: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    order_.push_back(rec.id);
    if (const auto recording = foxglove_ ? foxglove_->recording() : nullptr) recordForFoxglove([&] {
        recording->addFrame(rec, frame->image.bytes);
    });
    emit frameStored(verdictFor(rec, t0_, std::nullopt, std::nullopt));
    held_.push_back(rec.id);
    // While a session is being built (hybrid retrieval embeds the regulations in a local event
    // loop, so frames keep arriving here), it takes the frames stored meanwhile once it is up.
    if (!opening_) {
        if (ensureSession()) drainHeld();
        held_.clear();  // stalled: retry() queues every frame without a verdict
    }
    emitQueue();
}

void AiWorker::recordForFoxglove(const std::function<void()>& write) {
    try {
        write();
    } catch (const std::exception& e) {
        // Said once: the file keeps every chunk written before (a streaming reader reads them).
        if (!foxglove_failed_)
            emit problem(tr("The recording for Foxglove could not go on: %1").arg(QString::fromUtf8(e.what())));
        foxglove_failed_ = true;
    }
}

void AiWorker::drainHeld() {
    for (core::Id id : held_) session_->pipeline().enqueueFrame(id);
    held_.clear();
    if (finish_held_) {
        finish_held_ = false;
        session_->pipeline().finish();
    }
}

bool AiWorker::ensureSession() {
    if (session_ && !session_ended_) return true;
    if (stalled_) return false;  // waits for retry()
    if (opening_) return false;  // being built further up the stack (see store())
    session_context_.reset();
    session_.reset();
    // Without a cache that fits (none yet, or one of another model or corpus), hybrid retrieval
    // embeds every regulation clause before the first frame. The index says so with its first
    // count; it alone knows whether its cache fits.
    bool embeds_corpus = false;
    QElapsedTimer clock;
    clock.start();
    opening_ = true;
    try {
        ai::stages::SessionOptions session_options = options_.session;
        if (session_options.retrieval_mode == core::RetrievalMode::Hybrid)
            session_options.embedding_progress = [this, &embeds_corpus](int done, int total) {
                if (!embeds_corpus) {
                    embeds_corpus = true;
                    emit retrievalPreparing(QString::fromStdString(options_.session.embedding_model));
                }
                emit retrievalProgress(done, total);
            };
        session_ = std::make_unique<ai::stages::AnalysisSession>(*store_, session_options);
        opening_ = false;
    } catch (const std::exception& e) {
        opening_ = false;
        if (embeds_corpus) emit retrievalPrepared(false, clock.elapsed() / 1000.0);
        if (close_held_) {
            close_held_ = false;
            close();
            return false;
        }
        stalled_ = true;
        emit problem(tr("The analysis cannot start: %1").arg(QString::fromUtf8(e.what())));
        emit stalledChanged(true, waiting());
        return false;
    }
    if (close_held_) {  // close() came while the session was being built
        close_held_ = false;
        close();
        return false;
    }
    session_ended_ = false;
    if (embeds_corpus) emit retrievalPrepared(session_->retrievalMode() == core::RetrievalMode::Hybrid, clock.elapsed() / 1000.0);
    if (!session_->retrievalFallbackReason().isEmpty())
        emit problem(tr("Hybrid retrieval is not available (%1), so regulations are found by keywords only; the "
                        "analysis goes on. To use it, pull the embedding model with `ollama pull %2` and check "
                        "that Ollama is running, or choose Keywords in Settings.")
                         .arg(session_->retrievalFallbackReason(),
                              QString::fromStdString(options_.session.embedding_model)));
    session_context_ = std::make_unique<QObject>();
    auto& p = session_->pipeline();
    connect(&p, &ai::stages::AnalysisPipeline::frameDone, session_context_.get(),
            [this](qint64 id, core::AssessmentStatus status, std::optional<core::SafetyLabel>, int) {
                onFrameDone(id, status);
            });
    connect(&p, &ai::stages::AnalysisPipeline::frameSkipped, session_context_.get(),
            [this](qint64 id, const QString& why) {
        skipped_.insert(id);
        // The pipeline has stored the skip (a reopened inspection shows it); the timeline shows it now.
        std::optional<core::FrameSkip> skip = core::FrameSkip{id, why.toStdString(), core::wallNow()};
        if (const auto frame = store_->frame(id))
            emit frameAnalysed(verdictFor(*frame, t0_, std::nullopt, store_->override_(id), skip));
        emitQueue();
    });
    connect(&p, &ai::stages::AnalysisPipeline::reportReady, session_context_.get(), [this](qint64 report_id) {
        report_wanted_ = false;
        emit reportReady(inspectionDir(), report_id);
    });
    connect(&p, &ai::stages::AnalysisPipeline::message, session_context_.get(),
            [](const QString& m) { qCInfo(lcAiWorker) << m; });
    connect(&p, &ai::stages::AnalysisPipeline::finished, session_context_.get(),
            [this](bool ok, const QString& message) { onFinished(ok, message); });
    for (ai::serving::EndpointPool* pool : session_->pools().pools())
        connect(pool, &ai::serving::EndpointPool::endpointChanged, session_context_.get(), [this] { emitServers(); });
    emitServers();
    session_->start();
    return !session_ended_;
}

void AiWorker::onFrameDone(qint64 frame_id, core::AssessmentStatus status) {
    done_.insert(frame_id);
    const auto frame = store_->frame(frame_id);
    if (!frame) return;
    const auto assessment = store_->latestAssessment(frame_id);
    const auto override_ = store_->override_(frame_id);
    emit frameAnalysed(verdictFor(*frame, t0_, assessment, override_));
    if (const auto recording = foxglove_ ? foxglove_->recording() : nullptr) recordForFoxglove([&] {
        core::FrameTrace t;
        t.frame = *frame;
        t.assessment = assessment;
        t.override_ = override_;
        recording->addVerdict(t);
    });
    if (status == core::AssessmentStatus::Failed)
        emit problem(tr("Frame %1 could not be analysed: %2. It is marked failed; Mission ▸ Retry analysis tries again.")
                         .arg(frame->index + 1)
                         .arg(assessment ? QString::fromStdString(assessment->reason) : tr("no answer")));
    emitQueue();
}

void AiWorker::onFinished(bool ok, const QString& message) {
    session_ended_ = true;
    qCInfo(lcAiWorker) << "analysis finished" << ok << message;
    if (ok) return;
    if (message.contains(QLatin1String("cancelled"), Qt::CaseInsensitive) && !stalled_) return;
    // Ollama down, a model missing, ...: every waiting frame stays pending until retry().
    stalled_ = true;
    const int n = waiting();
    emit problem(tr("The analysis stopped: %1 %n frame(s) wait for analysis; they are kept and analysed when you "
                    "retry (Mission ▸ Retry analysis) or when Ollama answers again.", nullptr, n)
                     .arg(message));
    emit stalledChanged(true, n);
}

int AiWorker::waiting() const {
    int n = 0;
    for (core::Id id : order_) n += !done_.count(id) && !skipped_.count(id);
    return n;
}

void AiWorker::finishInput() {
    flushWaiting();
    if (!store_) return;
    report_wanted_ = true;
    if (opening_) {
        finish_held_ = true;  // after the frames stored meanwhile
        return;
    }
    if (ensureSession()) {
        drainHeld();
        session_->pipeline().finish();
    }
}

void AiWorker::retry() {
    if (!store_ || opening_) return;  // a session being built takes every stored frame anyway
    stalled_ = false;
    held_.clear();  // queued below with every frame without a verdict
    finish_held_ = false;  // report_wanted_ asks for the report below
    session_ended_ = true;  // a fresh session: the old one accepts no more frames
    if (!ensureSession()) return;
    emit stalledChanged(false, 0);
    // Every frame without a final verdict: never analysed, or failed before.
    int queued = 0;
    for (core::Id id : order_) {
        if (skipped_.count(id)) continue;
        const auto a = store_->latestAssessment(id);
        if (a && a->status != core::AssessmentStatus::Failed) continue;
        done_.erase(id);
        session_->pipeline().enqueueFrame(id);
        ++queued;
    }
    qCInfo(lcAiWorker) << "retry:" << queued << "frame(s) queued again";
    if (report_wanted_) session_->pipeline().finish();
    emitQueue();
}

void AiWorker::close() {
    if (opening_) {  // the session being built holds the store: close once it is up
        close_held_ = true;
        return;
    }
    flushWaiting();  // they belong to this inspection
    session_context_.reset();
    session_.reset();
    if (store_) store_->setEnded(core::wallNow());
    recorder_.reset();
    store_.reset();
    order_.clear();
    done_.clear();
    skipped_.clear();
    held_.clear();
    gate_ = decltype(gate_)();
    stalled_ = session_ended_ = report_wanted_ = finish_held_ = false;
    t0_ = -1;
}

void AiWorker::recordMap() {
    if (!store_) return;
    try {
        recordMapFiles(*store_);
    } catch (const std::exception& e) {
        emit problem(tr("The SLAM map could not be recorded with the inspection: %1").arg(QString::fromUtf8(e.what())));
    }
}

void AiWorker::emitServers() {
    if (!session_) return;
    // A server in several stages' pools is shown once, with its load summed.
    struct Seen {
        QString endpoint;
        bool down = false;
        int busy = 0, capacity = 0;
    };
    std::vector<Seen> seen;
    for (const ai::serving::EndpointPool* pool : session_->pools().pools())
        for (int i = 0; i < pool->endpointCount(); ++i) {
            const ai::serving::EndpointState st = pool->state(i);
            auto it = std::find_if(seen.begin(), seen.end(), [&](const Seen& s) { return s.endpoint == st.endpoint; });
            if (it == seen.end()) it = seen.insert(seen.end(), Seen{st.endpoint});
            it->down = it->down || st.health == ai::serving::EndpointHealth::Down;
            it->busy += st.busy;
            it->capacity += st.capacity;
        }
    if (seen.size() < 2) return;   // one server: the Ollama indicator says it all
    QStringList parts;
    bool all_up = true;
    for (const Seen& s : seen) {
        const QString host = QUrl(s.endpoint).authority().isEmpty() ? s.endpoint : QUrl(s.endpoint).authority();
        all_up = all_up && !s.down;
        parts << (s.down ? tr("%1 down").arg(host) : tr("%1 busy %2 of %3").arg(host).arg(s.busy).arg(s.capacity));
    }
    emit serversChanged(tr("Model servers: %1").arg(parts.join(QStringLiteral(" · "))), all_up);
}

void AiWorker::emitQueue() {
    int done = 0;
    for (core::Id id : order_) done += done_.count(id) || skipped_.count(id);
    emit queueChanged(done, static_cast<int>(order_.size()));
}

}  // namespace sitewalk::runtime
