#include "app/gui/mission_worker.hpp"

#include <QLoggingCategory>
#include <algorithm>

#include "core/slam/occupancy_grid_builder.hpp"

Q_LOGGING_CATEGORY(lcMission, "sitewalk.gui.mission", QtInfoMsg)

namespace sitewalk::gui {

using namespace core::nav;

namespace {
// The global costmap grown (unknown cells) to cover every waypoint, so a waypoint SLAM has
// not seen yet is planned towards through unexplored space instead of being "off the map".
std::shared_ptr<const Costmap2D> coverWaypoints(std::shared_ptr<const Costmap2D> map, const Mission& mission,
                                                double margin = 2.0) {
    if (!map || map->empty() || mission.empty()) return map;
    const double res = map->resolution();
    Eigen::Vector2d lo = map->origin();
    Eigen::Vector2d hi = lo + res * Eigen::Vector2d(map->width(), map->height());
    const Eigen::Vector2d lo0 = lo, hi0 = hi;
    for (const Waypoint& w : mission.waypoints) {
        lo = lo.cwiseMin(Eigen::Vector2d(w.pose.x - margin, w.pose.y - margin));
        hi = hi.cwiseMax(Eigen::Vector2d(w.pose.x + margin, w.pose.y + margin));
    }
    if (lo == lo0 && hi == hi0) return map;
    // Whole cells, so the old cells line up with the new grid.
    const Eigen::Vector2d shift = ((lo0 - lo) / res).array().ceil().matrix() * res;
    const Eigen::Vector2d origin = lo0 - shift;
    const int dx = static_cast<int>(std::lround(shift.x() / res)), dy = static_cast<int>(std::lround(shift.y() / res));
    const int w = static_cast<int>(std::ceil((hi.x() - origin.x()) / res));
    const int h = static_cast<int>(std::ceil((hi.y() - origin.y()) / res));
    auto out = std::make_shared<Costmap2D>(w, h, res, origin, kUnknownCost);
    for (int y = 0; y < map->height(); ++y)
        std::copy_n(map->data() + map->index(0, y), map->width(), out->data() + out->index(dx, y + dy));
    return out;
}
}  // namespace

ExecutorConfig MissionWorker::defaultConfig() {
    ExecutorConfig c;
    // SLAM maps as it goes: the route runs through space it has not seen yet.
    c.planner.allow_unknown = true;
    // A waypoint that lands on a mapped obstacle (a few noisy points, a cell of drift) is
    // approached at the nearest free cell instead of failing the route.
    c.planner.goal_tolerance = 0.5;
    return c;
}

MissionWorker::MissionWorker(ExecutorConfig config, QObject* parent)
    : QObject(parent), config_(config), exec_(config) {
    qRegisterMetaType<MissionProgress>();
    qRegisterMetaType<MissionNote>();
    qRegisterMetaType<Mission>();
    qRegisterMetaType<core::Pose2>();
    qRegisterMetaType<std::vector<Eigen::Vector3d>>();
}

void MissionWorker::offerSweep(std::shared_ptr<const core::PointCloud> sweep, const core::Pose3& odom_base,
                               const core::Pose3& lidar_extrinsic) {
    const std::lock_guard lock(mutex_);
    sweep_ = std::move(sweep);
    sweep_odom_ = odom_base;
    sweep_extrinsic_ = lidar_extrinsic;
}

std::optional<core::Pose2> MissionWorker::mapPose(const core::Pose3& odom_base) const {
    if (!tracking_) return std::nullopt;
    return core::toPose2(map_from_odom_ * odom_base);
}

void MissionWorker::setMapFromOdom(const core::Pose3& map_from_odom, bool tracking) {
    map_from_odom_ = map_from_odom;
    tracking_ = tracking;
}

void MissionWorker::setGlobalCostmap(std::shared_ptr<const Costmap2D> global) {
    global_ = coverWaypoints(std::move(global), exec_.mission());
}

void MissionWorker::setRobotState(const robot::RobotState& state) {
    const MissionState s = exec_.state();
    if (s == MissionState::Running || s == MissionState::Paused) tick(state);
}

void MissionWorker::tick(const robot::RobotState& state) {
    // The local costmap from the newest sweep, placed with the SLAM correction.
    std::shared_ptr<const core::PointCloud> sweep;
    core::Pose3 sweep_odom, extrinsic;
    {
        const std::lock_guard lock(mutex_);
        sweep = std::move(sweep_);
        sweep_.reset();
        sweep_odom = sweep_odom_;
        extrinsic = sweep_extrinsic_;
    }
    if (sweep && tracking_) {
        // SLAM's x, y and heading, the robot's own height, roll and pitch (as the CLI's nav
        // driver): SLAM's pitch drift would otherwise lift the far floor into the band.
        // The height stays SLAM's: the map frame's floor (floor_z) is SLAM's, not odometry's.
        const core::Pose3 map_from_base = map_from_odom_ * sweep_odom;
        const core::Pose2 planar = core::toPose2(map_from_base);
        core::Pose3 level = core::nav::levelledPose(planar, sweep_odom);
        level.translation().z() = map_from_base.translation().z();
        const core::Pose3 map_from_sensor = level * extrinsic;
        // The floor under the robot, from where SLAM has the base now: SLAM's height drifts
        // 10-17 cm in 20-40 s on a flat floor, and a floor fixed at the start would then rise
        // into the obstacle band all round the robot.
        const double floor_z = map_from_base.translation().z() + core::slam::GridConfig{}.floor_z;
        local_.update(*sweep, map_from_sensor, planar, floor_z);
        have_local_ = true;
    }
    if (!global_) return;  // no map yet: the mission waits for the first one (about 2 s)

    ExecutorInput in;
    in.now = state.stamp;
    in.pose = mapPose(state.odom_pose);
    in.global = global_.get();
    in.local = have_local_ ? &local_.costmap() : nullptr;
    const ExecutorOutput out = exec_.tick(in);
    bool path_changed = false;
    for (const MissionEvent& e : out.events) {
        using T = MissionEvent::Type;
        if (e.type == T::WaypointReached) ++reached_;
        if (e.type == T::LoopCompleted) reached_ = 0;
        if (e.type == T::PathPlanned || e.type == T::Replanned) path_changed = true;
        if (e.type == T::ClearCostmaps) local_.clear();
        qCDebug(lcMission) << toString(e.type) << e.waypoint << e.message.c_str();
        QString text = QString::fromStdString(e.message);
        // "blocked at (x, y)" says where; the planner's own words say why.
        if (e.type == T::Failed && !exec_.lastError().empty() && e.message.find(exec_.lastError()) == std::string::npos)
            text += QStringLiteral(" (%1)").arg(QString::fromStdString(exec_.lastError()));
        emit note({e.type, e.waypoint, text});
    }
    const bool running = exec_.state() == MissionState::Running;
    if (running && !halted_) emit command(out.cmd.vx, out.cmd.vy, out.cmd.yaw_rate);
    if (was_running_ && !running) {
        emit stopRequested();
        path_changed = true;
    }
    was_running_ = running;
    if (path_changed) emitPath();
    if (!out.events.empty()) emitProgress();
}

bool MissionWorker::begin() {
    halted_ = false;
    reached_ = 0;
    was_running_ = true;
    global_ = coverWaypoints(global_, exec_.mission());
    emitProgress();
    return true;
}

void MissionWorker::startMission(const Mission& mission) {
    goal_ = false;
    applyConfig();
    if (!exec_.start(mission)) {
        emit note({MissionEvent::Type::Failed, -1, QString::fromStdString(exec_.lastError())});
        emitProgress();
        return;
    }
    begin();
}

void MissionWorker::goTo(const core::Pose2& goal, bool use_yaw) {
    goal_ = true;
    applyConfig();
    if (!exec_.goTo(goal, use_yaw)) {
        emit note({MissionEvent::Type::Failed, -1, QString::fromStdString(exec_.lastError())});
        return;
    }
    begin();
}

void MissionWorker::pause() {
    exec_.pause();
    emit stopRequested();
    emitProgress();
}

void MissionWorker::resume() {
    halted_ = false;
    exec_.resume();
    emitProgress();
}

void MissionWorker::abort() {
    const MissionState s = exec_.state();
    if (s != MissionState::Running && s != MissionState::Paused) return;
    exec_.abort();
    emit note({MissionEvent::Type::Aborted, exec_.currentWaypoint(), QStringLiteral("aborted by the operator")});
    emit stopRequested();
    was_running_ = false;
    emitPath();
    emitProgress();
}

void MissionWorker::setSpeedLimit(double linear, double yaw_rate) {
    // At once, also mid-mission: the controller's next cycle keeps to the new limits
    // (clamped to what the robot accepts).
    config_.controller.max_linear = linear;
    config_.controller.max_yaw_rate = yaw_rate;
    exec_.setSpeedLimits(linear, yaw_rate);
}

void MissionWorker::applyConfig() {
    exec_.setSpeedLimits(config_.controller.max_linear, config_.controller.max_yaw_rate);
}

void MissionWorker::reset() {
    abort();
    global_.reset();
    have_local_ = false;
    local_.clear();
    tracking_ = false;
    map_from_odom_ = core::Pose3::Identity();
}

void MissionWorker::emitPath() {
    std::vector<Eigen::Vector3d> path;
    if (exec_.state() == MissionState::Running || exec_.state() == MissionState::Paused)
        for (const auto& p : exec_.currentPath().points) path.emplace_back(p.x(), p.y(), 0.0);
    emit pathChanged(path);
}

void MissionWorker::emitProgress() {
    MissionProgress p;
    p.state = exec_.state();
    p.phase = exec_.phase();
    p.waypoint = exec_.currentWaypoint();
    p.total = static_cast<int>(exec_.mission().waypoints.size());
    p.reached = reached_;
    p.loops_done = exec_.loopsDone();
    p.loops = exec_.mission().loops;
    p.goal = goal_;
    emit progress(p);
}

}  // namespace sitewalk::gui
