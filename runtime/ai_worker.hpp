#pragma once
// The live analysis on its own QThread: records the camera frames of a mission into a new
// inspection (at the configured frame rate, with the robot's SLAM pose) and runs each
// through the four AI stages (ai/stages AnalysisSession) against the configured Ollama.
// When the input ends (the mission is over) the report stage (B4) runs.
//
// No frame is lost when Ollama is down or a reply is malformed: the frame is stored first;
// a frame whose analysis could not run stays pending (and one whose reply stayed invalid is
// marked failed), and retry() runs the analysis again on every frame without a verdict.
//
// Threads: offerFrame() from any thread (the link's); the slots run on the worker's thread,
// which owns the inspection store and the session.
#include <QObject>
#include <QString>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <set>

#include "ai/stages/analysis_session.hpp"
#include "runtime/verdict.hpp"
#include "core/store/inspection_store.hpp"
#include "runtime/first_pose_gate.hpp"
#include "runtime/foxglove_slot.hpp"
#include "runtime/frame_source.hpp"
#include "runtime/frame_recorder.hpp"
#include "runtime/inspection_setup.hpp"
#include "runtime/meta_types.hpp"

namespace sitewalk::runtime {

struct AiWorkerOptions {
    ai::stages::SessionOptions session;
    double frame_rate = 1.0;             // frames per second (robot clock) kept while recording
    std::filesystem::path inspections;   // parent folder of new inspections
    QString label = QStringLiteral("live");  // folder name suffix ("sim-A", "go2")
    InspectionSetup setup;      // kind, site, source, robot; settings filled in if empty
};

class AiWorker : public QObject {
    Q_OBJECT
public:
    explicit AiWorker(QObject* parent = nullptr);
    ~AiWorker() override;

    // Any thread: a camera frame with the odometry at its arrival (and, from the simulator,
    // its truth for evaluation). Kept when recording (at the frame rate) or when a burst
    // capture asked for it; the rest is dropped here.
    void offerFrame(std::shared_ptr<const SourceFrame> frame);
    // Any thread.
    void setRecording(bool on) { recording_ = on; }
    void captureBurst(int frames) { burst_ += frames; }
    // Before the first frame: where stored frames and verdicts are also recorded for Foxglove
    // while a recording runs (LiveRuntime's).
    void setFoxgloveSlot(std::shared_ptr<const FoxgloveSlot> slot) { foxglove_ = std::move(slot); }
    // Any thread: the newest localization; frames taken while it is not tracking are stored without a pose.
    void setMapFromOdom(const core::Pose3& map_from_odom, bool tracking = true);

    // Worker thread (tests, diagnostics)
    QString inspectionDir() const;
    int storedFrames() const { return static_cast<int>(order_.size()); }

public slots:
    void configure(const sitewalk::runtime::AiWorkerOptions& options);
    // No more frames for now: write the report once every frame is analysed.
    void finishInput();
    // Runs the analysis again on every frame without a verdict (and writes the report if it
    // was asked for).
    void retry();
    // Ends the inspection (the next recorded frame starts a new one).
    void close();
    // Records the map files SLAM wrote into the inspection's maps/.
    void recordMap();

signals:
    void inspectionCreated(const QString& dir);
    void frameStored(const sitewalk::runtime::FrameVerdict& pending);
    void frameAnalysed(const sitewalk::runtime::FrameVerdict& verdict);
    // Frames with a final answer (verdict or skipped as a near-duplicate) of all stored.
    void queueChanged(int done, int total);
    void reportReady(const QString& dir, qint64 report_id);
    // A problem a user should know about, in plain words with what to do.
    void problem(const QString& text);
    // Hybrid retrieval's first analysis embeds the whole regulation corpus (then cached): said
    // before it starts (frames wait meanwhile) and when it is done (`hybrid` false: it fell
    // back to keywords, and problem() says why).
    void retrievalPreparing(const QString& embedding_model);
    void retrievalPrepared(bool hybrid, double seconds);
    // While the regulations are embedded: clauses done so far, and in all.
    void retrievalProgress(int done, int total);
    // With several model servers (a servers file): each one's state and load, in one line;
    // `all_up` false while one is down.
    void serversChanged(const QString& text, bool all_up);
    // True while frames wait because the analysis stopped (Ollama down, models missing).
    void stalledChanged(bool stalled, int waiting);

private:
    // Frames taken before localization's first pose wait in gate_ (first_pose_gate.hpp).
    void store(std::shared_ptr<const SourceFrame> frame, std::optional<core::Pose3> pose);
    void storeNow(const std::shared_ptr<const SourceFrame>& frame, const std::optional<core::Pose3>& pose);
    void flushWaiting();
    std::optional<core::Pose3> poseNow(const SourceFrame& frame);
    bool ensureStore(const SourceFrame& first);
    bool ensureSession();
    void recordForFoxglove(const std::function<void()>& write);
    void drainHeld();  // after ensureSession(): queue the frames stored while it was built
    void onFrameDone(qint64 frame_id, core::AssessmentStatus status);
    void onFinished(bool ok, const QString& message);
    void emitQueue();
    void emitServers();
    int waiting() const;

    AiWorkerOptions options_;
    std::unique_ptr<core::InspectionStore> store_;
    std::unique_ptr<FrameRecorder> recorder_;
    std::unique_ptr<ai::stages::AnalysisSession> session_;
    std::unique_ptr<QObject> session_context_;  // owns the connections to the session's pipeline
    bool session_ended_ = false, report_wanted_ = false, stalled_ = false;
    double t0_ = -1;
    std::vector<core::Id> order_;              // stored frames, capture order
    std::set<core::Id> done_;                  // verdict or failed
    std::set<core::Id> skipped_;               // near-duplicates the selection skipped
    // Building a session can take a while (hybrid retrieval embeds the regulations first) and
    // runs a local event loop: frames stored meanwhile wait in held_, and a finishInput() or
    // close() meanwhile is done once the session is up.
    bool opening_ = false, finish_held_ = false, close_held_ = false;
    std::vector<core::Id> held_;
    FirstPoseGate<std::shared_ptr<const SourceFrame>> gate_;

    // Frame intake (any thread)
    std::atomic<bool> recording_{false};
    std::atomic<int> burst_{0};
    std::mutex intake_mutex_;
    double last_taken_s_ = -1e18;
    core::Pose3 map_from_odom_ = core::Pose3::Identity();
    bool tracking_ = false;  // no pose until localization gives one
    std::shared_ptr<const FoxgloveSlot> foxglove_;
    bool foxglove_failed_ = false;
};

}  // namespace sitewalk::runtime

Q_DECLARE_METATYPE(sitewalk::runtime::AiWorkerOptions)
