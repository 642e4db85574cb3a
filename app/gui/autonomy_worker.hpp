#pragma once
// The autonomy side of the console on its own QThread: turns sweeps + odometry into the
// display map (newest sweep wins when it falls behind; nothing queues without bound) and
// publishes the map at most twice a second. SLAM and the mission executor plug in here.
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

#include "app/gui/map_accumulator.hpp"
#include "app/gui/robot_worker.hpp"

namespace sitewalk::gui {

class AutonomyWorker : public QObject {
    Q_OBJECT
public:
    explicit AutonomyWorker(QObject* parent = nullptr);

    // Any thread: keeps only the newest sweep and schedules its processing.
    void offerSweep(std::shared_ptr<const core::PointCloud> sweep, const core::Pose3& odom_pose,
                    const core::Pose3& lidar_extrinsic);
    int droppedSweeps() const { return dropped_.load(); }

public slots:
    void reset();

signals:
    void mapUpdated(std::shared_ptr<const std::vector<Eigen::Vector3f>> points);
    void localizationChanged(const QString& state);

private:
    void processLatest();
    void publish();

    std::mutex mutex_;
    std::shared_ptr<const core::PointCloud> pending_;
    core::Pose3 pending_pose_ = core::Pose3::Identity(), extrinsic_ = core::Pose3::Identity();
    std::atomic<bool> scheduled_{false};
    std::atomic<int> dropped_{0};
    MapAccumulator map_;
    std::uint64_t published_version_ = 0;
    QTimer* publish_timer_ = nullptr;
};

}  // namespace sitewalk::gui

Q_DECLARE_METATYPE(std::shared_ptr<const std::vector<Eigen::Vector3f>>)
