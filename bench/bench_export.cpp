// sitewalk-bench export [--frames N] [--json]: how long the exports (PDF, HTML, Markdown, CSV,
// JSON and the MCAP recording, as <format>_ms and <format>_bytes) of a synthetic
// inspection take (N frames of 640x480 JPEG, one finding per 8 frames), their sizes,
// and whether JSON export -> import -> export gives the same bytes.
#include <unistd.h>

#include <QCommandLineParser>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/bench.hpp"
#include "bench/bench_text.hpp"
#include "core/review/exporter.hpp"
#include "core/review/json_export.hpp"
#include "core/review/json_import.hpp"
#include "runtime/inspection_setup.hpp"

namespace sitewalk::bench {
namespace {

namespace fs = std::filesystem;

void buildInspection(core::InspectionStore& st, int frames) {
    st.upsertClause({"1926.501(b)(1)", "1926.501", "Duty to have fall protection",
                     "Each employee on a walking/working surface with an unprotected side or edge which is 6 feet "
                     "or more above a lower level shall be protected from falling by the use of guardrail systems, "
                     "safety net systems, or personal fall arrest systems."});
    std::vector<core::Id> ids;
    st.transaction([&] {
        for (int i = 0; i < frames; ++i) {
            cv::Mat img(480, 640, CV_8UC3, cv::Scalar(90 + i % 100, 110, 130));
            cv::putText(img, "frame " + std::to_string(i), {40, 240}, cv::FONT_HERSHEY_SIMPLEX, 2, {255, 255, 255}, 3);
            std::vector<std::uint8_t> jpeg;
            cv::imencode(".jpg", img, jpeg, {cv::IMWRITE_JPEG_QUALITY, 85});
            core::FrameRecord f;
            f.index = i;
            f.stamp = core::Timestamp::fromSeconds(0.5 * i);
            f.width = 640;
            f.height = 480;
            core::Pose3 p = core::Pose3::Identity();
            p.translation() = Eigen::Vector3d(0.2 * i, 3 * std::sin(i * 0.05), 0);
            f.pose = p;
            const core::Id id = st.addFrame(f, jpeg);
            ids.push_back(id);
            st.addCaption({0, id, "A worker near an unprotected slab edge on level " + std::to_string(i % 4) + ".", {}});
            core::AssessmentRecord a;
            a.frame_id = id;
            a.severity = i % 8 == 0 ? 4 : 2;
            a.label = i % 8 == 0 ? core::SafetyLabel::Unsafe : core::SafetyLabel::Safe;
            a.reason = "Edge without guardrail.";
            st.addAssessment(a);
        }
        for (int i = 0; i + 1 < frames; i += 8) {
            core::FindingRecord f;
            f.title = "Unprotected edge near frame " + std::to_string(i);
            f.text = "Workers near an edge more than 6 ft high without guardrails, nets or arrest systems.";
            f.severity = 4;
            f.category = "falls";
            f.frame_ids = {ids[static_cast<std::size_t>(i)], ids[static_cast<std::size_t>(i + 1)]};
            f.clause_ids = {"1926.501(b)(1)"};
            st.addFinding(f);
        }
    });
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int benchExport(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Report export time and size per format on a synthetic inspection, and the JSON round trip."));
    p.addHelpOption();
    p.addOption({"frames", tr("Frames in the synthetic inspection (default 200)."), "N", "200"});
    p.addOption({"json", tr("Print JSON.")});
    if (const auto rc = readOptions(p, "export", args)) return *rc;
    const int frames = std::max(8, p.value("frames").toInt());
    const fs::path root = fs::temp_directory_path() / ("sitewalk-bench-export-" + std::to_string(::getpid()));
    fs::remove_all(root);
    nlohmann::ordered_json out{{"bench", "export"}, {"frames", frames}};
    try {
        {
            runtime::InspectionSetup setup;
            setup.kind = core::SourceKind::Import;  // synthetic records, not a walk
            setup.site = "Benchmark site";
            setup.inspector = "bench";
            auto st = runtime::createInspection(root / "insp", setup);
            buildInspection(*st, frames);
        }
        auto t0 = std::chrono::steady_clock::now();
        auto store = core::InspectionStore::open(root / "insp", core::InspectionStore::Mode::ReadOnly);
        const auto snap = core::review::loadSnapshot(*store);
        out["snapshot_ms"] = msSince(t0);
        std::string json;
        for (auto fmt : {core::review::ExportFormat::Pdf, core::review::ExportFormat::Html,
                         core::review::ExportFormat::Markdown, core::review::ExportFormat::Csv,
                         core::review::ExportFormat::Json, core::review::ExportFormat::Mcap}) {
            t0 = std::chrono::steady_clock::now();
            const std::string bytes = core::review::renderExport(snap, fmt);
            out[std::string(core::review::formatName(fmt)) + "_ms"] = msSince(t0);
            out[std::string(core::review::formatName(fmt)) + "_bytes"] = bytes.size();
            if (fmt == core::review::ExportFormat::Json) json = bytes;
        }
        t0 = std::chrono::steady_clock::now();
        auto copy = core::review::importJson(json, root / "copy");
        out["import_ms"] = msSince(t0);
        out["round_trip_identical"] = core::review::exportJson(core::review::loadSnapshot(*copy)) == json;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sitewalk-bench export: %s\n", e.what());
        fs::remove_all(root);
        return 1;
    }
    fs::remove_all(root);
    if (p.isSet("json")) {
        std::printf("%s\n", out.dump(2).c_str());
    } else {
        for (const auto& [k, v] : out.items()) std::printf("%-22s %s\n", k.c_str(), v.dump().c_str());
    }
    return 0;
}

}  // namespace sitewalk::bench
