// The console on field laptops: the Drive and Review layouts at 1366×768 and 1920×1080, in
// English and Spanish, with a site inspection open and a finding selected. Each screenshot
// (artifacts/gui/layout_<layout>_<w>x<h>_<language>.png) is checked: not blank, no label or
// button cut short, the floor plan with its walls and icons, at least eight findings rows in
// Review, the selected finding's frame with its box in the camera panel under a REVIEW
// badge, and Esc back to live.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabBar>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <cmath>

#include "app/gui/camera_panel.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/hazard_box_painter.hpp"
#include "app/gui/hazard_icon.hpp"
#include "app/gui/language.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/review/review_panel.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/vtk_view.hpp"
#include "gui_test_support.hpp"
#include "test_inspection.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

QDockWidget* dockOf(QWidget* w) {
    for (QWidget* p = w; p; p = p->parentWidget())
        if (auto* d = qobject_cast<QDockWidget*>(p)) return d;
    return nullptr;
}

// Visible labels and push buttons whose text needs more room than they have.
QStringList clippedTexts(QWidget* root) {
    QStringList clipped;
    for (QWidget* w : root->findChildren<QWidget*>()) {
        // On screen: a dock behind another's tab counts as visible but shows nothing.
        if (!w->isVisible() || w->window() != root || w->visibleRegion().isEmpty()) continue;
        if (auto* bar = qobject_cast<QToolBar*>(w)) {
            // Nothing in a tool bar's » menu.
            auto* ext = bar->findChild<QToolButton*>("qt_toolbar_ext_button");
            if (ext && ext->isVisible()) {
                auto* d = dockOf(bar);
                clipped << QString("tool bar %1 has a » menu (bar %2 px, hint %3; dock %4 hidden %5 region %6)")
                               .arg(bar->objectName())
                               .arg(bar->width())
                               .arg(bar->sizeHint().width())
                               .arg(d ? d->objectName() : "-")
                               .arg(d ? d->isHidden() : -1)
                               .arg(d ? d->visibleRegion().boundingRect().width() : -1);
            }
            continue;
        }
        QString text;
        QSize need = w->sizeHint();
        if (auto* l = qobject_cast<QLabel*>(w)) {
            text = l->text();
            if (text.isEmpty()) continue;  // an image, or nothing yet
            if (l->wordWrap()) need = {std::min(need.width(), l->width()), l->heightForWidth(l->width())};
        } else if (auto* b = qobject_cast<QPushButton*>(w)) {
            text = b->text();
        } else {
            continue;
        }
        if (need.width() > w->width() + 1 || need.height() > w->height() + 1)
            clipped << QString("\"%1\" (%2) needs %3x%4, has %5x%6")
                           .arg(text.left(40), w->objectName().isEmpty() ? w->metaObject()->className() : w->objectName())
                           .arg(need.width())
                           .arg(need.height())
                           .arg(w->width())
                           .arg(w->height());
    }
    return clipped;
}

// The width a tab's whole title needs (QTabBar::tabSizeHint is protected: reached through a
// pointer to the member, taken in a subclass).
struct TabHint : QTabBar {
    static QSize of(const QTabBar* bar, int i) {
        constexpr QSize (QTabBar::*hint)(int) const = &TabHint::tabSizeHint;
        return (bar->*hint)(i);
    }
};

// Dock tabs whose title is cut short ("Plano de pla…") or pushed off the bar.
QStringList elidedTabs(QWidget* root) {
    QStringList cut;
    for (QTabBar* bar : root->findChildren<QTabBar*>()) {
        if (!bar->isVisible() || bar->window() != root) continue;
        for (int i = 0; i < bar->count(); ++i) {
            const QRect r = bar->tabRect(i);
            if (r.width() < TabHint::of(bar, i).width() || r.right() > bar->width() || r.left() < 0)
                cut << QString("tab \"%1\" has %2 px, needs %3 (bar %4 px)")
                           .arg(bar->tabText(i))
                           .arg(r.width())
                           .arg(TabHint::of(bar, i).width())
                           .arg(bar->width());
        }
    }
    return cut;
}

// Floor-plan markers the legend covers.
QStringList coveredMarkers(const FloorPlanView* plan) {
    QStringList covered;
    const QRectF legend = plan->legendRect();
    for (int n = 1; n <= plan->markerCount(); ++n) {
        const auto r = plan->markerRect(n);
        if (r && legend.intersects(*r))
            covered << QString("marker %1 at (%2, %3) under the legend (%4, %5 %6x%7)")
                           .arg(n)
                           .arg(r->center().x())
                           .arg(r->center().y())
                           .arg(legend.x())
                           .arg(legend.y())
                           .arg(legend.width())
                           .arg(legend.height());
    }
    return covered;
}

// Pixels of `colour` (within 40 per channel) along the middle of the box's left edge.
int edgePixels(const QImage& img, const QRectF& box, const QColor& colour) {
    int n = 0;
    const int x0 = int(box.left()) - 3, x1 = int(box.left()) + 4;
    for (int y = int(box.top() + box.height() * 0.3); y < int(box.top() + box.height() * 0.7); ++y)
        for (int x = x0; x <= x1; ++x) {
            if (!img.rect().contains(x, y)) continue;
            const QColor c = img.pixelColor(x, y);
            n += std::abs(c.red() - colour.red()) < 40 && std::abs(c.green() - colour.green()) < 40 &&
                 std::abs(c.blue() - colour.blue()) < 40;
        }
    return n;
}


}  // namespace

class ConsoleLayouts : public ::testing::TestWithParam<std::tuple<QSize, const char*>> {};

TEST_P(ConsoleLayouts, drive_and_review_show_what_the_inspector_needs) {
    test::app();
    const auto [screen, language] = GetParam();
    auto insp = test::makeSiteInspection(10);
    {
        // The first finding's first frame (frame 0) has B3's box of the hazard.
        auto store = core::InspectionStore::open(insp.dir, core::InspectionStore::Mode::ReadWrite);
        auto a = *store->latestAssessment(insp.frame_ids[0]);
        a.id = 0;
        a.box = core::ImageBox{0.45, 0.3, 0.85, 0.75};
        a.category = core::HazardCategory::Ppe;
        store->addAssessment(a);
    }
    MainWindowServices quiet;
    quiet.ask_on_start = false;
    MainWindow w(quiet);
    AppSettings s = w.settings();
    s.language = language;
    s.theme = "daylight";  // the high-contrast theme field laptops use outside
    w.applySettings(s);
    ASSERT_EQ(w.languages()->language(), QString(language));
    w.resize(screen);
    w.show();
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(QString::fromStdString(insp.dir.string()));
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }, 15000));
    ASSERT_EQ(opened.at(0).at(0).toString(), QString());
    ASSERT_EQ(w.reviewPanel()->findingCount(), 10);
    EXPECT_TRUE(w.floorPlan()->hasWalls());
    EXPECT_EQ(w.floorPlan()->markerCount(), 10);
    const QString size = QString("%1x%2").arg(screen.width()).arg(screen.height());

    // Drive: the map and camera take most of the window.
    w.driveLayoutAction()->trigger();
    ASSERT_EQ(w.layoutPreset(), MainWindow::Layout::Drive);
    EXPECT_EQ(QSettings().value("window/layout").toString(), "drive");
    // The selected finding: its frame, box and REVIEW badge in the camera panel.
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.reviewPanel()->selectFinding(insp.finding_ids[0]);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    CameraPanel* camera = w.cameraPanel();
    ASSERT_TRUE(test::waitFor([&] { return w.mapView()->view()->lastFrame().width() > 0 &&
                                           test::distinctColours(w.mapView()->view()->lastFrame()) > 10; }, 15000));
    test::waitFor([] { return false; }, 150);  // let the docks settle after the switch
    EXPECT_GT(w.mapView()->width() * w.mapView()->height(), screen.width() * screen.height() / 3)
        << "Drive: the map is large";
    EXPECT_TRUE(w.floorPlan()->isVisible()) << "Drive: the floor plan under the camera";
    EXPECT_GT(camera->width() * camera->height(), screen.width() * screen.height() / 9) << "Drive: the camera is large";
    EXPECT_TRUE(camera->reviewing());
    ASSERT_TRUE(camera->hazardBox());
    EXPECT_TRUE(camera->liveButton()->isVisible());
    EXPECT_EQ(w.timeline()->selectedFrame(), insp.frame_ids[0]) << "the timeline highlights the frame";
    EXPECT_EQ(w.floorPlan()->selectedNumber(), 1) << "the floor plan highlights the finding";
    EXPECT_FALSE(w.mapView()->followRobot()) << "the map went to the finding";
    const QImage drive = w.grab().toImage();
    drive.save(test::artifactPath(QString("layout_drive_%1_%2.png").arg(size, language)));
    EXPECT_GT(test::distinctColours(drive), 200) << "Drive screenshot looks blank";
    const QImage cam = camera->grab().toImage();
    cam.save(test::artifactPath(QString("layout_camera_%1_%2.png").arg(size, language)));
    const QRectF box(camera->frameRect().left() + 0.45 * camera->frameRect().width(),
                     camera->frameRect().top() + 0.3 * camera->frameRect().height(),
                     0.4 * camera->frameRect().width(), 0.45 * camera->frameRect().height());
    EXPECT_GT(edgePixels(cam, box, hazardBoxColour(BoxTone::Unsafe)), 10) << "the box's left edge in the camera panel";
    QStringList clipped = clippedTexts(&w) + elidedTabs(&w);
    EXPECT_TRUE(clipped.isEmpty()) << "Drive " << size.toStdString() << " " << language << ": "
                                   << clipped.join("; ").toStdString();
    ASSERT_FALSE(w.floorPlan()->legendRect().isEmpty()) << "the legend is shown";
    QStringList covered = coveredMarkers(w.floorPlan());
    EXPECT_TRUE(covered.isEmpty()) << "Drive " << size.toStdString() << ": " << covered.join("; ").toStdString();

    // Review, in one click: at least eight findings rows, the trace, camera and floor plan.
    w.reviewLayoutAction()->trigger();
    ASSERT_EQ(w.layoutPreset(), MainWindow::Layout::Review);
    EXPECT_EQ(QSettings().value("window/layout").toString(), "review");
    test::waitFor([&] { return w.reviewPanel()->visibleTableRows() >= 8; }, 2000);
    EXPECT_GE(w.reviewPanel()->visibleTableRows(), 8) << "table " << w.reviewPanel()->table()->height() << " px";
    EXPECT_TRUE(w.floorPlan()->isVisible()) << "Review: the floor plan beside the camera";
    for (QWidget* panel : {static_cast<QWidget*>(w.reviewPanel()), static_cast<QWidget*>(w.tracePanel()),
                           static_cast<QWidget*>(camera)})
        EXPECT_TRUE(panel->isVisible() && dockOf(panel) && !dockOf(panel)->isFloating());
    EXPECT_GT(w.reviewPanel()->width(), screen.width() / 3) << "Review: the report is large";
    EXPECT_TRUE(camera->reviewing() && camera->hazardBox()) << "the frame stays under review across layouts";
    const QImage review = w.grab().toImage();
    review.save(test::artifactPath(QString("layout_review_%1_%2.png").arg(size, language)));
    EXPECT_GT(test::distinctColours(review), 200) << "Review screenshot looks blank";
    clipped = clippedTexts(&w) + elidedTabs(&w);
    EXPECT_TRUE(clipped.isEmpty()) << "Review " << size.toStdString() << " " << language << ": "
                                   << clipped.join("; ").toStdString();
    ASSERT_FALSE(w.floorPlan()->legendRect().isEmpty()) << "the legend is shown";
    covered = coveredMarkers(w.floorPlan());
    EXPECT_TRUE(covered.isEmpty()) << "Review " << size.toStdString() << ": " << covered.join("; ").toStdString();
    // A click on its title folds the legend to one line, or unfolds it; either way it stays
    // clear of the markers.
    const bool folded = w.floorPlan()->legendCollapsed();
    const QRectF first = w.floorPlan()->legendRect();
    QTest::mouseClick(w.floorPlan(), Qt::LeftButton, {}, (first.topLeft() + QPointF(12, 8)).toPoint());
    EXPECT_NE(w.floorPlan()->legendCollapsed(), folded);
    const QRectF second = w.floorPlan()->legendRect();
    EXPECT_LT(std::min(first.height(), second.height()), std::max(first.height(), second.height()) / 2)
        << "folded, the legend is its title line";
    covered = coveredMarkers(w.floorPlan());
    EXPECT_TRUE(covered.isEmpty()) << "Review " << size.toStdString() << ", legend "
                                   << (folded ? "unfolded: " : "folded: ") << covered.join("; ").toStdString();
    w.floorPlan()->grab().save(test::artifactPath(QString("layout_plan_%1_%2.png").arg(size, language)));
    QTest::mouseClick(w.floorPlan(), Qt::LeftButton, {}, (second.topLeft() + QPointF(12, 8)).toPoint());
    EXPECT_EQ(w.floorPlan()->legendCollapsed(), folded);

    // Esc: back to live (no robot here: the empty panel), the map following the robot again.
    QSignalSpy live(camera, &CameraPanel::liveShown);
    w.backToLiveAction()->trigger();
    EXPECT_EQ(live.count(), 1);
    EXPECT_FALSE(camera->reviewing());
    EXPECT_FALSE(camera->liveButton()->isVisible());
    EXPECT_TRUE(w.mapView()->followRobot());
    EXPECT_EQ(w.floorPlan()->selectedNumber(), 0);

    w.driveLayoutAction()->trigger();  // the next window starts where most tests expect it
    AppSettings back = w.settings();
    back.language = "en";
    back.theme = "normal";
    w.applySettings(back);
}

INSTANTIATE_TEST_SUITE_P(Screens, ConsoleLayouts,
                         ::testing::Values(std::make_tuple(QSize(1366, 768), "en"), std::make_tuple(QSize(1366, 768), "es"),
                                           std::make_tuple(QSize(1920, 1080), "en"),
                                           std::make_tuple(QSize(1920, 1080), "es")));

// Esc leaves review from anywhere in the window; a key press on the camera panel works too.
TEST(ConsoleLayouts, escape_key_goes_back_to_live) {
    test::app();
    auto insp = test::makeInspection(24);
    MainWindowServices quiet;
    quiet.ask_on_start = false;
    MainWindow w(quiet);
    w.resize(1366, 768);
    w.show();
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(QString::fromStdString(insp.dir.string()));
    ASSERT_TRUE(test::waitFor([&] { return opened.count() > 0; }, 15000));
    QSignalSpy traced(&w, &MainWindow::traceShown);
    w.timeline()->selectFrame(insp.frame_ids[5], true);
    ASSERT_TRUE(test::waitFor([&] { return traced.count() > 0; }));
    ASSERT_TRUE(w.cameraPanel()->reviewing());
    EXPECT_TRUE(w.floorPlan()->selectedPlace()) << "the frame's place on the floor plan";
    w.activateWindow();
    w.timeline()->setFocus();
    QTest::keyClick(w.timeline(), Qt::Key_Escape);
    EXPECT_FALSE(w.cameraPanel()->reviewing());
    EXPECT_FALSE(w.floorPlan()->selectedPlace());
}

// The floor plan's icons: one pictogram per category, each different from the others.
TEST(FloorPlanIcons, every_category_has_its_own_icon) {
    test::app();
    std::vector<QImage> icons;
    for (auto c : {core::HazardCategory::Falls, core::HazardCategory::Housekeeping, core::HazardCategory::Ppe,
                   core::HazardCategory::Electrical, core::HazardCategory::StruckBy, core::HazardCategory::Other}) {
        QImage img(40, 40, QImage::Format_RGB32);
        img.fill(Qt::white);
        QPainter p(&img);
        paintHazardIcon(p, {20, 20}, 16, c, QColor(200, 30, 30));
        p.end();
        icons.push_back(img);
        EXPECT_FALSE(hazardCategoryTitle(c).isEmpty());
    }
    for (std::size_t a = 0; a < icons.size(); ++a)
        for (std::size_t b = a + 1; b < icons.size(); ++b) {
            int differ = 0;
            for (int y = 0; y < 40; ++y)
                for (int x = 0; x < 40; ++x) differ += icons[a].pixel(x, y) != icons[b].pixel(x, y);
            EXPECT_GT(differ, 30) << "icons " << a << " and " << b << " look alike";
        }
}

// The 3D view's display cloud: thinned to one point per 8 cm cube, the floor grey, a wall
// coloured by height (dark blue low, light yellow high).
TEST(DisplayCloud, thins_the_map_fades_the_floor_and_shades_obstacles_by_height) {
    std::vector<Eigen::Vector3f> cloud;
    for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 200; ++j) cloud.emplace_back(i * 0.01f, j * 0.01f, 0.0f);  // 2 m x 2 m of floor, 1 cm apart
    for (int k = 1; k <= 25; ++k) cloud.emplace_back(1.0f, 1.0f, k * 0.1f);           // a post to 2.5 m
    const DisplayCloud shown = displayCloud(cloud);
    EXPECT_NEAR(shown.floor_z, 0.0f, 1e-6);
    EXPECT_LT(shown.points.size(), 1000u) << "40,000 floor points thinned to 25 x 25 cubes";
    EXPECT_GE(shown.floor_points, 600u);
    ASSERT_EQ(shown.points.size(), shown.colours.size());
    const Rgb* low = nullptr;
    const Rgb* high = nullptr;
    for (std::size_t i = 0; i < shown.points.size(); ++i) {
        const auto& p = shown.points[i];
        const Rgb& c = shown.colours[i];
        if (p.z() == 0.0f) {
            EXPECT_TRUE(c.r == kFloorColour.r && c.g == kFloorColour.g && c.b == kFloorColour.b);
        }
        if (std::abs(p.z() - 0.2f) < 1e-4) low = &c;
        if (std::abs(p.z() - 2.5f) < 1e-4) high = &c;
    }
    ASSERT_TRUE(low && high);
    EXPECT_GT(low->b, low->r) << "low obstacle parts are blue";
    EXPECT_GT(high->r, high->b) << "high ones yellow";
    EXPECT_GT(int(high->r) + high->g + high->b, int(low->r) + low->g + low->b) << "and lighter";
}

namespace {
// WCAG's relative luminance and contrast ratio.
double luminance(Rgb c) {
    auto lin = [](unsigned char v) {
        const double s = v / 255.0;
        return s <= 0.03928 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}
double contrast(Rgb a, Rgb b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}
}  // namespace

// The height ramp is calm and ordered, not a rainbow: lightness rises all along it, the hue
// turns one way only (blue to yellow, never through green and red), and on both themes every
// height stands out from the background (the daylight theme's pale grey, the dark one's slate).
TEST(DisplayCloud, the_height_ramp_is_perceptual_and_reads_on_the_daylight_theme) {
    double last_l = -1;
    int hue_turns = 0;
    double last_yb = -1e9;
    for (int i = 0; i <= 100; ++i) {
        const Rgb c = heightRampColour(i / 100.0f);
        const double l = luminance(c);
        EXPECT_GT(l, last_l) << "lightness rises at " << i;
        last_l = l;
        // Blue-yellow opponent axis: (r + g) / 2 - b rises monotonically along the ramp.
        const double yb = (c.r + c.g) / 2.0 - c.b;
        hue_turns += yb < last_yb - 1.0;
        last_yb = yb;
        // A rainbow passes through green and red; this ramp through neither.
        EXPECT_FALSE(c.g > c.r + 10 && c.g > c.b + 10) << "green at " << i;
        EXPECT_FALSE(c.r > c.g + 50 && c.r > c.b + 50) << "red at " << i;
    }
    EXPECT_EQ(hue_turns, 0);
    const Rgb daylight_bg{237, 240, 242}, dark_bg{26, 31, 38};  // vtk_scene_renderer.cpp's backgrounds
    for (int i = 0; i <= 100; ++i) {
        const float z = i / 100.0f * 2.5f;
        EXPECT_GE(contrast(heightColour(z, 0, 2.5f, true), daylight_bg), 2.5) << "daylight, " << z << " m";
        EXPECT_GE(contrast(heightColour(z, 0, 2.5f, false), dark_bg), 2.5) << "dark theme, " << z << " m";
    }
    EXPECT_GT(luminance(heightColour(2.5f, 0, 2.5f, true)), luminance(heightColour(0, 0, 2.5f, true)))
        << "daylight: the top still the lightest";
}
