// The MCAP recording of an inspection (issue 26, part 1), read back by the official reader
// (@mcap/core, tests/js/mcap_check.mjs): channel count, schemas, message counts per channel,
// time range, and that the summary's index seeks to a time. The counts are the test's own,
// from the inspection's records.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/review/exporter.hpp"
#include "core/review/foxglove_schemas.hpp"
#include "core/review/hazard_box.hpp"
#include "core/review/mcap_export.hpp"
#include "core/review/mcap_writer.hpp"
#include "core/slam/map_io.hpp"
#include "review_fixture.hpp"
#include "tests/program_run.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;
namespace fs = std::filesystem;

namespace {

// Runs the independent reader on `mcap` with `expect`; its report when it fails.
sitewalk::test::ProgramRun readWithMcapCore(const fs::path& mcap, const nlohmann::json& expect) {
    const fs::path expect_file = mcap.string() + ".expect.json";
    std::ofstream(expect_file) << expect.dump(1);
    return sitewalk::test::runProgram("node", "",
                                      "'" SITEWALK_SOURCE_DIR "/tests/js/mcap_check.mjs' '" + mcap.string() + "' '" +
                                          expect_file.string() + "'");
}

std::uint64_t ns(Timestamp t) { return static_cast<std::uint64_t>(t.ns); }

// The sample walk with its LiDAR map saved beside the floor plan.
struct Walk {
    TempDir dir{"mcap"};
    std::vector<Eigen::Vector3f> map_points;
    Walk() {
        auto sample = makeReportSample(dir.path());
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> x(-2, 12), y(-5, 6), z(0, 2.5);
        for (int i = 0; i < 3000; ++i) map_points.emplace_back(x(rng), y(rng), z(rng));
        std::string error;
        EXPECT_TRUE(slam::writePcd(dir.path() / "maps" / "map.pcd", map_points, &error)) << error;
        sample.store->addMapFile({0, MapFileKind::PointsPcd, "maps/map.pcd", Timestamp::fromSeconds(1.7e9 + 150)});
    }
    InspectionSnapshot snapshot() const {
        auto store = InspectionStore::open(dir.path(), InspectionStore::Mode::ReadOnly);
        return loadSnapshot(*store);
    }
};

// What the recording must hold, counted from the inspection's records; `seek` is the time of
// the middle frame.
nlohmann::json expectationsFor(const InspectionSnapshot& s, std::size_t min_chunks) {
    using nlohmann::json;
    std::map<std::string, std::pair<std::string, int>> channels;
    auto count = [&](const char* topic, FoxgloveType type, int n) {
        if (n > 0) channels[topic] = {foxgloveSchemaName(type), n};
    };
    const std::uint64_t start = ns(s.frames.front().frame.stamp), end = ns(s.frames.back().frame.stamp);
    const std::uint64_t seek = ns(s.frames[s.frames.size() / 2].frame.stamp);
    int images = 0, posed = 0, verdicts = 0, skips = 0, after_seek = 0;
    for (const FrameTrace& t : s.frames) {
        const bool later = ns(t.frame.stamp) >= seek;
        const bool image = !s.readImage(t.frame).empty();
        const bool verdict = effectiveLabel(t) || (t.assessment && t.assessment->status == AssessmentStatus::Failed);
        images += image;
        posed += t.frame.pose.has_value();
        verdicts += verdict;
        skips += t.skip.has_value();
        // image + its annotations, pose on /tf and the walk, the verdict, the skip
        if (later) after_seek += 2 * image + 2 * t.frame.pose.has_value() + verdict + t.skip.has_value();
    }
    int calls_after = 0;
    for (const auto& [id, call] : s.calls) {
        const FrameTrace* t = call.frame_id ? s.frameById(*call.frame_id) : nullptr;
        calls_after += (t ? ns(t->frame.stamp) : end) >= seek;
    }
    int placed = 0;
    for (const FindingRecord& f : s.findings)
        placed += f.place && f.place->kind != PlacementKind::Bearing && f.status != FindingStatus::FalseAlarm;
    count(mcap_topic::kImage, FoxgloveType::CompressedImage, images);
    count(mcap_topic::kHazards, FoxgloveType::ImageAnnotations, images);
    count(mcap_topic::kTf, FoxgloveType::FrameTransform, posed > 0 ? posed + 1 : 0);
    count(mcap_topic::kMapPoints, FoxgloveType::PointCloud, 1);
    count(mcap_topic::kPath, FoxgloveType::SceneUpdate, posed);
    count(mcap_topic::kFindings, FoxgloveType::SceneUpdate, placed > 0 ? 1 : 0);
    count(mcap_topic::kVerdicts, FoxgloveType::Log, verdicts);
    count(mcap_topic::kStages, FoxgloveType::Log, static_cast<int>(s.calls.size()) + skips);
    json c = json::object();
    for (const auto& [topic, v] : channels) c[topic] = {{"schema", v.first}, {"count", v.second}};
    return {{"channels", c},
            {"start", std::to_string(start)},
            {"end", std::to_string(end)},
            {"seek", std::to_string(seek)},
            {"after_seek", after_seek + calls_after},
            {"min_chunks", min_chunks}};
}

}  // namespace

TEST(McapExport, the_official_reader_finds_every_channel_message_and_seeks_by_time) {
    Walk walk;
    const InspectionSnapshot s = walk.snapshot();
    ASSERT_EQ(s.frames.size(), 6u);
    ASSERT_FALSE(s.calls.empty());
    const nlohmann::json expect = expectationsFor(s, 1);
    // The sample has every kind of record: all eight channels are there.
    EXPECT_EQ(expect["channels"].size(), 8u) << expect.dump(1);

    const fs::path out = walk.dir / "walk.mcap";
    exportInspection(walk.dir.path(), ExportFormat::Mcap, out);
    const auto r = readWithMcapCore(out, expect);
    EXPECT_EQ(r.rc, 0) << r.out;

    // Small chunks: the index spans many, and seeking still finds exactly what is after the time.
    McapExportOptions small;
    small.chunk_bytes = 4096;
    const fs::path chunked = walk.dir / "chunked.mcap";
    std::ofstream(chunked, std::ios::binary) << exportMcap(s, {}, small);
    const auto rc = readWithMcapCore(chunked, expectationsFor(s, 6));
    EXPECT_EQ(rc.rc, 0) << rc.out;
}

TEST(McapExport, frames_carry_their_jpeg_box_and_pose_in_foxglove_fields) {
    Walk walk;
    const InspectionSnapshot s = walk.snapshot();
    const std::string bytes = exportMcap(s);
    ASSERT_GT(bytes.size(), 16u);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
    EXPECT_EQ(bytes.substr(bytes.size() - 8), std::string("\x89MCAP0\r\n", 8));
    // The first frame with a hazard box: its annotation is a closed loop in pixels.
    const FrameTrace* boxed = nullptr;
    for (const auto& t : s.frames)
        if (hazardBox(t)) {
            boxed = &t;
            break;
        }
    ASSERT_NE(boxed, nullptr);
    const auto hb = *hazardBox(*boxed);
    const double x0 = hb.box.x0 * boxed->frame.width;
    // The JSON text sits uncompressed in the chunk: find the loop's first corner.
    nlohmann::json corner = {{"x", x0}, {"y", hb.box.y0 * boxed->frame.height}};
    EXPECT_NE(bytes.find(corner.dump()), std::string::npos) << corner.dump();
    EXPECT_NE(bytes.find("\"format\":\"jpeg\""), std::string::npos);
    EXPECT_NE(bytes.find("\"child_frame_id\":\"base_link\""), std::string::npos);
}

TEST(McapWriter, many_small_chunks_out_of_order_are_indexed_for_the_reader) {
    TempDir dir("mcap-writer");
    fs::create_directories(dir.path());
    McapWriter::Options o;
    o.chunk_bytes = 512;
    McapWriter w(o);
    const auto schema = w.addSchema(foxgloveSchemaName(FoxgloveType::Log), "jsonschema", foxgloveJsonSchema(FoxgloveType::Log));
    const auto a = w.addChannel(schema, "/a", "json", {{"note", "first"}});
    const auto b = w.addChannel(schema, "/b", "json");
    // Times go back and forth within each chunk; the reader must still see them in order.
    int after = 0;
    std::uint64_t first = ~0ull, last = 0;
    for (int i = 0; i < 200; ++i) {
        const std::uint64_t t = 1'000'000'000ull + static_cast<std::uint64_t>((i % 2 == 0 ? i + 1 : i - 1)) * 1000;
        w.addMessage(i % 3 == 0 ? b : a, t, "{\"i\":" + std::to_string(i) + "}");
        after += t >= 1'000'100'000ull;
        first = std::min(first, t);
        last = std::max(last, t);
    }
    EXPECT_GT(w.chunkCount(), 10u);
    const fs::path out = dir / "w.mcap";
    std::ofstream(out, std::ios::binary) << w.finish();
    int on_b = 0;
    for (int i = 0; i < 200; ++i) on_b += i % 3 == 0;
    const nlohmann::json expect = {
        {"channels", {{"/a", {{"schema", "foxglove.Log"}, {"count", 200 - on_b}}}, {"/b", {{"schema", "foxglove.Log"}, {"count", on_b}}}}},
        {"start", std::to_string(first)},
        {"end", std::to_string(last)},
        {"seek", "1000100000"},
        {"after_seek", after},
        {"min_chunks", 10}};
    const auto r = readWithMcapCore(out, expect);
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_THROW(w.addMessage(a, 0, "{}"), McapError);
}

TEST(McapWriter, a_sink_gets_the_same_file_chunk_by_chunk_as_it_is_written) {
    auto fill = [](McapWriter& w) {
        const auto s = w.addSchema("foxglove.Log", "jsonschema", "{}");
        const auto c = w.addChannel(s, "/log", "json");
        w.drain();
        for (int i = 0; i < 50; ++i) w.addMessage(c, 1'000'000'000ull + i * 100'000'000ull, "{\"i\":" + std::to_string(i) + "}");
    };
    McapWriter::Options o;
    o.chunk_ns = 1'000'000'000;  // a chunk per simulated second
    McapWriter whole(o);
    fill(whole);
    const std::string expected = whole.finish();

    std::string streamed;
    std::vector<std::size_t> sizes;  // the file's size after each hand-over
    o.sink = [&](std::string_view b) {
        streamed.append(b);
        sizes.push_back(streamed.size());
    };
    McapWriter w(o);
    fill(w);
    // 50 messages 0.1 s apart: four whole seconds are closed chunks already in the sink.
    EXPECT_EQ(w.chunkCount(), 5u);
    EXPECT_EQ(sizes.size(), 5u);  // the header and channels, then four chunks
    EXPECT_EQ(w.finish(), "");
    EXPECT_EQ(streamed, expected);
}
