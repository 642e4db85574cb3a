#include "robot/go2/go2_messages.hpp"

#include <Eigen/Geometry>
#include <vector>

#include "robot/go2/go2_api.hpp"

namespace sitewalk::robot::go2 {

void applySportModeState(const unitree_go_msg_dds__SportModeState_& msg, RobotState& state) {
    state.stamp = {std::int64_t{msg.stamp.sec} * 1'000'000'000 + msg.stamp.nanosec};
    const auto& imu = msg.imu_state;
    // Unitree orders the quaternion w, x, y, z.
    Eigen::Quaterniond q(imu.quaternion[0], imu.quaternion[1], imu.quaternion[2], imu.quaternion[3]);
    if (q.norm() < 1e-6) q = Eigen::Quaterniond::Identity();
    q.normalize();
    state.odom_pose = core::Pose3::Identity();
    state.odom_pose.linear() = q.toRotationMatrix();
    state.odom_pose.translation() = Eigen::Vector3d(msg.position[0], msg.position[1], msg.position[2]);
    // The sport service reports velocity in the odometry frame; ours is in the body frame.
    const Eigen::Vector3d v_odom(msg.velocity[0], msg.velocity[1], msg.velocity[2]);
    state.velocity = q.conjugate() * v_odom;
    state.yaw_rate = msg.yaw_speed;
    state.body_height = msg.body_height;
    state.mode = modeFromUnitree(msg.mode);
    state.error_code = msg.error_code;
    state.gyro = Eigen::Vector3d(imu.gyroscope[0], imu.gyroscope[1], imu.gyroscope[2]);
    state.accel = Eigen::Vector3d(imu.accelerometer[0], imu.accelerometer[1], imu.accelerometer[2]);
    state.rpy = Eigen::Vector3d(imu.rpy[0], imu.rpy[1], imu.rpy[2]);
}

void applyLowState(const unitree_go_msg_dds__LowState_& msg, RobotState& state) {
    state.battery_percent = msg.bms_state.soc <= 100 ? static_cast<double>(msg.bms_state.soc) : -1.0;
    state.battery_voltage = msg.power_v;
}

CloudDecodeResult decodeCloudMessage(const sensor_msgs_msg_dds__PointCloud2_& msg, core::PointCloud& out,
                                     const CloudDecodeLimits& limits) {
    std::vector<PointFieldView> fields;
    const std::uint32_t n_fields = msg.fields._buffer ? msg.fields._length : 0;
    fields.reserve(std::min<std::uint32_t>(n_fields, 256));
    for (std::uint32_t i = 0; i < n_fields && i < 256; ++i) {
        const auto& f = msg.fields._buffer[i];
        fields.push_back({f.name ? std::string_view(f.name) : std::string_view(), f.offset, f.datatype, f.count});
    }
    if (n_fields > 256) {
        CloudDecodeResult r;
        r.reason = "absurd field count " + std::to_string(n_fields);
        return r;
    }
    PointCloud2View view;
    view.stamp = {std::int64_t{msg.header.stamp.sec} * 1'000'000'000 + msg.header.stamp.nanosec};
    view.height = msg.height;
    view.width = msg.width;
    view.fields = fields;
    view.is_bigendian = msg.is_bigendian;
    view.point_step = msg.point_step;
    view.row_step = msg.row_step;
    if (msg.data._buffer) view.data = {msg.data._buffer, msg.data._length};
    return decodePointCloud2(view, out, limits);
}

bool jpegSize(std::span<const std::uint8_t> b, int& width, int& height) {
    if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;
    std::size_t i = 2;
    while (i + 4 <= b.size()) {
        if (b[i] != 0xFF) return false;
        const std::uint8_t marker = b[i + 1];
        if (marker == 0xFF) { ++i; continue; }  // fill byte
        const std::size_t len = (std::size_t{b[i + 2]} << 8) | b[i + 3];
        // Start-of-frame markers (baseline, progressive, ...) carry the size.
        const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
            if (i + 9 > b.size()) return false;
            height = (b[i + 5] << 8) | b[i + 6];
            width = (b[i + 7] << 8) | b[i + 8];
            return width > 0 && height > 0;
        }
        if (len < 2) return false;
        i += 2 + len;
    }
    return false;
}

}  // namespace sitewalk::robot::go2
