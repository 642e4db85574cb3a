#pragma once
// Small hand-made scenes for the simulator's tests.
#include <string>

namespace sitewalk::robot::sim::test {

// A 10 m x 10 m walled room (walls 3 m high, inner faces at x, y = 0.1 and 9.9) with the
// robot at its centre facing +x. `objects` is spliced into the objects list.
inline std::string roomScene(const std::string& extra_objects = "", const std::string& hazards = "") {
    return R"({
  "format_version": 1, "id": "room", "name": "test room",
  "extent": {"min": [0, 0], "max": [10, 10]},
  "hazards": [)" + hazards + R"(],
  "objects": [
    {"id": "w_s", "kind": "wall", "from": [0, 0], "to": [10, 0], "height": 3, "thickness": 0.2},
    {"id": "w_e", "kind": "wall", "from": [10, 0], "to": [10, 10], "height": 3, "thickness": 0.2},
    {"id": "w_n", "kind": "wall", "from": [10, 10], "to": [0, 10], "height": 3, "thickness": 0.2},
    {"id": "w_w", "kind": "wall", "from": [0, 10], "to": [0, 0], "height": 3, "thickness": 0.2})" +
           (extra_objects.empty() ? "" : ",\n" + extra_objects) + R"(
  ],
  "robot": {"start": {"x": 5, "y": 5, "yaw_deg": 0}},
  "route": {"waypoints": [{"x": 7, "y": 5}]}
})";
}

}  // namespace sitewalk::robot::sim::test
