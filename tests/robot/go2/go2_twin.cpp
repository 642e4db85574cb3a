#include "go2_twin.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "idl/go2_state.h"
#include "idl/point_cloud2.h"
#include "idl/unitree_api.h"
#include "robot/go2/go2_api.hpp"

namespace sitewalk::robot::go2::testing {

using core::steadyNow;

struct Go2Twin::Dds {
    std::unique_ptr<DdsParticipant> participant;
    dds_entity_t state_writer = 0, low_writer = 0, cloud_writer = 0;
    dds_entity_t sport_req_reader = 0, video_req_reader = 0;
    dds_entity_t sport_resp_writer = 0, video_resp_writer = 0;
    dds_entity_t waitset = 0, wakeup = 0;
};

TwinCloud makeRingCloud(int n, float radius, core::Timestamp stamp) {
    TwinCloud c;
    c.stamp = stamp;
    c.width = static_cast<std::uint32_t>(n);
    c.fields = {{"x", 0, kFloat32}, {"y", 4, kFloat32}, {"z", 8, kFloat32},
                {"intensity", 12, kFloat32}, {"ring", 16, kUInt16}, {"time", 18, kFloat32}};
    c.point_step = 22;
    c.row_step = c.point_step * c.width;
    c.data.resize(c.row_step);
    for (int i = 0; i < n; ++i) {
        const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(n);
        const float v[4] = {radius * std::cos(a), radius * std::sin(a), 0.1f * float(i % 16), float(i % 256)};
        const std::uint16_t ring = static_cast<std::uint16_t>(i % 16);
        const float t = 0.1f * float(i) / float(n);
        std::uint8_t* p = c.data.data() + std::size_t(i) * c.point_step;
        std::memcpy(p, v, sizeof v);
        std::memcpy(p + 16, &ring, 2);
        std::memcpy(p + 18, &t, 4);
    }
    return c;
}

Go2Twin::Go2Twin(Config config) : config_(std::move(config)) {
    // A real JPEG, so the camera path can be decoded downstream.
    cv::Mat img(240, 320, CV_8UC3);
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) img.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x), uchar(y), 128);
    cv::imencode(".jpg", img, jpeg_);
}

Go2Twin::~Go2Twin() { stop(); }

bool Go2Twin::start(std::string* error) {
    if (running_) return true;
    auto d = std::make_unique<Dds>();
    d->participant = DdsParticipant::open(config_.dds, error);
    if (!d->participant) return false;
    auto& p = *d->participant;
    const auto& s = config_.dds;
    d->state_writer = p.writer(p.topic(&unitree_go_msg_dds__SportModeState__desc, s.state_topic, error), false, error);
    d->low_writer = p.writer(p.topic(&unitree_go_msg_dds__LowState__desc, s.low_state_topic, error), false, error);
    d->cloud_writer = p.writer(p.topic(&sensor_msgs_msg_dds__PointCloud2__desc, s.lidar_topic, error), true, error);
    d->sport_req_reader = p.reader(p.topic(&unitree_api_msg_dds__Request__desc, requestTopic(kSportService), error), 64, error);
    d->video_req_reader = p.reader(p.topic(&unitree_api_msg_dds__Request__desc, requestTopic(kVideoService), error), 8, error);
    d->sport_resp_writer = p.writer(p.topic(&unitree_api_msg_dds__Response__desc, responseTopic(kSportService), error), true, error);
    d->video_resp_writer = p.writer(p.topic(&unitree_api_msg_dds__Response__desc, responseTopic(kVideoService), error), true, error);
    for (dds_entity_t e : {d->state_writer, d->low_writer, d->cloud_writer, d->sport_req_reader,
                           d->video_req_reader, d->sport_resp_writer, d->video_resp_writer})
        if (e < 0) return false;
    d->waitset = dds_create_waitset(p.handle());
    d->wakeup = dds_create_guardcondition(p.handle());
    dds_waitset_attach(d->waitset, d->wakeup, 0);
    dds_waitset_attach(d->waitset, dds_create_readcondition(d->sport_req_reader, DDS_ANY_STATE), 1);
    dds_waitset_attach(d->waitset, dds_create_readcondition(d->video_req_reader, DDS_ANY_STATE), 2);
    dds_ = std::move(d);
    start_ = steadyNow();
    running_ = true;
    thread_ = std::thread([this] { run(); });
    return true;
}

void Go2Twin::stop() {
    if (!running_) return;
    running_ = false;
    dds_set_guardcondition(dds_->wakeup, true);
    if (thread_.joinable()) thread_.join();
    dds_.reset();
}

void Go2Twin::setReplyCode(std::int64_t api_id, std::int32_t code) {
    std::lock_guard lock(mutex_);
    reply_codes_[api_id] = code;
}

void Go2Twin::setBattery(int percent, float volts) {
    battery_percent_ = percent;
    battery_volts_ = volts;
}

std::vector<TwinRequest> Go2Twin::requests() const {
    std::lock_guard lock(mutex_);
    return log_;
}

std::vector<TwinRequest> Go2Twin::requests(std::int64_t api_id) const {
    std::lock_guard lock(mutex_);
    std::vector<TwinRequest> out;
    for (const auto& r : log_)
        if (r.api_id == api_id) out.push_back(r);
    return out;
}

void Go2Twin::publishCloud(const TwinCloud& c) {
    if (!running_) return;
    std::vector<sensor_msgs_msg_dds__PointField_> fields(c.fields.size());
    for (std::size_t i = 0; i < c.fields.size(); ++i) {
        fields[i].name = const_cast<char*>(c.fields[i].name.c_str());
        fields[i].offset = c.fields[i].offset;
        fields[i].datatype = c.fields[i].datatype;
        fields[i].count = c.fields[i].count;
    }
    sensor_msgs_msg_dds__PointCloud2_ msg;
    std::memset(&msg, 0, sizeof msg);
    msg.header.stamp.sec = static_cast<std::int32_t>(c.stamp.ns / 1'000'000'000);
    msg.header.stamp.nanosec = static_cast<std::uint32_t>(c.stamp.ns % 1'000'000'000);
    msg.header.frame_id = const_cast<char*>("utlidar_lidar");
    msg.height = c.height;
    msg.width = c.width;
    msg.fields._buffer = fields.data();
    msg.fields._length = msg.fields._maximum = static_cast<std::uint32_t>(fields.size());
    msg.is_bigendian = c.is_bigendian;
    msg.point_step = c.point_step;
    msg.row_step = c.row_step;
    msg.data._buffer = const_cast<std::uint8_t*>(c.data.data());
    msg.data._length = msg.data._maximum = static_cast<std::uint32_t>(c.data.size());
    dds_write(dds_->cloud_writer, &msg);
}

void Go2Twin::answer(const std::string& service, const void* sample) {
    const auto& req = *static_cast<const unitree_api_msg_dds__Request_*>(sample);
    TwinRequest r{service, req.header.identity.id, req.header.identity.api_id, req.header.policy.noreply,
                  req.parameter ? req.parameter : "", steadyNow()};
    std::int32_t code = 0;
    {
        std::lock_guard lock(mutex_);
        log_.push_back(r);
        if (auto it = reply_codes_.find(r.api_id); it != reply_codes_.end()) code = it->second;
    }
    if (config_.print_requests) {
        std::printf("t=%.3f %s api=%lld (%s) id=%lld noreply=%d param=%s\n", r.received - start_, service.c_str(),
                    static_cast<long long>(r.api_id), service == kSportService ? sportApiName(r.api_id) : "GetImageSample",
                    static_cast<long long>(r.id), int(r.noreply), r.parameter.c_str());
        std::fflush(stdout);
    }
    // The robot's posture follows the sport commands it accepts.
    if (service == kSportService && code == 0) {
        switch (r.api_id) {
            case sport_api::kDamp: mode_ = 7; break;
            case sport_api::kBalanceStand: case sport_api::kStandUp: case sport_api::kStopMove: mode_ = 1; break;
            case sport_api::kStandDown: mode_ = 5; break;
            case sport_api::kRecoveryStand: mode_ = 8; break;
            case sport_api::kMove: mode_ = 3; break;
            default: break;
        }
    }
    if (r.noreply || silent_) return;
    unitree_api_msg_dds__Response_ res;
    std::memset(&res, 0, sizeof res);
    res.header.identity.id = r.id;
    res.header.identity.api_id = r.api_id;
    res.header.status.code = code;
    res.data = const_cast<char*>("");
    if (service == kVideoService && code == 0) {
        res.binary._buffer = jpeg_.data();
        res.binary._length = res.binary._maximum = static_cast<std::uint32_t>(jpeg_.size());
    }
    dds_write(service == kSportService ? dds_->sport_resp_writer : dds_->video_resp_writer, &res);
}

void Go2Twin::run() {
    const double state_dt = 1.0 / config_.state_rate_hz;
    const double low_dt = 1.0 / config_.low_state_rate_hz;
    core::Timestamp next_state = steadyNow(), next_low = next_state, next_cloud = next_state;
    float x = 0;
    while (running_) {
        const core::Timestamp now = steadyNow();
        const double wait = std::max(0.0, next_state - now);
        dds_waitset_wait(dds_->waitset, nullptr, 0, static_cast<dds_duration_t>(wait * 1e9));
        if (!running_) break;
        for (auto [reader, service] : {std::pair{dds_->sport_req_reader, kSportService},
                                       std::pair{dds_->video_req_reader, kVideoService}}) {
            for (;;) {
                void* samples[8] = {};
                dds_sample_info_t infos[8];
                const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
                if (n <= 0) break;
                for (int i = 0; i < n; ++i)
                    if (infos[i].valid_data) answer(service, samples[i]);
                dds_return_loan(reader, samples, n);
            }
        }
        const core::Timestamp t = steadyNow();
        if (t >= next_state) {
            next_state = t + state_dt;
            if (!paused_) {
                unitree_go_msg_dds__SportModeState_ s;
                std::memset(&s, 0, sizeof s);
                const core::Timestamp robot_clock = t;
                s.stamp.sec = static_cast<std::int32_t>(robot_clock.ns / 1'000'000'000);
                s.stamp.nanosec = static_cast<std::uint32_t>(robot_clock.ns % 1'000'000'000);
                s.imu_state.quaternion[0] = 1.0f;
                s.mode = mode_;
                if (mode_ == 3) x += 0.001f;
                s.position[0] = x;
                s.body_height = mode_ == 5 || mode_ == 7 ? 0.08f : 0.32f;
                dds_write(dds_->state_writer, &s);
                ++states_published_;
            }
        }
        if (t >= next_low) {
            next_low = t + low_dt;
            if (!paused_) {
                auto* low = static_cast<unitree_go_msg_dds__LowState_*>(std::calloc(1, sizeof(unitree_go_msg_dds__LowState_)));
                low->bms_state.soc = static_cast<std::uint8_t>(battery_percent_.load());
                low->power_v = battery_volts_;
                dds_write(dds_->low_writer, low);
                std::free(low);
            }
        }
        if (config_.cloud_rate_hz > 0 && t >= next_cloud && !paused_) {
            next_cloud = t + 1.0 / config_.cloud_rate_hz;
            publishCloud(makeRingCloud(2000, 5.0f, t));
        }
    }
}

}  // namespace sitewalk::robot::go2::testing
