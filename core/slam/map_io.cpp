#include "core/slam/map_io.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <locale>
#include <nlohmann/json.hpp>
#include <sstream>

namespace sitewalk::core::slam {

static bool fail(std::string* error, std::string message) {
    if (error) *error = std::move(message);
    return false;
}

bool writeGridPgm(const std::filesystem::path& pgm, const std::filesystem::path& yaml, const OccupancyGrid& grid,
                  std::string* error) {
    std::string image = "P5\n# SiteWalk occupancy grid\n" + std::to_string(grid.width) + " " +
                        std::to_string(grid.height) + "\n255\n";
    const std::size_t header = image.size();
    image.resize(header + static_cast<std::size_t>(std::max(grid.width, 0)) * static_cast<std::size_t>(std::max(grid.height, 0)));
    std::size_t k = header;
    for (int y = grid.height - 1; y >= 0; --y)
        for (int x = 0; x < grid.width; ++x) {
            const std::int8_t v = grid.at(x, y);
            image[k++] = static_cast<char>(v == OccupancyGrid::kUnknown ? 205 : v >= 50 ? 0 : 254);
        }
    std::ofstream out(pgm, std::ios::binary);
    out.write(image.data(), static_cast<std::streamsize>(image.size()));
    if (!out) {
        if (error) *error = "Writing " + pgm.string() + " failed (disk full?).";
        return false;
    }
    std::ostringstream y;
    y.imbue(std::locale::classic());
    y.setf(std::ios::fixed);
    y.precision(6);
    y << "image: " << pgm.filename().string() << "\nresolution: " << grid.resolution << "\norigin: ["
      << grid.origin.x() << ", " << grid.origin.y() << ", 0.000000]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    std::ofstream yout(yaml, std::ios::binary);
    yout << y.str();
    if (!yout) {
        if (error) *error = "Writing " + yaml.string() + " failed (disk full?).";
        return false;
    }
    return true;
}

bool writePcd(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& points, std::string* error) {
    std::ofstream out(path, std::ios::binary);
    if (!out) return fail(error, "Cannot write " + path.string() + ": check that the folder exists and is writable.");
    out << "# .PCD v0.7 - SiteWalk map\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
        << "\nDATA binary\n";
    for (const auto& p : points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
    if (!out) return fail(error, "Writing " + path.string() + " failed (disk full?).");
    return true;
}

bool readPcd(const std::filesystem::path& path, std::vector<Eigen::Vector3f>& points, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(error, "Cannot open the map points " + path.string() + ": is the map folder complete?");
    std::vector<std::string> fields;
    std::vector<int> sizes, counts;
    std::vector<char> types;
    std::size_t n = 0;
    std::string line, data;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string key;
        ls >> key;
        if (key == "FIELDS") for (std::string f; ls >> f;) fields.push_back(f);
        else if (key == "SIZE") for (int s; ls >> s;) sizes.push_back(s);
        else if (key == "TYPE") for (char t; ls >> t;) types.push_back(t);
        else if (key == "COUNT") for (int c; ls >> c;) counts.push_back(c);
        else if (key == "POINTS") ls >> n;
        else if (key == "DATA") {
            ls >> data;
            break;
        }
    }
    if (counts.empty()) counts.assign(fields.size(), 1);
    if (fields.empty() || sizes.size() != fields.size() || types.size() != fields.size() || counts.size() != fields.size())
        return fail(error, path.string() + " is not a PCD file SiteWalk can read (bad header).");
    int xi = -1, yi = -1, zi = -1;
    std::vector<int> offset(fields.size(), 0);
    int stride = 0;
    for (std::size_t f = 0; f < fields.size(); ++f) {
        offset[f] = stride;
        stride += sizes[f] * counts[f];
        if (fields[f] == "x") xi = static_cast<int>(f);
        if (fields[f] == "y") yi = static_cast<int>(f);
        if (fields[f] == "z") zi = static_cast<int>(f);
    }
    if (xi < 0 || yi < 0 || zi < 0) return fail(error, path.string() + " has no x y z fields.");
    for (int i : {xi, yi, zi})
        if (sizes[static_cast<std::size_t>(i)] != 4 || types[static_cast<std::size_t>(i)] != 'F')
            return fail(error, path.string() + ": x y z must be 4-byte floats.");
    points.clear();
    points.reserve(n);
    auto keep = [&](float x, float y, float z) {
        if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) points.emplace_back(x, y, z);
    };
    if (data == "ascii") {
        std::vector<double> vals;
        while (std::getline(in, line) && points.size() < n) {
            std::istringstream ls(line);
            vals.clear();
            for (double v; ls >> v;) vals.push_back(v);
            if (vals.size() < fields.size()) continue;
            keep(static_cast<float>(vals[static_cast<std::size_t>(xi)]), static_cast<float>(vals[static_cast<std::size_t>(yi)]),
                 static_cast<float>(vals[static_cast<std::size_t>(zi)]));
        }
    } else if (data == "binary") {
        std::vector<char> rec(static_cast<std::size_t>(stride));
        for (std::size_t i = 0; i < n && in.read(rec.data(), stride); ++i) {
            float v[3];
            std::memcpy(&v[0], rec.data() + offset[static_cast<std::size_t>(xi)], 4);
            std::memcpy(&v[1], rec.data() + offset[static_cast<std::size_t>(yi)], 4);
            std::memcpy(&v[2], rec.data() + offset[static_cast<std::size_t>(zi)], 4);
            keep(v[0], v[1], v[2]);
        }
    } else {
        return fail(error, path.string() + " uses PCD data '" + data + "'; save it as ascii or binary.");
    }
    return true;
}

static nlohmann::json poseJson(const Pose3& T) {
    const Eigen::Quaterniond q(T.rotation());
    const Eigen::Vector3d t = T.translation();
    return nlohmann::json::array({t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()});
}

static bool jsonPose(const nlohmann::json& j, Pose3& T) {
    if (!j.is_array() || j.size() != 7) return false;
    Eigen::Quaterniond q(j[3].get<double>(), j[4].get<double>(), j[5].get<double>(), j[6].get<double>());
    if (q.norm() < 1e-9) return false;
    T = Pose3::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
    return true;
}

bool writeGraphJson(const std::filesystem::path& path, const SavedGraph& g, std::string* error) {
    nlohmann::json j;
    j["format"] = "sitewalk-pose-graph";
    j["version"] = 1;
    j["lidar_extrinsic"] = poseJson(g.lidar_extrinsic);
    auto& nodes = j["nodes"] = nlohmann::json::array();
    for (std::size_t i = 0; i < g.graph.size(); ++i) {
        nlohmann::json n = {{"id", i}, {"stamp_ns", i < g.stamps.size() ? g.stamps[i].ns : 0},
                            {"pose", poseJson(g.graph.pose(static_cast<int>(i)))}};
        if (i < g.descriptors.size() && !g.descriptors[i].empty()) {
            const ScanContext& d = g.descriptors[i];
            n["scan_context"] = {{"rings", d.cells.rows()}, {"sectors", d.cells.cols()},
                                 {"cells", std::vector<float>(d.cells.data(), d.cells.data() + d.cells.size())}};
        }
        nodes.push_back(std::move(n));
    }
    auto& edges = j["edges"] = nlohmann::json::array();
    for (const auto& e : g.graph.edges()) {
        std::vector<double> info(e.information.data(), e.information.data() + 36);
        edges.push_back({{"from", e.from}, {"to", e.to}, {"loop", e.loop}, {"active", e.active},
                         {"measurement", poseJson(e.measurement)}, {"information", info}});
    }
    std::ofstream out(path);
    if (!out) return fail(error, "Cannot write " + path.string() + ": check that the folder exists and is writable.");
    out << j.dump(1);
    return static_cast<bool>(out) || fail(error, "Writing " + path.string() + " failed (disk full?).");
}

bool readGraphJson(const std::filesystem::path& path, SavedGraph& g, std::string* error) {
    std::ifstream in(path);
    if (!in) return fail(error, "Cannot open the pose graph " + path.string() + ": is the map folder complete?");
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.value("format", "") != "sitewalk-pose-graph")
            return fail(error, path.string() + " is not a SiteWalk pose graph.");
        g.stamps.clear();
        g.descriptors.clear();
        g.graph.clear();
        g.lidar_extrinsic = Pose3::Identity();
        jsonPose(j.at("lidar_extrinsic"), g.lidar_extrinsic);
        for (const auto& n : j.at("nodes")) {
            Pose3 T;
            if (!jsonPose(n.at("pose"), T)) return fail(error, path.string() + " has a malformed node pose.");
            g.graph.addNode(T);
            g.stamps.push_back(Timestamp{n.value("stamp_ns", std::int64_t{0})});
            ScanContext d;
            if (n.contains("scan_context")) {
                const auto& sc = n.at("scan_context");
                const int rings = sc.at("rings").get<int>(), sectors = sc.at("sectors").get<int>();
                const auto cells = sc.at("cells").get<std::vector<float>>();
                if (rings <= 0 || sectors <= 0 || cells.size() != static_cast<std::size_t>(rings) * static_cast<std::size_t>(sectors))
                    return fail(error, path.string() + " has a malformed place descriptor.");
                d.cells = Eigen::Map<const Eigen::MatrixXf>(cells.data(), rings, sectors);
                d.ring_key = d.cells.rowwise().mean();
            }
            g.descriptors.push_back(std::move(d));
        }
        for (const auto& e : j.at("edges")) {
            PoseGraphEdge edge;
            edge.from = e.at("from").get<int>();
            edge.to = e.at("to").get<int>();
            edge.loop = e.value("loop", false);
            edge.active = e.value("active", true);
            const auto info = e.at("information").get<std::vector<double>>();
            if (info.size() != 36 || !jsonPose(e.at("measurement"), edge.measurement) || edge.from < 0 || edge.to < 0 ||
                edge.from >= static_cast<int>(g.graph.size()) || edge.to >= static_cast<int>(g.graph.size()))
                return fail(error, path.string() + " has a malformed edge.");
            edge.information = Eigen::Map<const Matrix6d>(info.data());
            g.graph.addEdge(edge);
        }
    } catch (const std::exception& e) {
        return fail(error, path.string() + " is damaged (" + e.what() + "); map this site again.");
    }
    return true;
}

}  // namespace sitewalk::core::slam
