#pragma once
// The robot's side of the Go2 DDS link, for tests and demos without a robot: publishes
// SportModeState_ and LowState_, answers sport and videohub requests (keeping a log of
// every request with its arrival time), publishes PointCloud2. Same IDL as the link.
//
// Runs its own thread between start() and stop(); every method is thread-safe.
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/types/time.hpp"
#include "robot/go2/dds_participant.hpp"
#include "robot/go2/go2_settings.hpp"
#include "robot/go2/point_cloud2_decoder.hpp"

namespace sitewalk::robot::go2::testing {

struct TwinRequest {
    std::string service;  // "sport" or "videohub"
    std::int64_t id = 0;
    std::int64_t api_id = 0;
    bool noreply = false;
    std::string parameter;
    core::Timestamp received;  // steady clock
};

// A PointCloud2 to publish as it is, malformed or not.
struct TwinCloud {
    std::uint32_t height = 1, width = 0;
    struct Field {
        std::string name;
        std::uint32_t offset;
        std::uint8_t datatype;
        std::uint32_t count = 1;
    };
    std::vector<Field> fields;
    bool is_bigendian = false;
    std::uint32_t point_step = 0, row_step = 0;
    std::vector<std::uint8_t> data;
    core::Timestamp stamp;
};

// A well-formed sweep: n points on a ring of radius r, fields x y z intensity ring time.
TwinCloud makeRingCloud(int n, float radius, core::Timestamp stamp);

class Go2Twin {
public:
    struct Config {
        Go2Settings dds;                  // domain id and interface, as the link's
        double state_rate_hz = 100;
        double low_state_rate_hz = 10;
        double cloud_rate_hz = 0;         // periodic ring clouds (0: only publishCloud())
        bool print_requests = false;      // one stdout line per request (the twin program)
    };

    explicit Go2Twin(Config config);
    ~Go2Twin();

    // False with `error` set when DDS could not start.
    bool start(std::string* error);
    void stop();

    // Robot behaviour.
    void setMode(std::uint8_t unitree_mode) { mode_ = unitree_mode; }
    std::uint8_t mode() const { return mode_; }
    void pauseState(bool paused) { paused_ = paused; }  // simulates a cut cable
    void setReplyCode(std::int64_t api_id, std::int32_t code);
    void setSilent(bool silent) { silent_ = silent; }  // receives but never answers
    void setBattery(int percent, float volts);

    void publishCloud(const TwinCloud& cloud);

    std::vector<TwinRequest> requests() const;
    std::vector<TwinRequest> requests(std::int64_t api_id) const;
    std::uint64_t statesPublished() const { return states_published_; }

private:
    struct Dds;
    void run();
    void answer(const std::string& service, const void* request);

    Config config_;
    std::unique_ptr<Dds> dds_;
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::atomic<std::uint8_t> mode_{1};
    std::atomic<bool> paused_{false};
    std::atomic<bool> silent_{false};
    std::atomic<int> battery_percent_{87};
    std::atomic<float> battery_volts_{28.9f};
    std::atomic<std::uint64_t> states_published_{0};
    mutable std::mutex mutex_;
    std::map<std::int64_t, std::int32_t> reply_codes_;
    std::vector<TwinRequest> log_;
    std::vector<std::uint8_t> jpeg_;
    core::Timestamp start_;
};

}  // namespace sitewalk::robot::go2::testing
