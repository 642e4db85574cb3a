// `sitewalk-cli mission --nav` as a user runs it: the JSON says honestly how the walk ended.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "core/nav/mission_json.hpp"
#include "robot/sim/camera_renderer.hpp"

namespace fs = std::filesystem;

TEST(NavCli, an_unreachable_goal_ends_the_mission_as_failed_with_the_reason_in_the_json) {
    if (auto why = sitewalk::robot::sim::CameraRenderer::displayProblem()) FAIL() << *why;
    const fs::path bin_dir = SITEWALK_BINARY_DIR;  // the build tree this test was built in
    const fs::path cli = fs::path(bin_dir) / "app/cli/sitewalk-cli";
    ASSERT_TRUE(fs::exists(cli)) << cli << " is not built: build the sitewalk-cli target first";
    const fs::path dir = fs::temp_directory_path() / ("sitewalk_nav_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path out = dir / "out.json", saved = dir / "goal.json";
    // Beyond scene A's east wall: the planner finds no way, recovery cannot help.
    const std::string cmd = "\"" + cli.string() + "\" mission --scene A --no-ai --nav --goal 20.6,7.0,90 --fps 0.2 " +
                            "--max-seconds 60 --json --save-mission \"" + saved.string() + "\" --out \"" +
                            (dir / "inspection").string() + "\" > \"" + out.string() + "\" 2> \"" +
                            (dir / "err.txt").string() + "\"";
    const int rc = std::system(cmd.c_str());
    EXPECT_NE(rc, 0);  // a failed walk is a failed command
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << text.str();
    EXPECT_FALSE(j["route_completed"].get<bool>());
    EXPECT_EQ(j["end"], "navigation_failed");
    EXPECT_NE(j["failure"].get<std::string>().find("waypoint 1 unreachable"), std::string::npos) << j["failure"];
    ASSERT_EQ(j["waypoints"].size(), 1u);
    EXPECT_FALSE(j["waypoints"][0]["reached"].get<bool>());
    EXPECT_EQ(j["waypoints_reached"], 0);
    EXPECT_LT(j["sim_seconds"].get<double>(), 15.0);  // fails within 10 s of walking
    EXPECT_EQ(j["navigation"]["localization"], "ground_truth");
    // The mission that ran was saved and loads back as the same goal.
    const sitewalk::core::nav::Mission m = sitewalk::core::nav::loadMission(saved);
    ASSERT_EQ(m.waypoints.size(), 1u);
    EXPECT_DOUBLE_EQ(m.waypoints[0].pose.x, 20.6);
    EXPECT_TRUE(m.waypoints[0].use_yaw);
    fs::remove_all(dir);
}
