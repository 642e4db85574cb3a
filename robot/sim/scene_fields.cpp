#include "robot/sim/scene_fields.hpp"

#include <cmath>
#include <sstream>

namespace sitewalk::robot::sim {

namespace {
std::string show(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}
}  // namespace

void Fields::fail(const std::string& key, const std::string& problem) const {
    throw SceneError(file_, key.empty() ? path_ : field(key), problem);
}

Fields Fields::child(const char* key) const {
    if (!has(key)) fail(key, "missing (required object)");
    if (!j_.at(key).is_object()) fail(key, "must be an object {...}");
    return Fields(j_.at(key), file_, field(key));
}

std::vector<Fields> Fields::array(const char* key, bool required) const {
    std::vector<Fields> out;
    if (!has(key)) {
        if (required) fail(key, "missing (required list)");
        return out;
    }
    const auto& a = j_.at(key);
    if (!a.is_array()) fail(key, "must be a list [...]");
    for (std::size_t i = 0; i < a.size(); ++i) {
        std::string p = field(key) + "[" + std::to_string(i) + "]";
        if (a[i].is_object() && a[i].contains("id") && a[i]["id"].is_string())
            p += " (" + a[i]["id"].get<std::string>() + ")";
        out.emplace_back(a[i], file_, p);
    }
    return out;
}

double Fields::number(const char* key, double lo, double hi) const {
    if (!has(key)) fail(key, "missing (required number)");
    const auto& v = j_.at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi)
        fail(key, "must be between " + show(lo) + " and " + show(hi) + ", got " + show(d));
    return d;
}

double Fields::number(const char* key, double fallback, double lo, double hi) const {
    return has(key) ? number(key, lo, hi) : fallback;
}

int Fields::integer(const char* key, int fallback, int lo, int hi) const {
    if (!has(key)) return fallback;
    const auto& v = j_.at(key);
    if (!v.is_number_integer()) fail(key, "must be a whole number");
    const long long n = v.get<long long>();
    if (n < lo || n > hi) fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                                        ", got " + std::to_string(n));
    return static_cast<int>(n);
}

bool Fields::boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!j_.at(key).is_boolean()) fail(key, "must be true or false");
    return j_.at(key).get<bool>();
}

std::string Fields::string(const char* key) const {
    if (!has(key)) fail(key, "missing (required text)");
    if (!j_.at(key).is_string()) fail(key, "must be a text string");
    std::string s = j_.at(key).get<std::string>();
    if (s.empty()) fail(key, "must not be empty");
    return s;
}

std::string Fields::string(const char* key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

std::vector<std::string> Fields::strings(const char* key) const {
    std::vector<std::string> out;
    if (!has(key)) return out;
    const auto& a = j_.at(key);
    if (!a.is_array()) fail(key, "must be a list of text strings");
    for (const auto& e : a) {
        if (!e.is_string()) fail(key, "must be a list of text strings");
        out.push_back(e.get<std::string>());
    }
    return out;
}

Eigen::Vector3d Fields::point(const char* key, double z, double limit) const {
    if (!has(key)) fail(key, "missing (required [x, y] or [x, y, z] in metres)");
    return point(key, Eigen::Vector3d(0, 0, z), limit);
}

Eigen::Vector3d Fields::point(const char* key, const Eigen::Vector3d& fallback, double limit) const {
    if (!has(key)) return fallback;
    const auto& a = j_.at(key);
    if (!a.is_array() || a.size() < 2 || a.size() > 3)
        fail(key, "must be [x, y] or [x, y, z] in metres");
    Eigen::Vector3d p = fallback;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number()) fail(key, "must hold numbers");
        p[long(i)] = a[i].get<double>();
        if (!std::isfinite(p[long(i)]) || std::abs(p[long(i)]) > limit)
            fail(key, "coordinate " + show(p[long(i)]) + " is outside the site (|v| <= " + show(limit) + " m)");
    }
    return p;
}

Eigen::Vector3d Fields::size3(const char* key, double lo, double hi) const {
    if (!has(key)) fail(key, "missing (required [sx, sy, sz] in metres)");
    const auto& a = j_.at(key);
    if (!a.is_array() || a.size() != 3) fail(key, "must be [sx, sy, sz] in metres");
    Eigen::Vector3d s;
    for (int i = 0; i < 3; ++i) {
        if (!a[std::size_t(i)].is_number()) fail(key, "must hold numbers");
        s[i] = a[std::size_t(i)].get<double>();
        if (!std::isfinite(s[i]) || s[i] < lo || s[i] > hi)
            fail(key, "each size must be between " + show(lo) + " and " + show(hi) + " m, got " + show(s[i]));
    }
    return s;
}

Eigen::Vector2d Fields::size2(const char* key, double lo, double hi) const {
    if (!has(key)) fail(key, "missing (required [sx, sy] in metres)");
    const auto& a = j_.at(key);
    if (!a.is_array() || a.size() != 2) fail(key, "must be [sx, sy] in metres");
    Eigen::Vector2d s;
    for (int i = 0; i < 2; ++i) {
        if (!a[std::size_t(i)].is_number()) fail(key, "must hold numbers");
        s[i] = a[std::size_t(i)].get<double>();
        if (!std::isfinite(s[i]) || s[i] < lo || s[i] > hi)
            fail(key, "each size must be between " + show(lo) + " and " + show(hi) + " m, got " + show(s[i]));
    }
    return s;
}

Eigen::Vector3f Fields::color(const char* key, const Eigen::Vector3f& fallback) const {
    if (!has(key)) return fallback;
    const auto& a = j_.at(key);
    if (!a.is_array() || a.size() != 3) fail(key, "must be [r, g, b] with each 0..1");
    Eigen::Vector3f c;
    for (int i = 0; i < 3; ++i) {
        if (!a[std::size_t(i)].is_number()) fail(key, "must be [r, g, b] with each 0..1");
        c[i] = a[std::size_t(i)].get<float>();
        if (!(c[i] >= 0.f && c[i] <= 1.f)) fail(key, "must be [r, g, b] with each 0..1");
    }
    return c;
}

std::vector<Eigen::Vector2d> Fields::polyline(const char* key, std::size_t min_points) const {
    if (!has(key)) fail(key, "missing (required list of [x, y] points)");
    const auto& a = j_.at(key);
    if (!a.is_array() || a.size() < min_points)
        fail(key, "must be a list of at least " + std::to_string(min_points) + " [x, y] points");
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : a) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            fail(key, "every point must be [x, y] in metres");
        const Eigen::Vector2d q(p[0].get<double>(), p[1].get<double>());
        if (!q.allFinite() || q.cwiseAbs().maxCoeff() > 200) fail(key, "point outside the site (|v| <= 200 m)");
        out.push_back(q);
    }
    return out;
}

}  // namespace sitewalk::robot::sim
