// MainWindow: what happens when the user acts: opening inspections, selecting frames and
// findings, the robot link and teleop, settings and help.
#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>

#include "app/gui/background.hpp"
#include "app/gui/camera_panel.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/language.hpp"
#include "app/gui/latency_probe.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/media_sources.hpp"
#include "app/gui/walk_through.hpp"
#include "app/gui/webhook_dialog.hpp"
#include "app/common/user_paths.hpp"
#include "app/gui/mission_control.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/ollama_probe.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/settings_dialog.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/version.hpp"
#include "app/gui/review/review_panel.hpp"

namespace sitewalk::gui {

void MainWindow::wirePanels() {
    connect(estop_, &QAction::triggered, this, &MainWindow::emergencyStop);
    // A finding's marker on the floor plan selects it in the findings list (and so traces it).
    connect(floor_plan_, &FloorPlanView::findingClicked, this, [this](int number) {
        if (number < 1 || number > static_cast<int>(snapshot_.plan_finding_ids.size())) return;
        const core::Id id = snapshot_.plan_finding_ids[static_cast<std::size_t>(number - 1)];
        for (std::size_t row = 0; row < snapshot_.findings.size(); ++row)
            if (snapshot_.findings[row].id == id) findings_->selectRow(static_cast<int>(row));
        review_->selectFinding(id);
    });
    // Esc (or the camera's button): back to the live feed, the map following the robot again.
    connect(back_to_live_, &QAction::triggered, camera_, &CameraPanel::showLive);
    connect(camera_, &CameraPanel::liveShown, this, [this] {
        floor_plan_->setSelection(0, std::nullopt);
        if (robot()) floor_plan_->showLive();  // the live mission's plan, when there is one
        map_->setSelectedFrame(std::nullopt);
        std::vector<FindingMarker> markers = map_->scene().findings;
        for (auto& m : markers) m.selected = false;
        map_->setFindingMarkers(markers);
        selected_finding_ = 0;
        map_->setFollowRobot(true);
        say(tr("Showing the live camera."));
    });
    connect(start_, &QAction::triggered, this, &MainWindow::showStartDialog);
    connect(open_, &QAction::triggered, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open an inspection folder"));
        if (!dir.isEmpty()) openInspection(dir);
    });
    connect(import_, &QAction::triggered, this, [this] {
        StartChoice c;
        c.kind = StartChoice::Kind::Video;
        c.path = QFileDialog::getOpenFileName(this, tr("Import a video"), QString(),
                                              tr("Videos (*.mp4 *.mov *.avi *.mkv);;All files (*)"));
        if (!c.path.isEmpty()) start(c);
    });
    connect(camera_action_, &QAction::triggered, this, [this] {
        StartChoice c;
        c.kind = StartChoice::Kind::Camera;
        start(c);
    });
    // Video import and the camera walk-through make inspections; the window opens them.
    media_ = new MediaSources(this, jobs_);
    connect(media_, &MediaSources::message, this, &MainWindow::say);
    connect(media_, &MediaSources::openRequested, this, &MainWindow::openInspection);
    connect(media_, &MediaSources::liveImage, this, [this](const QImage& img) {
        FrameVerdict v;
        v.index = -1;
        camera_->showFrame(img, v, true);
    });
    connect(media_, &MediaSources::framesAdded, this, [this] {
        reader_->refresh([this](InspectionSnapshot s) {
            if (!s.error.isEmpty()) return;
            snapshot_.frames = std::move(s.frames);
            snapshot_.verdicts = s.verdicts;
            timeline_->setFrames(snapshot_.verdicts);
        });
    });
    connect(quit_, &QAction::triggered, this, &QWidget::close);
    connect(settings_action_, &QAction::triggered, this, &MainWindow::openSettings);
    connect(webhook_action_, &QAction::triggered, this, &MainWindow::openWebhookDialog);
    connect(daylight_, &QAction::toggled, this, [this](bool on) {
        AppSettings s = settings_;
        s.theme = on ? "daylight" : "normal";
        applySettings(s);
    });
    connect(large_, &QAction::toggled, this, [this](bool on) {
        AppSettings s = settings_;
        s.large_controls = on;
        applySettings(s);
    });
    connect(reset_layout_, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(full_screen_, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });
    connect(connect_, &QAction::triggered, this, [this] {
        StartChoice c = last_link_;  // reconnecting after a Go2 must not start the simulator
        if (c.kind == StartChoice::Kind::Simulator) c.scene = settings_.scene;
        startRobot(c);
    });
    connect(disconnect_, &QAction::triggered, this, &MainWindow::stopRobot);
    connect(stand_, &QAction::triggered, this, [this] {
        if (robot()) QMetaObject::invokeMethod(robot(), &RobotWorker::standUp, Qt::QueuedConnection);
    });
    connect(lie_, &QAction::triggered, this, [this] {
        if (robot()) QMetaObject::invokeMethod(robot(), &RobotWorker::lieDown, Qt::QueuedConnection);
    });
    connect(teleop_, &QAction::toggled, this, [this](bool on) {
        teleop_keys_.releaseAll();
        if (on && robot()) robot()->rearm();  // turning teleop on is the operator's go after a stop
        on ? teleop_timer_.start() : teleop_timer_.stop();
        if (!on) sendTeleop();
        say(on ? tr("Keyboard teleop on: hold Shift and use W/A/S/D, Q/E.") : tr("Keyboard teleop off."));
    });
    connect(shortcuts_, &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(diagnostics_, &QAction::triggered, this, &MainWindow::showDiagnostics);
    connect(about_, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About SiteWalk"),
                           tr("<h3>SiteWalk %1</h3><p>Construction-site safety inspection with a Unitree Go2: "
                              "map, camera, per-frame verdicts and a traceable report.</p><p>Build %2</p>")
                               .arg(QString::fromUtf8(app::kVersion), QString::fromUtf8(app::kGitHash)));
    });

    connect(timeline_, &VerdictTimeline::frameSelected, this, &MainWindow::selectFrame);
    connect(findings_, &FindingsPanel::findingSelected, this, &MainWindow::selectFinding);
    connect(trace_, &TracePanel::frameShown, this, [this](core::Id id) { showPlace(framePlace(id), floor_plan_->selectedNumber()); });
    connect(trace_, &TracePanel::frameActivated, this, [this](core::Id id) {
        timeline_->selectFrame(id);
        selectFrame(id);
    });
    connect(robot_panel_, &RobotPanel::standUpRequested, stand_, &QAction::trigger);
    connect(robot_panel_, &RobotPanel::lieDownRequested, lie_, &QAction::trigger);
    connect(robot_panel_, &RobotPanel::teleopToggled, teleop_, &QAction::setChecked);
    connect(teleop_, &QAction::toggled, robot_panel_, &RobotPanel::setTeleopChecked);
    connect(robot_panel_, &RobotPanel::speedLimitChanged, this, [this](double v) {
        if (robot())
            QMetaObject::invokeMethod(robot(), [w = robot(), v] { w->setSpeedLimit(v, 1.0); }, Qt::QueuedConnection);
    });
    connect(map_, &MapView::waypointsChanged, this, [this] { mission_->showWaypoints(map_->waypoints()); });
    connect(mission_, &MissionPanel::waypointSelected, map_, &MapView::selectWaypoint);
    connect(mission_, &MissionPanel::waypointEdited, this, [this](int i, double x, double y, double yaw_deg) {
        map_->waypoints().move(i, x, y);
        map_->waypoints().setHeading(i, yaw_deg * M_PI / 180.0);
        map_->refreshWaypoints();
    });
    connect(mission_, &MissionPanel::deleteRequested, this, [this](int i) {
        map_->waypoints().remove(i);
        map_->refreshWaypoints();
    });
    connect(map_, &MapView::goalRequested, this, [this](const core::Pose2&) {
        if (!robot()) say(tr("Goal noted. Connect a robot to drive there."));
    });
}

void MainWindow::setReportWidget(QWidget* widget) {
    if (!widget) return;
    QWidget* old = report_dock_->widget();
    report_dock_->setWidget(widget);
    if (old == findings_) {
        findings_->hide();
        findings_->setParent(this);  // kept: it still answers findingsPanel() for wiring
    }
}

void MainWindow::openInspection(const QString& dir) {
    say(tr("Opening %1…").arg(dir));
    stopRobot();
    reader_->open(dir.toStdString(), [this](InspectionSnapshot s) { onSnapshot(std::move(s)); });
}

void MainWindow::onSnapshot(InspectionSnapshot s) {
    if (!s.error.isEmpty()) {
        say(s.error);
        emit inspectionOpened(s.error);
        return;
    }
    snapshot_ = std::move(s);
    timeline_->setFrames(snapshot_.verdicts);
    findings_->setFindings(snapshot_.findings,
                           snapshot_.report ? QString::fromStdString(snapshot_.report->rendered_text) : QString());
    // The map: where the frames were taken, and a marker per finding at its hazard.
    std::vector<Eigen::Vector3d> path;
    for (const auto& f : snapshot_.frames)
        if (f.pose) path.push_back(f.pose->translation());
    map_->setTrajectory(path);
    // The saved SLAM map (PCD points, OctoMap voxels) when the folder has one.
    map_->setMapPoints(snapshot_.map.points ? snapshot_.map.points
                                            : std::make_shared<const std::vector<Eigen::Vector3f>>());
    map_->setVoxels(snapshot_.map.voxels);
    map_->setFindingMarkers(findingMarkers(snapshot_.findings, snapshot_.frames,
                                           snapshot_.site_register ? &*snapshot_.site_register : nullptr));
    map_->setSelectedFrame(std::nullopt);
    if (!path.empty()) {
        const auto& last = snapshot_.frames.back();
        if (last.pose) map_->setRobotPose(core::toPose2(*last.pose));
    }
    map_->resetView();
    floor_plan_->setPlan(snapshot_.floor_plan);
    if (snapshot_.site_register)  // the hazards coloured by the site register's states
        floor_plan_->setRegister(snapshot_.site_register,
                                 registerMarkerNumbers(*snapshot_.site_register, snapshot_.plan_finding_ids));
    followWebhook(snapshot_.dir);
    if (!review_->setInspection(QString::fromStdString(snapshot_.dir.string())))
        say(tr("The report can be read but not edited: %1").arg(review_->lastError()));
    trace_->clear();
    camera_->clearFrame();
    retranslate();
    say(tr("Opened %1: %n frame(s)", nullptr, static_cast<int>(snapshot_.frames.size()))
            .arg(QString::fromStdString(snapshot_.info.site)));
    if (!snapshot_.map.note.isEmpty()) say(snapshot_.map.note);
    emit inspectionOpened(QString());
}

std::optional<core::Pose2> MainWindow::framePlace(core::Id frame_id) const {
    for (const auto& f : snapshot_.frames)
        if (f.id == frame_id && f.pose) return core::toPose2(*f.pose);
    return std::nullopt;
}

void MainWindow::selectFrame(core::Id frame_id) {
    reader_->traceFrame(frame_id, [this, frame_id](FrameTraceResult r) {
        FrameVerdict v;
        for (const auto& fv : timeline_->frames())
            if (fv.frame_id == frame_id) v = fv;
        if (!r.image.isNull()) camera_->showFrame(r.image, v, false, hazardBox(r.trace));
        showPlace(framePlace(frame_id), 0);
        trace_->showFrame(r);
        if (layout_ == Layout::Review) trace_dock_->raise();  // driving, the map stays in front
        emit traceShown();
    });
}

void MainWindow::selectFinding(core::Id finding_id, int entry_number) {
    selected_finding_ = finding_id;
    reader_->traceFinding(finding_id, [this, finding_id, entry_number](FindingTraceResult r) {
        if (finding_id != selected_finding_) return;  // a newer selection is on its way
        trace_->showFinding(r, entry_number);
        if (layout_ == Layout::Review) trace_dock_->raise();  // driving, the map stays in front
        // Highlight the finding's markers; show its first frame.
        std::vector<FindingMarker> markers = map_->scene().findings;
        std::optional<core::Pose2> hazard;  // where the finding's marker is (its place, else a frame's)
        for (auto& m : markers) {
            m.selected = m.finding_id == finding_id;
            if (m.selected && !hazard) hazard = core::Pose2{m.position.x(), m.position.y(), 0};
        }
        map_->setFindingMarkers(markers);
        if (!r.trace.frames.empty()) {
            const core::Id first = r.trace.frames.front().frame.id;
            timeline_->selectFrame(first);
            showPlace(framePlace(first), planNumberOf(finding_id));
            if (hazard) map_->centreOn({hazard->x, hazard->y});
            FrameVerdict v;
            for (const auto& fv : timeline_->frames())
                if (fv.frame_id == first) v = fv;
            if (!r.images.empty() && !r.images.front().isNull())
                camera_->showFrame(r.images.front(), v, false, hazardBox(r.trace.frames.front()));
        }
        emit traceShown();
    });
}

int MainWindow::planNumberOf(core::Id finding_id) const {
    for (std::size_t i = 0; i < snapshot_.plan_finding_ids.size(); ++i)
        if (snapshot_.plan_finding_ids[i] == finding_id) return static_cast<int>(i) + 1;
    return 0;
}

void MainWindow::showPlace(std::optional<core::Pose2> place, int plan_number) {
    map_->setSelectedFrame(place);
    if (place) map_->centreOn({place->x, place->y});
    floor_plan_->setSelection(plan_number, place ? std::optional<QPointF>(QPointF(place->x, place->y)) : std::nullopt);
}

void MainWindow::showStartDialog() {
    StartDialog dialog(settings_, services_.scenes, services_.camera_available || WalkThrough::cameraAvailable(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    start(dialog.choice());
}

void MainWindow::start(const StartChoice& choice) {
    switch (choice.kind) {
        case StartChoice::Kind::PastInspection:
            if (choice.path.isEmpty())
                say(tr("Choose the folder of the inspection to open."));
            else
                openInspection(choice.path);
            return;
        case StartChoice::Kind::Video:
            if (choice.path.isEmpty())
                say(tr("Choose the video file to import."));
            else
                media_->importVideo(choice.path, settings_.frame_rate);
            return;
        case StartChoice::Kind::Camera:
            stopRobot();
            media_->startCamera(settings_.frame_rate);
            return;
        case StartChoice::Kind::Simulator:
            settings_.scene = choice.scene;
            [[fallthrough]];
        case StartChoice::Kind::Go2:
            if (choice.kind == StartChoice::Kind::Go2) {
                settings_.go2_interface = choice.go2_interface;
                settings_.go2_domain = choice.go2_domain;
                settings_.go2_lidar_topic = choice.go2_lidar_topic;
            }
            startRobot(choice);
            return;
    }
}

void MainWindow::startRobot(const StartChoice& choice) {
    stopRobot();
    last_link_ = choice;
    map_placed_ = false;
    floor_plan_->startLive();  // the map as SLAM grows it, the robot on it
    if (!services_.make_link) {
        say(tr("No robot link is built into this program."));
        return;
    }
    auto make = services_.make_link;
    RobotWorker* robot = mission_control_->attachRobot([make, choice] { return make(choice); }, choice);
    connect(robot, &RobotWorker::connected, this, [this](const QString& name, const QString& sim_scene) {
        link_name_ = name;
        link_scene_ = sim_scene;
        link_title_.clear();
        link_health_.reset();
        showLinkTitle();
        say(tr("Connected to %1").arg(link_title_));
        emit robotConnected(name);
    });
    connect(robot, &RobotWorker::connectFailed, this, [this](const QString& why) {
        indicators_->setLink(tr("failed"), false);
        say(tr("Could not connect to the robot: %1").arg(why));
        QMessageBox::warning(this, tr("Robot"), tr("Could not connect to the robot.\n\n%1").arg(why));
    });
    connect(robot, &RobotWorker::stateChanged, this, &MainWindow::onRobotState);
    camera_feed_.attach(robot, camera_);
    connect(robot, &RobotWorker::alarm, this, [this](const QString& text) { say(tr("Robot alarm: %1").arg(text)); });
    connect(robot, &RobotWorker::commandFailed, this,
            [this](const QString& what, const QString& why) { say(tr("%1 failed: %2").arg(what, why)); });
    connect(robot, &RobotWorker::emergencyStopDone, this, [this](bool ok, const QString& msg) {
        say(ok ? tr("Emergency stop: the robot is stopped and its motors are soft.")
               : tr("Emergency stop could not be confirmed: %1").arg(msg));
    });
    map_->clearAll();
    camera_->clearFrame();  // no image or verdict of an earlier inspection over the new feed
    indicators_->setLink(tr("connecting…"), false);
    live_->connectLink();
    const double limit = robot_panel_->speedLimit();
    QMetaObject::invokeMethod(robot, [robot, limit] { robot->setSpeedLimit(limit, 1.0); }, Qt::QueuedConnection);
}

void MainWindow::stopRobot() {
    if (!robot()) return;
    camera_feed_.detach();
    mission_control_->detachRobot();  // the runtime stops the link and joins its thread
    link_name_.clear();
    link_scene_.clear();
    link_title_.clear();
    link_health_.reset();
    robot_panel_->setLinkName({});
    indicators_->setLink({}, false);
}

QString MainWindow::linkTitle() const {
    if (!link_scene_.isEmpty()) {
        const QString title = StartDialog::sceneTitle(link_scene_);
        if (title != link_scene_) return tr("Simulated Go2 (%1)").arg(title);
    }
    return link_name_;
}

void MainWindow::showLinkTitle() {
    if (link_name_.isEmpty()) return;  // not connected
    const QString title = linkTitle();
    if (title == link_title_) return;  // unchanged (retranslate() also runs on every live read-back)
    link_title_ = title;
    robot_panel_->setLinkName(link_title_);
    if (link_health_)
        indicators_->setLink(QStringLiteral("%1 (%2)").arg(link_title_, RobotPanel::healthName(*link_health_)),
                             *link_health_ == robot::LinkHealth::Ok);
    else
        indicators_->setLink(link_title_, true);
}

void MainWindow::onRobotState(const robot::RobotState& state) {
    robot_panel_->setState(state);
    indicators_->setBattery(state.battery_percent);
    link_health_ = state.health;
    indicators_->setLink(QStringLiteral("%1 (%2)").arg(link_title_, RobotPanel::healthName(state.health)),
                         state.health == robot::LinkHealth::Ok);
    if (!map_placed_ && !mission_control_->mapTracking()) return;
    map_placed_ = true;
    const core::Pose2 p = core::toPose2(mission_control_->toMap(state.odom_pose));  // in the SLAM map
    map_->setRobotPose(p);
    map_->appendTrajectory({p.x, p.y, 0});
    floor_plan_->setLiveRobot(p);
}

void MainWindow::sendTeleop() {
    if (!robot()) return;
    const auto cmd = teleop_keys_.command({robot_panel_->speedLimit(), 1.0});
    const bool moving = cmd.vx != 0 || cmd.vy != 0 || cmd.yaw_rate != 0;
    robot_panel_->setTeleopActive(moving);
    if (moving) {
        QMetaObject::invokeMethod(robot(), [w = robot(), cmd] { w->move(cmd.vx, cmd.vy, cmd.yaw_rate); },
                                  Qt::QueuedConnection);
    } else if (teleop_moving_) {
        QMetaObject::invokeMethod(robot(), &RobotWorker::stopMove, Qt::QueuedConnection);
    }
    teleop_moving_ = moving;
}

void MainWindow::emergencyStop() {
    mission_control_->emergencyStop();  // no mission command leaves after this
    teleop_->setChecked(false);
    teleop_keys_.releaseAll();
    if (!robot()) {
        say(tr("Emergency stop: no robot is connected."));
        return;
    }
    robot()->emergencyStopNow();
    say(tr("EMERGENCY STOP sent."));
}

void MainWindow::openSettings() {
    SettingsDialog dialog(settings_, ollama_->models(), this);
    connect(&dialog, &SettingsDialog::refreshModelsRequested, this, [this](const QString& ep) {
        ollama_->setEndpoint(QUrl(ep));
    });
    connect(ollama_, &OllamaProbe::statusChanged, &dialog,
            [&dialog](OllamaProbe::Status, const QStringList& models) { dialog.setInstalledModels(models); });
    if (dialog.exec() != QDialog::Accepted) return;
    applySettings(dialog.settings());
    QSettings store;
    settings_.save(store);
}

void MainWindow::followWebhook(const std::filesystem::path& dir) {
    if (dir == webhook_dir_) return;
    webhook_dir_ = dir;
    if (dir.empty())
        webhooks_->close();
    else
        webhooks_->open(dir);
}

void MainWindow::openWebhookDialog() {
    if (webhook_dir_.empty()) {
        say(tr("Open an inspection first: a webhook belongs to one inspection."));
        return;
    }
    runtime::WebhookStatus status;
    try {
        status = runtime::inspectionWebhookStatus(webhook_dir_, webhooks_->secretsDir());
    } catch (const core::StoreError& e) {
        say(tr("The webhook cannot be set: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    WebhookDialog dialog(webhook_dir_, webhooks_->secretsDir(), status, this);
    if (dialog.exec() != QDialog::Accepted) return;
    webhooks_->sendNow();
    say(tr("Webhook saved. Events are sent while this inspection is open."));
}

void MainWindow::showShortcuts() { QMessageBox::information(this, tr("Keyboard shortcuts"), shortcutsText()); }

QString MainWindow::shortcutsText() const {
    return tr("<table>"
           "<tr><td><b>Space</b></td><td>Emergency stop (always)</td></tr>"
           "<tr><td><b>Ctrl+T</b></td><td>Keyboard teleop on/off; then hold <b>Shift</b> with W/S, A/D, Q/E</td></tr>"
           "<tr><td><b>Ctrl+Up / Ctrl+Down</b></td><td>Stand up / lie down</td></tr>"
           "<tr><td><b>Ctrl+K / Ctrl+Shift+K</b></td><td>Connect / disconnect the robot</td></tr>"
           "<tr><td><b>Ctrl+N / Ctrl+O</b></td><td>New / open inspection</td></tr>"
           "<tr><td><b>F5 / F6 / Shift+F5</b></td><td>Run / pause / stop the route</td></tr>"
           "<tr><td><b>Ctrl+R</b></td><td>Record a route while driving by teleop / stop recording</td></tr>"
           "<tr><td><b>N, G, W</b></td><td>Map: navigate, set goal, edit waypoints</td></tr>"
           "<tr><td><b>T, F, R</b></td><td>Map: top-down, follow robot, reset view</td></tr>"
           "<tr><td><b>Home</b></td><td>Map: find the robot and follow it again</td></tr>"
           "<tr><td><b>Esc</b></td><td>Leave review: back to the live camera</td></tr>"
           "<tr><td><b>Ctrl+1 / Ctrl+2</b></td><td>Drive layout / Review layout</td></tr>"
           "<tr><td><b>Arrows, +, −</b></td><td>Map: orbit (Shift: pan), zoom; timeline: previous/next frame, zoom</td></tr>"
           "<tr><td><b>Ctrl+Shift+D / Ctrl+Shift+L</b></td><td>Daylight theme / large controls</td></tr>"
           "<tr><td><b>Tab</b></td><td>Move between panels</td></tr>"
           "</table>");
}

void MainWindow::showDiagnostics() {
    QMessageBox::information(this, tr("Diagnostics"),
                             tr("GUI event loop: worst stall %1 ms (%2 ms of it the console's own work), mean "
                                "lateness %3 ms over %4 samples; pauses of the whole computer: %5 (longest %6 ms).\n"
                                "Robot link: %7\nOllama: %8")
                                 .arg(latency_->worstMs(), 0, 'f', 1)
                                 .arg(latency_->worstOwnMs(), 0, 'f', 1)
                                 .arg(latency_->meanMs(), 0, 'f', 2)
                                 .arg(latency_->samples())
                                 .arg(latency_->machinePauses())
                                 .arg(latency_->longestMachinePauseMs(), 0, 'f', 0)
                                 .arg(link_title_.isEmpty() ? tr("none") : link_title_, indicators_->ollamaText()));
}

}  // namespace sitewalk::gui
