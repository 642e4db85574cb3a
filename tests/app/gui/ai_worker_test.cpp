// The console's live analysis worker against the test Ollama server (real HTTP on a real
// socket): frames recorded at the frame rate, analysed live, the report at the end; Ollama
// down or a malformed reply loses no frame and a retry analyses them.
#include <gtest/gtest.h>

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTemporaryDir>

#include "app/gui/ai_worker.hpp"
#include "app/gui/inspection_reader.hpp"
#include "gui_test_support.hpp"
#include "tests/ai/fake_ollama/fake_ollama_server.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

// A camera frame: grey site, with a strongly coloured "hazard" on odd variants (the fake
// reads saturated colour as a hazard), and a pattern that differs per variant.
std::shared_ptr<const robot::CameraFrame> frame(double t, int variant) {
    QImage img(320, 180, QImage::Format_RGB32);
    img.fill(QColor(120, 118, 112));
    QPainter p(&img);
    for (int i = 0; i < 12; ++i) p.fillRect((variant * 37 + i * 53) % 300, (i * 29) % 160, 18, 18, QColor(90 + i * 5, 90 + i * 5, 90 + i * 5));
    if (variant % 2) p.fillRect(90, 50, 120, 90, QColor(20, 60, 230));  // blue: a cord in water
    p.end();
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "JPG", 90);
    auto f = std::make_shared<robot::CameraFrame>();
    f->image.bytes.assign(bytes.begin(), bytes.end());
    f->image.width = img.width();
    f->image.height = img.height();
    f->image.stamp = core::Timestamp::fromSeconds(t);
    f->gt_unsafe = variant % 2 == 1;
    return f;
}

quint16 freePort() {
    QTcpServer s;
    s.listen(QHostAddress::LocalHost, 0);
    return s.serverPort();
}

struct AiHarness {
    QTemporaryDir dir;
    AiWorker worker;
    QSignalSpy stored{&worker, &AiWorker::frameStored};
    QSignalSpy analysed{&worker, &AiWorker::frameAnalysed};
    QSignalSpy problems{&worker, &AiWorker::problem};
    QSignalSpy reports{&worker, &AiWorker::reportReady};
    QSignalSpy queue{&worker, &AiWorker::queueChanged};
    QSignalSpy stalled{&worker, &AiWorker::stalledChanged};

    explicit AiHarness(const QString& endpoint, bool frame_selection = false) {
        AiWorkerOptions o;
        o.session.ollama.endpoint = QUrl(endpoint);
        o.session.ollama.max_retries = 0;  // fail fast when the server is down
        o.session.ollama.first_token_timeout_ms = 10000;
        o.session.settings.frame_selection = frame_selection;
        o.frame_rate = 1.0;
        o.inspections = dir.path().toStdString();
        o.label = "test";
        o.info.site = "test site";
        o.info.source_kind = "simulator";
        o.info.source = "T";
        worker.configure(o);
    }
    std::vector<FrameVerdict> verdicts() const {
        std::vector<FrameVerdict> out;
        for (const auto& args : analysed) out.push_back(args.at(0).value<FrameVerdict>());
        return out;
    }
    QString allProblems() const {
        QString s;
        for (const auto& args : problems) s += args.at(0).toString() + "\n";
        return s;
    }
};

}  // namespace

TEST(AiWorker, records_at_the_frame_rate_while_recording_analyses_live_and_reports_at_the_end) {
    gui::test::app();
    sitewalk::test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen());
    AiHarness h(server.url());
    // Not recording: nothing is kept.
    h.worker.offerFrame(frame(1.0, 0), core::Pose3::Identity());
    gui::test::waitFor([] { return false; }, 50);
    EXPECT_EQ(h.stored.count(), 0);

    h.worker.setRecording(true);
    // Frames at 4 Hz for 2 s: at 1 frame/s, three are kept (t = 2, 3, 4).
    core::Pose3 map_from_odom = core::toPose3(core::Pose2{1.0, 2.0, 0.0});
    h.worker.setMapFromOdom(map_from_odom);
    for (int i = 0; i <= 8; ++i) h.worker.offerFrame(frame(2.0 + 0.25 * i, i / 4), core::toPose3(core::Pose2{0.1 * i, 0, 0}));
    ASSERT_TRUE(gui::test::waitFor([&] { return h.stored.count() == 3; }, 5000));
    const auto first = h.stored.at(0).at(0).value<FrameVerdict>();
    EXPECT_EQ(first.verdict, Verdict::Pending);
    EXPECT_EQ(first.index, 0);
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 3; }, 30000)) << h.allProblems().toStdString();
    int unsafe = 0;
    for (const auto& v : h.verdicts()) {
        EXPECT_NE(v.verdict, Verdict::Pending);
        unsafe += v.verdict == Verdict::Unsafe;
    }
    EXPECT_EQ(unsafe, 1) << "the frame with the cord in water (variant 1)";
    EXPECT_EQ(h.queue.last().at(0).toInt(), 3);
    EXPECT_EQ(h.queue.last().at(1).toInt(), 3);

    h.worker.setRecording(false);
    h.worker.finishInput();
    ASSERT_TRUE(gui::test::waitFor([&] { return h.reports.count() == 1; }, 30000)) << h.allProblems().toStdString();

    auto store = core::InspectionStore::open(h.worker.inspectionDir().toStdString(), core::InspectionStore::Mode::ReadOnly);
    const auto frames = store->frames();
    ASSERT_EQ(frames.size(), 3u);
    ASSERT_TRUE(frames[1].pose);
    // Stored with the SLAM pose: map <- odom applied to the odometry at capture (t = 3: i = 4).
    EXPECT_NEAR(frames[1].pose->translation().x(), 1.4, 1e-6);
    EXPECT_NEAR(frames[1].pose->translation().y(), 2.0, 1e-6);
    EXPECT_EQ(frames[1].gt_label, std::optional<std::string>("unsafe"));
    EXPECT_FALSE(store->findings().empty());
}

TEST(AiWorker, ollama_down_keeps_every_frame_pending_and_a_retry_analyses_them) {
    gui::test::app();
    const quint16 port = freePort();
    AiHarness h(QStringLiteral("http://127.0.0.1:%1").arg(port));
    h.worker.setRecording(true);
    for (int i = 0; i < 3; ++i) h.worker.offerFrame(frame(1.0 + i, i), core::Pose3::Identity());
    ASSERT_TRUE(gui::test::waitFor([&] { return h.stored.count() == 3 && h.stalled.count() > 0; }, 20000));
    EXPECT_TRUE(h.stalled.last().at(0).toBool());
    EXPECT_TRUE(h.allProblems().contains("wait for analysis")) << h.allProblems().toStdString();
    EXPECT_EQ(h.analysed.count(), 0) << "no frame is marked failed because the server was down";
    // A frame recorded while the analysis is stopped is stored and waits too.
    h.worker.offerFrame(frame(4.0, 3), core::Pose3::Identity());
    ASSERT_TRUE(gui::test::waitFor([&] { return h.stored.count() == 4; }, 5000));
    {
        auto store = core::InspectionStore::open(h.worker.inspectionDir().toStdString(), core::InspectionStore::Mode::ReadOnly);
        EXPECT_EQ(store->frameCount(), 4);
        EXPECT_TRUE(store->latestAssessments().empty());
    }

    // Ollama comes up on that port; the retry analyses all four.
    sitewalk::test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen(port));
    h.worker.retry();
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 4; }, 30000)) << h.allProblems().toStdString();
    for (const auto& v : h.verdicts()) EXPECT_TRUE(v.verdict == Verdict::Safe || v.verdict == Verdict::Unsafe);
    EXPECT_FALSE(h.stalled.last().at(0).toBool());
}

TEST(AiWorker, a_malformed_reply_marks_the_frame_failed_with_a_message_and_a_retry_fixes_it) {
    gui::test::app();
    sitewalk::test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen());
    // The first caption and its repair come back as garbage.
    sitewalk::test::FakeRule bad;
    bad.marker = "[template b1_caption";
    bad.behaviour = sitewalk::test::Behaviour::Reply;
    bad.reply = "I am not JSON at all";
    bad.times = 2;
    server.addRule(bad);
    AiHarness h(server.url());
    h.worker.setRecording(true);
    h.worker.offerFrame(frame(1.0, 1), core::Pose3::Identity());
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 1; }, 30000)) << h.allProblems().toStdString();
    EXPECT_EQ(h.verdicts().front().verdict, Verdict::Failed);
    EXPECT_TRUE(h.allProblems().contains("could not be analysed")) << h.allProblems().toStdString();
    h.worker.retry();
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 2; }, 30000)) << h.allProblems().toStdString();
    EXPECT_EQ(h.verdicts().back().verdict, Verdict::Unsafe);
}

// A frame the frame selection skips (the same image at the same place a second later) gets
// its own final state, not "pending" for ever, and says why when hovered.
TEST(AiWorker, a_near_duplicate_frame_is_marked_skipped_not_left_pending) {
    gui::test::app();
    sitewalk::test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen());
    AiHarness h(server.url(), true);
    h.worker.setRecording(true);
    for (int i = 0; i < 3; ++i) h.worker.offerFrame(frame(2.0 + i, 0), core::Pose3::Identity());  // one view, three times
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 3; }, 30000)) << h.allProblems().toStdString();
    int skipped = 0, assessed = 0;
    for (const auto& v : h.verdicts()) {
        EXPECT_NE(v.verdict, Verdict::Pending);
        if (v.verdict == Verdict::Skipped) {
            ++skipped;
            EXPECT_FALSE(v.reason.isEmpty());
        }
        assessed += v.verdict == Verdict::Safe || v.verdict == Verdict::Unsafe;
    }
    EXPECT_EQ(assessed, 1);
    EXPECT_EQ(skipped, 2);
    EXPECT_EQ(h.queue.last().at(0).toInt(), 3);
}

// The skip is stored: the inspection read back (as File ▸ Open reads it) shows the two
// near-duplicates "skipped", not "pending", and the trace says why.
TEST(AiWorker, skipped_frames_are_stored_so_the_reopened_inspection_shows_them_skipped) {
    gui::test::app();
    sitewalk::test::FakeOllamaServer server;
    ASSERT_TRUE(server.listen());
    AiHarness h(server.url(), true);
    h.worker.setRecording(true);
    for (int i = 0; i < 3; ++i) h.worker.offerFrame(frame(2.0 + i, 0), core::Pose3::Identity());
    ASSERT_TRUE(gui::test::waitFor([&] { return h.analysed.count() == 3; }, 30000)) << h.allProblems().toStdString();
    const std::filesystem::path dir = h.worker.inspectionDir().toStdString();
    h.worker.close();

    auto store = core::InspectionStore::open(dir, core::InspectionStore::Mode::ReadOnly);
    const auto skips = store->skips();
    ASSERT_EQ(skips.size(), 2u);
    EXPECT_FALSE(skips[0].reason.empty());
    const InspectionSnapshot snap = InspectionReader::readSnapshot(*store);
    ASSERT_EQ(snap.verdicts.size(), 3u);
    int skipped = 0, assessed = 0;
    for (const auto& v : snap.verdicts) {
        EXPECT_NE(v.verdict, Verdict::Pending) << "frame " << v.index;
        skipped += v.verdict == Verdict::Skipped;
        assessed += v.verdict == Verdict::Safe || v.verdict == Verdict::Unsafe;
    }
    EXPECT_EQ(skipped, 2);
    EXPECT_EQ(assessed, 1);
    EXPECT_EQ(snap.verdicts[1].verdict, Verdict::Skipped);
    EXPECT_EQ(snap.verdicts[1].reason, skippedReason());
    EXPECT_TRUE(store->traceFrame(snap.verdicts[1].frame_id).skip.has_value());
}
