// sitewalk-cli go2 [--interface IF] [--domain N] [--seconds S] [--command C] [--json]:
// connects to a Unitree Go2 over DDS (or to the go2_twin program on "lo"), prints its
// state, LiDAR and camera rates, and optionally sends one command.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"
#include "app/cli/option_values.hpp"
#include "robot/go2/go2_dds_link.hpp"

namespace sitewalk::cli {

int runGo2(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Connect to a Unitree Go2 over DDS, show its state and send a command."));
    p.addHelpOption();
    p.addOption({"interface", tr("Network interface wired to the robot (e.g. enp3s0; lo for go2_twin)."), "IF"});
    p.addOption({"domain", tr("DDS domain id (the robot uses 0)."), "N", "0"});
    p.addOption({"seconds", tr("How long to watch the robot (default 3)."), "S", "3"});
    p.addOption({"command", tr("Send one command: stand-up, stand-down, balance-stand, recovery-stand, stop, damp."), "C"});
    p.addOption({"lidar-topic", tr("PointCloud2 topic of the LiDAR (default rt/utlidar/cloud)."), "TOPIC"});
    p.addOption({"camera-hz", tr("Camera frames per second to request (default 1; 0 off)."), "HZ", "1"});
    p.addOption({"json", tr("Print JSON.")});
    p.process(QStringList{"sitewalk-cli go2"} + args);

    robot::go2::Go2Settings s;
    s.network_interface = p.value("interface").toStdString();
    s.domain_id = p.value("domain").toInt();
    const std::optional<double> camera_hz = numberWithin(p.value("camera-hz"), 0, 30);
    if (!camera_hz) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli go2: --camera-hz takes a rate from 0 (off) to 30.")));
        return 2;
    }
    s.camera_rate_hz = *camera_hz;
    if (p.isSet("lidar-topic")) s.lidar_topic = p.value("lidar-topic").toStdString();
    const std::optional<double> seconds_value = numberWithin(p.value("seconds"), 0, 3600);
    if (!seconds_value) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli go2: --seconds takes 0-3600.")));
        return 2;
    }
    const double seconds = *seconds_value;

    robot::go2::Go2DdsLink link(s);
    std::atomic<int> sweeps{0}, frames{0}, points{0};
    robot::RobotLink::Listener l;
    l.on_sweep = [&](const core::PointCloud& c) { ++sweeps; points = static_cast<int>(c.size()); };
    l.on_camera = [&](const robot::CameraFrame&) { ++frames; };
    l.on_alarm = [](const std::string& a) { std::fprintf(stderr, "%s %s\n", qPrintable(tr("ALARM:")), a.c_str()); };
    link.setListener(l);
    const auto connected = link.connect();
    if (!connected.ok) {
        std::fprintf(stderr, "%s\n", connected.message.c_str());
        return 1;
    }

    nlohmann::json out{{"link", link.name()}};
    if (p.isSet("command")) {
        const QString c = p.value("command");
        robot::CommandResult r = robot::CommandResult::failure(tr("unknown command").toStdString());
        if (c == "stand-up") r = link.standUp();
        else if (c == "stand-down") r = link.standDown();
        else if (c == "balance-stand") r = link.balanceStand();
        else if (c == "recovery-stand") r = link.recoveryStand();
        else if (c == "stop") r = link.stopMove();
        else if (c == "damp") r = link.damp();
        out["command"] = {{"name", c.toStdString()}, {"ok", r.ok}, {"message", r.message}};
        if (!p.isSet("json"))
            std::printf("%s: %s\n", qPrintable(c), r.ok ? qPrintable(tr("done")) : r.message.c_str());
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    const robot::RobotState st = link.latestState();
    const auto stats = link.stats();
    link.disconnect();

    const auto t = st.odom_pose.translation();
    out["state"] = {{"mode", robot::toString(st.mode)}, {"health", robot::toString(st.health)},
                    {"battery_percent", st.battery_percent}, {"battery_voltage", st.battery_voltage},
                    {"position", {t.x(), t.y(), t.z()}}, {"body_height", st.body_height},
                    {"error_code", st.error_code}, {"latency_ms", st.latency_ms}};
    const double w = seconds > 0 ? seconds : 1;
    out["rates"] = {{"state_hz", double(stats.states) / w}, {"lidar_hz", sweeps / w}, {"points_per_sweep", points.load()},
                    {"camera_fps", frames / w}, {"clouds_rejected", stats.clouds_rejected},
                    {"last_cloud_error", stats.last_cloud_error}};
    if (p.isSet("json")) {
        std::printf("%s\n", jsonOutput(out).c_str());
    } else {
        const auto num = [](double v, int decimals) { return QString::number(v, 'f', decimals); };
        std::printf("%s\n", link.name().c_str());
        std::printf("%s\n", qPrintable(tr("mode %1, link %2, battery %3 % (%4 V), position %5 %6 %7 m, body height %8 m, "
                                          "error code %9")
                                           .arg(QString::fromLatin1(robot::toString(st.mode)),
                                                QString::fromLatin1(robot::toString(st.health)), num(st.battery_percent, 0),
                                                num(st.battery_voltage, 1), num(t.x(), 2), num(t.y(), 2), num(t.z(), 2),
                                                num(st.body_height, 2), QString::number(st.error_code))));
        std::printf("%s\n", qPrintable(tr("last round trip %1 ms; state %2 Hz, LiDAR %3 Hz (%4 points), camera %5 fps, "
                                          "%6 malformed clouds")
                                           .arg(num(st.latency_ms, 1), num(double(stats.states) / w, 0), num(sweeps / w, 1),
                                                QString::number(points.load()), num(frames / w, 1),
                                                QString::number(static_cast<qulonglong>(stats.clouds_rejected)))));
        if (!stats.last_cloud_error.empty())
            std::printf("%s\n", qPrintable(tr("last malformed cloud: %1").arg(QString::fromStdString(stats.last_cloud_error))));
    }
    return 0;
}

}  // namespace sitewalk::cli
