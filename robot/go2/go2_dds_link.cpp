#include "robot/go2/go2_dds_link.hpp"

#include <QLoggingCategory>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "idl/unitree_api.h"
#include "robot/go2/dds_participant.hpp"
#include "robot/go2/go2_api.hpp"
#include "robot/go2/go2_messages.hpp"
#include "robot/go2/motion_keeper.hpp"
#include "robot/go2/rpc_table.hpp"

Q_LOGGING_CATEGORY(lcGo2, "sitewalk.robot.go2", QtInfoMsg)

namespace sitewalk::robot::go2 {
namespace {

using core::steadyNow;
using core::Timestamp;

core::Pose3 mountPose(const std::array<double, 6>& m) {
    core::Pose3 T = core::Pose3::Identity();
    T.translation() = Eigen::Vector3d(m[0], m[1], m[2]);
    T.linear() = (Eigen::AngleAxisd(m[5], Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(m[4], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(m[3], Eigen::Vector3d::UnitX())).toRotationMatrix();
    return T;
}

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", s);
    return buf;
}

// Takes every waiting sample of a reader (loaned, no copies) and hands the valid ones on.
template <typename T, typename F>
void takeAll(dds_entity_t reader, F&& handle) {
    constexpr int kBatch = 16;
    for (;;) {
        void* samples[kBatch] = {};
        dds_sample_info_t infos[kBatch];
        const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
        if (n <= 0) return;
        for (int i = 0; i < n; ++i)
            if (infos[i].valid_data) handle(*static_cast<const T*>(samples[i]));
        dds_return_loan(reader, samples, n);
        if (n < kBatch) return;
    }
}

}  // namespace

struct Go2DdsLink::Impl {
    explicit Impl(const Go2Settings& s)
        : settings(s), motion({1.0 / std::max(s.move_resend_hz, 1.0), s.move_hold_s}) {}

    const Go2Settings settings;
    Listener listener;

    // DDS entities, alive between connect() and disconnect().
    std::unique_ptr<DdsParticipant> dds;
    dds_entity_t state_reader = 0, low_reader = 0, cloud_reader = 0;
    dds_entity_t sport_resp_reader = 0, video_resp_reader = 0;
    dds_entity_t sport_req_writer = 0, video_req_writer = 0;
    dds_entity_t waitset = 0, wakeup = 0;
    std::thread rx_thread, control_thread;
    std::atomic<bool> running{false};

    // State as last received, and link health.
    mutable std::mutex state_mutex;
    std::condition_variable first_state_cv;
    RobotState state;
    Timestamp last_state_rx;  // steady clock
    bool have_state = false;
    VelocityLimits limits;

    // Requests.
    RequestIdClock ids;
    PendingRequests pending;

    // Motion (control thread).
    std::mutex control_mutex;
    std::condition_variable control_cv;
    MotionKeeper motion;
    bool motion_blocked = false;  // link lost: move() refused

    // Camera: one request in flight at a time.
    std::atomic<std::int64_t> camera_pending_id{0};
    Timestamp camera_sent, next_camera;

    mutable std::mutex stats_mutex;
    Stats stats;
    Timestamp last_cloud_log;

    bool openEntities(std::string* error);
    dds_return_t sendRequest(dds_entity_t writer, std::int64_t id, std::int64_t api_id,
                             const std::string& parameter, bool noreply);
    CommandResult call(std::int64_t api_id, const std::string& parameter, const char* what,
                       double timeout_s = -1);
    // Every command but Move ends a held velocity first, so it is not re-sent after it.
    void endMotion() {
        std::lock_guard lock(control_mutex);
        motion.clear();
    }
    void rxLoop();
    void controlLoop();
    void onResponse(const unitree_api_msg_dds__Response_& msg);
    void onCloud(const sensor_msgs_msg_dds__PointCloud2_& msg);
    void checkHealth(Timestamp now);
    void cameraTick(Timestamp now);
    LinkHealth health() const {
        std::lock_guard lock(state_mutex);
        return state.health;
    }
    void setHealth(LinkHealth h) {
        std::lock_guard lock(state_mutex);
        state.health = h;
    }
};

bool Go2DdsLink::Impl::openEntities(std::string* error) {
    dds = DdsParticipant::open(settings, error);
    if (!dds) return false;
    auto& p = *dds;
    const dds_entity_t t_state = p.topic(&unitree_go_msg_dds__SportModeState__desc, settings.state_topic, error);
    const dds_entity_t t_low = p.topic(&unitree_go_msg_dds__LowState__desc, settings.low_state_topic, error);
    const dds_entity_t t_cloud = p.topic(&sensor_msgs_msg_dds__PointCloud2__desc, settings.lidar_topic, error);
    const dds_entity_t t_sreq = p.topic(&unitree_api_msg_dds__Request__desc, requestTopic(kSportService), error);
    const dds_entity_t t_sres = p.topic(&unitree_api_msg_dds__Response__desc, responseTopic(kSportService), error);
    const dds_entity_t t_vreq = p.topic(&unitree_api_msg_dds__Request__desc, requestTopic(kVideoService), error);
    const dds_entity_t t_vres = p.topic(&unitree_api_msg_dds__Response__desc, responseTopic(kVideoService), error);
    if (t_state < 0 || t_low < 0 || t_cloud < 0 || t_sreq < 0 || t_sres < 0 || t_vreq < 0 || t_vres < 0)
        return false;
    state_reader = p.reader(t_state, 4, error);
    low_reader = p.reader(t_low, 1, error);
    cloud_reader = p.reader(t_cloud, 2, error);
    sport_resp_reader = p.reader(t_sres, 32, error);
    video_resp_reader = p.reader(t_vres, 4, error);
    sport_req_writer = p.writer(t_sreq, true, error);
    video_req_writer = p.writer(t_vreq, true, error);
    if (state_reader < 0 || low_reader < 0 || cloud_reader < 0 || sport_resp_reader < 0 ||
        video_resp_reader < 0 || sport_req_writer < 0 || video_req_writer < 0)
        return false;

    // One waitset wakes the reader thread for any data, or for shutdown.
    waitset = dds_create_waitset(p.handle());
    wakeup = dds_create_guardcondition(p.handle());
    dds_waitset_attach(waitset, wakeup, 0);
    for (dds_entity_t r : {state_reader, low_reader, cloud_reader, sport_resp_reader, video_resp_reader}) {
        const dds_entity_t cond = dds_create_readcondition(r, DDS_ANY_STATE);
        if (cond < 0 || dds_waitset_attach(waitset, cond, r) < 0) {
            *error = "Could not set up the DDS wait set: " + ddsError(cond);
            return false;
        }
    }
    return true;
}

dds_return_t Go2DdsLink::Impl::sendRequest(dds_entity_t writer, std::int64_t id, std::int64_t api_id,
                                           const std::string& parameter, bool noreply) {
    unitree_api_msg_dds__Request_ req;
    std::memset(&req, 0, sizeof req);
    req.header.identity.id = id;
    req.header.identity.api_id = api_id;
    req.header.policy.noreply = noreply;
    req.parameter = const_cast<char*>(parameter.c_str());  // read only by dds_write
    return dds_write(writer, &req);
}

CommandResult Go2DdsLink::Impl::call(std::int64_t api_id, const std::string& parameter, const char* what,
                                     double timeout_s) {
    if (timeout_s <= 0) timeout_s = settings.request_timeout_s;
    if (!running) return CommandResult::failure(std::string(what) + ": not connected to the robot.");
    const std::int64_t id = ids.next();
    const Timestamp sent = steadyNow();
    pending.expect(id);
    const dds_return_t rc = sendRequest(sport_req_writer, id, api_id, parameter, false);
    if (rc < 0) {
        pending.cancel(id);
        return CommandResult::failure(std::string(what) + ": could not send the command (" + ddsError(rc) + ").");
    }
    qCDebug(lcGo2) << "sent" << sportApiName(api_id) << "id" << id;
    const auto reply = pending.wait(id, timeout_s);
    if (!reply) {
        const LinkHealth h = health();
        std::string why = std::string(what) + ": the robot did not answer within " +
                          seconds(timeout_s) + " s";
        if (h == LinkHealth::Lost) why += " (the link is lost: check the cable and the robot's power).";
        else if (!running) why += " (disconnected).";
        else why += ". Check that the robot is in sport mode and no other controller holds it.";
        return CommandResult::failure(why);
    }
    {
        std::lock_guard lock(state_mutex);
        state.latency_ms = (reply->received - sent) * 1e3;
    }
    if (reply->code != 0) return CommandResult::failure(std::string(what) + ": " + describeStatus(reply->code) + ".");
    return CommandResult::success();
}

void Go2DdsLink::Impl::rxLoop() {
    while (running) {
        dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
        if (!running) break;

        // State: every sample updates it, the listener sees the newest of a batch.
        bool fresh = false;
        RobotState snapshot;
        takeAll<unitree_go_msg_dds__SportModeState_>(state_reader, [&](const auto& msg) {
            std::lock_guard lock(state_mutex);
            applySportModeState(msg, state);
            last_state_rx = steadyNow();
            // Lost and degraded links recover in checkHealth(), which also unblocks motion.
            if (state.health == LinkHealth::Connecting) state.health = LinkHealth::Ok;
            have_state = true;
            snapshot = state;
            fresh = true;
            std::lock_guard slock(stats_mutex);
            ++stats.states;
        });
        if (fresh) {
            first_state_cv.notify_all();
            if (listener.on_state) listener.on_state(snapshot);
        }
        takeAll<unitree_go_msg_dds__LowState_>(low_reader, [&](const auto& msg) {
            std::lock_guard lock(state_mutex);
            applyLowState(msg, state);
            std::lock_guard slock(stats_mutex);
            ++stats.low_states;
        });
        takeAll<sensor_msgs_msg_dds__PointCloud2_>(cloud_reader, [&](const auto& msg) { onCloud(msg); });
        takeAll<unitree_api_msg_dds__Response_>(sport_resp_reader, [&](const auto& msg) { onResponse(msg); });
        takeAll<unitree_api_msg_dds__Response_>(video_resp_reader, [&](const auto& msg) { onResponse(msg); });
    }
}

void Go2DdsLink::Impl::onResponse(const unitree_api_msg_dds__Response_& msg) {
    const std::int64_t id = msg.header.identity.id;
    RpcReply reply;
    reply.api_id = msg.header.identity.api_id;
    reply.code = msg.header.status.code;
    reply.received = steadyNow();

    // A camera frame answers the one image request in flight.
    std::int64_t expected = id;
    if (id != 0 && camera_pending_id.compare_exchange_strong(expected, 0)) {
        if (reply.code != 0 || !msg.binary._buffer || msg.binary._length == 0) {
            qCWarning(lcGo2) << "camera request failed:" << describeStatus(reply.code).c_str();
            return;
        }
        CameraFrame frame;
        frame.image.bytes.assign(msg.binary._buffer, msg.binary._buffer + msg.binary._length);
        jpegSize(frame.image.bytes, frame.image.width, frame.image.height);
        {
            // Robot clock, estimated from the last state and the time since it came.
            std::lock_guard lock(state_mutex);
            frame.image.stamp = have_state ? state.stamp + (reply.received - last_state_rx) : Timestamp{};
        }
        {
            std::lock_guard lock(stats_mutex);
            ++stats.camera_frames;
        }
        if (listener.on_camera) listener.on_camera(frame);
        return;
    }
    if (msg.data) reply.data = msg.data;
    if (msg.binary._buffer) reply.binary.assign(msg.binary._buffer, msg.binary._buffer + msg.binary._length);
    if (!pending.deliver(id, std::move(reply))) {
        std::lock_guard lock(stats_mutex);
        ++stats.replies_unmatched;
    }
}

void Go2DdsLink::Impl::onCloud(const sensor_msgs_msg_dds__PointCloud2_& msg) {
    core::PointCloud cloud;
    const CloudDecodeResult r = decodeCloudMessage(msg, cloud);
    const Timestamp now = steadyNow();
    bool log = false;
    {
        std::lock_guard lock(stats_mutex);
        if (!r.ok) {
            ++stats.clouds_rejected;
            stats.last_cloud_error = r.reason;
            // The first rejection, then at most one line every 5 s.
            log = stats.clouds_rejected == 1 || now - last_cloud_log > 5.0;
            if (log) last_cloud_log = now;
        } else {
            ++stats.clouds;
        }
    }
    if (!r.ok) {
        if (log)
            qCWarning(lcGo2).noquote() << "LiDAR message on" << settings.lidar_topic.c_str()
                                       << "rejected:" << r.reason.c_str();
        return;
    }
    if (!r.warning.empty()) qCDebug(lcGo2).noquote() << r.warning.c_str();
    if (listener.on_sweep) listener.on_sweep(cloud);
}

void Go2DdsLink::Impl::checkHealth(Timestamp now) {
    LinkHealth before, after;
    RobotState snapshot;
    {
        std::lock_guard lock(state_mutex);
        before = state.health;
        if (!have_state || before == LinkHealth::Disconnected || before == LinkHealth::Connecting) return;
        const double age = now - last_state_rx;
        if (age > settings.link_loss_s) state.health = LinkHealth::Lost;
        else if (age > settings.degraded_s) state.health = LinkHealth::Degraded;
        else state.health = LinkHealth::Ok;
        after = state.health;
        snapshot = state;
    }
    if (after == before) return;
    if (before == LinkHealth::Lost) {
        {
            std::lock_guard lock(control_mutex);
            motion_blocked = false;
        }
        qCInfo(lcGo2) << "link to the robot restored";
    }
    if (after == LinkHealth::Lost) {
        {
            // Nothing more is sent for motion until state returns.
            std::lock_guard lock(control_mutex);
            motion_blocked = true;
            // If only the state stream broke, commands may still get through: ask the robot
            // to stop now rather than walk out its last Move.
            if (motion.holding()) sendRequest(sport_req_writer, ids.next(), sport_api::kStopMove, "", true);
            motion.clear();
        }
        const std::string alarm = "Lost the link to the robot: no state for " +
                                  std::to_string(int(settings.link_loss_s * 1000)) +
                                  " ms. Motion commands stopped (the robot halts by itself within 1-2 s). "
                                  "Check the Ethernet cable and the robot's power; use the remote's "
                                  "emergency stop if the robot keeps moving.";
        qCWarning(lcGo2).noquote() << alarm.c_str();
        if (listener.on_alarm) listener.on_alarm(alarm);
    }
    if (listener.on_state) listener.on_state(snapshot);
}

void Go2DdsLink::Impl::cameraTick(Timestamp now) {
    if (settings.camera_rate_hz <= 0) return;
    const std::int64_t in_flight = camera_pending_id.load();
    if (in_flight != 0) {
        if (now - camera_sent < settings.camera_timeout_s) return;
        std::int64_t expected = in_flight;
        if (camera_pending_id.compare_exchange_strong(expected, 0)) {
            std::lock_guard lock(stats_mutex);
            ++stats.camera_timeouts;
        }
    }
    if (now < next_camera || health() != LinkHealth::Ok) return;
    next_camera = now + 1.0 / settings.camera_rate_hz;
    const std::int64_t id = ids.next();
    camera_pending_id = id;
    camera_sent = now;
    if (sendRequest(video_req_writer, id, video_api::kGetImageSample, "", false) < 0) camera_pending_id = 0;
}

void Go2DdsLink::Impl::controlLoop() {
    while (running) {
        {
            std::unique_lock lock(control_mutex);
            // Wake at the motion deadline, or every 10 ms for health and camera.
            Timestamp wake = steadyNow() + 0.01;
            if (auto d = motion.nextDeadline(); d && *d < wake) wake = *d;
            const auto until = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(wake.ns));
            control_cv.wait_until(lock, until);
            if (!running) break;
            // Sent under the lock: once endMotion() returns (before Damp, StandDown, ...),
            // no Move can follow the command on the wire.
            const MotionKeeper::Step step = motion.tick(steadyNow());
            if (step.action == MotionKeeper::Action::SendMove) {
                sendRequest(sport_req_writer, ids.next(), sport_api::kMove, moveParameter(step.cmd), true);
                std::lock_guard slock(stats_mutex);
                ++stats.moves_sent;
            } else if (step.action == MotionKeeper::Action::SendStop) {
                // No velocity command for the hold time: stop the robot rather than go silent.
                sendRequest(sport_req_writer, ids.next(), sport_api::kStopMove, "", true);
                qCDebug(lcGo2) << "no velocity command for" << settings.move_hold_s << "s: StopMove sent";
                std::lock_guard slock(stats_mutex);
                ++stats.stops_sent;
            }
        }
        const Timestamp now = steadyNow();
        checkHealth(now);
        cameraTick(now);
    }
}

// ---------------------------------------------------------------------------------------

Go2DdsLink::Go2DdsLink(Go2Settings settings) : settings_(std::move(settings)), impl_(std::make_unique<Impl>(settings_)) {}

Go2DdsLink::~Go2DdsLink() { disconnect(); }

std::string Go2DdsLink::name() const {
    return "Unitree Go2 (DDS" + (settings_.network_interface.empty() ? std::string() : " on " + settings_.network_interface) +
           ", domain " + std::to_string(settings_.domain_id) + ")";
}

CommandResult Go2DdsLink::connect() {
    auto& d = *impl_;
    if (d.running) return CommandResult::success();
    {
        std::lock_guard lock(d.state_mutex);
        d.state = RobotState{};
        d.state.health = LinkHealth::Connecting;
        d.have_state = false;
    }
    std::string error;
    if (!d.openEntities(&error)) {
        d.dds.reset();
        d.setHealth(LinkHealth::Disconnected);
        return CommandResult::failure(error);
    }
    d.pending.reopen();
    d.camera_pending_id = 0;
    d.next_camera = steadyNow();
    d.running = true;
    d.rx_thread = std::thread([&d] { d.rxLoop(); });
    d.control_thread = std::thread([&d] { d.controlLoop(); });

    std::unique_lock lock(d.state_mutex);
    const bool got = d.first_state_cv.wait_for(lock, std::chrono::duration<double>(settings_.connect_timeout_s),
                                               [&] { return d.have_state; });
    lock.unlock();
    if (!got) {
        disconnect();
        return CommandResult::failure(
            "No state from the robot within " + seconds(settings_.connect_timeout_s) +
            " s on " + (settings_.network_interface.empty() ? "any interface" : "interface '" + settings_.network_interface + "'") +
            ", DDS domain " + std::to_string(settings_.domain_id) +
            ". Check the Ethernet cable, that this computer has an address on 192.168.123.0/24 "
            "(e.g. 192.168.123.99), and the network interface setting.");
    }
    qCInfo(lcGo2).noquote() << "connected:" << name().c_str();
    return CommandResult::success();
}

void Go2DdsLink::disconnect() {
    auto& d = *impl_;
    if (!d.running) return;
    {
        // A velocity still held is stopped, not left to run out.
        std::lock_guard lock(d.control_mutex);
        if (d.motion.holding() && d.health() != LinkHealth::Lost)
            d.sendRequest(d.sport_req_writer, d.ids.next(), sport_api::kStopMove, "", true);
        d.motion.clear();
        d.motion_blocked = false;
        d.running = false;
    }
    d.control_cv.notify_all();
    dds_set_guardcondition(d.wakeup, true);
    d.pending.close();
    if (d.rx_thread.joinable()) d.rx_thread.join();
    if (d.control_thread.joinable()) d.control_thread.join();
    d.dds.reset();
    d.setHealth(LinkHealth::Disconnected);
}

bool Go2DdsLink::isConnected() const { return impl_->running; }

void Go2DdsLink::setListener(Listener listener) { impl_->listener = std::move(listener); }

RobotState Go2DdsLink::latestState() const {
    std::lock_guard lock(impl_->state_mutex);
    return impl_->state;
}

CommandResult Go2DdsLink::move(const VelocityCommand& cmd) {
    auto& d = *impl_;
    if (!d.running) return CommandResult::failure("Move: not connected to the robot.");
    VelocityCommand clamped;
    {
        std::lock_guard lock(d.state_mutex);
        clamped = clampToLimits(cmd, d.limits);
    }
    {
        // Checked under the same lock the link-loss handler takes, so no command slips in
        // after the loss.
        std::lock_guard lock(d.control_mutex);
        if (d.motion_blocked)
            return CommandResult::failure("Move refused: the link to the robot is lost. Wait for it to come back.");
        d.motion.command(clamped, steadyNow());
    }
    d.control_cv.notify_all();
    return CommandResult::success();
}

CommandResult Go2DdsLink::stopMove() {
    impl_->endMotion();
    return impl_->call(sport_api::kStopMove, "", "Stop");
}

CommandResult Go2DdsLink::standUp() {
    impl_->endMotion();
    return impl_->call(sport_api::kStandUp, "", "Stand up");
}

CommandResult Go2DdsLink::standDown() {
    impl_->endMotion();
    return impl_->call(sport_api::kStandDown, "", "Stand down");
}

CommandResult Go2DdsLink::balanceStand() {
    impl_->endMotion();
    return impl_->call(sport_api::kBalanceStand, "", "Balance stand");
}

CommandResult Go2DdsLink::recoveryStand() {
    impl_->endMotion();
    return impl_->call(sport_api::kRecoveryStand, "", "Recovery stand");
}

CommandResult Go2DdsLink::damp() {
    auto& d = *impl_;
    d.endMotion();
    // The emergency stop goes out whatever the link health says; if the robot does not
    // confirm, it is sent again (a lost packet must not cost the stop).
    const double wait_s = d.settings.request_timeout_s / 3;
    CommandResult result = d.call(sport_api::kDamp, "", "Emergency stop (damp)", wait_s);
    for (int retry = 0; retry < 2 && !result.ok && d.running; ++retry) {
        qCWarning(lcGo2) << "Damp not confirmed, sending it again";
        result = d.call(sport_api::kDamp, "", "Emergency stop (damp)", wait_s);
    }
    if (!result.ok && d.running) result.message += " Use the remote's emergency stop.";
    return result;
}

VelocityLimits Go2DdsLink::limits() const {
    std::lock_guard lock(impl_->state_mutex);
    return impl_->limits;
}

void Go2DdsLink::setLimits(const VelocityLimits& limits) {
    std::lock_guard lock(impl_->state_mutex);
    impl_->limits = limits;
}

core::Pose3 Go2DdsLink::lidarExtrinsic() const { return mountPose(settings_.lidar_mount); }
core::Pose3 Go2DdsLink::cameraExtrinsic() const { return mountPose(settings_.camera_mount); }

Go2DdsLink::Stats Go2DdsLink::stats() const {
    std::lock_guard lock(impl_->stats_mutex);
    return impl_->stats;
}

}  // namespace sitewalk::robot::go2
