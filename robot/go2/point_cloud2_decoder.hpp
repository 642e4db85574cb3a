#pragma once
// Decodes a sensor_msgs/PointCloud2 of any field layout (x, y, z and optionally intensity,
// ring and per-point time; any point_step; either endianness; every PointField datatype)
// into a core::PointCloud. Malformed messages are rejected with a reason, never a crash.
//
// A plain function on a DDS-free view of the message, so tests and the fuzzer can feed it
// anything. No allocation beyond the output cloud, no I/O.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/types/point_cloud.hpp"

namespace sitewalk::robot::go2 {

// PointField datatypes (sensor_msgs/PointField.msg).
enum PointFieldType : std::uint8_t {
    kInt8 = 1, kUInt8 = 2, kInt16 = 3, kUInt16 = 4, kInt32 = 5, kUInt32 = 6, kFloat32 = 7, kFloat64 = 8
};

struct PointFieldView {
    std::string_view name;
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;
    std::uint32_t count = 1;
};

struct PointCloud2View {
    core::Timestamp stamp;  // header stamp
    std::uint32_t height = 0;
    std::uint32_t width = 0;
    std::span<const PointFieldView> fields;
    bool is_bigendian = false;
    std::uint32_t point_step = 0;
    std::uint32_t row_step = 0;
    std::span<const std::uint8_t> data;
};

struct CloudDecodeLimits {
    std::uint64_t max_points = 8'000'000;  // far above any LiDAR sweep
    std::uint32_t max_point_step = 4096;
    std::size_t max_fields = 64;
};

struct CloudDecodeResult {
    bool ok = false;
    std::string reason;            // why it was rejected (empty when ok)
    std::string warning;           // accepted, but a channel was dropped (why)
    std::size_t skipped_points = 0;  // points with a non-finite x, y or z (not an error)
};

// Bytes per element of a PointField datatype, 0 for an unknown one.
std::size_t pointFieldSize(std::uint8_t datatype);

// Fills `out` (cleared first). Per-point times become seconds after out.stamp, which is
// the earliest point's time (the start of the sweep); without a time field out.stamp is
// the header stamp. Times are read as: a float field in seconds (relative to the header,
// or absolute epoch seconds if they are plainly absolute), an integer field in nanoseconds.
CloudDecodeResult decodePointCloud2(const PointCloud2View& msg, core::PointCloud& out,
                                    const CloudDecodeLimits& limits = {});

}  // namespace sitewalk::robot::go2
