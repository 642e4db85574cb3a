// The GUI latency probe: the GUI thread's own stalls count, the machine's pauses do not.
// A machine pause is made for real: a child process stops this whole process (SIGSTOP) and
// lets it go on (SIGCONT) 150 ms later, as a busy host stops a virtual machine.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <QTimer>
#include <chrono>
#include <cstdio>
#include <thread>

#include "app/gui/latency_probe.hpp"
#include "gui_test_support.hpp"

using namespace sitewalk::gui;

namespace {

constexpr std::int64_t kMs = 1'000'000;

struct ProbeRun {
    double worst = 0, own = 0, paused = 0, longest_pause = 0;
    int pauses = 0;
};

// Runs the probe for `ms` with `during` called once from the event loop after 100 ms.
ProbeRun probeAround(const std::function<void()>& during, int ms = 600) {
    test::app();
    LatencyProbe probe(5);
    probe.start();
    QTimer::singleShot(100, during);
    test::waitFor([] { return false; }, ms);
    probe.stop();
    ProbeRun r{probe.worstMs(), probe.worstOwnMs(), probe.machinePausedMs(), probe.longestMachinePauseMs(),
          probe.machinePauses()};
    std::printf("[ probe ] worst %.1f ms, own %.1f ms, machine paused %d times for %.1f ms (longest %.1f)\n", r.worst,
                r.own, r.pauses, r.paused, r.longest_pause);
    return r;
}

}  // namespace

TEST(LatencyProbe, covered_time_merges_overlaps_and_clips_to_the_stall) {
    using I = LatencyProbe::Interval;
    EXPECT_DOUBLE_EQ(LatencyProbe::coveredMs({}, 0, 100 * kMs), 0.0);
    EXPECT_DOUBLE_EQ(LatencyProbe::coveredMs({I{10 * kMs, 30 * kMs}}, 0, 100 * kMs), 20.0);
    // Clipped to the stall at both ends
    EXPECT_DOUBLE_EQ(LatencyProbe::coveredMs({I{-50 * kMs, 30 * kMs}, I{90 * kMs, 200 * kMs}}, 0, 100 * kMs), 40.0);
    // Overlapping and out of order: counted once
    EXPECT_DOUBLE_EQ(LatencyProbe::coveredMs({I{40 * kMs, 70 * kMs}, I{10 * kMs, 50 * kMs}, I{20 * kMs, 30 * kMs}}, 0,
                                             100 * kMs),
                     60.0);
    // Outside the stall
    EXPECT_DOUBLE_EQ(LatencyProbe::coveredMs({I{200 * kMs, 300 * kMs}}, 0, 100 * kMs), 0.0);
}

TEST(LatencyProbe, a_stall_of_the_gui_thread_itself_counts_as_its_own) {
    // 120 ms of work on the GUI thread (blocked, as on a lock: no CPU needed, so other
    // processes cannot take the blame). Its bystander keeps waking on time, so none of it
    // is taken for a machine pause. A real pause of the machine in the same 600 ms would, and
    // rightly, so the check may take three tries; code that blames the machine for the GUI
    // thread's own stalls fails all three.
    bool counted = false;
    for (int attempt = 0; attempt < 3 && !counted; ++attempt) {
        const ProbeRun r = probeAround([] { std::this_thread::sleep_for(std::chrono::milliseconds(120)); });
        EXPECT_GE(r.worst, 110.0);
        counted = r.own >= 110.0 && r.paused < 10.0;
    }
    EXPECT_TRUE(counted) << "the GUI thread's own 120 ms stall was not counted as its own";
}

TEST(LatencyProbe, a_pause_of_the_whole_process_is_the_machines_not_the_gui_threads) {
    const pid_t self = getpid();
    pid_t child = -1;
    const ProbeRun r = probeAround([&] {
        child = fork();
        if (child == 0) {  // only async-signal-safe calls here
            kill(self, SIGSTOP);
            const timespec pause{0, 150 * kMs};
            nanosleep(&pause, nullptr);
            kill(self, SIGCONT);
            _exit(0);
        }
    });
    ASSERT_GT(child, 0) << "fork failed";
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_GE(r.worst, 130.0) << "the event loop did not notice the pause";
    EXPECT_GE(r.pauses, 1);
    EXPECT_GE(r.longest_pause, 130.0);
    EXPECT_LT(r.own, 40.0) << "the machine's pause was blamed on the GUI thread";
}
