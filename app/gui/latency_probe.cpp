#include "app/gui/latency_probe.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace sitewalk::gui {

namespace {
constexpr std::int64_t kMs = 1'000'000;
constexpr int kBystanderPeriodMs = 3;
constexpr std::int64_t kPauseNs = 5 * kMs;       // shorter late wake-ups are not called pauses
constexpr std::int64_t kJudgeAfterNs = 500 * kMs;  // a stall is judged at the latest this long after it
constexpr std::int64_t kKeepPausesNs = 10'000 * kMs;
constexpr std::int64_t kListHelpersNs = 500 * kMs;  // how often Qt's pool threads are looked up again
}  // namespace

// Sleeps kBystanderPeriodMs at a time and notes every wake-up later than it should be by more
// than kPauseNs, less the time it waited for a CPU: a span when the machine did not run.
class LatencyProbe::Bystander {
public:
    Bystander() : thread_([this] { run(); }) {}
    ~Bystander() {
        stop_.store(true);
        thread_.join();
    }
    std::int64_t lastWakeNs() const { return last_wake_.load(std::memory_order_acquire); }
    double coveredMs(std::int64_t a, std::int64_t b) const {
        std::lock_guard lock(mutex_);
        return LatencyProbe::coveredMs(pauses_, a, b);
    }
    void stats(int& count, double& total_ms, double& longest_ms) const {
        std::lock_guard lock(mutex_);
        count = count_;
        total_ms = total_ns_ * 1e-6;
        longest_ms = longest_ns_ * 1e-6;
    }
    void reset() {
        std::lock_guard lock(mutex_);
        pauses_.clear();
        count_ = 0;
        total_ns_ = longest_ns_ = 0;
    }

private:
    void run() {
        const std::int64_t period = kBystanderPeriodMs * kMs;
        std::int64_t prev = nowNs(), prev_wait = runQueueWaitNs();
        last_wake_.store(prev, std::memory_order_release);
        while (!stop_.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(kBystanderPeriodMs));
            const std::int64_t t = nowNs(), wait = runQueueWaitNs();
            const std::int64_t queued = wait >= 0 && prev_wait >= 0 ? wait - prev_wait : 0;
            const std::int64_t late = t - prev - period - queued;
            if (late > kPauseNs) {
                std::lock_guard lock(mutex_);
                pauses_.push_back({prev + period, prev + period + late});
                ++count_;
                total_ns_ += late;
                longest_ns_ = std::max(longest_ns_, late);
                // Only the last kKeepPausesNs are kept (at most 2000: each pause is over kPauseNs)
                pauses_.erase(pauses_.begin(), std::find_if(pauses_.begin(), pauses_.end(), [&](const Interval& p) {
                                  return p.end >= t - kKeepPausesNs;
                              }));
            }
            last_wake_.store(t, std::memory_order_release);
            prev = t;
            prev_wait = wait;
        }
    }

    std::atomic<bool> stop_{false};
    std::atomic<std::int64_t> last_wake_{0};
    mutable std::mutex mutex_;
    std::vector<Interval> pauses_;
    int count_ = 0;
    std::int64_t total_ns_ = 0, longest_ns_ = 0;
    std::thread thread_;  // last: starts once the members above exist
};

LatencyProbe::LatencyProbe(int period_ms, QObject* parent) : QObject(parent), period_ms_(period_ms) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(period_ms_);
    connect(&timer_, &QTimer::timeout, this, &LatencyProbe::tick);
}

LatencyProbe::~LatencyProbe() = default;

std::int64_t LatencyProbe::nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

bool LatencyProbe::readSchedstat(const char* path, std::int64_t& on_cpu, std::int64_t& waiting) {
#ifdef __linux__
    // Plain POSIX calls (a few microseconds): this runs 100-300 times a second.
    const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    char buf[96];
    const ssize_t n = ::read(fd, buf, sizeof buf - 1);
    ::close(fd);
    if (n <= 0) return false;
    buf[n] = 0;
    long long cpu = 0, wait = 0;
    if (std::sscanf(buf, "%lld %lld", &cpu, &wait) != 2) return false;
    on_cpu = cpu;
    waiting = wait;
    return true;
#else
    (void)path;
    (void)on_cpu;
    (void)waiting;
    return false;
#endif
}

std::int64_t LatencyProbe::runQueueWaitNs() {
    std::int64_t cpu = 0, wait = 0;
    return readSchedstat("/proc/thread-self/schedstat", cpu, wait) ? wait : -1;
}

std::int64_t LatencyProbe::helpersWaitNs() {
    auto sum = [this] {
        std::int64_t total = 0;
        char path[64];
        for (const int tid : helper_tids_) {
            std::snprintf(path, sizeof path, "/proc/self/task/%d/schedstat", tid);
            std::int64_t cpu = 0, wait = 0;
            if (readSchedstat(path, cpu, wait)) total += wait;
        }
        return total;
    };
    const std::int64_t now = nowNs();
    if (now - helpers_listed_ns_ < kListHelpersNs) return sum();
    // The pool's threads come and go (they expire when idle): the delta up to now is taken
    // with the old list, the baseline for the next one with the new list.
    const std::int64_t old_total = sum();
    helpers_listed_ns_ = now;
    helper_tids_.clear();
#ifdef __linux__
    if (DIR* dir = ::opendir("/proc/self/task")) {
        while (const dirent* e = ::readdir(dir)) {
            if (e->d_name[0] == '.') continue;
            char path[320], comm[32] = {};
            std::snprintf(path, sizeof path, "/proc/self/task/%s/comm", e->d_name);
            const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
            if (fd < 0) continue;
            const ssize_t n = ::read(fd, comm, sizeof comm - 1);
            ::close(fd);
            if (n > 0 && std::strncmp(comm, "Thread (pooled)", 15) == 0) helper_tids_.push_back(std::atoi(e->d_name));
        }
        ::closedir(dir);
    }
#endif
    const std::int64_t new_total = sum();
    helpers_rebase_ns_ = new_total - old_total;
    return old_total;
}

double LatencyProbe::coveredMs(const std::vector<Interval>& intervals, std::int64_t a, std::int64_t b) {
    // Intervals may overlap each other: merge while summing (they arrive in time order, but
    // do not rely on it).
    std::vector<Interval> parts;
    for (const Interval& i : intervals) {
        const std::int64_t lo = std::max(a, i.begin), hi = std::min(b, i.end);
        if (hi > lo) parts.push_back({lo, hi});
    }
    std::sort(parts.begin(), parts.end(), [](const Interval& x, const Interval& y) { return x.begin < y.begin; });
    std::int64_t covered = 0, reach = a;
    for (const Interval& p : parts) {
        const std::int64_t lo = std::max(p.begin, reach);
        if (p.end > lo) covered += p.end - lo;
        reach = std::max(reach, p.end);
    }
    return covered * 1e-6;
}

void LatencyProbe::start() {
    bystander_ = std::make_unique<Bystander>();
    reset();
    has_schedstat_ = last_wait_ns_ >= 0;
    running_ = true;
    timer_.start();
}

void LatencyProbe::stop() {
    timer_.stop();
    if (!running_) return;
    running_ = false;
    judge(true);
    if (bystander_) bystander_->stats(pauses_, paused_ms_, longest_pause_ms_);
    bystander_.reset();
}

void LatencyProbe::reset() {
    worst_ms_ = total_ms_ = worst_own_ms_ = worst_own_at_ms_ = waited_ms_ = 0;
    paused_ms_ = longest_pause_ms_ = helpers_ms_ = 0;
    samples_ = pauses_ = 0;
    pending_.clear();
    if (bystander_) bystander_->reset();
    start_ns_ = last_ns_ = nowNs();
    if (!readSchedstat("/proc/thread-self/schedstat", last_cpu_ns_, last_wait_ns_)) last_wait_ns_ = -1;
    helpers_listed_ns_ = 0;  // look the pool's threads up now
    helpers_rebase_ns_ = 0;
    last_helpers_ns_ = helpersWaitNs() + helpers_rebase_ns_;
}

void LatencyProbe::tick() {
    const std::int64_t now = nowNs();
    // Lateness beyond the period is time the event loop could not run.
    const std::int64_t due = last_ns_ + period_ms_ * kMs;
    const double late = std::max<std::int64_t>(0, now - due) * 1e-6;
    last_ns_ = now;
    double waited = 0, on_cpu = 0, helpers = 0;
    if (has_schedstat_) {
        std::int64_t cpu = 0, wait = 0;
        if (readSchedstat("/proc/thread-self/schedstat", cpu, wait) && last_wait_ns_ >= 0) {
            waited = (wait - last_wait_ns_) * 1e-6;
            on_cpu = (cpu - last_cpu_ns_) * 1e-6;
            last_wait_ns_ = wait;
            last_cpu_ns_ = cpu;
        }
        helpers_rebase_ns_ = 0;
        const std::int64_t h = helpersWaitNs();
        helpers = std::max<std::int64_t>(0, h - last_helpers_ns_) * 1e-6;
        last_helpers_ns_ = h + helpers_rebase_ns_;
    }
    waited_ms_ += waited;
    worst_ms_ = std::max(worst_ms_, late);
    total_ms_ += late;
    ++samples_;
    // Only a stall that could beat the worst own one so far waits for the bystander's word
    if (late - waited > worst_own_ms_) pending_.push_back({due, now, late, waited, on_cpu, helpers});
    judge(false);
    if (bystander_) bystander_->stats(pauses_, paused_ms_, longest_pause_ms_);
}

void LatencyProbe::judge(bool all) {
    const std::int64_t now = nowNs();
    std::size_t done = 0;
    for (; done < pending_.size(); ++done) {
        const Stall& s = pending_[done];
        const bool seen = !bystander_ || bystander_->lastWakeNs() >= s.end;
        if (!all && !seen && now - s.end < kJudgeAfterNs) break;
        const double paused = bystander_ ? bystander_->coveredMs(s.begin, s.end) : 0.0;
        // Blocked (neither running nor queued nor paused): part of it may be the wait for
        // Qt's painting helpers that were themselves waiting for a CPU.
        const double blocked = std::max(0.0, s.late_ms - s.waited_ms - paused - s.on_cpu_ms);
        const double helpers = std::min(blocked, s.helpers_ms);
        helpers_ms_ += helpers;
        const double own = std::max(0.0, s.late_ms - s.waited_ms - paused - helpers);
        if (own > worst_own_ms_) {
            worst_own_ms_ = own;
            worst_own_at_ms_ = (s.end - start_ns_) * 1e-6;
        }
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

}  // namespace sitewalk::gui
