#pragma once
// Measures how late the GUI thread's event loop runs a periodic timer: the worst lateness
// is how long the GUI was stalled. Used by tests and shown in Help ▸ Diagnostics.
//
// On a shared machine part of a stall is not ours: the thread was ready but another process
// had the CPU. Linux counts that time per thread (run-queue wait, /proc/thread-self/schedstat);
// the "own" figures subtract it, leaving the GUI thread's own work and its blocking waits.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace sitewalk::gui {

class LatencyProbe : public QObject {
    Q_OBJECT
public:
    explicit LatencyProbe(int period_ms = 10, QObject* parent = nullptr);

    void start();
    void stop();
    void reset();
    double worstMs() const { return worst_ms_; }
    double meanMs() const { return samples_ ? total_ms_ / samples_ : 0.0; }
    int samples() const { return samples_; }
    // The worst lateness less the time the thread waited for a CPU in that interval.
    double worstOwnMs() const { return worst_own_ms_; }
    // When that worst own stall ended, in ms since start().
    double worstOwnAtMs() const { return worst_own_at_ms_; }
    // Time the GUI thread spent ready but not running (other processes had the CPUs).
    double waitedForCpuMs() const { return waited_ms_; }
    // Whether the run-queue wait could be read (Linux); without it own == total.
    bool measuresCpuWait() const { return has_schedstat_; }

private:
    void tick();
    static qint64 runQueueWaitNs();  // -1 when unknown

    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ns_ = 0, last_wait_ns_ = -1;
    int period_ms_;
    double worst_ms_ = 0, total_ms_ = 0, worst_own_ms_ = 0, worst_own_at_ms_ = 0, waited_ms_ = 0;
    int samples_ = 0;
    bool has_schedstat_ = false;
};

}  // namespace sitewalk::gui
