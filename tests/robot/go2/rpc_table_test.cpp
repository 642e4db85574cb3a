#include "robot/go2/rpc_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

namespace sitewalk::robot::go2 {
namespace {

TEST(RequestIdClock, ids_are_nanoseconds_and_strictly_increasing_across_threads) {
    RequestIdClock clock;
    const std::int64_t before = core::steadyNow().ns;
    std::vector<std::vector<std::int64_t>> per_thread(4);
    std::vector<std::thread> threads;
    for (auto& ids : per_thread)
        threads.emplace_back([&] { for (int i = 0; i < 2000; ++i) ids.push_back(clock.next()); });
    for (auto& t : threads) t.join();
    std::vector<std::int64_t> all;
    for (auto& ids : per_thread) {
        EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
        all.insert(all.end(), ids.begin(), ids.end());
    }
    std::sort(all.begin(), all.end());
    EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "duplicate id";
    EXPECT_GE(all.front(), before);
}

TEST(PendingRequests, reply_reaches_the_waiter_of_its_id_only) {
    PendingRequests table;
    table.expect(1);
    table.expect(2);
    std::thread replier([&] {
        RpcReply r;
        r.code = 3204;
        EXPECT_TRUE(table.deliver(2, r));
    });
    const auto reply = table.wait(2, 1.0);
    replier.join();
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->code, 3204);
    EXPECT_EQ(table.size(), 1u);  // id 1 still waits
}

TEST(PendingRequests, reply_for_an_unknown_id_is_refused) {
    PendingRequests table;
    table.expect(5);
    EXPECT_FALSE(table.deliver(6, RpcReply{}));
    EXPECT_TRUE(table.deliver(5, RpcReply{}));
    EXPECT_FALSE(table.deliver(5, RpcReply{})) << "a duplicate reply";
}

TEST(PendingRequests, wait_times_out_empty_and_forgets_the_id) {
    PendingRequests table;
    table.expect(7);
    const auto t0 = core::steadyNow();
    EXPECT_FALSE(table.wait(7, 0.05));
    EXPECT_GE(core::steadyNow() - t0, 0.045);
    EXPECT_EQ(table.size(), 0u);
    EXPECT_FALSE(table.deliver(7, RpcReply{})) << "a late reply finds nobody";
}

TEST(PendingRequests, close_wakes_waiters_at_once) {
    PendingRequests table;
    table.expect(8);
    std::thread closer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        table.close();
    });
    const auto t0 = core::steadyNow();
    EXPECT_FALSE(table.wait(8, 5.0));
    closer.join();
    EXPECT_LT(core::steadyNow() - t0, 1.0);
}

}  // namespace
}  // namespace sitewalk::robot::go2
