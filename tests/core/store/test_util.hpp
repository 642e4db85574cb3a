#pragma once
// Helpers shared by the store tests: temporary folders and small frames.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"

namespace sitewalk::core::test {

class TempDir {
public:
    TempDir() {
        std::string tmpl = (std::filesystem::temp_directory_path() / "sitewalk-test-XXXXXX").string();
        path_ = ::mkdtemp(tmpl.data());
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ec);
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline InspectionInfo sampleInfo() {
    InspectionInfo i;
    i.site = "Test site";
    i.source_kind = core::SourceKind::Simulator;
    i.source = "A";
    i.robot = "Unitree Go2 EDU (simulated)";
    i.inspector = "tester";
    return i;
}

inline std::vector<std::uint8_t> fakeJpeg(int n) {
    std::vector<std::uint8_t> b{0xFF, 0xD8, 0xFF, 0xE0};
    for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(i * 31));
    b.push_back(0xFF);
    b.push_back(0xD9);
    return b;
}

inline FrameRecord sampleFrame(double t) {
    FrameRecord f;
    f.stamp = Timestamp::fromSeconds(t);
    f.width = 64;
    f.height = 48;
    f.pose = toPose3({t, 2.0, 0.1}, 0.3);
    f.source = "sim:A";
    return f;
}

}  // namespace sitewalk::core::test
