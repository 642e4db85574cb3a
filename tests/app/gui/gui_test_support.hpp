#pragma once
// Shared helpers for the console's widget tests: one QApplication for the process, an
// artefact folder for screenshots, and a way to wait on the event loop.
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdlib>
#include <functional>
#include <set>

namespace sitewalk::gui::test {

inline QApplication& app() {
    static int argc = 1;
    static char name[] = "sitewalk_gui_tests";
    static char* argv[] = {name, nullptr};
    static QApplication* instance = [] {
        if (!std::getenv("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        // Settings, saved layouts and caches (the embedding index) go to throw-away folders,
        // never the user's.
        static QTemporaryDir config, cache;
        qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
        qputenv("XDG_CACHE_HOME", cache.path().toLocal8Bit());
        auto* a = new QApplication(argc, argv);
        QCoreApplication::setOrganizationName("SiteWalkTests");
        QCoreApplication::setApplicationName("sitewalk_gui_tests");
        return a;
    }();
    return *instance;
}

inline bool haveDisplay() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}

// VTK draws through X even when Qt is offscreen: without a display a rendering check
// would pass without checking anything, so it fails instead and says how to run it.
#define SITEWALK_REQUIRE_DISPLAY() \
    ASSERT_TRUE(::sitewalk::gui::test::haveDisplay()) << "needs an X display: run the tests with scripts/test.sh or under xvfb-run"

// Runs the event loop until `done` is true or `ms` pass; returns done(). The loop sleeps
// between events as the application's own does (a processEvents() spin would hold a CPU at
// 100 %, starving the workers and the GUI thread's own helpers on a loaded machine); `done`
// is checked every 5 ms.
inline bool waitFor(const std::function<bool()>& done, int ms = 10000) {
    if (done()) return true;
    QElapsedTimer t;
    t.start();
    QEventLoop loop;
    QTimer check;
    check.setInterval(5);
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done() || t.elapsed() >= ms) loop.quit();
    });
    check.start();
    loop.exec();
    return done();
}

inline QString artifactPath(const QString& file) {
    const char* bin = std::getenv("SITEWALK_BINARY_DIR");
    QDir dir(QString::fromLocal8Bit(bin ? bin : SITEWALK_BINARY_DIR) + "/artifacts/gui");
    dir.mkpath(".");
    return dir.filePath(file);
}

// How many distinct colours an image has (a blank render has one or two).
inline int distinctColours(const QImage& image, int step = 3) {
    std::set<QRgb> colours;
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < img.height(); y += step)
        for (int x = 0; x < img.width(); x += step) colours.insert(img.pixel(x, y));
    return static_cast<int>(colours.size());
}

}  // namespace sitewalk::gui::test
