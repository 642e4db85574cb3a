#include "core/types/data_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace sitewalk::core {

namespace fs = std::filesystem;

static bool looksLikeDataDir(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p / "resources", ec) && fs::is_directory(p / "regulations", ec);
}

fs::path dataDir() {
    if (const char* env = std::getenv("SITEWALK_DATA_DIR"); env && *env) return fs::path(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share" / "sitewalk";
        if (looksLikeDataDir(installed)) return installed;
    }
#ifdef SITEWALK_SOURCE_DIR
    if (looksLikeDataDir(SITEWALK_SOURCE_DIR)) return fs::path(SITEWALK_SOURCE_DIR);
#endif
    return fs::current_path(ec);
}

fs::path dataPath(const fs::path& relative) { return dataDir() / relative; }

}  // namespace sitewalk::core
