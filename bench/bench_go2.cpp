// sitewalk-bench go2 [--json] [--points N]: PointCloud2 decoding speed for the layouts a
// Go2 meets (the built-in L1 LiDAR, a RoboSense driver, a big-endian cloud).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "robot/go2/point_cloud2_decoder.hpp"

namespace sitewalk::bench {
namespace {

using namespace robot::go2;

struct Layout {
    const char* name;
    std::vector<PointFieldView> fields;
    std::uint32_t step;
    bool big_endian;
};

void fill(std::vector<std::uint8_t>& data, const Layout& l, std::uint32_t n) {
    data.assign(std::size_t(n) * l.step, 0);
    for (std::uint32_t i = 0; i < n; ++i) {
        std::uint8_t* p = data.data() + std::size_t(i) * l.step;
        for (const auto& f : l.fields) {
            const double v = 0.001 * i + f.offset;
            std::uint8_t b[8] = {};
            if (f.datatype == kFloat32) { const float x = float(v); std::memcpy(b, &x, 4); }
            else if (f.datatype == kFloat64) std::memcpy(b, &v, 8);
            else if (f.datatype == kUInt16) { const std::uint16_t x = std::uint16_t(i % 32); std::memcpy(b, &x, 2); }
            const std::size_t sz = pointFieldSize(f.datatype);
            if (l.big_endian)
                for (std::size_t k = 0; k < sz / 2; ++k) std::swap(b[k], b[sz - 1 - k]);
            std::memcpy(p + f.offset, b, sz);
        }
    }
}

}  // namespace

int benchGo2(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("PointCloud2 decoding speed for the Go2's LiDAR layouts."));
    p.addHelpOption();
    p.addOption({"json", tr("Print JSON.")});
    p.addOption({"points", tr("Points per sweep (default 30000)."), "N", "30000"});
    if (const auto rc = readOptions(p, "go2", args)) return *rc;
    const std::uint32_t n = p.value("points").toUInt();
    if (n == 0 || n > 4'000'000) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-bench go2: --points takes 1-4000000.")));
        return 2;
    }
    const std::vector<Layout> layouts = {
        {"utlidar (xyz f32, intensity f32, ring u16, time f32)",
         {{"x", 0, kFloat32, 1}, {"y", 4, kFloat32, 1}, {"z", 8, kFloat32, 1}, {"intensity", 12, kFloat32, 1},
          {"ring", 16, kUInt16, 1}, {"time", 18, kFloat32, 1}}, 22, false},
        {"rslidar (xyz f32, padding, intensity f32, ring u16, timestamp f64)",
         {{"x", 0, kFloat32, 1}, {"y", 4, kFloat32, 1}, {"z", 8, kFloat32, 1}, {"intensity", 16, kFloat32, 1},
          {"ring", 20, kUInt16, 1}, {"timestamp", 24, kFloat64, 1}}, 32, false},
        {"big-endian xyz f64", {{"x", 0, kFloat64, 1}, {"y", 8, kFloat64, 1}, {"z", 16, kFloat64, 1}}, 24, true},
    };
    nlohmann::json results = nlohmann::json::array();
    std::vector<std::uint8_t> data;
    for (const auto& l : layouts) {
        fill(data, l, n);
        PointCloud2View v;
        v.stamp = core::Timestamp::fromSeconds(100);
        v.width = n;
        v.height = 1;
        v.fields = l.fields;
        v.is_bigendian = l.big_endian;
        v.point_step = l.step;
        v.row_step = l.step * n;
        v.data = data;
        core::PointCloud cloud;
        const int reps = 20;
        const auto t0 = std::chrono::steady_clock::now();
        bool ok = true;
        for (int i = 0; i < reps; ++i) ok &= decodePointCloud2(v, cloud).ok;
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
        results.push_back({{"layout", l.name}, {"points", n}, {"ok", ok && cloud.size() == n},
                           {"ms_per_sweep", ms}, {"mpoints_per_s", n / ms / 1e3}});
    }
    if (p.isSet("json")) {
        std::printf("%s\n", nlohmann::json{{"bench", "go2"}, {"results", results}}.dump(2).c_str());
    } else {
        for (const auto& r : results)
            std::printf("%-70s %7.2f ms/sweep  %6.1f Mpoints/s%s\n", r["layout"].get<std::string>().c_str(),
                        r["ms_per_sweep"].get<double>(), r["mpoints_per_s"].get<double>(),
                        r["ok"].get<bool>() ? "" : "  DECODE FAILED");
    }
    return 0;
}

}  // namespace sitewalk::bench
