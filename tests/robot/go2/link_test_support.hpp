#pragma once
// Shared set-up of the loopback link tests: a twin and a link on one test's own domain.
#include <chrono>
#include <functional>
#include <thread>

#include "go2_twin.hpp"
#include "robot/go2/go2_dds_link.hpp"

namespace sitewalk::robot::go2::testing {

inline Go2Settings loopbackSettings(int domain_id) {
    Go2Settings s;
    s.network_interface = "lo";
    s.domain_id = domain_id;
    s.camera_rate_hz = 0;
    s.connect_timeout_s = 3.0;
    s.request_timeout_s = 0.5;
    return s;
}

// Polls `done` every 5 ms until it holds or `timeout_s` passes.
inline bool waitFor(const std::function<bool()>& done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return done();
}

}  // namespace sitewalk::robot::go2::testing
