#include "robot/go2/point_cloud2_decoder.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace sitewalk::robot::go2 {
namespace {

// Packs points field by field in any datatype and byte order, like a driver would.
struct CloudBuilder {
    std::vector<PointFieldView> fields;  // names are string literals: views stay valid on copy
    std::uint32_t point_step = 0;
    bool big_endian = false;
    std::vector<std::uint8_t> data;

    CloudBuilder& field(const char* name, std::uint32_t offset, std::uint8_t type, std::uint32_t count = 1) {
        fields.push_back({name, offset, type, count});
        return *this;
    }
    void put(std::size_t point, const std::string& name, double value) {
        const PointFieldView* f = nullptr;
        for (auto& x : fields)
            if (x.name == name) f = &x;
        ASSERT_NE(f, nullptr);
        if (data.size() < (point + 1) * point_step) data.resize((point + 1) * point_step, 0xAB);
        std::uint8_t bytes[8];
        const std::size_t n = pointFieldSize(f->datatype);
        switch (f->datatype) {
            case kInt8: { auto v = static_cast<std::int8_t>(value); std::memcpy(bytes, &v, 1); break; }
            case kUInt8: { auto v = static_cast<std::uint8_t>(value); std::memcpy(bytes, &v, 1); break; }
            case kInt16: { auto v = static_cast<std::int16_t>(value); std::memcpy(bytes, &v, 2); break; }
            case kUInt16: { auto v = static_cast<std::uint16_t>(value); std::memcpy(bytes, &v, 2); break; }
            case kInt32: { auto v = static_cast<std::int32_t>(value); std::memcpy(bytes, &v, 4); break; }
            case kUInt32: { auto v = static_cast<std::uint32_t>(value); std::memcpy(bytes, &v, 4); break; }
            case kFloat32: { auto v = static_cast<float>(value); std::memcpy(bytes, &v, 4); break; }
            case kFloat64: std::memcpy(bytes, &value, 8); break;
        }
        if (big_endian != (std::endian::native == std::endian::big))
            for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
        std::memcpy(data.data() + point * point_step + f->offset, bytes, n);
    }
    PointCloud2View view(std::uint32_t width, std::uint32_t height = 1) const {
        PointCloud2View v;
        v.stamp = core::Timestamp::fromSeconds(100.0);
        v.width = width;
        v.height = height;
        v.fields = fields;
        v.is_bigendian = big_endian;
        v.point_step = point_step;
        v.row_step = point_step * width;
        v.data = data;
        return v;
    }
};

CloudBuilder xyzFloat32(std::uint32_t step = 16) {
    CloudBuilder b;
    b.point_step = step;
    b.field("x", 0, kFloat32).field("y", 4, kFloat32).field("z", 8, kFloat32);
    return b;
}

TEST(PointCloud2Decoder, decodes_float32_xyz_with_intensity_ring_and_time) {
    CloudBuilder b;
    b.point_step = 22;
    b.field("x", 0, kFloat32).field("y", 4, kFloat32).field("z", 8, kFloat32)
        .field("intensity", 12, kFloat32).field("ring", 16, kUInt16).field("time", 18, kFloat32);
    for (int i = 0; i < 3; ++i) {
        b.put(i, "x", 1.5 * i); b.put(i, "y", -2.0 * i); b.put(i, "z", 0.25);
        b.put(i, "intensity", 10.0 * i); b.put(i, "ring", i + 1); b.put(i, "time", 0.01 * i);
    }
    core::PointCloud cloud;
    const auto r = decodePointCloud2(b.view(3), cloud);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_EQ(cloud.size(), 3u);
    EXPECT_FLOAT_EQ(cloud.points[2].x(), 3.0f);
    EXPECT_FLOAT_EQ(cloud.points[2].y(), -4.0f);
    EXPECT_FLOAT_EQ(cloud.points[1].z(), 0.25f);
    ASSERT_EQ(cloud.intensity.size(), 3u);
    EXPECT_FLOAT_EQ(cloud.intensity[2], 20.0f);
    ASSERT_EQ(cloud.ring.size(), 3u);
    EXPECT_EQ(cloud.ring[2], 3);
    ASSERT_TRUE(cloud.hasTimes());
    EXPECT_NEAR(cloud.time_offset[2], 0.02, 1e-6);
    EXPECT_EQ(cloud.stamp, core::Timestamp::fromSeconds(100.0));
}

TEST(PointCloud2Decoder, big_endian_message_decodes_to_the_same_values) {
    for (bool big : {false, true}) {
        CloudBuilder b = xyzFloat32();
        b.big_endian = big;
        b.field("intensity", 12, kUInt16).field("ring", 14, kUInt16);
        b.put(0, "x", 1.25); b.put(0, "y", -7.5); b.put(0, "z", 3.0);
        b.put(0, "intensity", 1234); b.put(0, "ring", 513);
        core::PointCloud cloud;
        const auto r = decodePointCloud2(b.view(1), cloud);
        ASSERT_TRUE(r.ok) << r.reason;
        EXPECT_FLOAT_EQ(cloud.points[0].x(), 1.25f) << "big endian " << big;
        EXPECT_FLOAT_EQ(cloud.points[0].y(), -7.5f);
        EXPECT_FLOAT_EQ(cloud.intensity[0], 1234.0f);
        EXPECT_EQ(cloud.ring[0], 513);
    }
}

TEST(PointCloud2Decoder, reads_every_pointfield_datatype_for_coordinates) {
    const std::uint8_t types[] = {kInt8, kUInt8, kInt16, kUInt16, kInt32, kUInt32, kFloat32, kFloat64};
    for (bool big : {false, true}) {
        for (std::uint8_t t : types) {
            CloudBuilder b;
            b.big_endian = big;
            b.point_step = 3 * 8 + 5;  // odd step: unaligned reads
            b.field("z", 1, t).field("x", 9, t).field("y", 17, t);
            b.put(0, "x", 7); b.put(0, "y", 100); b.put(0, "z", 42);
            core::PointCloud cloud;
            const auto r = decodePointCloud2(b.view(1), cloud);
            ASSERT_TRUE(r.ok) << r.reason;
            EXPECT_FLOAT_EQ(cloud.points[0].x(), 7.0f) << "datatype " << int(t) << " big " << big;
            EXPECT_FLOAT_EQ(cloud.points[0].y(), 100.0f) << "datatype " << int(t);
            EXPECT_FLOAT_EQ(cloud.points[0].z(), 42.0f) << "datatype " << int(t);
        }
    }
}

TEST(PointCloud2Decoder, organized_cloud_with_row_padding_is_read_row_by_row) {
    CloudBuilder b = xyzFloat32(12);
    for (int i = 0; i < 6; ++i) { b.put(i, "x", i); b.put(i, "y", 0); b.put(i, "z", 0); }
    // 2 rows of 2 points with 12 bytes of padding after each row: rebuild with the stride.
    std::vector<std::uint8_t> padded;
    for (int row = 0; row < 2; ++row) {
        padded.insert(padded.end(), b.data.begin() + row * 24, b.data.begin() + row * 24 + 24);
        padded.insert(padded.end(), 12, 0xEE);
    }
    PointCloud2View v = b.view(2, 2);
    v.row_step = 36;
    v.data = padded;
    core::PointCloud cloud;
    const auto r = decodePointCloud2(v, cloud);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_EQ(cloud.size(), 4u);
    EXPECT_FLOAT_EQ(cloud.points[2].x(), 2.0f);
    EXPECT_FLOAT_EQ(cloud.points[3].x(), 3.0f);
}

TEST(PointCloud2Decoder, points_with_nan_coordinates_are_skipped_and_counted) {
    CloudBuilder b = xyzFloat32();
    b.put(0, "x", 1); b.put(0, "y", 1); b.put(0, "z", 1);
    b.put(1, "x", std::numeric_limits<double>::quiet_NaN()); b.put(1, "y", 1); b.put(1, "z", 1);
    b.put(2, "x", 2); b.put(2, "y", std::numeric_limits<double>::infinity()); b.put(2, "z", 1);
    core::PointCloud cloud;
    const auto r = decodePointCloud2(b.view(3), cloud);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(cloud.size(), 1u);
    EXPECT_EQ(r.skipped_points, 2u);
}

TEST(PointCloud2Decoder, integer_time_field_is_nanoseconds) {
    CloudBuilder b = xyzFloat32(16);
    b.field("t", 12, kUInt32);  // Ouster style
    for (int i = 0; i < 2; ++i) { b.put(i, "x", 1); b.put(i, "y", 1); b.put(i, "z", 1); }
    b.put(0, "t", 5'000'000); b.put(1, "t", 55'000'000);
    core::PointCloud cloud;
    ASSERT_TRUE(decodePointCloud2(b.view(2), cloud).ok);
    EXPECT_NEAR(cloud.time_offset[0], 0.0, 1e-7);
    EXPECT_NEAR(cloud.time_offset[1], 0.05, 1e-7);
    EXPECT_EQ(cloud.stamp, core::Timestamp::fromSeconds(100.005));
}

TEST(PointCloud2Decoder, absolute_epoch_times_become_offsets_from_the_first_point) {
    CloudBuilder b;
    b.point_step = 20;
    b.field("x", 0, kFloat32).field("y", 4, kFloat32).field("z", 8, kFloat32).field("timestamp", 12, kFloat64);
    for (int i = 0; i < 2; ++i) { b.put(i, "x", 1); b.put(i, "y", 1); b.put(i, "z", 1); }
    b.put(0, "timestamp", 1'700'000'000.25);  // RoboSense style
    b.put(1, "timestamp", 1'700'000'000.35);
    PointCloud2View v = b.view(2);
    v.stamp = core::Timestamp::fromSeconds(1'700'000'000.30);
    core::PointCloud cloud;
    ASSERT_TRUE(decodePointCloud2(v, cloud).ok);
    EXPECT_NEAR(cloud.time_offset[1], 0.1, 1e-5);
    EXPECT_NEAR(cloud.stamp.seconds(), 1'700'000'000.25, 1e-5);
}

TEST(PointCloud2Decoder, times_that_are_not_times_are_dropped_with_a_warning) {
    CloudBuilder b = xyzFloat32();
    b.field("time", 12, kFloat32);
    b.put(0, "x", 1); b.put(0, "y", 1); b.put(0, "z", 1); b.put(0, "time", 3.0e38);
    core::PointCloud cloud;
    const auto r = decodePointCloud2(b.view(1), cloud);
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.warning.empty());
    EXPECT_FALSE(cloud.hasTimes());
    EXPECT_EQ(cloud.size(), 1u);
}

TEST(PointCloud2Decoder, empty_sweep_is_valid) {
    CloudBuilder b = xyzFloat32();
    core::PointCloud cloud;
    const auto r = decodePointCloud2(b.view(0), cloud);
    EXPECT_TRUE(r.ok) << r.reason;
    EXPECT_TRUE(cloud.empty());
}

TEST(PointCloud2Decoder, data_longer_than_the_layout_is_accepted) {
    CloudBuilder b = xyzFloat32();
    b.put(0, "x", 1); b.put(0, "y", 2); b.put(0, "z", 3);
    b.data.resize(b.data.size() + 100);
    core::PointCloud cloud;
    EXPECT_TRUE(decodePointCloud2(b.view(1), cloud).ok);
    EXPECT_EQ(cloud.size(), 1u);
}

// --- malformed messages -----------------------------------------------------------------

CloudDecodeResult decode(const PointCloud2View& v) {
    core::PointCloud cloud;
    cloud.points.emplace_back(9, 9, 9);  // must be cleared on rejection too
    const auto r = decodePointCloud2(v, cloud);
    if (!r.ok) {
        EXPECT_TRUE(cloud.empty());
    }
    return r;
}

TEST(PointCloud2Decoder, short_data_is_rejected_with_the_sizes) {
    CloudBuilder b = xyzFloat32();
    for (int i = 0; i < 4; ++i) { b.put(i, "x", 1); b.put(i, "y", 1); b.put(i, "z", 1); }
    PointCloud2View v = b.view(4);
    v.data = v.data.first(v.data.size() - 1);
    const auto r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("short data"), std::string::npos) << r.reason;
    EXPECT_NE(r.reason.find("63"), std::string::npos) << r.reason;
}

TEST(PointCloud2Decoder, point_step_smaller_than_the_fields_is_rejected) {
    CloudBuilder b = xyzFloat32(16);
    for (int i = 0; i < 2; ++i) { b.put(i, "x", 1); b.put(i, "y", 1); b.put(i, "z", 1); }
    PointCloud2View v = b.view(2);
    v.point_step = 8;  // z at offset 8 no longer fits
    v.row_step = 16;
    const auto r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("runs past point_step"), std::string::npos) << r.reason;
}

TEST(PointCloud2Decoder, zero_point_step_is_rejected) {
    CloudBuilder b;
    b.field("x", 0, kFloat32).field("y", 0, kFloat32).field("z", 0, kFloat32);
    b.point_step = 0;
    std::vector<std::uint8_t> data(64);
    PointCloud2View v = b.view(4);
    v.data = data;
    EXPECT_FALSE(decode(v).ok);
}

TEST(PointCloud2Decoder, row_step_smaller_than_a_row_is_rejected) {
    CloudBuilder b = xyzFloat32();
    for (int i = 0; i < 4; ++i) { b.put(i, "x", 1); b.put(i, "y", 1); b.put(i, "z", 1); }
    PointCloud2View v = b.view(2, 2);
    v.row_step = 16;
    const auto r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("row_step"), std::string::npos) << r.reason;
}

TEST(PointCloud2Decoder, absurd_sizes_are_rejected_without_allocating) {
    CloudBuilder b = xyzFloat32();
    b.put(0, "x", 1); b.put(0, "y", 1); b.put(0, "z", 1);
    PointCloud2View v = b.view(1);
    v.width = 0xFFFFFFFFu;
    v.height = 0xFFFFFFFFu;  // would wrap in 32 bits
    auto r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("absurd size"), std::string::npos) << r.reason;

    v = b.view(1);
    v.width = 1'000'000;  // within limits, but the data is 16 bytes
    v.row_step = 16'000'000;
    r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("short data"), std::string::npos) << r.reason;

    v = b.view(1);
    v.point_step = 0x80000000u;
    EXPECT_FALSE(decode(v).ok);
}

TEST(PointCloud2Decoder, field_with_count_running_past_the_step_is_rejected) {
    CloudBuilder b = xyzFloat32(16);
    b.field("normal", 12, kFloat32, 3);  // 12 bytes from offset 12 in a 16-byte step
    b.put(0, "x", 1); b.put(0, "y", 1); b.put(0, "z", 1);
    EXPECT_FALSE(decode(b.view(1)).ok);
}

TEST(PointCloud2Decoder, field_offset_near_uint32_max_is_rejected) {
    CloudBuilder b = xyzFloat32(16);
    b.fields[1].offset = 0xFFFFFFFEu;
    b.put(0, "x", 1);
    EXPECT_FALSE(decode(b.view(1)).ok);
}

TEST(PointCloud2Decoder, unknown_datatype_is_rejected) {
    CloudBuilder b = xyzFloat32();
    b.fields[2].datatype = 9;
    std::vector<std::uint8_t> data(16);
    PointCloud2View v = b.view(1);
    v.data = data;
    const auto r = decode(v);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find("unknown datatype"), std::string::npos) << r.reason;
}

TEST(PointCloud2Decoder, missing_coordinate_field_is_rejected) {
    CloudBuilder b;
    b.point_step = 8;
    b.field("x", 0, kFloat32).field("y", 4, kFloat32);
    std::vector<std::uint8_t> data(8);
    PointCloud2View v = b.view(1);
    v.data = data;
    EXPECT_FALSE(decode(v).ok);
}

}  // namespace
}  // namespace sitewalk::robot::go2
