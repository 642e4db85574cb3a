// The live MCAP recording of a mission (issue 26, part 1): `sitewalk-cli mission --record`
// on a short walk of scene A against the fake-ollama program, read back by the official
// reader (@mcap/core, tests/js/mcap_check.mjs): the channels and their schemas, the frames
// and verdicts the inspection stored, one point cloud per LiDAR sweep with the transforms
// beside it, the time range, seeking, and what a reader gets from a file cut short.
#include <gtest/gtest.h>

#include <QProcess>
#include <QTemporaryDir>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/review/inspection_snapshot.hpp"
#include "core/review/foxglove_messages.hpp"
#include "core/review/mcap_recording.hpp"
#include "core/store/inspection_store.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;
namespace topic = core::review::mcap_topic;

namespace {

struct ProcRun {
    int exit_code = -1;
    std::string out, err;
};

ProcRun runProc(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(300000)) return {};
    return {p.exitCode(), p.readAllStandardOutput().toStdString(), p.readAllStandardError().toStdString()};
}

// mcap_check.mjs's verdict and the counts it read (its last line).
struct Check {
    ProcRun run;
    nlohmann::json read;
};
Check check(const std::filesystem::path& mcap, const nlohmann::json& expect) {
    const std::string expect_file = mcap.string() + ".expect.json";
    std::ofstream(expect_file) << expect.dump(1);
    Check c{runProc("node", {SITEWALK_SOURCE_DIR "/tests/js/mcap_check.mjs", QString::fromStdString(mcap.string()),
                         QString::fromStdString(expect_file)}),
            {}};
    const auto nl = c.run.out.rfind('\n', c.run.out.size() - 2);
    if (c.run.exit_code == 0) c.read = nlohmann::json::parse(c.run.out.substr(nl == std::string::npos ? 0 : nl + 1));
    return c;
}

}  // namespace

TEST(CliRecord, a_mission_records_every_sweep_frame_and_verdict_for_foxglove) {
    test::ensureQtApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    QProcess fake;
    fake.start(QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama"), {"--port", "0"});
    ASSERT_TRUE(fake.waitForStarted(5000));
    ASSERT_TRUE(fake.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    ASSERT_TRUE(url.startsWith("http://127.0.0.1:")) << url.toStdString();

    const QString out_dir = tmp.filePath("insp"), mcap = tmp.filePath("walk.mcap");
    const ProcRun mission = runProc(QStringLiteral(SITEWALK_BINARY_DIR "/app/cli/sitewalk-cli"),
                            {"mission", "--scene", "A", "--out", out_dir, "--endpoint", url, "--fps", "1", "--all-frames",
                             "--max-seconds", "12", "--record", mcap, "--json"});
    fake.terminate();
    fake.waitForFinished(2000);
    // A walk cut at 12 s has not completed its route: exit code 1, and the summary says why.
    ASSERT_LE(mission.exit_code, 1) << mission.out << mission.err;
    const auto summary = nlohmann::json::parse(mission.out.substr(mission.out.find('{')));
    ASSERT_TRUE(summary.contains("recording")) << summary.dump(1);
    const auto& said = summary["recording"]["messages"];

    // What the inspection stored: every frame an image, every posed frame a step of the walk,
    // every assessment a verdict with its box.
    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    const auto snapshot = core::review::loadSnapshot(*store);
    const int frames = static_cast<int>(snapshot.frames.size());
    int posed = 0, verdicts = 0;
    for (const auto& t : snapshot.frames) {
        posed += t.frame.pose.has_value();
        verdicts += core::review::effectiveLabel(t) || (t.assessment && t.assessment->status == core::AssessmentStatus::Failed);
    }
    ASSERT_GE(frames, 10);
    ASSERT_GT(verdicts, 0);
    // The simulated LiDAR turns at 10 Hz: a sweep a tenth of a second over the 12 s.
    const int sweeps = said.value(topic::kLidarPoints, 0);
    EXPECT_GE(sweeps, 110);
    EXPECT_LE(sweeps, 121);
    const int stages = said.value(topic::kStages, 0);
    EXPECT_GE(stages, 3 * verdicts);  // B1, B2 and B3 for each frame at least

    using nlohmann::json;
    const std::uint64_t first = core::review::foxglove_json::timeOf(snapshot.frames.front().frame.stamp);
    const std::uint64_t last = core::review::foxglove_json::timeOf(snapshot.frames.back().frame.stamp);
    json expect = {{"channels",
                    {{topic::kImage, {{"schema", "foxglove.CompressedImage"}, {"count", frames}}},
                     {topic::kHazards, {{"schema", "foxglove.ImageAnnotations"}, {"count", verdicts}}},
                     // the lidar's and the camera's mounts once, map->odom and odom->base per sweep
                     {topic::kTf, {{"schema", "foxglove.FrameTransform"}, {"count", 2 + 2 * sweeps}}},
                     {topic::kLidarPoints, {{"schema", "foxglove.PointCloud"}, {"count", sweeps}}},
                     {topic::kPath, {{"schema", "foxglove.SceneUpdate"}, {"count", posed}}},
                     {topic::kVerdicts, {{"schema", "foxglove.Log"}, {"count", verdicts}}},
                     {topic::kStages, {{"schema", "foxglove.Log"}, {"count", stages}}}}},
                   {"seek", std::to_string((first + last) / 2)},
                   {"min_chunks", 8},
                   {"truncate_at", 0.6}};
    const Check c = check(mcap.toStdString(), expect);
    ASSERT_EQ(c.run.exit_code, 0) << c.run.out << c.run.err;
    // The time range: from the first sweep (before the first frame) to the walk's end.
    const std::uint64_t start = std::stoull(c.read["start"].get<std::string>()), end = std::stoull(c.read["end"].get<std::string>());
    EXPECT_LE(start, first);
    EXPECT_GE(end, last);
    EXPECT_NEAR((end - start) * 1e-9, 12.0, 0.5);
    EXPECT_EQ(std::to_string(start), summary["recording"]["start_ns"].get<std::string>());
    // Cut at 60 %, the file still gives the chunks written before; the index needs the end.
    const auto& cut = c.read["truncated"];
    EXPECT_GE(cut["whole_chunks"].get<int>(), 4) << cut.dump();
    EXPECT_GT(cut["messages"].get<int>(), 0) << cut.dump();
    EXPECT_NE(cut["indexed_reader"].get<std::string>().find("refused"), std::string::npos) << cut.dump();
    EXPECT_EQ(std::filesystem::file_size(mcap.toStdString()), summary["recording"]["bytes"].get<std::uint64_t>());
}
