// `sitewalk-cli analyze` records the frames its frame selection skips, so the console shows
// them "skipped" when the inspection is opened (not "pending" for ever). Both programs run
// as processes: the CLI against the fake-ollama program.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "core/store/inspection_store.hpp"

using namespace sitewalk;

namespace {
const QString kCli = QStringLiteral(SITEWALK_CLI);
const QString kFake = QStringLiteral(SITEWALK_FAKE_OLLAMA);
}  // namespace

TEST(CliAnalyzeSkips, near_duplicate_frames_of_a_video_are_stored_as_skipped) {
    static int argc = 1;
    static char name[] = "sitewalk_cli_store_tests";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    // 5 s of one unchanging view at 5 fps: analysed at 1 fps, the frames after the first are
    // near-duplicates of the one before.
    const std::string video = tmp.filePath("still.avi").toStdString();
    {
        cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 5, cv::Size(320, 240));
        ASSERT_TRUE(w.isOpened());
        cv::Mat img(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
        cv::rectangle(img, {40, 40}, {120, 200}, cv::Scalar(90, 90, 90), cv::FILLED);
        cv::rectangle(img, {180, 60}, {280, 140}, cv::Scalar(60, 70, 80), cv::FILLED);
        for (int i = 0; i < 25; ++i) w.write(img);
    }
    QProcess fake;
    fake.start(kFake, {"--port", "0"});
    ASSERT_TRUE(fake.waitForStarted(5000));
    ASSERT_TRUE(fake.waitForReadyRead(5000));
    const QString url = QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
    ASSERT_TRUE(url.startsWith("http://127.0.0.1:")) << url.toStdString();

    const QString out_dir = tmp.filePath("insp");
    QProcess cli;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    env.insert("SITEWALK_LANG", "en");
    cli.setProcessEnvironment(env);
    cli.start(kCli, {"analyze", QString::fromStdString(video), "--out", out_dir, "--endpoint", url});
    ASSERT_TRUE(cli.waitForFinished(120000));
    const QString said = QString::fromUtf8(cli.readAllStandardOutput() + cli.readAllStandardError());
    fake.terminate();
    fake.waitForFinished(2000);
    ASSERT_EQ(cli.exitCode(), 0) << said.toStdString();

    auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
    const int frames = store->frameCount();
    ASSERT_GE(frames, 4) << said.toStdString();
    const auto skips = store->skips();
    EXPECT_EQ(static_cast<int>(skips.size()), frames - 1) << said.toStdString();
    EXPECT_FALSE(store->skip(store->frames().front().id).has_value()) << "the first view is analysed";
    for (const auto& k : skips) {
        EXPECT_FALSE(k.reason.empty());
        EXPECT_FALSE(store->latestAssessment(k.frame_id).has_value());
    }
    EXPECT_TRUE(said.contains(QString("%1 skipped as near-duplicates").arg(skips.size()))) << said.toStdString();
}
