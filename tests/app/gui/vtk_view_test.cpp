// The 3D view really renders through VTK (offscreen, read back into a QImage).
#include <gtest/gtest.h>

#include <cmath>

#include "app/gui/vtk_scene_renderer.hpp"
#include "app/gui/vtk_view.hpp"
#include "gui_test_support.hpp"

using namespace sitewalk::gui;

namespace {
std::shared_ptr<MapScene> sampleScene() {
    auto s = std::make_shared<MapScene>();
    auto pts = std::make_shared<std::vector<Eigen::Vector3f>>();
    // A room of walls: 4 × 6 m, 2.5 m high, points every 10 cm.
    for (float z = 0; z <= 2.5f; z += 0.1f)
        for (float t = 0; t <= 1.0f; t += 0.01f) {
            pts->emplace_back(-2 + 4 * t, -3, z);
            pts->emplace_back(-2 + 4 * t, 3, z);
            pts->emplace_back(-2, -3 + 6 * t, z);
            pts->emplace_back(2, -3 + 6 * t, z);
        }
    s->points = pts;
    s->points_version = 1;
    s->robot = sitewalk::core::Pose2{0, 0, 0.5};
    s->trajectory = {{-1, -2, 0}, {0, -1, 0}, {0, 0, 0}};
    s->planned_path = {{0, 0, 0}, {1, 1, 0}, {1, 2, 0}};
    s->waypoints = {{1, 2, 0}};
    s->findings = {{{-1, 1, 0}, 5, false}};
    return s;
}
}  // namespace

TEST(VtkSceneRenderer, renders_a_map_that_is_not_blank) {
    SITEWALK_REQUIRE_DISPLAY();
    VtkSceneRenderer renderer;
    ASSERT_TRUE(renderer.available()) << renderer.unavailableReason().toStdString();
    OrbitCamera cam;
    const QImage img = renderer.render(*sampleScene(), cam, QSize(320, 240));
    ASSERT_EQ(img.size(), QSize(320, 240));
    img.save(test::artifactPath("vtk_renderer.png"));
    EXPECT_GT(test::distinctColours(img), 20);
}

TEST(VtkSceneRenderer, top_down_view_puts_a_finding_marker_where_the_camera_says) {
    SITEWALK_REQUIRE_DISPLAY();
    VtkSceneRenderer renderer;
    ASSERT_TRUE(renderer.available());
    MapScene scene;
    scene.show_grid = false;
    scene.findings = {{{2, 1, 0}, 5, false}};
    OrbitCamera cam;
    cam.top_down = true;
    cam.ortho_half_height = 4;
    const QImage img = renderer.render(scene, cam, QSize(400, 400)).convertToFormat(QImage::Format_RGB32);
    // World (2, 1) → pixel: x = 200 + 2/4*200 = 300, y = 200 - 1/4*200 = 150.
    const QColor c = img.pixelColor(300, 150);
    const QColor bg = img.pixelColor(5, 5);
    EXPECT_GT(std::abs(c.red() - bg.red()) + std::abs(c.green() - bg.green()), 60)
        << "marker colour " << c.name().toStdString() << " vs background " << bg.name().toStdString();
}

TEST(VtkSceneRenderer, top_down_view_shows_the_selected_frames_camera_cone_where_it_was_taken) {
    SITEWALK_REQUIRE_DISPLAY();
    VtkSceneRenderer renderer;
    ASSERT_TRUE(renderer.available());
    MapScene scene;
    scene.show_grid = false;
    OrbitCamera cam;
    cam.top_down = true;
    cam.ortho_half_height = 4;
    const QImage before = renderer.render(scene, cam, QSize(400, 400)).convertToFormat(QImage::Format_RGB32);
    scene.selected_frame = sitewalk::core::Pose2{2, 1, 0};  // looking east (+x)
    const QImage img = renderer.render(scene, cam, QSize(400, 400)).convertToFormat(QImage::Format_RGB32);
    img.save(test::artifactPath("vtk_selected_frame.png"));
    // The cone opens east of (2, 1): world (2.45, 1) -> pixel (322, 150) is yellow; west of it is not.
    const auto yellow = [](const QColor& c) { return c.red() > 150 && c.green() > 130 && c.blue() < 90; };
    EXPECT_FALSE(yellow(before.pixelColor(322, 150))) << before.pixelColor(322, 150).name().toStdString();
    EXPECT_TRUE(yellow(img.pixelColor(322, 150))) << img.pixelColor(322, 150).name().toStdString();
    EXPECT_FALSE(yellow(img.pixelColor(280, 150))) << img.pixelColor(280, 150).name().toStdString();
}

TEST(VtkView, shows_a_rendered_frame_in_the_widget) {
    SITEWALK_REQUIRE_DISPLAY();
    test::app();
    VtkView view;
    view.resize(480, 360);
    view.setScene(sampleScene());
    view.show();
    ASSERT_TRUE(test::waitFor([&] { return view.framesRendered() > 0; }));
    const QImage shot = view.grab().toImage();
    shot.save(test::artifactPath("vtk_view.png"));
    EXPECT_GT(test::distinctColours(shot), 20);
}

TEST(VtkView, coalesces_many_redraw_requests_into_few_frames) {
    SITEWALK_REQUIRE_DISPLAY();
    test::app();
    VtkView view;
    view.resize(200, 150);
    view.setScene(sampleScene());
    view.show();
    ASSERT_TRUE(test::waitFor([&] { return view.framesRendered() > 0; }));
    const int before = view.framesRendered();
    for (int i = 0; i < 200; ++i) view.requestRender();
    test::waitFor([] { return false; }, 300);
    EXPECT_GE(view.framesRendered(), before + 1);
    EXPECT_LE(view.framesRendered(), before + 20);
}
