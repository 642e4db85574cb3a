#pragma once
// When a patrol's route runs: every N minutes or hours inside daily windows on chosen weekdays,
// in the local time of the computer that runs it (the process's time zone), and whether the
// robot may go when a run is due (battery above the threshold, not busy, not lost). Pure
// functions of a schedule and a clock reading, so the CLI's simulated clock and the console's
// wall clock ask the same questions. Any thread.
//
// Local times are wall-clock times: a 07:00 run stays at 07:00 across a DST change. A run whose
// local time does not exist (the hour the clocks skip) runs when the clocks jump; one whose
// local time happens twice (the hour repeated) runs once, the first time.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sitewalk::core {

// One daily window: on the weekdays in `days` (bit 0 = Monday ... bit 6 = Sunday), runs start at
// `from_minute` and then every period while before `to_minute` (minutes of the local day,
// 0..1440; to > from).
struct PatrolWindow {
    unsigned days = 0x1f;  // Monday to Friday
    int from_minute = 7 * 60;
    int to_minute = 17 * 60;
    bool operator==(const PatrolWindow&) const = default;
};

struct PatrolSchedule {
    int every_minutes = 60;             // 1 .. 1440
    std::vector<PatrolWindow> windows;  // at least one
    double min_battery_percent = 0;     // a run is skipped at or below it (0: never for the battery)
    bool operator==(const PatrolSchedule&) const = default;
};

// "" when the schedule can run; otherwise what is wrong, in English for logs (callers that show
// it check the fields themselves).
std::string scheduleProblem(const PatrolSchedule& schedule);

// Text forms, as the CLI takes and the store keeps them.
// A window: "mon-fri 07:00-17:00", "sat,sun 09:00-12:30", "daily 00:00-24:00".
std::optional<PatrolWindow> parseWindow(const std::string& text);
std::string windowText(const PatrolWindow& window);
// A period: "10m", "2h", "90" (minutes).
std::optional<int> parsePeriodMinutes(const std::string& text);

// Seconds since the Unix epoch (UTC).
using EpochSeconds = std::int64_t;

// The instants a local date and minute of the day name in the process's time zone: none in the
// hour the clocks skip, two in the hour they repeat, otherwise one. `minute` may be 1440
// (midnight after). Earliest first.
std::vector<EpochSeconds> localInstants(int year, unsigned month, unsigned day, int minute);
// The local calendar date and minute of the day at `t`.
struct LocalDateTime {
    int year = 1970;
    unsigned month = 1, day = 1;
    int minute = 0;     // of the day
    int weekday = 0;    // 0 = Monday
};
LocalDateTime localDateTime(EpochSeconds t);
// "2026-12-14 07:00" (local) -> instant; none when malformed or in the skipped hour.
std::optional<EpochSeconds> parseLocalTime(const std::string& text);
std::string localTimeText(EpochSeconds t);  // "2026-12-14 07:00"

// The first run due at or after `t`, within the next 8 days; none when the schedule has none.
std::optional<EpochSeconds> nextRunAtOrAfter(const PatrolSchedule& schedule, EpochSeconds t);
// Every run due in [from, to), in order.
std::vector<EpochSeconds> runsBetween(const PatrolSchedule& schedule, EpochSeconds from, EpochSeconds to);

// What the robot is doing when a run falls due.
struct RobotCondition {
    bool busy = false;                  // another mission, the operator driving, a run still going
    bool lost = false;                  // its position on the site's map is not known
    std::optional<double> battery_percent;  // none: not known
};
enum class PatrolOutcome { Ran, Failed, SkippedBusy, SkippedLost, SkippedBattery };
const char* toString(PatrolOutcome o);  // "ran", "failed", "skipped_busy", "skipped_lost", "skipped_battery"
std::optional<PatrolOutcome> patrolOutcomeFromString(const std::string& s);
// Whether a due run goes (Ran) or is skipped, and why. Busy first (the robot is not ours),
// then lost (it cannot walk a route it cannot find), then the battery (unknown counts as low
// when there is a threshold).
PatrolOutcome decideRun(const PatrolSchedule& schedule, const RobotCondition& robot);

}  // namespace sitewalk::core
