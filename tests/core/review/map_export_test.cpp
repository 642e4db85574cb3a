// The maps for survey, BIM and robotics tools (issue 26, part 2), read back by readers that
// are not ours: LAS 1.4 parsed here from the ASPRS layout, PLY and PCD by PCL, the ROS map's
// YAML keys as Nav2's map_server reads them, the PNG by OpenCV with its world file.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <random>
#include <sstream>

#include "core/review/exporter.hpp"
#include "core/review/floor_grid.hpp"
#include "core/review/map_export.hpp"
#include "core/review/record_json.hpp"
#include "core/slam/las_writer.hpp"
#include "core/slam/map_io.hpp"
#include "review_fixture.hpp"

using namespace sitewalk::core;
using namespace sitewalk::core::review;
using namespace sitewalk::core::review::test;
namespace fs = std::filesystem;

namespace {

struct Bounds {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    void add(const Eigen::Vector3d& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
};

// The sample inspection with a LiDAR map and a floor plan with free, occupied and unknown cells.
struct Mapped {
    TempDir dir{"maps"};
    std::vector<Eigen::Vector3f> points;
    slam::OccupancyGrid grid;
    Bounds bounds;
    Mapped() {
        auto sample = makeReportSample(dir.path(), /*with_grid=*/false);
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> x(-3.25f, 14.5f), y(-6.0f, 5.75f), z(-0.2f, 2.8f);
        for (int i = 0; i < 5000; ++i) {
            points.emplace_back(x(rng), y(rng), z(rng));
            bounds.add(points.back().cast<double>());
        }
        std::string error;
        fs::create_directories(dir.path() / "maps");
        EXPECT_TRUE(slam::writePcd(dir.path() / "maps" / "map.pcd", points, &error)) << error;
        grid = slam::OccupancyGrid::covering({-3.2, -6.1}, {14.4, 5.8}, 0.05);
        for (int cy = 0; cy < grid.height; ++cy)
            for (int cx = 0; cx < grid.width; ++cx)
                grid.set(cx, cy, cx < 5 || cy < 5 ? slam::OccupancyGrid::kOccupied
                                  : cx > grid.width - 20            ? slam::OccupancyGrid::kUnknown
                                                                     : slam::OccupancyGrid::kFree);
        EXPECT_TRUE(slam::writeGridPgm(dir.path() / "maps" / "map.pgm", dir.path() / "maps" / "map.yaml", grid, &error)) << error;
        sample.store->addMapFile({0, MapFileKind::PointsPcd, "maps/map.pcd", Timestamp::fromSeconds(1.7e9 + 150)});
        sample.store->addMapFile({0, MapFileKind::GridPgm, "maps/map.pgm", Timestamp::fromSeconds(1.7e9 + 150)});
    }
};

template <class T>
T at(const std::string& s, std::size_t offset) {
    T v;
    std::memcpy(&v, s.data() + offset, sizeof v);
    return v;
}

template <class Cloud>
void expectSameCloud(const Cloud& cloud, const Mapped& m) {
    ASSERT_EQ(cloud.size(), m.points.size());
    Bounds b;
    for (const auto& p : cloud) b.add(Eigen::Vector3d(p.x, p.y, p.z));
    EXPECT_EQ(b.lo, m.bounds.lo);
    EXPECT_EQ(b.hi, m.bounds.hi);
}

}  // namespace

TEST(MapExport, las_1_4_header_points_and_bounds_read_back_to_the_millimetre) {
    Mapped m;
    const fs::path out = m.dir / "site.las";
    EXPECT_EQ(exportMap(m.dir.path(), MapFormat::Las, out), std::vector<fs::path>{out});
    const std::string las = readFile(out);
    ASSERT_GE(las.size(), 375u);
    EXPECT_EQ(las.substr(0, 4), "LASF");
    EXPECT_EQ(las[24], 1);
    EXPECT_EQ(las[25], 4);
    EXPECT_EQ(at<std::uint16_t>(las, 94), 375);          // header size
    const auto data_offset = at<std::uint32_t>(las, 96);
    EXPECT_EQ(at<std::uint32_t>(las, 100), 0u);          // no VLRs
    EXPECT_EQ(static_cast<int>(las[104]), 6);             // point format 6
    const auto record = at<std::uint16_t>(las, 105);
    EXPECT_EQ(record, 30);
    EXPECT_EQ(at<std::uint32_t>(las, 107), 0u);          // legacy count: 0 for format 6
    const auto count = at<std::uint64_t>(las, 247);
    EXPECT_EQ(count, m.points.size());
    EXPECT_EQ(at<std::uint64_t>(las, 255), m.points.size());  // all first returns
    EXPECT_EQ(at<std::uint16_t>(las, 92), 2023);             // created 2023-11-14 (the map file's time)
    ASSERT_EQ(las.size(), data_offset + count * record);
    Eigen::Vector3d scale, offset, hi, lo;
    for (int a = 0; a < 3; ++a) {
        scale[a] = at<double>(las, 131 + 8 * a);
        offset[a] = at<double>(las, 155 + 8 * a);
        hi[a] = at<double>(las, 179 + 16 * a);
        lo[a] = at<double>(las, 187 + 16 * a);
    }
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(lo[a], m.bounds.lo[a], 0.0005) << a;
        EXPECT_NEAR(hi[a], m.bounds.hi[a], 0.0005) << a;
    }
    Bounds b;
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t r = data_offset + i * record;
        const Eigen::Vector3d p(at<std::int32_t>(las, r) * scale.x() + offset.x(),
                                at<std::int32_t>(las, r + 4) * scale.y() + offset.y(),
                                at<std::int32_t>(las, r + 8) * scale.z() + offset.z());
        EXPECT_LT((p - m.points[i].cast<double>()).cwiseAbs().maxCoeff(), 0.0005 + 1e-9) << i;
        EXPECT_EQ(static_cast<unsigned char>(las[r + 14]), 0x11) << "return 1 of 1";
        b.add(p);
    }
    EXPECT_EQ(b.lo, lo) << "the header's bounds are those of the stored points";
    EXPECT_EQ(b.hi, hi);
}

TEST(MapExport, las_with_colours_is_point_format_7) {
    const std::vector<Eigen::Vector3f> pts = {{1, 2, 3}, {-1, 0.5f, 2}};
    const std::string las = slam::lasBytes(pts, {}, {100, 200}, {{{65535, 0, 0}}, {{0, 32768, 65535}}});
    EXPECT_EQ(static_cast<int>(las[104]), 7);
    EXPECT_EQ(at<std::uint16_t>(las, 105), 36);
    ASSERT_EQ(las.size(), 375u + 2 * 36);
    EXPECT_EQ(at<std::uint16_t>(las, 375 + 12), 100);          // intensity
    EXPECT_EQ(at<std::uint16_t>(las, 375 + 36 + 30 + 2), 32768);  // green of the second point
}

TEST(MapExport, ply_and_pcd_read_back_by_pcl_with_the_same_points_and_bounds) {
    Mapped m;
    const fs::path ply = m.dir / "site.ply", pcd = m.dir / "site.pcd";
    exportMap(m.dir.path(), MapFormat::Ply, ply);
    exportMap(m.dir.path(), MapFormat::Pcd, pcd);
    pcl::PointCloud<pcl::PointXYZ> a, b;
    ASSERT_EQ(pcl::io::loadPLYFile(ply.string(), a), 0);
    ASSERT_EQ(pcl::io::loadPCDFile(pcd.string(), b), 0);
    expectSameCloud(a, m);
    expectSameCloud(b, m);
    EXPECT_EQ(readFile(ply).substr(0, 3), "ply");
    EXPECT_FALSE(fs::exists(ply.string() + ".partial"));
}

TEST(MapIo, pcd_from_other_tools_ascii_and_with_extra_fields_reads_through_pcl) {
    TempDir dir("pcd-ascii");
    fs::create_directories(dir.path());
    std::ofstream(dir / "a.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                                    "COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                                    "1 2 3 9\nnan nan nan 0\n-4.5 0.25 7 1\n";
    std::vector<Eigen::Vector3f> pts;
    std::string error;
    ASSERT_TRUE(slam::readPcd(dir / "a.pcd", pts, &error)) << error;
    ASSERT_EQ(pts.size(), 2u) << "the non-finite point is dropped";
    EXPECT_EQ(pts[1], Eigen::Vector3f(-4.5f, 0.25f, 7));
    std::ofstream(dir / "b.pcd") << "not a point cloud\n";
    EXPECT_FALSE(slam::readPcd(dir / "b.pcd", pts, &error));
    EXPECT_NE(error.find("not a PCD file"), std::string::npos) << error;
    // Headers that lie (PCL alone crashed on such files): too few bytes, counts that disagree.
    std::ofstream(dir / "short.pcd", std::ios::binary) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                                           "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n0123456789ab";
    EXPECT_FALSE(slam::readPcd(dir / "short.pcd", pts, &error));
    std::ofstream(dir / "odd.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
    EXPECT_FALSE(slam::readPcd(dir / "odd.pcd", pts, &error));
    std::ofstream(dir / "zip.pcd", std::ios::binary) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                                         "WIDTH 10\nHEIGHT 1\nPOINTS 10\nDATA binary_compressed\n\xff\xff\xff\x7f\x78\0\0\0abc";
    EXPECT_FALSE(slam::readPcd(dir / "zip.pcd", pts, &error));
    // PCL's own compressed PCD reads (the hand-written reader before could not).
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.push_back({1.5f, -2, 3});
    cloud.push_back({0, 0.125f, -9});
    ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((dir / "lzf.pcd").string(), cloud), 0);
    ASSERT_TRUE(slam::readPcd(dir / "lzf.pcd", pts, &error)) << error;
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_EQ(pts[1], Eigen::Vector3f(0, 0.125f, -9));
    ASSERT_TRUE(slam::writePly(dir / "c.ply", {{1, 2, 3}, {4, 5, 6}}, &error)) << error;
    ASSERT_TRUE(slam::readPly(dir / "c.ply", pts, &error)) << error;
    EXPECT_EQ(pts.size(), 2u);
    EXPECT_EQ(pts[1], Eigen::Vector3f(4, 5, 6));
}

TEST(MapExport, the_ros_map_has_nav2_keys_resolution_origin_and_the_same_cells) {
    Mapped m;
    const fs::path yaml = m.dir / "site.yaml", pgm = m.dir / "site.pgm";
    EXPECT_EQ(exportMap(m.dir.path(), MapFormat::RosMap, yaml), (std::vector<fs::path>{yaml, pgm}));
    const std::string text = readFile(yaml);
    std::map<std::string, std::string> keys;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
        if (const auto colon = line.find(':'); colon != std::string::npos) keys[line.substr(0, colon)] = line.substr(colon + 2);
    for (const char* key : {"image", "mode", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"})
        EXPECT_EQ(keys.count(key), 1u) << key << " missing in\n" << text;
    EXPECT_EQ(keys["image"], "site.pgm");
    EXPECT_EQ(keys["mode"], "trinary");
    EXPECT_DOUBLE_EQ(std::stod(keys["resolution"]), 0.05);
    double ox = 0, oy = 0, yaw = 1;
    ASSERT_EQ(std::sscanf(keys["origin"].c_str(), "[%lf, %lf, %lf]", &ox, &oy, &yaw), 3) << keys["origin"];
    EXPECT_NEAR(ox, m.grid.origin.x(), 1e-6);
    EXPECT_NEAR(oy, m.grid.origin.y(), 1e-6);
    EXPECT_EQ(yaw, 0.0);
    // The PGM, as map_server reads it: the same free, occupied and unknown cells.
    const std::string image = readFile(pgm);
    std::istringstream header(image);
    std::string magic;
    int w = 0, h = 0, maxval = 0;
    header >> magic;
    header.ignore(1);
    if (header.peek() == '#') header.ignore(1 << 20, '\n');
    header >> w >> h >> maxval;
    EXPECT_EQ(magic, "P5");
    ASSERT_EQ(w, m.grid.width);
    ASSERT_EQ(h, m.grid.height);
    const char* px = image.data() + image.size() - static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    const double occupied_thresh = std::stod(keys["occupied_thresh"]), free_thresh = std::stod(keys["free_thresh"]);
    int mismatches = 0;
    for (int row = 0; row < h; ++row)
        for (int x = 0; x < w; ++x) {
            const double occ = (255.0 - static_cast<unsigned char>(px[row * w + x])) / 255.0;  // negate: 0
            const std::int8_t want = m.grid.at(x, h - 1 - row);
            const std::int8_t got = occ > occupied_thresh ? slam::OccupancyGrid::kOccupied
                                    : occ < free_thresh   ? slam::OccupancyGrid::kFree
                                                          : slam::OccupancyGrid::kUnknown;
            mismatches += got != want;
        }
    EXPECT_EQ(mismatches, 0);
    // Naming the .pgm gives the same pair.
    const fs::path other = m.dir / "other.pgm";
    EXPECT_EQ(exportMap(m.dir.path(), MapFormat::RosMap, other), (std::vector<fs::path>{m.dir / "other.yaml", other}));
}

TEST(MapExport, the_floor_plan_png_and_its_world_file_place_the_pixels_on_the_map) {
    Mapped m;
    const fs::path png = m.dir / "plan.png";
    EXPECT_EQ(exportMap(m.dir.path(), MapFormat::Png, png), (std::vector<fs::path>{png, m.dir / "plan.pgw"}));
    const cv::Mat img = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.type(), CV_8UC1);
    ASSERT_EQ(img.cols, m.grid.width);
    ASSERT_EQ(img.rows, m.grid.height);
    EXPECT_EQ(img.at<std::uint8_t>(img.rows - 1, 0), 0) << "the lower-left cell is a wall";
    EXPECT_EQ(img.at<std::uint8_t>(img.rows / 2, img.cols / 2), 254) << "free";
    EXPECT_EQ(img.at<std::uint8_t>(img.rows / 2, img.cols - 1), 205) << "unknown";
    std::istringstream w(readFile(m.dir / "plan.pgw"));
    double a = 0, d = 1, b = 1, e = 0, c = 0, f = 0;
    w >> a >> d >> b >> e >> c >> f;
    EXPECT_DOUBLE_EQ(a, 0.05);
    EXPECT_EQ(d, 0.0);
    EXPECT_EQ(b, 0.0);
    EXPECT_DOUBLE_EQ(e, -0.05);
    // The world position of pixel (col, row) is (c + col * a, f + row * e): the cell centres.
    const Eigen::Vector2d lower_left = m.grid.cellCenter(0, 0);
    EXPECT_NEAR(c, lower_left.x(), 1e-9);
    EXPECT_NEAR(f + (img.rows - 1) * e, lower_left.y(), 1e-9);
}

TEST(MapExport, an_inspection_without_maps_says_what_is_missing) {
    TempDir dir("no-maps");
    { auto s = makeSample(dir.path()); }
    try {
        exportMap(dir.path(), MapFormat::Las, dir / "x.las");
        ADD_FAILURE() << "no throw";
    } catch (const ExportError& e) {
        EXPECT_NE(std::string(e.what()).find("no saved LiDAR map"), std::string::npos) << e.what();
    }
    try {
        exportMap(dir.path(), MapFormat::RosMap, dir / "x.yaml");
        ADD_FAILURE() << "no throw";
    } catch (const ExportError& e) {
        EXPECT_NE(std::string(e.what()).find("no saved floor plan"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "x.las"));
    EXPECT_EQ(parseMapFormat("yaml"), MapFormat::RosMap);
    EXPECT_EQ(parseMapFormat("pdf"), std::nullopt);
    EXPECT_EQ(parseExportFormat("mcap"), ExportFormat::Mcap);
    EXPECT_STREQ(formatExtension(ExportFormat::Mcap), ".mcap");
}

// LAS colours from the camera (issue 26, part 2): a frame looking along +x whose image is red
// on its left half and blue on its right, one looking back along -x that is all green. The
// points in front take the half they project into, the point behind the green, a point off to
// the side that neither camera sees none; then the file is point format 7.
TEST(MapExport, las_points_take_their_colour_from_the_frames_that_see_them) {
    TempDir dir{"las-rgb"};
    CameraModel camera;
    camera.width = 160;
    camera.height = 120;
    camera.hfov_deg = 100;
    InspectionInfo info;
    info.site = "colours";
    info.started_at = Timestamp::fromSeconds(1.7e9);
    info.settings_json = nlohmann::json{{"camera", nlohmann::json::parse(toJson(camera).dump())}}.dump();
    auto store = InspectionStore::create(dir.path(), info);
    auto jpeg = [](const cv::Mat& img) {
        std::vector<std::uint8_t> out;
        cv::imencode(".jpg", img, out, {cv::IMWRITE_JPEG_QUALITY, 95});
        return out;
    };
    cv::Mat front(120, 160, CV_8UC3, cv::Scalar(255, 0, 0));  // BGR: blue
    front(cv::Rect(0, 0, 80, 120)).setTo(cv::Scalar(0, 0, 255));  // the left half red
    const cv::Mat back(120, 160, CV_8UC3, cv::Scalar(0, 255, 0));
    for (int i = 0; i < 2; ++i) {
        FrameRecord f;
        f.index = i;
        f.stamp = Timestamp::fromSeconds(1.7e9 + i);
        f.width = 160;
        f.height = 120;
        Pose3 p = Pose3::Identity();
        if (i == 1) p.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        f.pose = p;
        store->addFrame(f, jpeg(i == 0 ? front : back));
    }
    // Left of the camera is +y (core/types/camera_model.hpp).
    const std::vector<Eigen::Vector3f> points = {{3, 0.5f, 0}, {3, -0.5f, 0.2f}, {-3, 0.3f, 0}, {0, 5, 0}};
    std::string error;
    fs::create_directories(dir.path() / "maps");
    ASSERT_TRUE(slam::writePcd(dir.path() / "maps" / "map.pcd", points, &error)) << error;
    store->addMapFile({0, MapFileKind::PointsPcd, "maps/map.pcd", Timestamp::fromSeconds(1.7e9 + 5)});
    store.reset();

    const fs::path out = dir / "colour.las";
    exportMap(dir.path(), MapFormat::Las, out);
    const std::string las = readFile(out);
    EXPECT_EQ(static_cast<int>(las[104]), 7);  // with colours
    const auto record = at<std::uint16_t>(las, 105);
    ASSERT_EQ(record, 36);
    const auto data = at<std::uint32_t>(las, 96);
    ASSERT_EQ(at<std::uint64_t>(las, 247), points.size());
    const std::array<std::array<int, 3>, 4> want = {{{255, 0, 0}, {0, 0, 255}, {0, 255, 0}, {0, 0, 0}}};
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const int got = at<std::uint16_t>(las, data + i * record + 30 + 2 * static_cast<std::size_t>(c)) / 257;
            EXPECT_NEAR(got, want[i][static_cast<std::size_t>(c)], 12) << "point " << i << " channel " << c;
        }
}
