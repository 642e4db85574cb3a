#include "app/gui/autonomy_worker.hpp"

namespace sitewalk::gui {

AutonomyWorker::AutonomyWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<std::shared_ptr<const std::vector<Eigen::Vector3f>>>();
}

void AutonomyWorker::offerSweep(std::shared_ptr<const core::PointCloud> sweep, const core::Pose3& odom_pose,
                                const core::Pose3& lidar_extrinsic) {
    {
        const std::lock_guard lock(mutex_);
        if (pending_) dropped_.fetch_add(1);
        pending_ = std::move(sweep);
        pending_pose_ = odom_pose;
        extrinsic_ = lidar_extrinsic;
    }
    if (!scheduled_.exchange(true))
        QMetaObject::invokeMethod(this, &AutonomyWorker::processLatest, Qt::QueuedConnection);
}

void AutonomyWorker::processLatest() {
    scheduled_ = false;
    std::shared_ptr<const core::PointCloud> sweep;
    core::Pose3 pose, extrinsic;
    {
        const std::lock_guard lock(mutex_);
        sweep = std::move(pending_);
        pending_.reset();
        pose = pending_pose_;
        extrinsic = extrinsic_;
    }
    if (!sweep) return;
    if (!publish_timer_) {
        // Created here so the timer lives on this worker's thread.
        publish_timer_ = new QTimer(this);
        publish_timer_->setInterval(500);
        connect(publish_timer_, &QTimer::timeout, this, &AutonomyWorker::publish);
        publish_timer_->start();
        emit localizationChanged(tr("odometry"));
    }
    map_.add(*sweep, pose * extrinsic);
}

void AutonomyWorker::publish() {
    if (map_.version() == published_version_) return;
    published_version_ = map_.version();
    emit mapUpdated(std::make_shared<const std::vector<Eigen::Vector3f>>(map_.points()));
}

void AutonomyWorker::reset() {
    map_.clear();
    publish();
}

}  // namespace sitewalk::gui
