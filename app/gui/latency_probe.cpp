#include "app/gui/latency_probe.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sitewalk::gui {

LatencyProbe::LatencyProbe(int period_ms, QObject* parent) : QObject(parent), period_ms_(period_ms) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(period_ms_);
    connect(&timer_, &QTimer::timeout, this, &LatencyProbe::tick);
}

qint64 LatencyProbe::runQueueWaitNs() {
#ifdef __linux__
    // "<ns on cpu> <ns waiting on a run queue> <timeslices>"; read with plain POSIX calls
    // (a few microseconds), since this runs 100-200 times a second.
    const int fd = ::open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    char buf[96];
    const ssize_t n = ::read(fd, buf, sizeof buf - 1);
    ::close(fd);
    if (n <= 0) return -1;
    buf[n] = 0;
    long long on_cpu = 0, waiting = 0;
    if (std::sscanf(buf, "%lld %lld", &on_cpu, &waiting) != 2) return -1;
    return waiting;
#else
    return -1;
#endif
}

void LatencyProbe::start() {
    reset();
    clock_.start();
    last_ns_ = 0;
    last_wait_ns_ = runQueueWaitNs();
    has_schedstat_ = last_wait_ns_ >= 0;
    timer_.start();
}

void LatencyProbe::stop() { timer_.stop(); }

void LatencyProbe::reset() {
    worst_ms_ = total_ms_ = worst_own_ms_ = worst_own_at_ms_ = waited_ms_ = 0;
    samples_ = 0;
    if (clock_.isValid()) last_ns_ = clock_.nsecsElapsed();
    last_wait_ns_ = runQueueWaitNs();
}

void LatencyProbe::tick() {
    const qint64 now = clock_.nsecsElapsed();
    // Lateness beyond the period is time the event loop could not run.
    const double late = std::max(0.0, (now - last_ns_) * 1e-6 - period_ms_);
    last_ns_ = now;
    double waited = 0;
    if (has_schedstat_) {
        const qint64 wait = runQueueWaitNs();
        if (wait >= 0 && last_wait_ns_ >= 0) waited = (wait - last_wait_ns_) * 1e-6;
        last_wait_ns_ = wait;
    }
    waited_ms_ += waited;
    worst_ms_ = std::max(worst_ms_, late);
    if (late - waited > worst_own_ms_) {
        worst_own_ms_ = late - waited;
        worst_own_at_ms_ = now * 1e-6;
    }
    total_ms_ += late;
    ++samples_;
}

}  // namespace sitewalk::gui
