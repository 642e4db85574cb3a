// The link against the twin program in another process: real DDS traffic over loopback
// (unicast discovery on "lo"), as against a robot on a cable.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

#include "link_test_support.hpp"
#include "robot/go2/go2_api.hpp"

extern char** environ;

namespace sitewalk::robot::go2::testing {
namespace {

// The twin program with its stdout on a pipe, read line by line on a thread.
class TwinProcess {
public:
    explicit TwinProcess(int domain) {
        int fds[2];
        if (pipe(fds) != 0) return;
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
        posix_spawn_file_actions_addclose(&actions, fds[0]);
        const std::string d = std::to_string(domain);
        const char* argv[] = {GO2_TWIN_PATH, "--interface", "lo", "--domain", d.c_str(), "--duration", "20",
                              "--cloud-hz", "10", nullptr};
        if (posix_spawn(&pid_, GO2_TWIN_PATH, &actions, nullptr, const_cast<char**>(argv), environ) != 0) pid_ = 0;
        posix_spawn_file_actions_destroy(&actions);
        close(fds[1]);
        reader_ = std::thread([this, fd = fds[0]] {
            char buf[4096];
            ssize_t n;
            while ((n = read(fd, buf, sizeof buf)) > 0) {
                std::lock_guard lock(mutex_);
                out_.append(buf, static_cast<std::size_t>(n));
            }
            close(fd);
        });
    }
    ~TwinProcess() { stop(); }
    bool running() const { return pid_ > 0; }
    void stop() {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            int status = 0;
            waitpid(pid_, &status, 0);
            pid_ = 0;
        }
        if (reader_.joinable()) reader_.join();
    }
    std::string output() {
        std::lock_guard lock(mutex_);
        return out_;
    }
    std::size_t lines(const std::string& part) {
        std::istringstream in(output());
        std::size_t n = 0;
        for (std::string line; std::getline(in, line);)
            if (line.find(part) != std::string::npos) ++n;
        return n;
    }

private:
    pid_t pid_ = 0;
    std::thread reader_;
    std::mutex mutex_;
    std::string out_;
};

TEST(Go2TwinProcess, link_drives_the_twin_program_over_loopback) {
    TwinProcess twin(53);
    ASSERT_TRUE(twin.running());
    ASSERT_TRUE(waitFor([&] { return twin.lines("ready") == 1; }, 5.0)) << twin.output();

    Go2Settings s = loopbackSettings(53);
    s.camera_rate_hz = 5;
    Go2DdsLink link(s);
    std::atomic<int> sweeps{0}, frames{0};
    RobotLink::Listener l;
    l.on_sweep = [&](const core::PointCloud& c) { if (c.size() == 2000) ++sweeps; };
    l.on_camera = [&](const CameraFrame& f) { if (f.image.width == 320) ++frames; };
    link.setListener(l);
    const auto c = link.connect();
    ASSERT_TRUE(c.ok) << c.message;

    const auto r = link.standUp();
    EXPECT_TRUE(r.ok) << r.message;
    for (int i = 0; i < 5; ++i) {
        link.move({0.1, 0, 0.2});
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_TRUE(waitFor([&] { return twin.lines("api=1003") >= 1; }, 1.0)) << twin.output();
    EXPECT_TRUE(waitFor([&] { return sweeps >= 2 && frames >= 2; }, 2.0)) << sweeps << " sweeps, " << frames << " frames";
    link.disconnect();
    twin.stop();

    EXPECT_EQ(twin.lines("api=1004 (StandUp)"), 1u) << twin.output();
    EXPECT_GE(twin.lines("api=1008 (Move)"), 8u) << twin.output();
    EXPECT_GE(twin.lines("videohub api=1001"), 2u) << twin.output();
    EXPECT_EQ(twin.lines("done"), 1u);
}

}  // namespace
}  // namespace sitewalk::robot::go2::testing
