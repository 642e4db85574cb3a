#pragma once
// Reading one JSON object of a scene file with checks: every getter names the file and the
// field in its SceneError. Internal to the scene loader and the object builders.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "robot/sim/scene_error.hpp"

namespace sitewalk::robot::sim {

class Fields {
public:
    Fields(const nlohmann::json& j, std::string file, std::string path)
        : j_(j), file_(std::move(file)), path_(std::move(path)) {}

    bool has(const char* key) const { return j_.is_object() && j_.contains(key); }
    [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
    std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    const std::string& file() const { return file_; }
    const std::string& path() const { return path_; }
    const nlohmann::json& json() const { return j_; }
    Fields child(const char* key) const;                   // required object
    std::vector<Fields> array(const char* key, bool required = true) const;

    // Numbers must lie in [lo, hi] (sizes: no zero, no absurd values).
    double number(const char* key, double lo, double hi) const;                  // required
    double number(const char* key, double fallback, double lo, double hi) const;  // optional
    int integer(const char* key, int fallback, int lo, int hi) const;
    bool boolean(const char* key, bool fallback) const;
    std::string string(const char* key) const;                                    // required
    std::string string(const char* key, const std::string& fallback) const;
    std::vector<std::string> strings(const char* key) const;                      // optional
    // [x, y] or [x, y, z] (z defaults to `z`), each within +-limit.
    Eigen::Vector3d point(const char* key, double z = 0, double limit = 200) const;
    Eigen::Vector3d point(const char* key, const Eigen::Vector3d& fallback, double limit) const;
    // [sx, sy, sz] with each in [lo, hi].
    Eigen::Vector3d size3(const char* key, double lo, double hi) const;
    // [sx, sy] with each in [lo, hi].
    Eigen::Vector2d size2(const char* key, double lo, double hi) const;
    Eigen::Vector3f color(const char* key, const Eigen::Vector3f& fallback) const;
    std::vector<Eigen::Vector2d> polyline(const char* key, std::size_t min_points) const;

private:
    const nlohmann::json& j_;
    std::string file_, path_;
};

}  // namespace sitewalk::robot::sim
