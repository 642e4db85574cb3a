#pragma once
// Test-build diagnosis of GUI stalls: a watchdog thread watches a 2 ms heartbeat timer on
// the GUI thread; while the heartbeat is late by more than `threshold_ms`, it interrupts the
// GUI thread every few ms (a signal whose handler records the thread's call stack) and
// reads the thread's CPU time and run-queue wait (/proc/self/task/<tid>/schedstat). At the
// end, report() prints each stall: how long, how much of it the GUI thread was on a CPU,
// how much it waited for one, and the stacks seen (symbolised; link with -rdynamic).
// Linux only; SITEWALK_STALL_SAMPLER=1 turns it on in the end-to-end test.
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <cxxabi.h>
#include <execinfo.h>
#include <sys/syscall.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace sitewalk::gui::test {

class StallSampler {
public:
    explicit StallSampler(double threshold_ms = 25) : threshold_ns_(static_cast<long long>(threshold_ms * 1e6)) {}
    ~StallSampler() { stop(); }

    void start() {
        instance() = this;
        gui_tid_ = static_cast<pid_t>(::syscall(SYS_gettid));
        void* prime[4];
        ::backtrace(prime, 4);  // loads the unwinder now, not inside the signal handler
        struct sigaction sa {};
        sa.sa_handler = &StallSampler::onSignal;
        sa.sa_flags = SA_RESTART;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGPROF, &sa, nullptr);
        heartbeat_.store(nowNs());
        timer_.setTimerType(Qt::PreciseTimer);
        timer_.setInterval(2);
        QObject::connect(&timer_, &QTimer::timeout, [this] { heartbeat_.store(nowNs()); });
        timer_.start();
        running_ = true;
        watchdog_ = std::thread([this] { watch(); });
    }

    void stop() {
        if (!running_.exchange(false)) return;
        watchdog_.join();
        timer_.stop();
        ::signal(SIGPROF, SIG_IGN);
    }

    // Prints every stall over the threshold with its CPU figures and its distinct stacks.
    // Only stalls whose own part (late less the CPU wait) is over min_own_ms get their stacks.
    void report(double min_own_ms = 15, int max_frames = 24) const {
        int shown = 0;
        for (const Stall& s : stalls_) {
            if ((s.late_ns - s.wait_ns) * 1e-6 < min_own_ms) continue;
            ++shown;
            std::printf("[ stall ] %.1f ms late at t=%.2f s: GUI thread on a CPU %.1f ms, waiting for a CPU %.1f ms, "
                        "other (blocked/sleeping) %.1f ms; %d stack sample(s)\n",
                        s.late_ns * 1e-6, (s.start_ns - t0_) * 1e-9, s.cpu_ns * 1e-6, s.wait_ns * 1e-6,
                        (s.late_ns - s.cpu_ns - s.wait_ns) * 1e-6, s.last_sample - s.first_sample);
            for (int i = s.first_sample; i < s.last_sample && i < kSamples; ++i) {
                const Sample& smp = samples_[i];
                std::printf("  sample %d (+%.1f ms):\n", i - s.first_sample, (smp.t_ns - s.start_ns) * 1e-6);
                char** names = ::backtrace_symbols(smp.frames, smp.depth);
                for (int f = 2; f < smp.depth && f < max_frames; ++f) std::printf("    %s\n", demangle(names[f]).c_str());
                std::free(names);
            }
        }
        std::printf("[ stall ] %zu stall(s) over the threshold, %d with over %.0f ms of their own\n", stalls_.size(), shown,
                    min_own_ms);
    }
    double worstOwnCpuMs() const {
        double w = 0;
        for (const Stall& s : stalls_) w = std::max(w, s.cpu_ns * 1e-6);
        return w;
    }

private:
    static constexpr int kSamples = 4096, kDepth = 48;
    struct Sample {
        long long t_ns = 0;
        int depth = 0;
        void* frames[kDepth];
    };
    struct Stall {
        long long start_ns = 0, late_ns = 0, cpu_ns = 0, wait_ns = 0;
        int first_sample = 0, last_sample = 0;
    };

    static StallSampler*& instance() {
        static StallSampler* s = nullptr;
        return s;
    }
    static long long nowNs() {
        timespec ts{};
        ::clock_gettime(CLOCK_MONOTONIC, &ts);
        return ts.tv_sec * 1000000000LL + ts.tv_nsec;
    }
    static void onSignal(int) {
        StallSampler* self = instance();
        if (!self) return;
        const int i = self->next_sample_.load();
        if (i >= kSamples) return;
        Sample& s = self->samples_[i];
        s.t_ns = nowNs();
        s.depth = ::backtrace(s.frames, kDepth);
        self->next_sample_.store(i + 1);
    }
    bool schedstat(long long& cpu, long long& wait) const {
        char path[64];
        std::snprintf(path, sizeof path, "/proc/self/task/%d/schedstat", static_cast<int>(gui_tid_));
        FILE* f = std::fopen(path, "r");
        if (!f) return false;
        const bool ok = std::fscanf(f, "%lld %lld", &cpu, &wait) == 2;
        std::fclose(f);
        return ok;
    }
    static std::string demangle(const char* line) {
        std::string s(line);
        const auto open = s.find('('), plus = s.find('+', open);
        if (open == std::string::npos || plus == std::string::npos || plus == open + 1) return s;
        int status = 0;
        char* d = abi::__cxa_demangle(s.substr(open + 1, plus - open - 1).c_str(), nullptr, nullptr, &status);
        if (status != 0 || !d) return s;
        std::string out = s.substr(0, open + 1) + d + s.substr(plus);
        std::free(d);
        if (out.size() > 260) out = out.substr(0, 260) + "…";
        return out;
    }
    void watch() {
        t0_ = nowNs();
        long long cpu0 = 0, wait0 = 0, last_cpu = 0, last_wait = 0;
        bool stalled = false;
        long long beat_at_stall = 0, last_signal = 0;
        schedstat(last_cpu, last_wait);
        while (running_) {
            std::this_thread::sleep_for(std::chrono::milliseconds(3));
            const long long now = nowNs(), beat = heartbeat_.load();
            long long cpu = 0, wait = 0;
            schedstat(cpu, wait);
            if (!stalled && now - beat > threshold_ns_) {
                stalled = true;
                beat_at_stall = beat;
                // CPU figures from the last reading before the stall was seen (≤ 3 ms in).
                cpu0 = last_cpu;
                wait0 = last_wait;
                Stall s;
                s.start_ns = beat;
                s.first_sample = next_sample_.load();
                stalls_.push_back(s);
            }
            if (stalled && beat != beat_at_stall) {
                stalled = false;
                Stall& s = stalls_.back();
                s.late_ns = beat - beat_at_stall;
                s.cpu_ns = cpu - cpu0;
                s.wait_ns = wait - wait0;
                s.last_sample = next_sample_.load();
            } else if (stalled && now - last_signal > 8000000LL) {
                last_signal = now;
                ::syscall(SYS_tgkill, ::getpid(), gui_tid_, SIGPROF);
            }
            if (!stalled) {
                last_cpu = cpu;
                last_wait = wait;
            }
        }
        if (stalled) stalls_.pop_back();
    }

    long long threshold_ns_;
    long long t0_ = 0;
    pid_t gui_tid_ = 0;
    QTimer timer_;
    std::atomic<long long> heartbeat_{0};
    std::atomic<bool> running_{false};
    std::thread watchdog_;
    std::vector<Stall> stalls_;
    Sample samples_[kSamples];
    std::atomic<int> next_sample_{0};
};

}  // namespace sitewalk::gui::test

#include <QEvent>
#include <QMap>
#include <QPaintEvent>
#include <QWidget>

namespace sitewalk::gui::test {

// Counts paint events per widget (class, nearest object name, size of the painted area):
// which widgets repaint during a mission, and how much of them.
class PaintCounter : public QObject {
public:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint && watched->isWidgetType()) {
            auto* w = static_cast<QWidget*>(watched);
            QString name;
            for (QObject* o = w; o && name.isEmpty(); o = o->parent()) name = o->objectName();
            const QRect r = static_cast<QPaintEvent*>(event)->rect();
            const QString key = QStringLiteral("%1 in '%2' (%3x%4)").arg(w->metaObject()->className(), name)
                                    .arg(w->width()).arg(w->height());
            auto& c = counts_[key];
            c.first += 1;
            c.second += static_cast<qint64>(r.width()) * r.height();
        }
        return false;
    }
    void report(int top = 25) const {
        QList<QPair<qint64, QString>> rows;
        for (auto it = counts_.begin(); it != counts_.end(); ++it) rows.append({it->second, it.key()});
        std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        for (int i = 0; i < rows.size() && i < top; ++i)
            std::printf("[ paints ] %6d paints, %9.1f kpx: %s\n", counts_[rows[i].second].first, rows[i].first / 1000.0,
                        qPrintable(rows[i].second));
    }

private:
    QMap<QString, QPair<int, qint64>> counts_;
};

}  // namespace sitewalk::gui::test
