#pragma once
// Request ids and the table of requests waiting for their reply. Unitree's services answer
// on a shared response topic; a reply belongs to the request whose identity.id it echoes.
// Thread-safe: callers wait in wait(); the DDS reader thread calls deliver().
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::robot::go2 {

// Monotonic nanosecond ids (as Unitree's SDK uses), strictly increasing even when two
// requests are made within one clock tick.
class RequestIdClock {
public:
    std::int64_t next();

private:
    std::atomic<std::int64_t> last_{0};
};

struct RpcReply {
    std::int64_t api_id = 0;
    std::int32_t code = 0;
    std::string data;
    std::vector<std::uint8_t> binary;
    core::Timestamp received;  // steady clock
};

class PendingRequests {
public:
    // Registers a request before it is sent, so a fast reply is never missed.
    void expect(std::int64_t id);
    // Hands a reply to its waiter. False when nobody waits for that id (another client's
    // reply, a late one, or a noreply request): the caller drops it.
    bool deliver(std::int64_t id, RpcReply reply);
    // Waits for the reply to `id` and forgets the id. Empty on time-out or close().
    std::optional<RpcReply> wait(std::int64_t id, double timeout_s);
    // Forgets an id without waiting.
    void cancel(std::int64_t id);
    // Wakes every waiter empty-handed (disconnect); reopen() undoes it.
    void close();
    void reopen();
    std::size_t size() const;

private:
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    std::unordered_map<std::int64_t, std::optional<RpcReply>> table_;
    bool closed_ = false;
};

}  // namespace sitewalk::robot::go2
