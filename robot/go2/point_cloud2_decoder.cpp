#include "robot/go2/point_cloud2_decoder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

namespace sitewalk::robot::go2 {
namespace {

// Float time values above this are epoch seconds, not offsets within a sweep.
constexpr double kAbsoluteTimeS = 1e6;
// A point more than this far from the header stamp means the time field is not a time.
constexpr double kMaxTimeSpreadS = 3600.0;

float toFloat(double v) {
    constexpr double lim = std::numeric_limits<float>::max();
    return std::isfinite(v) ? static_cast<float>(std::clamp(v, -lim, lim)) : 0.0f;
}

struct FieldReader {
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;
};

template <typename T>
T loadAs(const std::uint8_t* p, bool swap) {
    using U = std::conditional_t<sizeof(T) == 1, std::uint8_t,
              std::conditional_t<sizeof(T) == 2, std::uint16_t,
              std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>>>;
    U raw;
    std::memcpy(&raw, p, sizeof(U));
    if (swap) {
        if constexpr (sizeof(U) == 2) raw = static_cast<U>(__builtin_bswap16(raw));
        if constexpr (sizeof(U) == 4) raw = __builtin_bswap32(raw);
        if constexpr (sizeof(U) == 8) raw = __builtin_bswap64(raw);
    }
    return std::bit_cast<T>(raw);
}

double readScalar(const std::uint8_t* p, std::uint8_t datatype, bool swap) {
    switch (datatype) {
        case kInt8: return loadAs<std::int8_t>(p, swap);
        case kUInt8: return loadAs<std::uint8_t>(p, swap);
        case kInt16: return loadAs<std::int16_t>(p, swap);
        case kUInt16: return loadAs<std::uint16_t>(p, swap);
        case kInt32: return loadAs<std::int32_t>(p, swap);
        case kUInt32: return loadAs<std::uint32_t>(p, swap);
        case kFloat32: return loadAs<float>(p, swap);
        case kFloat64: return loadAs<double>(p, swap);
        default: return std::numeric_limits<double>::quiet_NaN();
    }
}

bool isInteger(std::uint8_t datatype) { return datatype != kFloat32 && datatype != kFloat64; }

const PointFieldView* findField(std::span<const PointFieldView> fields,
                                std::initializer_list<std::string_view> names) {
    for (auto name : names)
        for (const auto& f : fields)
            if (f.name == name) return &f;
    return nullptr;
}

std::string describe(const PointFieldView& f) {
    return "field '" + std::string(f.name) + "' (offset " + std::to_string(f.offset) + ", datatype " +
           std::to_string(f.datatype) + ", count " + std::to_string(f.count) + ")";
}

CloudDecodeResult reject(std::string why) {
    CloudDecodeResult r;
    r.reason = std::move(why);
    return r;
}

}  // namespace

std::size_t pointFieldSize(std::uint8_t datatype) {
    switch (datatype) {
        case kInt8: case kUInt8: return 1;
        case kInt16: case kUInt16: return 2;
        case kInt32: case kUInt32: case kFloat32: return 4;
        case kFloat64: return 8;
        default: return 0;
    }
}

CloudDecodeResult decodePointCloud2(const PointCloud2View& msg, core::PointCloud& out,
                                    const CloudDecodeLimits& limits) {
    out = core::PointCloud{};
    out.stamp = msg.stamp;

    // Sizes first, in 64 bits so nothing wraps.
    const std::uint64_t n = std::uint64_t{msg.width} * msg.height;
    if (n > limits.max_points)
        return reject("absurd size: " + std::to_string(msg.width) + " x " + std::to_string(msg.height) +
                      " points (limit " + std::to_string(limits.max_points) + ")");
    if (msg.fields.size() > limits.max_fields)
        return reject("absurd field count " + std::to_string(msg.fields.size()));
    if (msg.point_step > limits.max_point_step)
        return reject("absurd point_step " + std::to_string(msg.point_step));

    // Every field must be a known type and lie inside one point.
    for (const auto& f : msg.fields) {
        const std::size_t size = pointFieldSize(f.datatype);
        if (size == 0) return reject(describe(f) + " has an unknown datatype");
        const std::uint64_t extent = std::uint64_t{f.offset} + std::uint64_t{size} * std::max<std::uint32_t>(f.count, 1);
        if (extent > msg.point_step)
            return reject(describe(f) + " runs past point_step " + std::to_string(msg.point_step));
    }
    const PointFieldView* fx = findField(msg.fields, {"x"});
    const PointFieldView* fy = findField(msg.fields, {"y"});
    const PointFieldView* fz = findField(msg.fields, {"z"});
    if (!fx || !fy || !fz) return reject("no x, y and z fields");
    if (n == 0) return {true, {}, {}, 0};  // an empty sweep is valid

    // Rows must fit their stride and the data must hold every row.
    const std::uint64_t row_bytes = std::uint64_t{msg.width} * msg.point_step;
    if (msg.point_step == 0) return reject("point_step is 0");
    if (msg.row_step < row_bytes)
        return reject("row_step " + std::to_string(msg.row_step) + " is smaller than a row of " +
                      std::to_string(msg.width) + " points x point_step " + std::to_string(msg.point_step));
    const std::uint64_t needed = std::uint64_t{msg.row_step} * (msg.height - 1) + row_bytes;
    if (msg.data.size() < needed)
        return reject("short data: " + std::to_string(msg.data.size()) + " bytes, the layout needs " +
                      std::to_string(needed));

    const PointFieldView* fi = findField(msg.fields, {"intensity", "reflectivity", "i"});
    const PointFieldView* fr = findField(msg.fields, {"ring", "line", "laser_id", "channel"});
    const PointFieldView* ft = findField(msg.fields, {"time", "t", "timestamp", "time_offset", "offset_time"});

    const bool swap = msg.is_bigendian != (std::endian::native == std::endian::big);
    out.reserve(static_cast<std::size_t>(n));
    std::vector<double> times;  // seconds after the header stamp
    if (ft) times.reserve(static_cast<std::size_t>(n));

    CloudDecodeResult result{true, {}, {}, 0};
    const double header_s = msg.stamp.seconds();
    for (std::uint32_t row = 0; row < msg.height; ++row) {
        const std::uint8_t* row_ptr = msg.data.data() + std::uint64_t{row} * msg.row_step;
        for (std::uint32_t col = 0; col < msg.width; ++col) {
            const std::uint8_t* p = row_ptr + std::uint64_t{col} * msg.point_step;
            const double x = readScalar(p + fx->offset, fx->datatype, swap);
            const double y = readScalar(p + fy->offset, fy->datatype, swap);
            const double z = readScalar(p + fz->offset, fz->datatype, swap);
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) ||
                std::abs(x) > std::numeric_limits<float>::max() ||
                std::abs(y) > std::numeric_limits<float>::max() ||
                std::abs(z) > std::numeric_limits<float>::max()) {
                ++result.skipped_points;
                continue;
            }
            out.points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
            if (fi) {
                const double v = readScalar(p + fi->offset, fi->datatype, swap);
                out.intensity.push_back(toFloat(v));
            }
            if (fr) {
                const double v = readScalar(p + fr->offset, fr->datatype, swap);
                out.ring.push_back(std::isfinite(v) ? static_cast<std::uint16_t>(std::clamp(v, 0.0, 65535.0)) : 0);
            }
            if (ft) {
                double t = readScalar(p + ft->offset, ft->datatype, swap);
                if (isInteger(ft->datatype)) t *= 1e-9;                 // nanoseconds
                else if (std::abs(t) > kAbsoluteTimeS) t -= header_s;  // epoch seconds
                times.push_back(std::isfinite(t) ? t : 0.0);
            }
        }
    }

    // Times become offsets from the earliest point, which is the sweep's start.
    if (ft && !times.empty()) {
        const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
        if (*lo < -kMaxTimeSpreadS || *hi > kMaxTimeSpreadS) {
            result.warning = "per-point times of " + describe(*ft) + " are not times within a sweep; ignored";
            return result;
        }
        const double t0 = *lo;
        out.stamp = msg.stamp + t0;
        out.time_offset.reserve(times.size());
        for (double t : times) out.time_offset.push_back(static_cast<float>(t - t0));
    }
    return result;
}

}  // namespace sitewalk::robot::go2
