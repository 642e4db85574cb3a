// The link against the twin over loopback, each test on its own DDS domain.
#include "robot/go2/go2_dds_link.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>

#include "link_test_support.hpp"
#include "robot/go2/go2_api.hpp"

namespace sitewalk::robot::go2::testing {
namespace {

class Go2LinkTest : public ::testing::Test {
protected:
    void start(int domain, Go2Settings settings = {}, bool use_defaults = true) {
        if (use_defaults) settings = loopbackSettings(domain);
        Go2Twin::Config tc;
        tc.dds = settings;
        twin_ = std::make_unique<Go2Twin>(tc);
        std::string error;
        ASSERT_TRUE(twin_->start(&error)) << error;
        link_ = std::make_unique<Go2DdsLink>(settings);
        RobotLink::Listener l;
        l.on_state = [this](const RobotState& s) {
            std::lock_guard lock(mutex_);
            states_.push_back(s);
        };
        l.on_alarm = [this](const std::string& a) {
            const auto moves = link_->stats().moves_sent;  // everything sent before the alarm
            std::lock_guard lock(mutex_);
            alarms_.push_back({a, core::steadyNow()});
            moves_at_alarm_ = moves;
        };
        l.on_sweep = [this](const core::PointCloud& c) {
            std::lock_guard lock(mutex_);
            sweeps_.push_back(c);
        };
        l.on_camera = [this](const CameraFrame& f) {
            std::lock_guard lock(mutex_);
            frames_.push_back(f);
        };
        link_->setListener(l);
        const auto r = link_->connect();
        ASSERT_TRUE(r.ok) << r.message;
    }
    void TearDown() override {
        if (link_) link_->disconnect();
        if (twin_) twin_->stop();
    }
    std::size_t count(std::int64_t api) const { return twin_->requests(api).size(); }

    std::unique_ptr<Go2Twin> twin_;
    std::unique_ptr<Go2DdsLink> link_;
    std::mutex mutex_;
    std::vector<RobotState> states_;
    std::vector<std::pair<std::string, core::Timestamp>> alarms_;
    std::vector<core::PointCloud> sweeps_;
    std::vector<CameraFrame> frames_;
    std::uint64_t moves_at_alarm_ = 0;
};

TEST_F(Go2LinkTest, state_arrives_with_mode_battery_and_health) {
    start(41);
    twin_->setBattery(64, 27.5f);
    ASSERT_TRUE(waitFor([&] { return link_->latestState().battery_percent == 64; }, 2.0));
    const RobotState s = link_->latestState();
    EXPECT_EQ(s.mode, RobotMode::BalanceStand);
    EXPECT_EQ(s.health, LinkHealth::Ok);
    EXPECT_NEAR(s.battery_voltage, 27.5, 1e-4);
    EXPECT_NEAR(s.body_height, 0.32, 1e-5);
    EXPECT_GT(s.stamp.ns, 0);
    std::lock_guard lock(mutex_);
    EXPECT_FALSE(states_.empty());
}

TEST_F(Go2LinkTest, reply_is_matched_to_its_request_by_id) {
    start(42);
    const auto r = link_->standUp();
    ASSERT_TRUE(r.ok) << r.message;
    const auto got = twin_->requests(sport_api::kStandUp);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_FALSE(got[0].noreply);
    EXPECT_GT(got[0].id, 0);
    EXPECT_GE(link_->latestState().latency_ms, 0.0);
    // A refusal comes back as a sentence, not a number.
    twin_->setReplyCode(sport_api::kBalanceStand, 3205);
    const auto refused = link_->balanceStand();
    EXPECT_FALSE(refused.ok);
    EXPECT_NE(refused.message.find("another client"), std::string::npos) << refused.message;
    const auto ids = twin_->requests();
    EXPECT_LT(ids.front().id, ids.back().id) << "ids come from a monotonic clock";
}

TEST_F(Go2LinkTest, command_times_out_with_a_message_when_the_robot_is_silent) {
    start(43);
    twin_->setSilent(true);
    const auto t0 = core::steadyNow();
    const auto r = link_->standDown();
    const double took = core::steadyNow() - t0;
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("did not answer"), std::string::npos) << r.message;
    EXPECT_GE(took, 0.45);
    EXPECT_LT(took, 1.5);
    EXPECT_EQ(count(sport_api::kStandDown), 1u);
}

TEST_F(Go2LinkTest, move_is_resent_at_20_hz_while_a_velocity_is_held_and_clamped) {
    start(44);
    // The caller commands at 5 Hz for 1 s; the link keeps Move at 20 Hz in between.
    for (int i = 0; i < 5; ++i) {
        ASSERT_TRUE(link_->move({1.0, -0.5, 3.0}).ok);
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const auto moves = twin_->requests(sport_api::kMove);
    ASSERT_GE(moves.size(), 16u);
    EXPECT_LE(moves.size(), 24u);
    double max_gap = 0;
    for (std::size_t i = 1; i < moves.size(); ++i) max_gap = std::max(max_gap, moves[i].received - moves[i - 1].received);
    EXPECT_LT(max_gap, 0.1);
    EXPECT_TRUE(moves[0].noreply);
    // Limits 0.15 m/s and 1.0 rad/s, applied before sending.
    EXPECT_EQ(moves[0].parameter, moveParameter({0.15, -0.15, 1.0}));
}

TEST_F(Go2LinkTest, stop_move_is_sent_within_300_ms_of_the_last_command) {
    start(45);
    ASSERT_TRUE(link_->move({0.1, 0, 0}).ok);
    const auto last_command = core::steadyNow();
    ASSERT_TRUE(waitFor([&] { return count(sport_api::kStopMove) > 0; }, 1.0));
    const auto stop = twin_->requests(sport_api::kStopMove).front();
    EXPECT_LT(stop.received - last_command, 0.3);
    EXPECT_GE(stop.received - last_command, 0.2);
    // Nothing moves the robot after the stop.
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    for (const auto& m : twin_->requests(sport_api::kMove)) EXPECT_LT(m.received, stop.received);
    EXPECT_EQ(count(sport_api::kStopMove), 1u);
}

TEST_F(Go2LinkTest, damp_works_from_every_state) {
    start(46);
    for (std::uint8_t mode : {0, 1, 3, 5, 7, 8}) {
        twin_->setMode(mode);
        ASSERT_TRUE(waitFor([&] { return unitreeMode(link_->latestState().mode) == mode; }, 1.0)) << int(mode);
        const auto r = link_->damp();
        EXPECT_TRUE(r.ok) << "from mode " << int(mode) << ": " << r.message;
        EXPECT_EQ(twin_->mode(), 7) << "from mode " << int(mode);
    }
    EXPECT_EQ(count(sport_api::kDamp), 6u);
    // Damp ends a held velocity: no Move follows it.
    ASSERT_TRUE(link_->move({0.1, 0, 0}).ok);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
    ASSERT_TRUE(link_->damp().ok);
    const auto damp_at = twin_->requests(sport_api::kDamp).back().received;
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    for (const auto& m : twin_->requests(sport_api::kMove)) EXPECT_LT(m.received, damp_at);
}

TEST_F(Go2LinkTest, damp_is_still_sent_when_the_link_is_lost) {
    start(47);
    twin_->pauseState(true);
    ASSERT_TRUE(waitFor([&] { return link_->latestState().health == LinkHealth::Lost; }, 1.0));
    const auto r = link_->damp();
    EXPECT_TRUE(r.ok) << r.message;  // the twin still hears and answers requests
    EXPECT_EQ(count(sport_api::kDamp), 1u);
}

TEST_F(Go2LinkTest, link_loss_is_detected_within_600_ms_and_stops_motion) {
    start(48);
    ASSERT_TRUE(link_->move({0.1, 0, 0}).ok);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto cut = core::steadyNow();
    twin_->pauseState(true);
    // Keep commanding as a navigation loop would.
    for (int i = 0; i < 8; ++i) {
        link_->move({0.1, 0, 0});
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::pair<std::string, core::Timestamp> alarm;
    {
        std::lock_guard lock(mutex_);
        ASSERT_EQ(alarms_.size(), 1u);
        alarm = alarms_.front();
    }
    EXPECT_LT(alarm.second - cut, 0.6);
    EXPECT_NE(alarm.first.find("Lost the link"), std::string::npos);
    EXPECT_EQ(link_->latestState().health, LinkHealth::Lost);
    const auto refused = link_->move({0.1, 0, 0});
    EXPECT_FALSE(refused.ok);
    {
        std::lock_guard lock(mutex_);
        EXPECT_EQ(link_->stats().moves_sent, moves_at_alarm_) << "a Move was sent after the link was lost";
        EXPECT_GT(moves_at_alarm_, 0u);
    }
    // The held velocity is stopped, in case commands still get through.
    EXPECT_EQ(count(sport_api::kStopMove), 1u);
    // State back: health back.
    twin_->pauseState(false);
    ASSERT_TRUE(waitFor([&] { return link_->latestState().health == LinkHealth::Ok; }, 1.0));
    EXPECT_TRUE(link_->move({0.1, 0, 0}).ok);
}

TEST_F(Go2LinkTest, malformed_point_clouds_are_rejected_and_good_ones_delivered) {
    start(49);
    TwinCloud good = makeRingCloud(500, 4.0f, core::Timestamp::fromSeconds(5));
    TwinCloud shortData = good;
    shortData.data.resize(shortData.data.size() - 7);
    TwinCloud wrongStep = good;
    wrongStep.point_step = 10;  // fields reach to byte 22
    TwinCloud absurd = good;
    absurd.width = 0xFFFFFFFFu;
    absurd.height = 0xFFFFFFFFu;
    TwinCloud hugeRow = good;
    hugeRow.row_step = 0xFFFFFFF0u;
    hugeRow.height = 3;
    // Paced like a LiDAR (the reader keeps the newest two sweeps only).
    for (const auto* c : {&shortData, &wrongStep, &absurd, &hugeRow}) {
        twin_->publishCloud(*c);
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    ASSERT_TRUE(waitFor([&] { return link_->stats().clouds_rejected == 4; }, 2.0)) << link_->stats().clouds_rejected;
    EXPECT_FALSE(link_->stats().last_cloud_error.empty());
    twin_->publishCloud(good);
    ASSERT_TRUE(waitFor([&] { std::lock_guard l(mutex_); return !sweeps_.empty(); }, 2.0));
    std::lock_guard lock(mutex_);
    ASSERT_EQ(sweeps_.size(), 1u);
    EXPECT_EQ(sweeps_[0].size(), 500u);
    EXPECT_TRUE(sweeps_[0].hasTimes());
    EXPECT_EQ(sweeps_[0].ring.size(), 500u);
}

TEST_F(Go2LinkTest, camera_frames_arrive_as_jpeg_at_the_configured_rate) {
    Go2Settings s = loopbackSettings(50);
    s.camera_rate_hz = 10;
    start(50, s, false);
    ASSERT_TRUE(waitFor([&] { std::lock_guard l(mutex_); return frames_.size() >= 3; }, 2.0));
    {
        std::lock_guard lock(mutex_);
        EXPECT_EQ(frames_[0].image.width, 320);
        EXPECT_EQ(frames_[0].image.height, 240);
        EXPECT_EQ(frames_[0].image.bytes[0], 0xFF);
        EXPECT_EQ(frames_[0].image.bytes[1], 0xD8);
    }
    const auto reqs = twin_->requests(video_api::kGetImageSample);
    ASSERT_GE(reqs.size(), 3u);
    EXPECT_EQ(reqs[0].service, kVideoService);
    for (std::size_t i = 1; i < reqs.size(); ++i) EXPECT_GT(reqs[i].received - reqs[i - 1].received, 0.08);
}

TEST(Go2Link, connect_without_a_robot_fails_with_advice) {
    Go2Settings s = loopbackSettings(51);
    s.connect_timeout_s = 0.3;
    Go2DdsLink link(s);
    const auto r = link.connect();
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("192.168.123"), std::string::npos) << r.message;
    EXPECT_FALSE(link.isConnected());
    EXPECT_EQ(link.latestState().health, LinkHealth::Disconnected);
}

TEST(Go2Link, commands_refuse_when_not_connected) {
    Go2DdsLink link(loopbackSettings(52));
    EXPECT_FALSE(link.move({0.1, 0, 0}).ok);
    EXPECT_FALSE(link.damp().ok);
    EXPECT_FALSE(link.standUp().ok);
}

}  // namespace
}  // namespace sitewalk::robot::go2::testing
