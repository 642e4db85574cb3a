#include "app/gui/autonomy_worker.hpp"

#include <QLoggingCategory>
#include <algorithm>

#include "core/nav/local_costmap.hpp"
#include "core/nav/occupancy_transform.hpp"

Q_LOGGING_CATEGORY(lcAutonomy, "sitewalk.gui.autonomy", QtInfoMsg)

namespace sitewalk::gui {

using core::slam::TrackingState;

namespace {
constexpr int kPublishMs = 500;   // map and state to the GUI at most twice a second
constexpr int kCostmapMs = 2000;  // global costmap rebuilt at most every two seconds

// Where `t` falls in the sweep's firing span, 0..1 (0.5 without per-point times).
double sweepFraction(const core::PointCloud& sweep, core::Timestamp t) {
    if (!sweep.hasTimes()) return 0.5;
    const auto [lo, hi] = std::minmax_element(sweep.time_offset.begin(), sweep.time_offset.end());
    const double first = *lo, span = *hi - *lo;
    return span > 0 ? std::clamp(((t - sweep.stamp) - first) / span, 0.0, 1.0) : 0.5;
}
}  // namespace

AutonomyWorker::AutonomyWorker(QObject* parent) : QObject(parent) {
    qRegisterMetaType<std::shared_ptr<const std::vector<Eigen::Vector3f>>>();
    qRegisterMetaType<std::shared_ptr<const core::nav::Costmap2D>>();
    qRegisterMetaType<sitewalk::core::Pose3>();
}

AutonomyWorker::~AutonomyWorker() = default;

QString AutonomyWorker::stateText(TrackingState state, bool relocalized) {
    if (relocalized) return tr("relocalized");
    switch (state) {
        case TrackingState::Initializing: return tr("starting");
        case TrackingState::Ok: return tr("tracking");
        case TrackingState::Degraded: return tr("degraded");
        case TrackingState::Lost: return tr("lost");
    }
    return {};
}

void AutonomyWorker::offerSweep(std::shared_ptr<const core::PointCloud> sweep, const core::Pose3& odom_base,
                                const core::Pose3& lidar_extrinsic, const SweepOdometry& motion) {
    {
        const std::lock_guard lock(mutex_);
        if (pending_) dropped_.fetch_add(1);  // SLAM is behind: the older sweep goes
        pending_ = std::move(sweep);
        pending_odom_ = odom_base;
        pending_extrinsic_ = lidar_extrinsic;
        pending_motion_ = motion;
    }
    if (!scheduled_.exchange(true))
        QMetaObject::invokeMethod(this, &AutonomyWorker::processLatest, Qt::QueuedConnection);
}

core::Pose3 AutonomyWorker::mapFromOdom() const {
    const std::lock_guard lock(mutex_);
    return map_from_odom_;
}

void AutonomyWorker::processLatest() {
    scheduled_ = false;
    std::shared_ptr<const core::PointCloud> sweep;
    core::Pose3 odom, extrinsic;
    SweepOdometry motion;
    {
        const std::lock_guard lock(mutex_);
        sweep = std::move(pending_);
        pending_.reset();
        odom = pending_odom_;
        extrinsic = pending_extrinsic_;
        motion = pending_motion_;
    }
    if (!sweep) return;
    if (!publish_timer_) {
        // Created here so the timer lives on this worker's thread.
        publish_timer_ = new QTimer(this);
        publish_timer_->setInterval(kPublishMs);
        connect(publish_timer_, &QTimer::timeout, this, &AutonomyWorker::publish);
        publish_timer_->start();
        costmap_clock_.start();
    }
    if (!slam_ || !extrinsic_.isApprox(extrinsic)) {
        core::slam::SlamConfig config;
        config.lidar_extrinsic = extrinsic;
        config.grid.min_hits = 2;  // one stray point does not make a wall the route must avoid
        // As the CLI's nav driver (app/cli/nav_motion_driver.hpp): SLAM's pitch drift puts
        // floor rings 3-4 m out into the obstacle band at the default 1.5 cm/m.
        config.grid.floor_slope = 0.03;
        extrinsic_ = extrinsic;
        slam_ = std::make_unique<core::slam::SlamSystem>(config);
        points_.clear();
        map_version_ = 0;
        published_version_ = costmap_version_ = ~0ULL;
    }
    QElapsedTimer clock;
    clock.start();
    // With the odometry at the sweep's firing times (as the CLI's nav driver): deskew by the
    // robot's motion and the IMU's "up"; SLAM's pose is then at the sweep's middle, so the
    // correction pairs it with the odometry at that time. Without: the old motion hint.
    const bool with_odometry = motion.complete();
    const core::slam::SlamUpdate u = with_odometry
                                         ? slam_->processSweep(*sweep, motion.middle, motion.first, motion.last)
                                         : slam_->processSweep(*sweep, odom);
    if (with_odometry) {
        with_odometry_.fetch_add(1);
        odom = core::interpolate(*motion.first, *motion.last, sweepFraction(*sweep, u.stamp));
    }
    processed_.fetch_add(1);
    state_ = u.state;
    if (u.relocalized) relocalized_ = true;
    else if (u.state != TrackingState::Ok) relocalized_ = false;
    qCDebug(lcAutonomy) << "sweep" << processed_.load() << core::slam::toString(u.state) << "fitness" << u.fitness
                        << clock.elapsed() << "ms" << QString::fromStdString(u.note);
    const bool tracking = u.processed && (u.state == TrackingState::Ok || u.state == TrackingState::Degraded);
    core::Pose3 correction;
    {
        const std::lock_guard lock(mutex_);
        if (tracking) map_from_odom_ = u.pose * odom.inverse();
        correction = map_from_odom_;
    }
    emit mapFromOdomChanged(correction, tracking);

    // Map points: apply what is new since our version (a loop closure resets the lot).
    if (slam_->mapVersion() != map_version_) {
        core::slam::PointMapDelta delta = slam_->mapDelta(map_version_);
        if (delta.reset) points_.clear();
        points_.insert(points_.end(), delta.points.begin(), delta.points.end());
        map_version_ = delta.to_version;
    }
    if (costmap_clock_.elapsed() >= kCostmapMs && map_version_ != costmap_version_) {
        costmap_clock_.restart();
        rebuildCostmap();
    }
}

void AutonomyWorker::rebuildCostmap() {
    QElapsedTimer clock;
    clock.start();
    const core::slam::OccupancyGrid slam_grid = slam_->occupancyGrid();
    if (slam_grid.empty()) return;
    costmap_version_ = map_version_;
    // Navigation plans at its own (finer) resolution: the local costmap is overlaid cell by
    // cell, so both must share it.
    const Eigen::Vector2d lo = slam_grid.origin;
    const Eigen::Vector2d hi = lo + slam_grid.resolution * Eigen::Vector2d(slam_grid.width, slam_grid.height);
    const core::slam::OccupancyGrid grid = core::nav::transformGrid(
        slam_grid, core::Pose2{}, Eigen::AlignedBox2d(lo, hi), core::nav::LocalCostmapConfig{}.resolution);
    auto costmap = std::make_shared<const core::nav::Costmap2D>(costmap_builder_.build(grid));
    qCDebug(lcAutonomy) << "global costmap" << costmap->width() << "x" << costmap->height() << "in"
                        << clock.elapsed() << "ms";
    emit costmapUpdated(std::move(costmap));
}

void AutonomyWorker::publish() {
    QString text = stateText(state_, relocalized_);
    if (const int dropped = dropped_.load(); dropped > 0)
        text = tr("%1 (%n sweep(s) dropped)", nullptr, dropped).arg(text);
    if (text != published_state_) {
        published_state_ = text;
        emit localizationChanged(text);
    }
    if (map_version_ == published_version_) return;
    published_version_ = map_version_;
    emit mapUpdated(std::make_shared<const std::vector<Eigen::Vector3f>>(points_));
}

void AutonomyWorker::reset() {
    {
        const std::lock_guard lock(mutex_);
        pending_.reset();
        map_from_odom_ = core::Pose3::Identity();
    }
    slam_.reset();
    points_.clear();
    map_version_ = 0;
    published_version_ = costmap_version_ = ~0ULL;
    state_ = TrackingState::Initializing;
    relocalized_ = false;
    dropped_ = 0;
    processed_ = 0;
    with_odometry_ = 0;
    published_state_.clear();
    emit mapUpdated(std::make_shared<const std::vector<Eigen::Vector3f>>());
}

}  // namespace sitewalk::gui
