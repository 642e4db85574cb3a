#pragma once
// A live inspection's workers, their threads and the wiring between them: the one owner of
// the runtime's threads. SLAM (AutonomyWorker), navigation (MissionWorker) and the analysis
// (AiWorker) live as long as this object; a robot link (RobotWorker) is attached per
// connection. Sweeps go from the link's thread straight to SLAM and navigation, camera
// frames to the analysis, the robot's state to navigation and its commands back to the
// robot; the map <- odom correction reaches navigation and the analysis after every sweep.
// While a route runs its frames are recorded; when it ends the analysis writes the report
// and SLAM's map is saved into the inspection's maps/.
//
// Threads: lives on the main thread, as do its signals; callers (the console's panels) talk
// to the workers through it or through their queued slots.
#include <QObject>
#include <QPointer>
#include <QString>
#include <filesystem>
#include <optional>

#include "runtime/ai_worker.hpp"
#include "runtime/autonomy_worker.hpp"
#include "runtime/foxglove_slot.hpp"
#include "runtime/mission_worker.hpp"
#include "runtime/robot_worker.hpp"

class QThread;

namespace sitewalk::runtime {

class LiveRuntime : public QObject {
    Q_OBJECT
public:
    explicit LiveRuntime(QObject* parent = nullptr);
    ~LiveRuntime() override;  // detaches the robot, then stops and joins every thread

    AutonomyWorker* autonomy() const { return autonomy_; }
    MissionWorker* mission() const { return mission_; }
    AiWorker* analysis() const { return analysis_; }
    // The attached robot (null when none).
    RobotWorker* robot() const { return robot_; }

    // A robot worker on a thread of its own for the link `factory` makes, wired to SLAM,
    // navigation and the analysis. SLAM, navigation and the analysis start afresh; the next
    // recorded frame opens a new inspection with `options`. Connect to the returned worker's
    // signals, then call connectLink(); nothing is sent to the link before.
    RobotWorker* attachRobot(RobotLinkFactory factory, const AiWorkerOptions& options);
    // Starts the attached robot's link (queued on its thread).
    void connectLink();
    // Stops the route, the recording and the link, and joins the robot's thread.
    void detachRobot();

    // The route / a goal on the mission thread (queued). The robot is re-armed first: this
    // is the operator's go after an emergency stop.
    void startMission(const core::nav::Mission& mission);
    void goTo(const core::Pose2& goal);
    // At once, from any thread: no mission command leaves after this, recording stops.
    void haltMission();

    // Records the live walk for Foxglove into `path` (core/review/mcap_recording.hpp) until
    // stopFoxgloveRecording(): every sweep with SLAM's correction, each stored frame and each
    // verdict. Replaces a recording in progress. Throws core::review::McapError with a sentence.
    void startFoxgloveRecording(const std::filesystem::path& path);
    // Finishes the file (its summary and index); what it holds. Nothing when none runs.
    std::optional<core::review::McapRecordingStats> stopFoxgloveRecording();
    bool foxgloveRecording() const { return foxglove_->recording() != nullptr; }

    // The live inspection's folder (empty until its first frame is stored).
    QString inspectionDir() const { return inspection_dir_; }

signals:
    // Something went wrong that a user should know, in plain words with what to do.
    void problem(const QString& text);

private:
    void onProgress(const MissionProgress& p);
    void onNote(const MissionNote& note);
    // Saves the SLAM map into the inspection; `then_finish`: then ends the analysis input.
    void saveMapToInspection(bool then_finish = false);

    QThread* autonomy_thread_;
    AutonomyWorker* autonomy_;
    QThread* mission_thread_;
    MissionWorker* mission_;
    QThread* analysis_thread_;
    AiWorker* analysis_;
    QThread* robot_thread_ = nullptr;
    QPointer<RobotWorker> robot_;
    QList<QMetaObject::Connection> robot_connections_;
    QString inspection_dir_;
    bool route_active_ = false;
    std::shared_ptr<FoxgloveSlot> foxglove_ = std::make_shared<FoxgloveSlot>();
};

}  // namespace sitewalk::runtime
