// go2_twin: plays a Unitree Go2 over DDS on this machine, for trying the console without a
// robot. Prints every request it gets (time, service, api id) on stdout.
//
//   go2_twin [--interface lo] [--domain 1] [--duration s] [--cloud-hz 10] [--lidar-topic t]
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "go2_twin.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
    using sitewalk::robot::go2::testing::Go2Twin;
    Go2Twin::Config config;
    config.dds.network_interface = "lo";
    config.dds.domain_id = 1;
    config.cloud_rate_hz = 10;
    config.print_requests = true;
    double duration = 0;  // 0: until Ctrl-C
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
        if (a == "--interface" && v) config.dds.network_interface = argv[++i];
        else if (a == "--domain" && v) config.dds.domain_id = std::atoi(argv[++i]);
        else if (a == "--duration" && v) duration = std::atof(argv[++i]);
        else if (a == "--cloud-hz" && v) config.cloud_rate_hz = std::atof(argv[++i]);
        else if (a == "--lidar-topic" && v) config.dds.lidar_topic = argv[++i];
        else {
            std::fprintf(stderr, "usage: %s [--interface lo] [--domain 1] [--duration s] [--cloud-hz 10] "
                                 "[--lidar-topic rt/utlidar/cloud]\n", argv[0]);
            return 2;
        }
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    Go2Twin twin(config);
    std::string error;
    if (!twin.start(&error)) {
        std::fprintf(stderr, "go2_twin: %s\n", error.c_str());
        return 1;
    }
    std::printf("ready interface=%s domain=%d\n", config.dds.network_interface.c_str(), config.dds.domain_id);
    std::fflush(stdout);
    const auto start = std::chrono::steady_clock::now();
    while (!g_stop) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (duration > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(duration)) break;
    }
    twin.stop();
    std::printf("done\n");
    return 0;
}
