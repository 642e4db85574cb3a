// The console's floor plan: SLAM's walls from above, the path and a numbered marker per
// finding, drawn from the reports' FloorPlan; a click on a marker selects that finding.
#include <gtest/gtest.h>

#include <QListWidget>
#include <QSignalSpy>
#include <QTest>

#include "app/gui/findings_panel.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/main_window.hpp"
#include "gui_test_support.hpp"
#include "test_inspection.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

// A walk along y = 1 from x = 0 to 8, a wall along y = 3 from x = 0 to 8 (10 cm cells), and
// finding 1 placed at (6, 2) within 0.5 m.
core::review::FloorPlan samplePlan() {
    std::vector<core::FrameRecord> frames;
    for (int i = 0; i <= 8; ++i) {
        core::FrameRecord f;
        f.id = i + 1;
        f.index = i;
        f.pose = core::toPose3(core::Pose2{double(i), 1.0, 0.0});
        frames.push_back(f);
    }
    core::review::FloorPlan fp;
    fp.plan = core::review::MapPlan(frames);
    core::review::FloorGrid g;
    g.resolution = 0.1;
    g.origin_x = 0;
    g.origin_y = 0;
    g.width = 80;
    g.height = 40;
    g.occupied.assign(std::size_t(g.width) * g.height, 0);
    for (int x = 0; x < 80; ++x) g.occupied[std::size_t(30) * g.width + x] = 1;
    fp.walls = core::review::occupiedRects(g);
    fp.grid = g;
    fp.plan.extend({-0.5, -0.5}, {8.5, 3.5});
    core::review::PlanMarker m;
    m.number = 1;
    m.at = {6.0, 2.0};
    m.radius_m = 0.5;
    m.placed = true;
    m.severity = 4;
    fp.markers.push_back(m);
    return fp;
}

bool dark(QRgb c) { return qRed(c) < 100 && qGreen(c) < 100 && qBlue(c) < 110; }
bool red(QRgb c) { return qRed(c) > 170 && qGreen(c) < 80 && qBlue(c) < 80; }

}  // namespace

TEST(FloorPlanView, draws_the_walls_the_path_and_the_marker_and_a_click_asks_for_the_finding) {
    test::app();
    FloorPlanView v;
    v.resize(640, 360);
    v.setPlan(samplePlan());
    v.show();
    const QImage img = v.grab().toImage();
    ASSERT_TRUE(v.hasWalls());
    ASSERT_EQ(v.markerCount(), 1);
    // The wall: a dark band across the plan above the marker; nothing dark below the walk.
    const QPointF marker = *v.markerPosition(1);
    int dark_above = 0, dark_below = 0;
    for (int x = 0; x < img.width(); ++x)
        for (int y = 0; y < img.height(); ++y) {
            if (!dark(img.pixel(x, y))) continue;
            // Image y grows downwards: the wall (y = 3 m) is above the marker (y = 2 m).
            if (y < marker.y() - 12) ++dark_above;
            else if (y > marker.y() + 40 && y < img.height() - 30) ++dark_below;  // above the scale bar
        }
    EXPECT_GT(dark_above, 300) << "the wall along y = 3 m";
    EXPECT_LT(dark_below, 20) << "nothing dark below the walk";
    int red_at_marker = 0;
    for (int dx = -8; dx <= 8; ++dx)
        for (int dy = -8; dy <= 8; ++dy)
            red_at_marker += red(img.pixel(int(marker.x()) + dx, int(marker.y()) + dy));
    EXPECT_GT(red_at_marker, 100) << "the finding's disc";

    QSignalSpy clicked(&v, &FloorPlanView::findingClicked);
    QTest::mouseClick(&v, Qt::LeftButton, {}, marker.toPoint());
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked.at(0).at(0).toInt(), 1);
    QTest::mouseClick(&v, Qt::LeftButton, {}, QPoint(5, 5));
    EXPECT_EQ(clicked.count(), 1) << "a click away from every marker asks for nothing";
    img.save(test::artifactPath("floor_plan_view.png"));

    v.clear();
    EXPECT_EQ(v.markerCount(), 0);
}

// Opening a past inspection fills the floor plan (its markers are the report's findings);
// clicking finding 2's marker selects it in the findings list.
TEST(FloorPlanView, an_opened_inspection_shows_its_findings_and_a_marker_selects_one) {
    test::app();
    auto insp = test::makeInspection(24);
    MainWindowServices quiet;
    quiet.ask_on_start = false;
    MainWindow w(quiet);
    w.resize(1400, 900);
    w.show();
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(QString::fromStdString(insp.dir.string()));
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }, 15000));
    auto* plan = w.floorPlan();
    ASSERT_NE(plan, nullptr);
    EXPECT_EQ(plan->markerCount(), 2);
    plan->resize(600, 400);
    const auto second = plan->markerPosition(2);
    ASSERT_TRUE(second);
    QTest::mouseClick(plan, Qt::LeftButton, {}, second->toPoint());
    EXPECT_EQ(w.findingsPanel()->list()->currentRow(), 1);
}
