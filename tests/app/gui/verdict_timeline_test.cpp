#include "app/gui/verdict_timeline.hpp"

#include <gtest/gtest.h>

#include <QHelpEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>

#include "gui_test_support.hpp"

using namespace sitewalk::gui;

namespace {
std::vector<FrameVerdict> frames(int n) {
    std::vector<FrameVerdict> v;
    for (int i = 0; i < n; ++i) {
        FrameVerdict f;
        f.frame_id = 1000 + i;
        f.index = i;
        f.t_seconds = i * 0.5;
        f.verdict = i % 7 == 0 ? Verdict::Unsafe : i % 11 == 0 ? Verdict::Failed : i % 13 == 0 ? Verdict::Pending : Verdict::Safe;
        f.severity = f.verdict == Verdict::Unsafe ? 4 + i % 2 : 1;
        f.reason = QStringLiteral("reason %1").arg(i);
        v.push_back(f);
    }
    return v;
}
}  // namespace

TEST(VerdictTimeline, unsafe_cells_are_shaded_by_severity) {
    FrameVerdict a, b;
    a.verdict = b.verdict = Verdict::Unsafe;
    a.severity = 4;
    b.severity = 5;
    EXPECT_NE(VerdictTimeline::colourFor(a), VerdictTimeline::colourFor(b));
    FrameVerdict safe, pending, failed;
    safe.verdict = Verdict::Safe;
    failed.verdict = Verdict::Failed;
    EXPECT_NE(VerdictTimeline::colourFor(safe), VerdictTimeline::colourFor(pending));
    EXPECT_NE(VerdictTimeline::colourFor(failed), VerdictTimeline::colourFor(safe));
    EXPECT_NE(VerdictTimeline::colourFor(failed), VerdictTimeline::colourFor(a));
    // A near-duplicate the analysis skipped does not look like a frame still waiting.
    FrameVerdict skipped;
    skipped.verdict = Verdict::Skipped;
    for (const FrameVerdict* other : {&pending, &safe, &failed, &a})
        EXPECT_NE(VerdictTimeline::colourFor(skipped), VerdictTimeline::colourFor(*other));
    EXPECT_EQ(verdictName(Verdict::Skipped), "skipped");
}

TEST(VerdictTimeline, paints_only_the_visible_cells_of_ten_thousand_frames) {
    test::app();
    VerdictTimeline t;
    t.resize(800, 70);
    t.show();
    t.setFrames(frames(10000));
    t.setCellWidth(8);
    const QImage shot = t.grab().toImage();
    const auto [first, last] = t.lastPaintedRange();
    EXPECT_GE(first, 0);
    EXPECT_LE(last - first, 800 / 8 + 2);
    EXPECT_GT(test::distinctColours(shot, 2), 3);
    shot.save(test::artifactPath("timeline_zoomed.png"));
}

TEST(VerdictTimeline, zoomed_out_shows_every_unsafe_frame_somewhere) {
    test::app();
    VerdictTimeline t;
    t.resize(500, 70);
    t.show();
    auto many = frames(10000);
    for (auto& f : many) f.verdict = Verdict::Safe;
    many[4321].verdict = Verdict::Unsafe;  // one unsafe frame among 10,000
    many[4321].severity = 5;
    t.setFrames(many);
    t.zoomToFit();
    const QImage shot = t.grab().toImage();
    shot.save(test::artifactPath("timeline_fit.png"));
    const QColor red = VerdictTimeline::colourFor(many[4321]);
    bool found = false;
    for (int x = 0; x < shot.width() && !found; ++x)
        if (shot.pixelColor(x, 20) == red) found = true;
    EXPECT_TRUE(found) << "a single unsafe frame must stay visible when zoomed out";
}

TEST(VerdictTimeline, click_selects_the_frame_under_the_cursor) {
    test::app();
    VerdictTimeline t;
    t.resize(400, 70);
    t.show();
    t.setFrames(frames(100));
    t.setCellWidth(10);
    t.setScrollOffset(0);
    QSignalSpy spy(&t, &VerdictTimeline::frameSelected);
    QTest::mouseClick(&t, Qt::LeftButton, {}, QPoint(35, 20));  // cell 3
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).value<sitewalk::core::Id>(), 1003);
    EXPECT_EQ(t.selectedFrame(), 1003);
    QTest::keyClick(&t, Qt::Key_Right);
    EXPECT_EQ(t.selectedFrame(), 1004);
}

TEST(VerdictTimeline, hover_tooltip_tells_time_and_reason) {
    test::app();
    VerdictTimeline t;
    t.resize(400, 70);
    t.show();
    t.setFrames(frames(100));
    t.setCellWidth(10);
    t.setScrollOffset(0);
    QHelpEvent help(QEvent::ToolTip, QPoint(75, 20), t.mapToGlobal(QPoint(75, 20)));  // cell 7: unsafe
    QApplication::sendEvent(&t, &help);
    const QString text = QToolTip::text();
    EXPECT_TRUE(text.contains("3.5 s")) << text.toStdString();
    EXPECT_TRUE(text.contains("reason 7")) << text.toStdString();
    EXPECT_TRUE(text.contains("unsafe")) << text.toStdString();
}

TEST(VerdictTimeline, zoom_keeps_the_centre_frame_and_upsert_replaces_by_id) {
    test::app();
    VerdictTimeline t;
    t.resize(400, 70);
    t.show();
    t.setFrames(frames(1000));
    t.setCellWidth(4);
    const int centre_before = t.positionAt(200);
    t.setCellWidth(16);
    EXPECT_NEAR(t.positionAt(200), centre_before, 1);
    FrameVerdict changed = t.frames()[10];
    changed.verdict = Verdict::Unsafe;
    changed.severity = 5;
    t.upsertFrame(changed);
    EXPECT_EQ(t.frames().size(), 1000u);
    EXPECT_EQ(t.frames()[10].verdict, Verdict::Unsafe);
}
