// libFuzzer target for the scene loader: any bytes as the text of a scene file. Loading
// either gives a scene within the loader's limits or throws SceneError naming what is wrong;
// it must never crash or hang.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "robot/sim/scene_error.hpp"
#include "robot/sim/scene_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A file name in an empty folder: mesh paths in the scene resolve against it.
    static const std::filesystem::path file = std::filesystem::temp_directory_path() / "sitewalk-scene-fuzz" / "scene.json";
    try {
        const auto scene = sitewalk::robot::sim::parseScene(std::string(reinterpret_cast<const char*>(data), size), file);
        (void)scene;
    } catch (const sitewalk::robot::sim::SceneError&) {
    }
    return 0;
}
