#include "app/gui/waypoint_list.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

namespace sitewalk::gui {

void WaypointList::insert(int at, const core::Pose2& p) {
    at = std::clamp(at, 0, size());
    poses_.insert(poses_.begin() + at, p);
}

void WaypointList::move(int index, double x, double y) {
    if (index < 0 || index >= size()) return;
    poses_[static_cast<std::size_t>(index)].x = x;
    poses_[static_cast<std::size_t>(index)].y = y;
}

void WaypointList::setHeading(int index, double yaw) {
    if (index < 0 || index >= size()) return;
    poses_[static_cast<std::size_t>(index)].yaw = core::wrapAngle(yaw);
}

void WaypointList::remove(int index) {
    if (index < 0 || index >= size()) return;
    poses_.erase(poses_.begin() + index);
}

std::optional<int> WaypointList::pick(double x, double y, double radius) const {
    std::optional<int> best;
    double best_d = radius;
    for (int i = 0; i < size(); ++i) {
        const auto& p = poses_[static_cast<std::size_t>(i)];
        const double d = std::hypot(p.x - x, p.y - y);
        if (d <= best_d) {
            best_d = d;
            best = i;
        }
    }
    return best;
}

QByteArray WaypointList::toJson() const {
    QJsonArray arr;
    for (const auto& p : poses_) arr.append(QJsonObject{{"x", p.x}, {"y", p.y}, {"yaw", p.yaw}});
    return QJsonDocument(QJsonObject{{"format", "sitewalk-waypoints"}, {"version", 1}, {"waypoints", arr}})
        .toJson(QJsonDocument::Indented);
}

QString WaypointList::fromJson(const QByteArray& json) {
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError)
        return QCoreApplication::translate("sitewalk::gui::WaypointList", "The waypoint file is not valid JSON (%1).").arg(err.errorString());
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != "sitewalk-waypoints")
        return QCoreApplication::translate("sitewalk::gui::WaypointList", "This is not a SiteWalk waypoint file.");
    std::vector<core::Pose2> poses;
    for (const auto& v : root.value("waypoints").toArray()) {
        const QJsonObject o = v.toObject();
        if (!o.value("x").isDouble() || !o.value("y").isDouble())
            return QCoreApplication::translate("sitewalk::gui::WaypointList", "A waypoint in the file has no x or y.");
        poses.push_back({o.value("x").toDouble(), o.value("y").toDouble(), o.value("yaw").toDouble()});
    }
    poses_ = std::move(poses);
    return {};
}

QString WaypointList::save(const QString& path) const {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return QCoreApplication::translate("sitewalk::gui::WaypointList", "Cannot write %1: %2").arg(path, f.errorString());
    f.write(toJson());
    if (!f.commit()) return QCoreApplication::translate("sitewalk::gui::WaypointList", "Cannot write %1: %2").arg(path, f.errorString());
    return {};
}

QString WaypointList::load(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return QCoreApplication::translate("sitewalk::gui::WaypointList", "Cannot read %1: %2").arg(path, f.errorString());
    return fromJson(f.readAll());
}

}  // namespace sitewalk::gui
