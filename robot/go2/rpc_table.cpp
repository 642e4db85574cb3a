#include "robot/go2/rpc_table.hpp"

#include <chrono>

namespace sitewalk::robot::go2 {

std::int64_t RequestIdClock::next() {
    const std::int64_t now = core::steadyNow().ns;
    std::int64_t last = last_.load();
    std::int64_t id;
    do {
        id = now > last ? now : last + 1;
    } while (!last_.compare_exchange_weak(last, id));
    return id;
}

void PendingRequests::expect(std::int64_t id) {
    std::lock_guard lock(mutex_);
    table_.emplace(id, std::nullopt);
}

bool PendingRequests::deliver(std::int64_t id, RpcReply reply) {
    {
        std::lock_guard lock(mutex_);
        auto it = table_.find(id);
        if (it == table_.end() || it->second) return false;
        it->second = std::move(reply);
    }
    cv_.notify_all();
    return true;
}

std::optional<RpcReply> PendingRequests::wait(std::int64_t id, double timeout_s) {
    std::unique_lock lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(timeout_s));
    cv_.wait_until(lock, deadline, [&] {
        auto it = table_.find(id);
        return closed_ || it == table_.end() || it->second.has_value();
    });
    std::optional<RpcReply> reply;
    if (auto it = table_.find(id); it != table_.end()) {
        reply = std::move(it->second);
        table_.erase(it);
    }
    return reply;
}

void PendingRequests::cancel(std::int64_t id) {
    std::lock_guard lock(mutex_);
    table_.erase(id);
}

void PendingRequests::close() {
    {
        std::lock_guard lock(mutex_);
        closed_ = true;
    }
    cv_.notify_all();
}

void PendingRequests::reopen() {
    std::lock_guard lock(mutex_);
    closed_ = false;
    table_.clear();
}

std::size_t PendingRequests::size() const {
    std::lock_guard lock(mutex_);
    return table_.size();
}

}  // namespace sitewalk::robot::go2
