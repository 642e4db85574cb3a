#pragma once
// A small inspection built directly with the store, for the review and export tests:
// frames with real JPEGs and poses, the simulator's truth (all frames but 4), captions,
// rules, assessments, a report, findings.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/store/inspection_store.hpp"

namespace sitewalk::core::review::test {

// A fresh, empty folder under the system temp dir, removed with the object.
class TempDir {
public:
    explicit TempDir(const std::string& name);
    ~TempDir();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

private:
    std::filesystem::path path_;
};

std::vector<std::uint8_t> makeJpeg(int width, int height, int seed);

struct Sample {
    std::unique_ptr<InspectionStore> store;
    std::vector<Id> frames;     // 6 frames
    std::vector<Id> findings;   // 3 findings: ladder (frames 1-2), ppe (frame 3), housekeeping (frame 5)
    Id report = 0;
};

// Builds the sample inspection in `dir`. `caption_extra` is appended to frame 1's caption.
Sample makeSample(const std::filesystem::path& dir, const std::string& caption_extra = "");

// The sample as a finished walk of scene A would leave it, for the report tests: B3's boxes
// on the unsafe frames, a site policy cited beside the OSHA clauses, the findings placed on
// the map with the inspector's notes, a report text with its summary, and SLAM's floor grid
// (maps/map.pgm + map.yaml) with walls around the walk and one inside it. `with_grid`
// false leaves the grid out.
Sample makeReportSample(const std::filesystem::path& dir, bool with_grid = true);
// The walls of makeReportSample's grid: the map-frame box of its inside wall.
inline constexpr double kInnerWallX0 = 9.0, kInnerWallX1 = 9.6, kInnerWallY0 = -4.0, kInnerWallY1 = 1.0;
inline constexpr const char* kReportSummary =
    "The walk found a ladder too short for its landing, a worker without a hard hat and scrap in the walkway.";

std::string readFile(const std::filesystem::path& p);

}  // namespace sitewalk::core::review::test
