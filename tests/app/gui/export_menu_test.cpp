// File → Export: every format from the menu, off the GUI thread with a progress bar, and
// the plain messages for a folder that can't be written and a full disk.
#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QProgressBar>
#include <QSignalSpy>
#include <csignal>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include "app/gui/job_progress.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/review/export_menu.hpp"
#include "app/gui/review/foxglove_record_action.hpp"
#include "core/slam/map_io.hpp"
#include "gui_test_support.hpp"
#include "test_inspection.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;
using core::review::ExportFormat;

namespace {

struct Fixture {
    test::TestInspection insp = test::makeInspection(20);
    MainWindow w{[] {
        MainWindowServices s;
        s.ask_on_start = false;
        return s;
    }()};
    ExportMenu* menu = nullptr;
    QTemporaryDir out;

    // `site`: the inspection with SLAM's grid and point map saved (makeSiteInspection).
    explicit Fixture(bool site = false) : insp(site ? test::makeSiteInspection(4) : test::makeInspection(20)) {
        test::app();
        w.show();
        QSignalSpy opened(&w, &MainWindow::inspectionOpened);
        w.openInspection(QString::fromStdString(insp.dir.string()));
        test::waitFor([&] { return opened.count() > 0; });
        menu = qobject_cast<ExportMenu*>(w.exportMenu());
    }

    // Exports and waits; returns the error ("" on success).
    QString exportTo(ExportFormat f, const QString& file) {
        QSignalSpy done(menu, &ExportMenu::exportFinished);
        if (!menu->exportTo(f, file)) return "not started";
        if (!test::waitFor([&] { return done.count() > 0; }, 30000)) return "timed out";
        return done[0][1].toString();
    }
};

QByteArray head(const QString& file, int n) {
    QFile f(file);
    f.open(QIODevice::ReadOnly);
    return f.read(n);
}

}  // namespace

TEST(ExportMenu, offers_every_format_in_the_file_menu) {
    test::app();
    Fixture fx;
    ASSERT_NE(fx.menu, nullptr);
    EXPECT_EQ(fx.menu->actions().size(), 7 + 1 + 5);  // the reports, a separator, the maps
    for (ExportFormat f : {ExportFormat::Pdf, ExportFormat::Html, ExportFormat::Markdown, ExportFormat::Csv,
                           ExportFormat::Json, ExportFormat::Bcf, ExportFormat::Mcap})
        ASSERT_NE(fx.menu->actionFor(f), nullptr);
    EXPECT_TRUE(fx.menu->actionFor(ExportFormat::Csv)->text().contains("CSV"));
    EXPECT_TRUE(fx.menu->actionFor(ExportFormat::Bcf)->text().contains("BCF"));
    EXPECT_TRUE(fx.menu->actionFor(ExportFormat::Mcap)->text().contains("Foxglove"));
    bool in_file_menu = false;
    for (QAction* a : fx.w.menuBar()->actions())
        if (a->menu() && a->menu()->actions().contains(fx.menu->menuAction())) in_file_menu = true;
    EXPECT_TRUE(in_file_menu);
}

TEST(ExportMenu, exports_each_format_with_a_progress_bar) {
    test::app();
    Fixture fx;
    QSignalSpy bar(fx.w.exportProgress()->bar(), &QProgressBar::valueChanged);
    const struct {
        ExportFormat f;
        const char* file;
        const char* magic;
    } cases[] = {{ExportFormat::Pdf, "r.pdf", "%PDF"},
                 {ExportFormat::Html, "r.html", "<"},
                 {ExportFormat::Markdown, "r.md", "#"},
                 {ExportFormat::Csv, "r.csv", ""},
                 {ExportFormat::Json, "r.json", "{"},
                 {ExportFormat::Bcf, "r.bcfzip", "PK\x03\x04"},
                 {ExportFormat::Mcap, "r.mcap", "\x89MCAP0\r\n"}};
    for (const auto& c : cases) {
        const QString file = fx.out.filePath(c.file);
        EXPECT_TRUE(fx.exportTo(c.f, file).isEmpty()) << c.file;
        EXPECT_TRUE(head(file, 8).startsWith(c.magic)) << c.file << ": " << head(file, 8).toStdString();
        EXPECT_GT(QFile(file).size(), 100) << c.file;
    }
    EXPECT_GT(bar.count(), 5);
    EXPECT_FALSE(fx.w.exportProgress()->isVisible()) << "the bar goes away when done";
}

TEST(ExportMenu, a_folder_that_cannot_be_written_is_said_plainly) {
    test::app();
    Fixture fx;
    // A regular file where the folder should be: no one, root included, can write there.
    const QString blocker = fx.out.filePath("not-a-folder");
    QFile(blocker).open(QIODevice::WriteOnly);
    const QString error = fx.exportTo(ExportFormat::Html, blocker + "/report.html");
    EXPECT_TRUE(error.contains("Choose another folder") || error.contains("Choose a folder you can write to"))
        << error.toStdString();
    EXPECT_FALSE(QFile::exists(blocker + "/report.html"));
    if (::geteuid() != 0) {
        QDir(fx.out.path()).mkdir("ro");
        QFile::setPermissions(fx.out.filePath("ro"), QFile::ReadOwner | QFile::ExeOwner);
        const QString ro = fx.exportTo(ExportFormat::Html, fx.out.filePath("ro/report.html"));
        EXPECT_TRUE(ro.contains("cannot write into the folder")) << ro.toStdString();
    }
}

TEST(ExportMenu, a_full_disk_is_said_plainly_and_leaves_no_partial_file) {
    test::app();
    Fixture fx;
    // The file-size limit makes writes fail the way a full disk does (EFBIG instead of ENOSPC).
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 20000;
    ::setrlimit(RLIMIT_FSIZE, &small);
    const QString file = fx.out.filePath("big.pdf");
    const QString error = fx.exportTo(ExportFormat::Pdf, file);
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
    EXPECT_TRUE(error.contains("disk is full")) << error.toStdString();
    EXPECT_TRUE(error.contains("Free some space")) << error.toStdString();
    EXPECT_FALSE(QFile::exists(file));
    EXPECT_FALSE(QFile::exists(file + ".partial"));
}

TEST(ExportMenu, exports_the_map_as_ply_that_reads_back_and_says_when_there_is_none) {
    test::app();
    Fixture fx(/*site=*/true);
    for (auto f : {core::review::MapFormat::Las, core::review::MapFormat::Ply, core::review::MapFormat::Pcd,
                   core::review::MapFormat::RosMap, core::review::MapFormat::Png})
        ASSERT_NE(fx.menu->actionFor(f), nullptr);
    EXPECT_TRUE(fx.menu->actionFor(core::review::MapFormat::Las)->text().contains("LAS"));

    // The inspection's saved LiDAR map as PLY: PCL reads back its every point.
    std::vector<Eigen::Vector3f> map, back;
    std::string err;
    ASSERT_TRUE(core::slam::readPcd(fx.insp.dir / "maps" / "map.pcd", map, &err)) << err;
    QSignalSpy done(fx.menu, &ExportMenu::mapExportFinished);
    const QString ply = fx.out.filePath("map.ply");
    ASSERT_TRUE(fx.menu->exportMapTo(core::review::MapFormat::Ply, ply));
    ASSERT_TRUE(test::waitFor([&] { return done.count() > 0; }, 30000));
    EXPECT_EQ(done[0][1].toString(), QString());
    EXPECT_EQ(done[0][0].toStringList(), QStringList{ply});
    ASSERT_TRUE(core::slam::readPly(ply.toStdString(), back, &err)) << err;
    ASSERT_EQ(back.size(), map.size());
    EXPECT_NEAR(back.back().x(), map.back().x(), 1e-6);
    EXPECT_NEAR(back.back().z(), map.back().z(), 1e-6);
    // The floor plan as a ROS map: its .yaml and .pgm.
    ASSERT_TRUE(fx.menu->exportMapTo(core::review::MapFormat::RosMap, fx.out.filePath("plan.yaml")));
    ASSERT_TRUE(test::waitFor([&] { return done.count() > 1; }, 30000));
    EXPECT_EQ(done[1][0].toStringList(), (QStringList{fx.out.filePath("plan.yaml"), fx.out.filePath("plan.pgm")}));
    EXPECT_TRUE(head(fx.out.filePath("plan.yaml"), 64).contains("image: plan.pgm"));

    // Without the map files: a plain sentence each, and nothing starts.
    std::filesystem::remove(fx.insp.dir / "maps" / "map.pcd");
    std::filesystem::remove(fx.insp.dir / "maps" / "map.pgm");
    QSignalSpy said(fx.menu, &ExportMenu::message);
    EXPECT_FALSE(fx.menu->exportMapTo(core::review::MapFormat::Las, fx.out.filePath("none.las")));
    ASSERT_EQ(said.count(), 1);
    EXPECT_TRUE(said[0][0].toString().contains("no LiDAR map")) << said[0][0].toString().toStdString();
    EXPECT_FALSE(fx.menu->exportMapTo(core::review::MapFormat::Png, fx.out.filePath("none.png")));
    ASSERT_EQ(said.count(), 2);
    EXPECT_TRUE(said[1][0].toString().contains("no floor plan")) << said[1][0].toString().toStdString();
    EXPECT_FALSE(QFile::exists(fx.out.filePath("none.las")));
}

// File ▸ Record for Foxglove, under Export: checked while the live recording runs; unchecked,
// the file is finished with its summary, and the official reader opens it (no robot here, so
// the channels are there with no message yet).
TEST(ExportMenu, record_for_foxglove_sits_under_export_and_finishes_a_file_the_reader_opens) {
    test::app();
    Fixture fx;
    auto* record = fx.w.findChild<FoxgloveRecordAction*>("recordFoxglove");
    ASSERT_NE(record, nullptr);
    EXPECT_TRUE(record->isCheckable());
    EXPECT_TRUE(record->text().contains("Foxglove"));
    QMenu* file_menu = nullptr;
    for (QAction* a : fx.w.menuBar()->actions())
        if (a->menu() && a->menu()->actions().contains(fx.menu->menuAction())) file_menu = a->menu();
    ASSERT_NE(file_menu, nullptr);
    const auto items = file_menu->actions();
    EXPECT_EQ(items.indexOf(record), items.indexOf(fx.menu->menuAction()) + 1);

    QSignalSpy said(record, &FoxgloveRecordAction::message);
    EXPECT_FALSE(record->startTo(fx.out.filePath("no/such/folder/walk.mcap")));
    EXPECT_FALSE(record->isChecked());
    EXPECT_TRUE(said.last()[0].toString().contains("could not start")) << said.last()[0].toString().toStdString();

    const QString file = fx.out.filePath("live.mcap");
    ASSERT_TRUE(record->startTo(file));
    EXPECT_TRUE(record->isChecked());
    EXPECT_TRUE(fx.w.liveRuntime()->foxgloveRecording());
    EXPECT_TRUE(record->stop());
    EXPECT_FALSE(record->isChecked());
    EXPECT_FALSE(fx.w.liveRuntime()->foxgloveRecording());
    EXPECT_TRUE(said.last()[0].toString().contains("0 LiDAR sweeps")) << said.last()[0].toString().toStdString();

    nlohmann::json channels = nlohmann::json::object();
    for (const auto& [topic, schema] : std::vector<std::pair<const char*, const char*>>{
             {"/camera/image/compressed", "foxglove.CompressedImage"}, {"/camera/hazards", "foxglove.ImageAnnotations"},
             {"/tf", "foxglove.FrameTransform"}, {"/lidar/points", "foxglove.PointCloud"},
             {"/walk/path", "foxglove.SceneUpdate"}, {"/inspection/verdicts", "foxglove.Log"},
             {"/inspection/stages", "foxglove.Log"}})
        channels[topic] = {{"schema", schema}, {"count", 0}};
    const QString expect = fx.out.filePath("live.expect.json");
    {
        QFile f(expect);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(nlohmann::json{{"channels", channels}, {"seek", "0"}, {"min_chunks", 0}}.dump()));
    }
    QProcess node;
    node.setProcessChannelMode(QProcess::MergedChannels);
    node.start("node", {SITEWALK_SOURCE_DIR "/tests/js/mcap_check.mjs", file, expect});
    ASSERT_TRUE(node.waitForFinished(60000));
    EXPECT_EQ(node.exitCode(), 0) << node.readAll().toStdString();
}
