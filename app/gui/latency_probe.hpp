#pragma once
// Measures how late the GUI thread's event loop runs a periodic timer: the worst lateness
// is how long the GUI was stalled. Used by tests and shown in Help ▸ Diagnostics.
//
// On a shared machine part of a stall is not ours, in two ways the probe tells apart:
// - the thread was ready but another process had the CPU: Linux counts that time per thread
//   (run-queue wait, /proc/thread-self/schedstat);
// - the whole machine did not run (a virtual machine whose host is busy, a laptop's power
//   saving, a debugger): a bystander thread that does nothing but sleep for a few ms wakes
//   late by the same amount. Its late wake-ups, less its own run-queue wait, are "machine
//   pauses";
// - the GUI thread waited for Qt's painting helpers while they waited for a CPU: Qt 6.4's
//   raster painter splits big fills and image draws over Qt's global thread pool and blocks
//   until they are done. Time the pool's threads ("Thread (pooled)") spent on a run queue
//   while the GUI thread was blocked is counted as such. (The console's own long jobs run on
//   a pool of their own, see background.hpp, so Qt's pool does only Qt's work.)
// The "own" figures subtract all three, leaving the GUI thread's own work and its other waits.
// A GUI stall is judged once the bystander has woken after it, so a pause both of them slept
// through is seen by the bystander before the stall is counted.
#include <QObject>
#include <QTimer>
#include <cstdint>
#include <memory>
#include <vector>

namespace sitewalk::gui {

class LatencyProbe : public QObject {
    Q_OBJECT
public:
    explicit LatencyProbe(int period_ms = 10, QObject* parent = nullptr);
    ~LatencyProbe() override;

    void start();
    void stop();
    void reset();
    double worstMs() const { return worst_ms_; }
    double meanMs() const { return samples_ ? total_ms_ / samples_ : 0.0; }
    int samples() const { return samples_; }
    // The worst lateness less the time the thread waited for a CPU and the machine was paused
    // in that interval.
    double worstOwnMs() const { return worst_own_ms_; }
    // When that worst own stall ended, in ms since start().
    double worstOwnAtMs() const { return worst_own_at_ms_; }
    // Time the GUI thread spent ready but not running (other processes had the CPUs).
    double waitedForCpuMs() const { return waited_ms_; }
    // Whether the run-queue wait could be read (Linux); without it only pauses are subtracted.
    bool measuresCpuWait() const { return has_schedstat_; }
    // Time Qt's painting helpers waited for a CPU while the GUI thread was blocked on them,
    // summed over the stalls that were candidates for the worst own one (ms).
    double paintHelpersWaitedMs() const { return helpers_ms_; }
    // Machine pauses the bystander saw since start(): count, total and longest (ms).
    int machinePauses() const { return pauses_; }
    double machinePausedMs() const { return paused_ms_; }
    double longestMachinePauseMs() const { return longest_pause_ms_; }

    // Time between steady-clock instants a and b (ns) covered by the intervals (ns), in ms.
    struct Interval {
        std::int64_t begin = 0, end = 0;
    };
    static double coveredMs(const std::vector<Interval>& intervals, std::int64_t a, std::int64_t b);

private:
    class Bystander;
    struct Stall {
        std::int64_t begin = 0, end = 0;  // steady-clock ns: when the tick was due, when it ran
        double late_ms = 0, waited_ms = 0, on_cpu_ms = 0, helpers_ms = 0;
    };
    void tick();
    void judge(bool all);  // counts pending stalls the bystander has seen past (all: every one)
    static std::int64_t nowNs();
    // "<ns on a CPU> <ns waiting on a run queue>" of /proc/thread-self or /proc/self/task/<tid>
    static bool readSchedstat(const char* path, std::int64_t& on_cpu, std::int64_t& waiting);
    static std::int64_t runQueueWaitNs();  // this thread's; -1 when unknown
    std::int64_t helpersWaitNs();          // summed over Qt's pool threads (list refreshed now and then)

    QTimer timer_;
    std::unique_ptr<Bystander> bystander_;
    std::vector<Stall> pending_;
    std::int64_t start_ns_ = 0, last_ns_ = 0, last_wait_ns_ = -1, last_cpu_ns_ = 0;
    std::vector<int> helper_tids_;
    std::int64_t helpers_listed_ns_ = 0, last_helpers_ns_ = 0, helpers_rebase_ns_ = 0;
    int period_ms_;
    double worst_ms_ = 0, total_ms_ = 0, worst_own_ms_ = 0, worst_own_at_ms_ = 0, waited_ms_ = 0;
    double paused_ms_ = 0, longest_pause_ms_ = 0, helpers_ms_ = 0;
    int samples_ = 0, pauses_ = 0;
    bool has_schedstat_ = false, running_ = false;
};

}  // namespace sitewalk::gui
