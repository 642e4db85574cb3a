// A patrol's schedule: daily windows on weekdays, the period, local wall-clock times across
// DST changes (Europe/Madrid's real rules from tzdata), and the battery, busy and lost skips.
#include <gtest/gtest.h>

#include <cstdlib>
#include <ctime>

#include "core/schedule/patrol_schedule.hpp"

using namespace sitewalk::core;

namespace {

// The process's zone is the schedule's: every test here runs in Madrid's.
class PatrolScheduleTest : public ::testing::Test {
protected:
    void SetUp() override {
        ::setenv("TZ", "Europe/Madrid", 1);
        ::tzset();
    }
};

EpochSeconds at(const std::string& local) {
    const auto t = parseLocalTime(local);
    EXPECT_TRUE(t) << local;
    return t.value_or(0);
}

PatrolSchedule weekdays(int every, int from, int to, double battery = 0) {
    return {every, {PatrolWindow{0x1f, from, to}}, battery};
}

std::vector<std::string> texts(const std::vector<EpochSeconds>& runs) {
    std::vector<std::string> out;
    for (auto r : runs) out.push_back(localTimeText(r));
    return out;
}

}  // namespace

TEST_F(PatrolScheduleTest, windows_and_periods_read_and_print_as_a_user_writes_them) {
    const auto w = parseWindow("Mon-Fri 07:00-17:00");
    ASSERT_TRUE(w);
    EXPECT_EQ(*w, (PatrolWindow{0x1f, 420, 1020}));
    EXPECT_EQ(windowText(*w), "mon-fri 07:00-17:00");
    EXPECT_EQ(windowText(*parseWindow("sat,sun 09:00-12:30")), "sat-sun 09:00-12:30");
    EXPECT_EQ(windowText(*parseWindow("daily 00:00-24:00")), "daily 00:00-24:00");
    EXPECT_EQ(parseWindow("mon,wed,fri 06:00-07:00")->days, 0x15u);
    EXPECT_EQ(parseWindow("sat-mon 06:00-07:00")->days, 0x61u);  // wraps over the week's end
    EXPECT_FALSE(parseWindow("mon-fri 17:00-07:00"));  // a window ends later the same day
    EXPECT_FALSE(parseWindow("funday 07:00-08:00"));
    EXPECT_FALSE(parseWindow("mon 07:00-25:00"));
    EXPECT_FALSE(parseWindow("mon"));
    EXPECT_EQ(parsePeriodMinutes("10m"), 10);
    EXPECT_EQ(parsePeriodMinutes("2h"), 120);
    EXPECT_EQ(parsePeriodMinutes("45"), 45);
    EXPECT_FALSE(parsePeriodMinutes("0m"));
    EXPECT_FALSE(parsePeriodMinutes("25h"));
    EXPECT_FALSE(parsePeriodMinutes("10s"));
    EXPECT_EQ(scheduleProblem(weekdays(10, 420, 1020)), "");
    EXPECT_NE(scheduleProblem({10, {}, 0}), "");
    EXPECT_NE(scheduleProblem(weekdays(10, 420, 1020, 100)), "");
}

TEST_F(PatrolScheduleTest, runs_fall_in_the_windows_on_their_weekdays_only) {
    const PatrolSchedule s = weekdays(120, 7 * 60, 17 * 60);  // every 2 h, 07:00-17:00, Monday to Friday
    // 2026-12-14 is a Monday.
    EXPECT_EQ(texts(runsBetween(s, at("2026-12-14 00:00"), at("2026-12-15 00:00"))),
              (std::vector<std::string>{"2026-12-14 07:00", "2026-12-14 09:00", "2026-12-14 11:00", "2026-12-14 13:00",
                                        "2026-12-14 15:00"}));  // 17:00 closes the window: no run then
    EXPECT_EQ(localTimeText(*nextRunAtOrAfter(s, at("2026-12-14 07:00"))), "2026-12-14 07:00");  // at, or after
    EXPECT_EQ(localTimeText(*nextRunAtOrAfter(s, at("2026-12-14 07:01"))), "2026-12-14 09:00");
    EXPECT_EQ(localTimeText(*nextRunAtOrAfter(s, at("2026-12-18 16:00"))), "2026-12-21 07:00");  // Friday evening -> Monday
    EXPECT_TRUE(runsBetween(s, at("2026-12-19 00:00"), at("2026-12-21 00:00")).empty());      // the weekend
    PatrolSchedule two = s;
    two.windows.push_back(*parseWindow("sat 10:00-11:00"));
    EXPECT_EQ(localTimeText(*nextRunAtOrAfter(two, at("2026-12-18 16:00"))), "2026-12-19 10:00");
    EXPECT_FALSE(nextRunAtOrAfter({10, {}, 0}, at("2026-12-14 00:00")));  // no window: never
}

TEST_F(PatrolScheduleTest, local_times_hold_across_daylight_saving_changes) {
    // Madrid: 2026-03-29 02:00 CET -> 03:00 CEST (the clocks skip an hour), 2026-10-25 03:00 CEST ->
    // 02:00 CET (they repeat one). Both are Sundays.
    const PatrolSchedule daily{60, {*parseWindow("daily 07:00-08:00")}, 0};
    const EpochSeconds before = *nextRunAtOrAfter(daily, at("2026-03-28 00:00"));
    const EpochSeconds after = *nextRunAtOrAfter(daily, before + 1);
    EXPECT_EQ(localTimeText(after), "2026-03-29 07:00");
    EXPECT_EQ(after - before, 23 * 3600);  // a 23-hour day, and still 07:00
    const EpochSeconds autumn = *nextRunAtOrAfter(daily, at("2026-10-25 00:00"));
    EXPECT_EQ(*nextRunAtOrAfter(daily, autumn + 1) - autumn, 24 * 3600);
    EXPECT_EQ(autumn - *nextRunAtOrAfter(daily, at("2026-10-24 00:00")), 25 * 3600);

    EXPECT_TRUE(localInstants(2026, 3, 29, 2 * 60 + 30).empty());      // 02:30 never happened
    EXPECT_EQ(localInstants(2026, 10, 25, 2 * 60 + 30).size(), 2u);    // 02:30 happened twice
    const PatrolSchedule night{30, {*parseWindow("sun 01:00-04:00")}, 0};
    // Spring: 02:00 and 02:30 do not exist and run when the clocks jump, once, with 03:00.
    const auto spring = runsBetween(night, at("2026-03-29 00:00"), at("2026-03-29 12:00"));
    EXPECT_EQ(texts(spring), (std::vector<std::string>{"2026-03-29 01:00", "2026-03-29 01:30", "2026-03-29 03:00",
                                                        "2026-03-29 03:30"}));
    // Autumn: 02:00 and 02:30 happen twice and run the first time only.
    const auto autumn_night = runsBetween(night, at("2026-10-25 00:00"), at("2026-10-25 12:00"));
    ASSERT_EQ(autumn_night.size(), 6u);
    EXPECT_EQ(autumn_night[2], localInstants(2026, 10, 25, 120).front());
    EXPECT_EQ(autumn_night[4] - autumn_night[3], 3600 + 1800);  // 02:30 (first) to 03:00 spans the repeated hour
    EXPECT_FALSE(parseLocalTime("2026-03-29 02:30"));
}

TEST_F(PatrolScheduleTest, a_due_run_is_skipped_when_busy_lost_or_low_on_battery) {
    const PatrolSchedule s = weekdays(10, 420, 1020, 30);
    EXPECT_EQ(decideRun(s, {false, false, 80.0}), PatrolOutcome::Ran);
    EXPECT_EQ(decideRun(s, {false, false, 30.0}), PatrolOutcome::SkippedBattery);  // at the threshold: skipped
    EXPECT_EQ(decideRun(s, {false, false, 30.5}), PatrolOutcome::Ran);
    EXPECT_EQ(decideRun(s, {false, false, std::nullopt}), PatrolOutcome::SkippedBattery);  // unknown counts as low
    EXPECT_EQ(decideRun(weekdays(10, 420, 1020, 0), {false, false, std::nullopt}), PatrolOutcome::Ran);
    EXPECT_EQ(decideRun(s, {true, true, 10.0}), PatrolOutcome::SkippedBusy);  // busy first
    EXPECT_EQ(decideRun(s, {false, true, 10.0}), PatrolOutcome::SkippedLost);
    for (auto o : {PatrolOutcome::Ran, PatrolOutcome::Failed, PatrolOutcome::SkippedBusy, PatrolOutcome::SkippedLost,
                   PatrolOutcome::SkippedBattery})
        EXPECT_EQ(patrolOutcomeFromString(toString(o)), o);
    EXPECT_FALSE(patrolOutcomeFromString("ran away"));
}
