#pragma once
// Time stamps shared by every library: nanoseconds on one clock per source.
// Robot data carries the robot's (or simulator's) clock; wall time is only for records.
#include <chrono>
#include <cstdint>

namespace sitewalk::core {

struct Timestamp {
    std::int64_t ns = 0;

    static constexpr Timestamp fromSeconds(double s) { return {static_cast<std::int64_t>(s * 1e9)}; }
    static constexpr Timestamp fromMillis(std::int64_t ms) { return {ms * 1'000'000}; }
    constexpr double seconds() const { return static_cast<double>(ns) * 1e-9; }
    constexpr std::int64_t millis() const { return ns / 1'000'000; }

    constexpr auto operator<=>(const Timestamp&) const = default;
    constexpr Timestamp operator+(double dt_s) const { return {ns + static_cast<std::int64_t>(dt_s * 1e9)}; }
    constexpr double operator-(Timestamp other) const { return static_cast<double>(ns - other.ns) * 1e-9; }
};

// Nanoseconds since the epoch, for records of when something happened on this machine.
inline Timestamp wallNow() {
    using namespace std::chrono;
    return {duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count()};
}

// A monotonic clock for time-outs and latencies (never goes back).
inline Timestamp steadyNow() {
    using namespace std::chrono;
    return {duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count()};
}

}  // namespace sitewalk::core
