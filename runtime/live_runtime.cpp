#include "runtime/live_runtime.hpp"

#include <QThread>
#include <filesystem>

#include "runtime/inspection_map.hpp"
#include "runtime/worker_threads.hpp"

namespace sitewalk::runtime {

using core::nav::MissionEvent;
using core::nav::MissionState;

namespace {

bool active(MissionState s) { return s == MissionState::Running || s == MissionState::Paused; }

template <class Worker>
QThread* onThreadOfItsOwn(Worker* worker, const char* name, QObject* parent) {
    auto* thread = new QThread(parent);
    thread->setObjectName(name);
    worker->moveToThread(thread);
    QObject::connect(thread, &QThread::finished, worker, &QObject::deleteLater);
    return thread;
}

}  // namespace

LiveRuntime::LiveRuntime(QObject* parent) : QObject(parent) {
    autonomy_ = new AutonomyWorker;
    autonomy_thread_ = onThreadOfItsOwn(autonomy_, "sitewalk-autonomy", this);
    mission_ = new MissionWorker;
    mission_thread_ = onThreadOfItsOwn(mission_, "sitewalk-mission", this);
    analysis_ = new AiWorker;
    analysis_thread_ = onThreadOfItsOwn(analysis_, "sitewalk-ai", this);

    // Where localization puts the robot: navigation plans in it, frames are stored with it
    // (set directly from SLAM's thread: the analysis reads it when a frame arrives).
    AiWorker* analysis = analysis_;
    connect(autonomy_, &AutonomyWorker::mapFromOdomChanged, mission_, &MissionWorker::setMapFromOdom);
    std::shared_ptr<FoxgloveSlot> foxglove = foxglove_;
    analysis_->setFoxgloveSlot(foxglove);
    connect(autonomy_, &AutonomyWorker::mapFromOdomChanged, autonomy_,
            [analysis, foxglove](const core::Pose3& correction, bool tracking) {
                analysis->setMapFromOdom(correction, tracking);
                foxglove->setMapFromOdom(correction);
            },
            Qt::DirectConnection);
    connect(autonomy_, &AutonomyWorker::costmapUpdated, mission_, &MissionWorker::setGlobalCostmap);
    connect(mission_, &MissionWorker::progress, this, &LiveRuntime::onProgress);
    connect(mission_, &MissionWorker::note, this, &LiveRuntime::onNote);
    connect(analysis_, &AiWorker::inspectionCreated, this, [this](const QString& dir) { inspection_dir_ = dir; });

    startBelowMain(autonomy_thread_, WorkPriority::Worker);
    startBelowMain(mission_thread_, WorkPriority::Worker);
    startBelowMain(analysis_thread_, WorkPriority::Worker);
}

LiveRuntime::~LiveRuntime() {
    detachRobot();
    for (QThread* t : {analysis_thread_, mission_thread_, autonomy_thread_}) {
        t->quit();
        t->wait();  // each worker is deleted on its thread's finished
    }
}

RobotWorker* LiveRuntime::attachRobot(RobotLinkFactory factory, const AiWorkerOptions& options) {
    detachRobot();
    auto* robot = new RobotWorker(std::move(factory));
    robot_ = robot;
    robot_thread_ = onThreadOfItsOwn(robot, "sitewalk-robot", this);
    AutonomyWorker* autonomy = autonomy_;
    MissionWorker* mission = mission_;
    AiWorker* analysis = analysis_;
    auto& c = robot_connections_;
    std::shared_ptr<FoxgloveSlot> foxglove = foxglove_;
    QPointer<LiveRuntime> self = this;
    // Sweeps and frames go straight from the link's thread to the workers (newest wins there).
    c << connect(robot, &RobotWorker::sweepArrived, autonomy,
                 [autonomy, mission, foxglove, self](std::shared_ptr<const core::PointCloud> sweep, const core::Pose3& odom,
                                                     const core::Pose3& extrinsic, const SweepOdometry& motion) {
                     if (const auto recording = foxglove->recording()) {
                         // The correction is SLAM's newest, made of the sweeps before this one.
                         try {
                             recording->setMounts(extrinsic);
                             recording->addSweep(*sweep, odom, foxglove->mapFromOdom());
                         } catch (const std::exception& e) {
                             foxglove->setRecording(nullptr);  // stopped: the file keeps its chunks so far
                             const QString why = QString::fromUtf8(e.what());
                             QMetaObject::invokeMethod(self.data(), [self, why] {
                                 if (self) emit self->problem(tr("The recording for Foxglove stopped: %1").arg(why));
                             });
                         }
                     }
                     mission->offerSweep(sweep, odom, extrinsic, motion);
                     autonomy->offerSweep(std::move(sweep), odom, extrinsic, motion);
                 },
                 Qt::DirectConnection);
    c << connect(robot, &RobotWorker::cameraFrameArrived, analysis,
                 [analysis](std::shared_ptr<const SourceFrame> f) { analysis->offerFrame(std::move(f)); },
                 Qt::DirectConnection);
    c << connect(robot, &RobotWorker::stateChanged, mission_, &MissionWorker::setRobotState);
    // Commands from the mission thread run on the robot's thread.
    c << connect(mission_, &MissionWorker::command, robot,
                 [robot](double vx, double vy, double yaw_rate) { robot->move(vx, vy, yaw_rate); });
    c << connect(mission_, &MissionWorker::stopRequested, robot, [robot] { robot->stopMove(); });

    inspection_dir_.clear();
    route_active_ = false;
    QMetaObject::invokeMethod(autonomy_, &AutonomyWorker::reset, Qt::QueuedConnection);
    QMetaObject::invokeMethod(mission_, &MissionWorker::reset, Qt::QueuedConnection);
    QMetaObject::invokeMethod(analysis_, [analysis, options] {
        analysis->close();
        analysis->configure(options);
    }, Qt::QueuedConnection);
    startBelowMain(robot_thread_, WorkPriority::Worker);
    return robot;
}

void LiveRuntime::connectLink() {
    if (robot_) QMetaObject::invokeMethod(robot_, &RobotWorker::connectLink, Qt::QueuedConnection);
}

void LiveRuntime::detachRobot() {
    if (!robot_thread_) return;
    haltMission();
    for (auto& c : robot_connections_) disconnect(c);
    robot_connections_.clear();
    if (robot_) QMetaObject::invokeMethod(robot_, &RobotWorker::disconnectLink, Qt::QueuedConnection);
    robot_thread_->quit();
    robot_thread_->wait();  // the worker is deleted on finished
    delete robot_thread_;
    robot_thread_ = nullptr;
    robot_ = nullptr;
    route_active_ = false;
}

void LiveRuntime::startMission(const core::nav::Mission& mission) {
    if (robot_) robot_->rearm();
    QMetaObject::invokeMethod(mission_, [w = mission_, mission] { w->startMission(mission); }, Qt::QueuedConnection);
}

void LiveRuntime::goTo(const core::Pose2& goal) {
    if (robot_) robot_->rearm();
    QMetaObject::invokeMethod(mission_, [w = mission_, goal] { w->goTo(goal, true); }, Qt::QueuedConnection);
}

void LiveRuntime::startFoxgloveRecording(const std::filesystem::path& path) {
    stopFoxgloveRecording();
    foxglove_->setRecording(std::make_shared<core::review::McapRecording>(path));
}

std::optional<core::review::McapRecordingStats> LiveRuntime::stopFoxgloveRecording() {
    const auto recording = foxglove_->recording();
    if (!recording) return std::nullopt;
    foxglove_->setRecording(nullptr);
    // A worker may still hold it for a sweep or frame in flight: that one is dropped after finish().
    recording->finish();
    return recording->stats();
}

void LiveRuntime::haltMission() {
    mission_->haltNow();  // atomic: the very next control cycle sends nothing
    QMetaObject::invokeMethod(mission_, &MissionWorker::abort, Qt::QueuedConnection);
    analysis_->setRecording(false);
}

void LiveRuntime::onProgress(const MissionProgress& p) {
    const bool was_active = route_active_;
    route_active_ = active(p.state);
    analysis_->setRecording(p.state == MissionState::Running);
    if (was_active && !route_active_) {
        // The input of this mission is complete: the map is saved with the inspection, then the
        // report stage runs over its frames (it places the hazards on that map).
        saveMapToInspection(/*then_finish=*/true);
    }
}

void LiveRuntime::onNote(const MissionNote& note) {
    if (note.type == MissionEvent::Type::CaptureFrame) analysis_->captureBurst(1);
}

void LiveRuntime::saveMapToInspection(bool then_finish) {
    QPointer<AiWorker> analysis = analysis_;
    auto finish = [analysis, then_finish] {
        if (then_finish && analysis) QMetaObject::invokeMethod(analysis, &AiWorker::finishInput, Qt::QueuedConnection);
    };
    if (inspection_dir_.isEmpty()) {
        finish();
        return;
    }
    // SLAM's thread writes the files, the analysis thread (which owns the store) records them.
    const std::filesystem::path maps = mapsFolder(inspection_dir_.toStdString());
    AutonomyWorker* autonomy = autonomy_;
    QPointer<LiveRuntime> self = this;
    QMetaObject::invokeMethod(
        autonomy,
        [autonomy, analysis, self, maps, finish] {
            std::string error;
            if (autonomy->saveMap(maps, &error)) {
                if (analysis) QMetaObject::invokeMethod(analysis, &AiWorker::recordMap, Qt::QueuedConnection);
                finish();  // queued after recordMap on the analysis thread
                return;
            }
            finish();
            const QString why = QString::fromStdString(error);
            if (self) QMetaObject::invokeMethod(self.data(), [self, why] {
                if (self) emit self->problem(tr("The SLAM map was not saved with the inspection: %1").arg(why));
            });
        },
        Qt::QueuedConnection);
}

}  // namespace sitewalk::runtime
