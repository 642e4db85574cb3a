#include "app/gui/latency_probe.hpp"

#include <algorithm>

namespace sitewalk::gui {

LatencyProbe::LatencyProbe(int period_ms, QObject* parent) : QObject(parent), period_ms_(period_ms) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(period_ms_);
    connect(&timer_, &QTimer::timeout, this, &LatencyProbe::tick);
}

void LatencyProbe::start() {
    reset();
    clock_.start();
    last_ns_ = 0;
    timer_.start();
}

void LatencyProbe::stop() { timer_.stop(); }

void LatencyProbe::reset() {
    worst_ms_ = total_ms_ = 0;
    samples_ = 0;
    if (clock_.isValid()) last_ns_ = clock_.nsecsElapsed();
}

void LatencyProbe::tick() {
    const qint64 now = clock_.nsecsElapsed();
    // Lateness beyond the period is time the event loop could not run.
    const double late = std::max(0.0, (now - last_ns_) * 1e-6 - period_ms_);
    last_ns_ = now;
    worst_ms_ = std::max(worst_ms_, late);
    total_ms_ += late;
    ++samples_;
}

}  // namespace sitewalk::gui
