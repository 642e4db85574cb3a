// libFuzzer target for the JSON import: any bytes as the text of an export file. The import
// either restores an inspection or throws ImportError / StoreError with a message; it must
// never crash, hang, or write outside the folder it is given.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "core/review/json_import.hpp"
#include "core/store/store_error.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One folder per process (libFuzzer may run several); emptied after every input.
    static const fs::path root = fs::temp_directory_path() / ("sitewalk-import-fuzz-" + std::to_string(getpid()));
    fs::create_directories(root);
    const fs::path dir = root / "inspection";
    try {
        auto store = sitewalk::core::review::importJson(std::string(reinterpret_cast<const char*>(data), size), dir);
    } catch (const sitewalk::core::review::ImportError&) {
    } catch (const sitewalk::core::StoreError&) {
    }
    std::error_code ec;
    fs::remove_all(root, ec);
    fs::create_directories(root, ec);
    return 0;
}
