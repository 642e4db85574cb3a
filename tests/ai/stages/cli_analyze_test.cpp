// End to end through the programs: a video file analysed by `sitewalk-cli analyze` against
// the fake-ollama program, both started as processes.
#include <gtest/gtest.h>

#include <QProcess>
#include <QTemporaryDir>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/store/inspection_store.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;

namespace {

const QString kCli = QStringLiteral(SITEWALK_BINARY_DIR "/app/cli/sitewalk-cli");
const QString kFake = QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama");

class CliAnalyze : public ::testing::Test {
protected:
    void SetUp() override {
        test::ensureQtApp();
        ASSERT_TRUE(tmp_.isValid());
        fake_.start(kFake, {"--port", "0"});
        ASSERT_TRUE(fake_.waitForStarted(5000));
        ASSERT_TRUE(fake_.waitForReadyRead(5000));
        url_ = QString::fromUtf8(fake_.readLine()).trimmed().section(' ', 2);
        ASSERT_TRUE(url_.startsWith("http://127.0.0.1:")) << url_.toStdString();
    }
    void TearDown() override {
        fake_.terminate();
        fake_.waitForFinished(2000);
    }
    int cli(const QStringList& args, QString* out, const QString& config_home = {}) {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
        if (!config_home.isEmpty()) env.insert("XDG_CONFIG_HOME", config_home);
        p.setProcessEnvironment(env);
        p.start(kCli, args);
        p.waitForFinished(120000);
        *out = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
        return p.exitCode();
    }
    std::string video() {
        const std::string path = tmp_.filePath("walk.avi").toStdString();
        cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 5, cv::Size(320, 240));
        for (int i = 0; i < 30; ++i) {  // 6 s: clear, then bricks, then clear
            cv::Mat img(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
            cv::rectangle(img, {i * 8, 20}, {i * 8 + 30, 60}, cv::Scalar(90, 90, 90), cv::FILLED);
            if (i >= 10 && i < 20) cv::rectangle(img, {100, 120}, {220, 220}, cv::Scalar(20, 40, 220), cv::FILLED);
            w.write(img);
        }
        return path;
    }
    QTemporaryDir tmp_;
    QProcess fake_;
    QString url_;
};

}  // namespace

TEST_F(CliAnalyze, a_video_becomes_an_inspection_whose_findings_trace_to_frames) {
    const QString out_dir = tmp_.filePath("insp");
    QString out;
    const int rc = cli({"analyze", QString::fromStdString(video()), "--out", out_dir, "--endpoint", url_,
                        "--all-frames"}, &out);
    ASSERT_EQ(rc, 0) << out.toStdString();
    EXPECT_TRUE(out.contains("unsafe")) << out.toStdString();
    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(store->frameCount(), 6);
    const auto findings = store->findings();
    ASSERT_FALSE(findings.empty()) << out.toStdString();
    const auto trace = store->traceFinding(findings[0].id);
    ASSERT_FALSE(trace.frames.empty());
    EXPECT_TRUE(trace.frames[0].caption);
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out_dir.toStdString()) / "exports" / "report_formal.md"));

    // Again on the same folder: everything is reused, nothing new is asked.
    const int calls = static_cast<int>(store->modelCalls().size());
    store.reset();
    ASSERT_EQ(cli({"analyze", QString::fromStdString(video()), "--out", out_dir, "--endpoint", url_, "--all-frames"}, &out), 0)
        << out.toStdString();
    store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(static_cast<int>(store->modelCalls().size()), calls);
}

TEST_F(CliAnalyze, a_file_that_is_not_a_video_gets_a_clear_error) {
    const std::string path = tmp_.filePath("notes.mp4").toStdString();
    std::ofstream(path) << "these are my notes, not a video";
    QString out;
    EXPECT_EQ(cli({"analyze", QString::fromStdString(path), "--out", tmp_.filePath("x"), "--endpoint", url_}, &out), 1);
    EXPECT_TRUE(out.contains("sitewalk-cli analyze:")) << out.toStdString();
    EXPECT_FALSE(std::filesystem::exists(tmp_.filePath("x").toStdString() + "/inspection.sqlite"));
}

TEST_F(CliAnalyze, a_missing_model_says_which_pull_command_to_run) {
    QString out;
    EXPECT_EQ(cli({"analyze", QString::fromStdString(video()), "--out", tmp_.filePath("m"), "--endpoint", url_,
                   "--models", "report=qwen3:32b"}, &out), 1);
    EXPECT_TRUE(out.contains("ollama pull qwen3:32b")) << out.toStdString();
}

TEST_F(CliAnalyze, an_embedding_model_set_for_captions_is_refused_before_any_frame) {
    QString out;
    const QString out_dir = tmp_.filePath("e");
    EXPECT_EQ(cli({"analyze", QString::fromStdString(video()), "--out", out_dir, "--endpoint", url_, "--models",
                   "caption=nomic-embed-text"}, &out), 1);
    EXPECT_TRUE(out.contains("The model nomic-embed-text only makes embeddings and cannot write text")) << out.toStdString();
    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_TRUE(store->modelCalls().empty());
}

TEST_F(CliAnalyze, a_run_in_which_every_frame_failed_exits_non_zero_and_says_so) {
    // A second server whose every caption request is refused.
    const QString script = tmp_.filePath("refuse.json");
    std::ofstream(script.toStdString()) << R"({"rules":[{"marker":"[template b1_","behaviour":"http","status":400,
                                                  "reply":"the request was refused"}]})";
    QProcess refusing;
    refusing.start(kFake, {"--port", "0", "--script", script});
    ASSERT_TRUE(refusing.waitForStarted(5000));
    ASSERT_TRUE(refusing.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(refusing.readLine()).trimmed().section(' ', 2);
    QString out;
    const int rc = cli({"analyze", QString::fromStdString(video()), "--out", tmp_.filePath("f"), "--endpoint", url,
                        "--all-frames"}, &out);
    refusing.terminate();
    refusing.waitForFinished(2000);
    EXPECT_EQ(rc, 1) << out.toStdString();
    EXPECT_TRUE(out.contains("The analysis failed: all 6 frame(s) failed")) << out.toStdString();
    EXPECT_TRUE(out.contains("0 analysed")) << out.toStdString();
    EXPECT_FALSE(out.contains("No unsafe")) << out.toStdString();
    EXPECT_FALSE(out.contains("Report (")) << out.toStdString();
    // The report it stored says so, and so does an export of the inspection.
    EXPECT_TRUE(out.contains("Report saying the analysis failed:")) << out.toStdString();
    auto store = core::InspectionStore::open(tmp_.filePath("f").toStdString(), core::InspectionStore::Mode::ReadOnly);
    const auto report = store->latestReport();
    ASSERT_TRUE(report);
    EXPECT_NE(report->rendered_text.find("## The analysis failed"), std::string::npos) << report->rendered_text;
    EXPECT_NE(report->rendered_text.find("the request was refused"), std::string::npos) << report->rendered_text;
    EXPECT_EQ(report->rendered_text.find("No unsafe"), std::string::npos) << report->rendered_text;
    store.reset();
    const QString md = tmp_.filePath("f.md");
    ASSERT_EQ(cli({"export", tmp_.filePath("f"), "--format", "md", "--out", md}, &out), 0) << out.toStdString();
    std::ifstream in(md.toStdString());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("The analysis failed: none of the 6 frames sent to the models could be assessed"),
              std::string::npos) << text;
    EXPECT_EQ(text.find("No findings."), std::string::npos) << text;
}

// An OpenAI-compatible engine (the fake answers /v1 as vLLM does, and wants its key) named in a
// servers file, with its key kept by `servers key`: the whole analysis runs over that protocol,
// structured output included; without the key the server refuses and the run says so.
TEST_F(CliAnalyze, an_openai_compatible_server_from_the_servers_file_analyses_a_video_with_its_key) {
    QProcess engine;
    engine.start(kFake, {"--port", "0", "--api-key", "sk-site-test-0123"});
    ASSERT_TRUE(engine.waitForStarted(5000));
    ASSERT_TRUE(engine.waitForReadyRead(5000));
    const QString engine_url = QString::fromUtf8(engine.readLine()).trimmed().section(' ', 2);
    const QString config = tmp_.filePath("config");
    const QString servers = tmp_.filePath("servers.json");
    {
        std::ofstream f(servers.toStdString());
        f << R"({"servers":[{"name":"vllm","url":")" << engine_url.toStdString()
          << R"(","protocol":"openai","capacity":2}]})";
        std::ofstream(tmp_.filePath("key.txt").toStdString()) << "sk-site-test-0123\n";
    }
    QString out;
    ASSERT_EQ(cli({"servers", "key", "vllm", "--from-file", tmp_.filePath("key.txt")}, &out, config), 0) << out.toStdString();
    const QString out_dir = tmp_.filePath("openai");
    const int rc = cli({"analyze", QString::fromStdString(video()), "--out", out_dir, "--server", "vllm", "--servers",
                        servers, "--all-frames"}, &out, config);
    ASSERT_EQ(rc, 0) << out.toStdString();
    EXPECT_EQ(out.indexOf("sk-site-test-0123"), -1) << out.toStdString();
    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    EXPECT_EQ(store->frameCount(), 6);
    ASSERT_FALSE(store->findings().empty()) << out.toStdString();
    for (const auto& c : store->modelCalls()) {
        EXPECT_TRUE(c.error.empty()) << c.error;
        EXPECT_EQ(c.options_json.find("sk-site-test"), std::string::npos);
    }
    store.reset();

    ASSERT_EQ(cli({"servers", "key", "vllm", "--clear"}, &out, config), 0) << out.toStdString();
    EXPECT_EQ(cli({"analyze", QString::fromStdString(video()), "--out", tmp_.filePath("nokey"), "--server", "vllm",
                   "--servers", servers, "--all-frames"}, &out, config), 1);
    EXPECT_TRUE(out.contains("401")) << out.toStdString();
    engine.terminate();
    engine.waitForFinished(2000);
}
