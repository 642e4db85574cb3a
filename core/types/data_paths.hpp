#pragma once
// Where SiteWalk's read-only data lives (resources/, regulations/, translations/):
// $SITEWALK_DATA_DIR, else <exe>/../share/sitewalk when installed, else the source tree.
#include <filesystem>

namespace sitewalk::core {

std::filesystem::path dataDir();
// dataDir() / relative, e.g. dataPath("resources/scenes/A.json").
std::filesystem::path dataPath(const std::filesystem::path& relative);

}  // namespace sitewalk::core
