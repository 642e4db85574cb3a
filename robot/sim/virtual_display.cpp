#include "robot/sim/virtual_display.hpp"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "robot/sim/camera_renderer.hpp"

namespace sitewalk::robot::sim {

std::optional<std::string> VirtualDisplay::ensure() {
    if (!CameraRenderer::displayProblem()) return std::nullopt;
    const char* xvfb = "/usr/bin/Xvfb";
    if (!std::filesystem::exists(xvfb))
        return std::string("no X display for the simulated camera and Xvfb is not installed: install the "
                           "'xvfb' package, or run under `xvfb-run -a <command>`");
    for (int n = 90; n < 140; ++n) {
        if (std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock") ||
            std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n)))
            continue;
        const std::string disp = ":" + std::to_string(n);
        const pid_t pid = fork();
        if (pid < 0) break;
        if (pid == 0) {
            execl(xvfb, "Xvfb", disp.c_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp", "-noreset",
                  static_cast<char*>(nullptr));
            _exit(127);
        }
        pid_ = pid;
        name_ = disp;
        setenv("DISPLAY", disp.c_str(), 1);
        unsetenv("XAUTHORITY");
        for (int i = 0; i < 100; ++i) {  // up to 5 s for the server to come up
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            if (!CameraRenderer::displayProblem()) return std::nullopt;
            int status = 0;
            if (waitpid(pid, &status, WNOHANG) == pid) break;  // died (display taken): next number
        }
        kill(pid, SIGTERM);
        waitpid(pid, nullptr, 0);
        pid_ = -1;
    }
    return std::string("could not start Xvfb for the simulated camera: run under `xvfb-run -a <command>`");
}

VirtualDisplay::~VirtualDisplay() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
    }
}

}  // namespace sitewalk::robot::sim
