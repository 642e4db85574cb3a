#pragma once
// Loading scene files (resources/scenes/*.json, format described in SCENES.md).
// Every problem throws SceneError naming the file, the field and what is wrong.
#include <filesystem>
#include <string>

#include "robot/sim/scene.hpp"

namespace sitewalk::robot::sim {

constexpr int kSceneFormatVersion = 1;

Scene loadScene(const std::filesystem::path& file);
// Parses scene text; `file` only names the source in errors and anchors mesh paths.
Scene parseScene(const std::string& json_text, const std::filesystem::path& file);
// "A", "B", "C", "corridor" or a path to a .json file.
Scene loadSceneByName(const std::string& name_or_path);
// The scene files shipped in resources/scenes (ids, sorted).
std::vector<std::string> shippedScenes();

}  // namespace sitewalk::robot::sim
