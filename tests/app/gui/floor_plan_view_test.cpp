// The console's floor plan: SLAM's walls from above, the path and a numbered marker per
// finding, drawn from the reports' FloorPlan; a click on a marker selects that finding; a
// site visit's hazards by register state (and in the 3D map); the live mission's map with the
// robot on it.
#include <gtest/gtest.h>

#include <QListWidget>
#include <QPainter>
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QTest>

#include "app/common/user_paths.hpp"
#include "app/gui/findings_panel.hpp"
#include "app/gui/floor_plan_view.hpp"
#include "app/gui/hazard_state.hpp"
#include "app/gui/inspection_reader.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_scene.hpp"
#include "app/gui/vtk_scene_renderer.hpp"
#include "core/store/site_store.hpp"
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

namespace {

// A site whose register this inspection's visit updated: finding A seen again where an older
// visit saw it, finding B new, finding C seen again at a place the inspector called a false
// alarm, and three older hazards this visit's findings did not see: one whose place the camera
// covered (not seen where it was), one it did not (not covered), one since resolved.
struct SiteVisitFixture {
    QTemporaryDir data;
    test::TestInspection insp;
    core::Id a = 0, b = 0, c = 0;
    Eigen::Vector3d not_seen{7.5, -2.5, 0}, not_covered{8.5, 2.5, 0}, resolved{1.0, -3.0, 0};

    SiteVisitFixture() {
        // The user's data folder (the site store) in a throw-away folder, as config and cache are.
        qputenv("XDG_DATA_HOME", data.path().toLocal8Bit());
        insp = test::makeSiteInspection(10);
        a = insp.finding_ids[2];
        b = insp.finding_ids[3];
        c = insp.finding_ids[4];
        auto inspection = core::InspectionStore::open(insp.dir, core::InspectionStore::Mode::ReadWrite);
        auto place = [&](core::Id id) {
            for (const auto& f : inspection->findings())
                if (f.id == id) return f.place->position;
            return Eigen::Vector3d(0, 0, 0);
        };
        auto sites = core::SiteStore::open(app::defaultSitesDir().toStdString());
        const core::SiteRecord site = sites->createSite("Tower 3, level 2");
        core::SiteVisit earlier;
        earlier.site_id = site.id;
        earlier.inspection_uuid = "an-earlier-visit";
        earlier.inspection_dir = "/nowhere";
        earlier.frame_is_site = true;
        const core::Id first = sites->addVisit(earlier);
        auto entry = [&](const char* category, const Eigen::Vector3d& at) {
            core::SiteStore::NewEntry n;
            n.entry.category = category;
            n.entry.title = "Seen before";
            n.entry.position = at;
            return n;
        };
        sites->applyRegister(first, {entry("electrical", place(a)), entry("struck_by", place(c)),
                                     entry("falls", not_seen), entry("ppe", not_covered), entry("housekeeping", resolved)},
                             {});
        const auto entries = sites->registerEntries(site.id);  // by id: the five above, in order
        core::SiteVisit now;
        now.site_id = site.id;
        now.inspection_uuid = inspection->info().uuid;
        now.inspection_dir = insp.dir.string();
        now.frame_is_site = true;
        const core::Id visit = sites->addVisit(now);
        core::SiteStore::NewEntry fresh = entry("struck_by", place(b));
        fresh.finding_id = b;
        sites->applyRegister(visit, {fresh},
                             {{entries[0].id, core::RegisterState::SeenAgain, a, "", false},
                              {entries[1].id, core::RegisterState::SeenAgain, c, "", true},
                              {entries[2].id, core::RegisterState::NotSeen, std::nullopt, "", false},
                              {entries[3].id, core::RegisterState::NotCovered, std::nullopt, "", false},
                              {entries[4].id, core::RegisterState::NotSeen, std::nullopt, "", false}});
        sites->decide(entries[4].id, core::RegisterDecision::Resolved, "A. Inspector");
        inspection->setSiteVisit({site.uuid, site.name, true, "", core::wallNow()});
    }
    ~SiteVisitFixture() { qunsetenv("XDG_DATA_HOME"); }
};

int near(const QImage& img, QPointF at, int r, const QColor& want, int tolerance = 30) {
    int n = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int x = int(at.x()) + dx, y = int(at.y()) + dy;
            if (!img.rect().contains(x, y)) continue;
            const QColor c = img.pixelColor(x, y);
            n += std::abs(c.red() - want.red()) < tolerance && std::abs(c.green() - want.green()) < tolerance &&
                 std::abs(c.blue() - want.blue()) < tolerance;
        }
    return n;
}

}  // namespace

// An inspection that is a visit of a site: each hazard on the floor plan and in the 3D map in
// its register state's colour and shape, the register's hazards this visit did not see drawn
// hollow where they were, and the legend naming the states.
TEST(FloorPlanView, a_site_visit_colours_its_hazards_by_register_state) {
    SITEWALK_REQUIRE_DISPLAY();  // the 3D map's part renders with VTK
    test::app();
    SiteVisitFixture site;
    InspectionSnapshot snap;
    {
        InspectionReader reader(qApp);
        bool done = false;
        reader.open(site.insp.dir, [&](InspectionSnapshot s) {
            snap = std::move(s);
            done = true;
        });
        ASSERT_TRUE(test::waitFor([&] { return done; }, 15000));
    }
    ASSERT_TRUE(snap.error.isEmpty()) << snap.error.toStdString();
    ASSERT_TRUE(snap.site_register) << "the visit's register was read";
    const SiteRegisterView& reg = *snap.site_register;
    EXPECT_EQ(reg.site_name, "Tower 3, level 2");
    ASSERT_EQ(reg.marks.size(), 6u);
    ASSERT_TRUE(reg.forFinding(site.a) && reg.forFinding(site.b) && reg.forFinding(site.c));
    EXPECT_EQ(reg.forFinding(site.a)->state, HazardState::SeenAgain);
    EXPECT_EQ(reg.forFinding(site.b)->state, HazardState::New);
    EXPECT_EQ(reg.forFinding(site.c)->state, HazardState::FalseAlarm);
    std::vector<HazardState> remembered;
    for (const auto& m : reg.marks)
        if (m.finding_id == 0) remembered.push_back(m.state);
    EXPECT_EQ(remembered, (std::vector<HazardState>{HazardState::NotSeen, HazardState::NotCovered, HazardState::Resolved}));

    // The floor plan.
    FloorPlanView v;
    v.resize(720, 520);
    v.setPlan(snap.floor_plan);
    const QRectF plain_legend = v.legendRect();
    v.setRegister(snap.site_register, registerMarkerNumbers(reg, snap.plan_finding_ids));
    v.show();
    ASSERT_TRUE(v.hasRegister());
    auto number = [&](core::Id id) {
        const auto it = std::find(snap.plan_finding_ids.begin(), snap.plan_finding_ids.end(), id);
        return static_cast<int>(it - snap.plan_finding_ids.begin()) + 1;
    };
    EXPECT_EQ(v.markerState(number(site.a)), HazardState::SeenAgain);
    EXPECT_EQ(v.markerState(number(site.b)), HazardState::New);
    EXPECT_EQ(v.markerState(number(site.c)), HazardState::FalseAlarm);
    EXPECT_FALSE(v.markerState(number(snap.findings.front().id))) << "a finding not in the register keeps its colour";
    const QImage img = v.grab().toImage();
    img.save(test::artifactPath("floor_plan_register.png"));
    EXPECT_GT(near(img, *v.markerPosition(number(site.b)), 9, hazardStateColour(HazardState::New)), 60)
        << "the new hazard's disc in vermilion";
    EXPECT_GT(near(img, *v.markerPosition(number(site.a)), 9, hazardStateColour(HazardState::SeenAgain)), 60)
        << "the one seen again in purple";
    const auto hollow = v.rememberedPositions();
    ASSERT_EQ(hollow.size(), 3u);
    // Hollow: white inside, the state's colour on the dashed ring (and in the pictogram).
    EXPECT_GT(near(img, hollow[0], 12, hazardStateColour(HazardState::NotSeen)), 15) << "not seen: a blue dashed ring";
    EXPECT_GT(near(img, hollow[0], 12, Qt::white, 6), 40) << "not seen: hollow";
    EXPECT_GT(near(img, hollow[2], 16, hazardStateColour(HazardState::Resolved)), 30) << "resolved: green with a tick";
    // Each state's mark differs in shape, not only colour: in grey the six still differ.
    std::vector<QImage> marks;
    for (int s = 0; s < kHazardStateCount; ++s) {
        QImage m(40, 40, QImage::Format_RGB32);
        m.fill(Qt::white);
        QPainter p(&m);
        paintHazardStateMark(p, {20, 20}, 12, core::HazardCategory::Other, static_cast<HazardState>(s));
        p.end();
        marks.push_back(m.convertToFormat(QImage::Format_Grayscale8));
        EXPECT_FALSE(hazardStateTitle(static_cast<HazardState>(s)).isEmpty());
    }
    for (std::size_t i = 0; i < marks.size(); ++i)
        for (std::size_t j = i + 1; j < marks.size(); ++j) {
            int differ = 0;
            for (int y = 0; y < 40; ++y)
                for (int x = 0; x < 40; ++x)
                    differ += std::abs(qGray(marks[i].pixel(x, y)) - qGray(marks[j].pixel(x, y))) > 40;
            EXPECT_GT(differ, 25) << "states " << i << " and " << j << " look alike in grey";
        }
    // The legend names the states too.
    v.setLegendCollapsed(false);
    EXPECT_GT(v.legendRect().height(), plain_legend.height() + 50) << "six state lines more";

    // The 3D map: pins in the state's colour for hazards there now, rings for the others.
    const auto markers = findingMarkers(snap.findings, snap.frames, &reg);
    int rings = 0, new_pins = 0;
    for (const auto& m : markers) {
        rings += m.finding_id == 0;
        new_pins += m.finding_id == site.b && m.state == HazardState::New;
    }
    EXPECT_EQ(rings, 3);
    EXPECT_EQ(new_pins, 1);
    VtkSceneRenderer renderer;
    ASSERT_TRUE(renderer.available()) << renderer.unavailableReason().toStdString();
    MapScene scene;
    scene.findings = markers;
    scene.show_grid = false;
    OrbitCamera cam;
    cam.top_down = true;
    cam.target = {4, 0, 0};
    cam.ortho_half_height = 6;
    const QImage top = renderer.render(scene, cam, QSize(480, 360), RenderStyle{true});
    top.save(test::artifactPath("map_register.png"));
    int blue = 0, vermilion = 0;
    for (int y = 0; y < top.height(); ++y)
        for (int x = 0; x < top.width(); ++x) {
            const QColor c = top.pixelColor(x, y);
            blue += std::abs(c.red() - 0) < 40 && std::abs(c.green() - 114) < 40 && std::abs(c.blue() - 178) < 40;
            vermilion += std::abs(c.red() - 213) < 40 && std::abs(c.green() - 94) < 40 && std::abs(c.blue() - 0) < 50;
        }
    EXPECT_GT(blue, 30) << "the hazard not seen where it was: a blue ring on the floor";
    EXPECT_GT(vermilion, 30) << "the new hazard: a vermilion pin";
}

// The live mission: the map as SLAM grows it (the global costmap, made into an image off the
// GUI thread), the robot at its pose with its heading, the planned and walked paths; a larger
// costmap widens the plan; opening an inspection leaves the live plan, "back to live" returns.
TEST(FloorPlanView, the_live_mission_draws_the_growing_map_the_robot_and_both_paths) {
    test::app();
    FloorPlanView v;
    v.resize(640, 420);
    v.show();
    v.startLive();
    ASSERT_TRUE(v.liveMode());
    auto room = [](double w_m, double h_m) {
        // A room of walls at 5 cm, unknown beyond 0.5 m outside them.
        const double res = 0.05;
        const int w = int(w_m / res), h = int(h_m / res);
        auto c = std::make_shared<core::nav::Costmap2D>(w, h, res, Eigen::Vector2d(-1, -3), core::nav::kUnknownCost);
        for (int y = 10; y < h - 10; ++y)
            for (int x = 10; x < w - 10; ++x) {
                const bool wall = x < 14 || y < 14 || x >= w - 14 || y >= h - 14;
                c->set(x, y, wall ? core::nav::kLethalCost : core::nav::kFreeCost);
            }
        return std::shared_ptr<const core::nav::Costmap2D>(std::move(c));
    };
    QSignalSpy shown(&v, &FloorPlanView::liveMapShown);
    v.setLiveCostmap(room(10, 6));
    ASSERT_TRUE(test::waitFor([&] { return v.hasLiveMap(); }, 5000));
    EXPECT_EQ(v.liveImagesMade(), 1);
    v.setLivePlannedPath({{1, 0, 0}, {4, 1, 0}, {7, 0, 0}});
    for (int i = 0; i <= 20; ++i) v.setLiveRobot({i * 0.1, -1.0 + i * 0.05, 0.6});
    EXPECT_EQ(v.liveRobot()->x, 2.0);
    EXPECT_GT(v.liveWalkedPoints(), 15);
    test::waitFor([] { return false; }, FloorPlanView::kLiveRepaintMs + 50);  // the throttled repaint
    const QImage img = v.grab().toImage();
    img.save(test::artifactPath("floor_plan_live.png"));
    const QPointF robot = *v.toWidget({2.0, 0.0});
    EXPECT_GT(near(img, robot, 8, QColor(20, 150, 60)), 40) << "the robot's disc at its pose";
    // Its heading: the arrow's tip (white) ahead of the centre along yaw 0.6 (widget y down).
    const QPointF tip = robot + QPointF(std::cos(0.6), -std::sin(0.6)) * 7.0;
    EXPECT_GT(near(img, tip, 1, Qt::white, 40), 0) << "the heading arrow points along the robot's yaw";
    EXPECT_GT(near(img, *v.toWidget({4.0, 1.0}), 3, QColor(230, 120, 0), 50), 2) << "the planned path";
    EXPECT_GT(near(img, *v.toWidget({1.0, -0.5}), 3, QColor(30, 110, 220), 50), 2) << "the walked path";
    EXPECT_GT(near(img, *v.toWidget({-0.4, 0.0}), 2, QColor(70, 72, 76), 20), 10) << "the west wall";
    const QRectF legend = v.legendRect();
    EXPECT_FALSE(legend.isEmpty());
    EXPECT_FALSE(legend.intersects(QRectF(robot - QPointF(12, 12), QSizeF(24, 24)))) << "the legend leaves the robot be";

    // The map grows: the plan takes in the larger costmap.
    const double before = (*v.toWidget({5, 0}) - *v.toWidget({0, 0})).x();
    v.setLiveCostmap(room(20, 12));
    ASSERT_TRUE(test::waitFor([&] { return v.liveImagesMade() == 2; }, 5000));
    EXPECT_LT((*v.toWidget({5, 0}) - *v.toWidget({0, 0})).x(), before * 0.8) << "drawn smaller to fit the larger map";
    EXPECT_EQ(shown.count(), 2);

    v.setPlan(samplePlan());
    EXPECT_FALSE(v.liveMode()) << "an opened inspection's plan";
    EXPECT_EQ(v.markerCount(), 1);
    EXPECT_TRUE(v.showLive());
    EXPECT_TRUE(v.liveMode());
    EXPECT_EQ(v.markerCount(), 0);
}
