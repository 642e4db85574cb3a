// libFuzzer target for the PointCloud2 decoder: the first bytes of the input become the
// header fields (sizes, steps, endianness, fields), the rest the point data.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "robot/go2/point_cloud2_decoder.hpp"

namespace {

struct Reader {
    const std::uint8_t* p;
    std::size_t n;
    template <typename T>
    T take() {
        T v{};
        const std::size_t k = n < sizeof(T) ? n : sizeof(T);
        std::memcpy(&v, p, k);
        p += k;
        n -= k;
        return v;
    }
};

constexpr std::string_view kNames[] = {"x", "y", "z", "intensity", "ring", "time", "t", "timestamp", "reflectivity", "other"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace sitewalk::robot::go2;
    Reader in{data, size};
    PointCloud2View v;
    v.stamp = {in.take<std::int64_t>()};
    v.height = in.take<std::uint8_t>() % 8;  // keep the work per input small
    v.width = in.take<std::uint16_t>();
    v.is_bigendian = in.take<std::uint8_t>() & 1;
    v.point_step = in.take<std::uint8_t>();
    v.row_step = in.take<std::uint16_t>();
    if (in.take<std::uint8_t>() & 1) {  // sometimes absurd sizes
        v.width = in.take<std::uint32_t>();
        v.height = in.take<std::uint32_t>();
        v.point_step = in.take<std::uint32_t>();
        v.row_step = in.take<std::uint32_t>();
    }
    const std::size_t n_fields = in.take<std::uint8_t>() % 12;
    std::vector<PointFieldView> fields;
    for (std::size_t i = 0; i < n_fields; ++i) {
        PointFieldView f;
        f.name = kNames[in.take<std::uint8_t>() % std::size(kNames)];
        f.offset = in.take<std::uint8_t>();
        if (f.offset == 0xFF) f.offset = in.take<std::uint32_t>();
        f.datatype = in.take<std::uint8_t>() % 10;
        f.count = in.take<std::uint8_t>() % 4;
        fields.push_back(f);
    }
    v.fields = fields;
    std::vector<std::uint8_t> bytes(in.p, in.p + in.n);  // exact size: overreads are caught
    v.data = bytes;
    sitewalk::core::PointCloud cloud;
    const CloudDecodeResult r = decodePointCloud2(v, cloud);
    if (r.ok && cloud.hasTimes() && cloud.time_offset.size() != cloud.points.size()) __builtin_trap();
    if (!r.ok && !cloud.empty()) __builtin_trap();
    return 0;
}
