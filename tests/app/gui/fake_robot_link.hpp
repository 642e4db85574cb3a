#pragma once
// A RobotLink for GUI tests: a thread that publishes state (200 Hz), LiDAR sweeps (10 Hz,
// a ring of walls) and camera JPEGs (10 Hz) while the robot walks a circle, and records
// the commands it receives. Stands in until the simulator's SimLink is wired in.
#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "robot/link/robot_link.hpp"

namespace sitewalk::gui::test {

class FakeRobotLink : public robot::RobotLink {
public:
    std::atomic<int> damp_calls{0}, move_calls{0}, stand_calls{0};
    std::atomic<double> last_vx{0};

    ~FakeRobotLink() override { disconnect(); }
    std::string name() const override { return "Fake Go2"; }
    robot::CommandResult connect() override {
        running_ = true;
        thread_ = std::thread([this] { run(); });
        return robot::CommandResult::success();
    }
    void disconnect() override {
        running_ = false;
        if (thread_.joinable()) thread_.join();
    }
    bool isConnected() const override { return running_; }
    void setListener(Listener l) override { listener_ = std::move(l); }
    robot::RobotState latestState() const override {
        const std::lock_guard lock(mutex_);
        return state_;
    }
    robot::CommandResult move(const robot::VelocityCommand& c) override {
        ++move_calls;
        last_vx = c.vx;
        return robot::CommandResult::success();
    }
    robot::CommandResult stopMove() override { return robot::CommandResult::success(); }
    robot::CommandResult standUp() override {
        ++stand_calls;
        return robot::CommandResult::success();
    }
    robot::CommandResult standDown() override { return robot::CommandResult::success(); }
    robot::CommandResult balanceStand() override { return robot::CommandResult::success(); }
    robot::CommandResult recoveryStand() override { return robot::CommandResult::success(); }
    robot::CommandResult damp() override {
        ++damp_calls;
        return robot::CommandResult::success();
    }
    robot::VelocityLimits limits() const override { return limits_; }
    void setLimits(const robot::VelocityLimits& l) override { limits_ = l; }
    core::Pose3 lidarExtrinsic() const override { return core::Pose3::Identity(); }
    core::Pose3 cameraExtrinsic() const override { return core::Pose3::Identity(); }

private:
    void run() {
        using namespace std::chrono;
        const auto t0 = steady_clock::now();
        int tick = 0;
        std::vector<std::uint8_t> jpeg = makeJpeg();
        while (running_) {
            const double t = duration<double>(steady_clock::now() - t0).count();
            robot::RobotState s;
            s.stamp = core::Timestamp::fromSeconds(t);
            s.odom_pose = core::toPose3(core::Pose2{2 * std::cos(t * 0.3), 2 * std::sin(t * 0.3), t * 0.3 + 1.57});
            s.mode = robot::RobotMode::Locomotion;
            s.health = robot::LinkHealth::Ok;
            s.battery_percent = 87;
            s.battery_voltage = 28.1;
            s.latency_ms = 4;
            {
                const std::lock_guard lock(mutex_);
                state_ = s;
            }
            if (listener_.on_state) listener_.on_state(s);
            if (tick % 20 == 0 && listener_.on_sweep) listener_.on_sweep(makeSweep(s));
            if (tick % 20 == 10 && listener_.on_camera) {
                robot::CameraFrame f;
                f.image.stamp = s.stamp;
                f.image.width = 640;
                f.image.height = 480;
                f.image.bytes = jpeg;
                listener_.on_camera(f);
            }
            ++tick;
            std::this_thread::sleep_for(milliseconds(5));
        }
    }

    static core::PointCloud makeSweep(const robot::RobotState& s) {
        // Walls of a 12 × 8 m room seen from the robot, in the sensor (= base) frame.
        core::PointCloud c;
        c.stamp = s.stamp;
        const core::Pose3 inv = s.odom_pose.inverse();
        for (int i = 0; i < 4000; ++i) {
            const double u = i / 4000.0;
            const double z = (i % 16) * 0.15;
            Eigen::Vector3d w;
            switch (i % 4) {
                case 0: w = {-6 + 12 * u, -4, z}; break;
                case 1: w = {-6 + 12 * u, 4, z}; break;
                case 2: w = {-6, -4 + 8 * u, z}; break;
                default: w = {6, -4 + 8 * u, z}; break;
            }
            c.points.push_back((inv * w).cast<float>());
        }
        return c;
    }

    static std::vector<std::uint8_t> makeJpeg() {
        QImage img(640, 480, QImage::Format_RGB32);
        img.fill(QColor(120, 110, 90));
        QPainter p(&img);
        p.fillRect(200, 150, 240, 180, Qt::yellow);
        p.end();
        QByteArray bytes;
        QBuffer buf(&bytes);
        buf.open(QIODevice::WriteOnly);
        img.save(&buf, "JPG", 85);
        return {bytes.begin(), bytes.end()};
    }

    Listener listener_;
    std::thread thread_;
    std::atomic<bool> running_{false};
    mutable std::mutex mutex_;
    robot::RobotState state_;
    robot::VelocityLimits limits_;
};

}  // namespace sitewalk::gui::test
