#pragma once
// The route the operator edits: an ordered list of floor poses, with picking, moving and
// JSON save/load (a small file an inspector can keep per site). Plain class, any thread.
#include <QString>
#include <optional>
#include <vector>

#include "core/types/pose.hpp"

namespace sitewalk::gui {

class WaypointList {
public:
    const std::vector<core::Pose2>& poses() const { return poses_; }
    int size() const { return static_cast<int>(poses_.size()); }
    bool empty() const { return poses_.empty(); }

    void add(const core::Pose2& p) { poses_.push_back(p); }
    void insert(int at, const core::Pose2& p);
    void move(int index, double x, double y);
    void setHeading(int index, double yaw);
    void remove(int index);
    void clear() { poses_.clear(); }

    // The waypoint within `radius` m of (x, y), nearest first, if any.
    std::optional<int> pick(double x, double y, double radius) const;

    QByteArray toJson() const;
    // Returns an error text (empty on success); the list is unchanged on error.
    QString fromJson(const QByteArray& json);
    QString save(const QString& path) const;
    QString load(const QString& path);

private:
    std::vector<core::Pose2> poses_;
};

}  // namespace sitewalk::gui
