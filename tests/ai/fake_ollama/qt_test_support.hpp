#pragma once
// Helpers for GoogleTest bodies that need Qt's event loop (network tests).
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <functional>

namespace sitewalk::test {

// One QCoreApplication for the whole test binary.
inline void ensureQtApp() {
    static int argc = 1;
    static char name[] = "sitewalk-test";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);
}

// Runs the event loop until `done()` is true or `timeout_ms` passes; returns done().
inline bool spinUntil(const std::function<bool()>& done, int timeout_ms = 10000) {
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeout_ms) {
        QEventLoop loop;
        QTimer::singleShot(5, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return done();
}

}  // namespace sitewalk::test
