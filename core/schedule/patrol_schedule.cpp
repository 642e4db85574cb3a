#include "core/schedule/patrol_schedule.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>

namespace sitewalk::core {

namespace {

namespace ch = std::chrono;

const char* const kDays[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return s;
}

int dayIndex(const std::string& name) {
    for (int i = 0; i < 7; ++i)
        if (name == kDays[i]) return i;
    return -1;
}

std::optional<unsigned> parseDays(const std::string& text) {
    if (text == "daily" || text == "every-day") return 0x7fu;
    if (text == "weekdays") return 0x1fu;
    if (text == "weekends") return 0x60u;
    unsigned mask = 0;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string part = text.substr(at, comma - at);
        const std::size_t dash = part.find('-');
        const int a = dayIndex(part.substr(0, dash));
        const int b = dash == std::string::npos ? a : dayIndex(part.substr(dash + 1));
        if (a < 0 || b < 0) return std::nullopt;
        for (int d = a;; d = (d + 1) % 7) {  // "sat-mon" wraps over the week's end
            mask |= 1u << d;
            if (d == b) break;
        }
        at = comma + 1;
    }
    return mask ? std::optional<unsigned>(mask) : std::nullopt;
}

std::optional<int> parseClock(const std::string& t) {
    int h = 0, m = 0;
    char tail = 0;
    if (std::sscanf(t.c_str(), "%d:%d%c", &h, &m, &tail) != 2) return std::nullopt;
    if (h < 0 || m < 0 || m > 59 || h > 24 || (h == 24 && m != 0)) return std::nullopt;
    return h * 60 + m;
}

std::string clockText(int minute) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02d:%02d", minute / 60, minute % 60);
    return buf;
}

long utcOffsetAt(EpochSeconds t) {
    const std::time_t tt = static_cast<std::time_t>(t);
    std::tm tm{};
    localtime_r(&tt, &tm);
    return tm.tm_gmtoff;
}

EpochSeconds naiveSeconds(int year, unsigned month, unsigned day, int minute) {
    const ch::sys_days d{ch::year{year} / ch::month{month} / ch::day{day}};
    return d.time_since_epoch().count() * 86400LL + minute * 60LL;
}

// The runs of one local day, in order, without repeats.
std::vector<EpochSeconds> runsOfDay(const PatrolSchedule& s, ch::year_month_day date) {
    const int wd = static_cast<int>(ch::weekday{ch::sys_days{date}}.iso_encoding()) - 1;
    std::vector<EpochSeconds> out;
    const int y = static_cast<int>(date.year());
    const unsigned mo = static_cast<unsigned>(date.month()), d = static_cast<unsigned>(date.day());
    for (const PatrolWindow& w : s.windows) {
        if (!(w.days & (1u << wd))) continue;
        for (int m = w.from_minute; m < w.to_minute; m += s.every_minutes) {
            auto at = localInstants(y, mo, d, m);
            // The skipped hour: the run goes when the clocks jump, the first minute that exists.
            for (int later = m + 1; at.empty() && later <= m + 180; ++later) at = localInstants(y, mo, d, later);
            if (!at.empty()) out.push_back(at.front());
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

}  // namespace

std::string scheduleProblem(const PatrolSchedule& s) {
    if (s.every_minutes < 1 || s.every_minutes > 1440) return "the period is 1 minute to 24 hours";
    if (s.windows.empty()) return "a patrol needs at least one daily window";
    for (const auto& w : s.windows)
        if (!(w.days & 0x7f) || w.from_minute < 0 || w.to_minute > 1440 || w.to_minute <= w.from_minute)
            return "a window runs on at least one weekday, from a time to a later one on the same day";
    if (!(s.min_battery_percent >= 0 && s.min_battery_percent < 100)) return "the battery threshold is 0 to 99 percent";
    return "";
}

std::optional<PatrolWindow> parseWindow(const std::string& text_in) {
    const std::string text = lower(text_in);
    const std::size_t space = text.find(' ');
    if (space == std::string::npos) return std::nullopt;
    const auto days = parseDays(text.substr(0, space));
    const std::string span = text.substr(text.find_first_not_of(' ', space));
    const std::size_t dash = span.find('-');
    if (!days || dash == std::string::npos) return std::nullopt;
    const auto from = parseClock(span.substr(0, dash)), to = parseClock(span.substr(dash + 1));
    if (!from || !to || *to <= *from) return std::nullopt;
    return PatrolWindow{*days, *from, *to};
}

std::string windowText(const PatrolWindow& w) {
    std::string days;
    if ((w.days & 0x7f) == 0x7f) {
        days = "daily";
    } else {
        for (int d = 0; d < 7; ++d) {
            if (!(w.days & (1u << d))) continue;
            int e = d;
            while (e + 1 < 7 && (w.days & (1u << (e + 1)))) ++e;
            days += (days.empty() ? "" : ",") + std::string(kDays[d]) + (e > d ? "-" + std::string(kDays[e]) : "");
            d = e;
        }
    }
    return days + " " + clockText(w.from_minute) + "-" + clockText(w.to_minute);
}

std::optional<int> parsePeriodMinutes(const std::string& text) {
    int n = 0;
    char unit = 'm', tail = 0;
    const int got = std::sscanf(text.c_str(), "%d%c%c", &n, &unit, &tail);
    if (got < 1 || got > 2 || n <= 0) return std::nullopt;
    if (unit == 'h') n *= 60;
    else if (unit != 'm') return std::nullopt;
    if (n > 1440) return std::nullopt;
    return n;
}

std::vector<EpochSeconds> localInstants(int year, unsigned month, unsigned day, int minute) {
    const EpochSeconds naive = naiveSeconds(year, month, day, minute);
    // The offsets in force half a day either side cover every real zone's transitions.
    std::vector<EpochSeconds> out;
    for (const long offset : {utcOffsetAt(naive - 14 * 3600), utcOffsetAt(naive + 14 * 3600)}) {
        const EpochSeconds t = naive - offset;
        if (utcOffsetAt(t) == offset && std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

LocalDateTime localDateTime(EpochSeconds t) {
    const std::time_t tt = static_cast<std::time_t>(t);
    std::tm tm{};
    localtime_r(&tt, &tm);
    return {tm.tm_year + 1900, static_cast<unsigned>(tm.tm_mon + 1), static_cast<unsigned>(tm.tm_mday),
            tm.tm_hour * 60 + tm.tm_min, (tm.tm_wday + 6) % 7};
}

std::optional<EpochSeconds> parseLocalTime(const std::string& text) {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    char sep = 0, tail = 0;
    if (std::sscanf(text.c_str(), "%d-%d-%d%c%d:%d%c", &y, &mo, &d, &sep, &h, &mi, &tail) != 6) return std::nullopt;
    if (sep != ' ' && sep != 'T') return std::nullopt;
    const ch::year_month_day date{ch::year{y} / ch::month{static_cast<unsigned>(mo)} / ch::day{static_cast<unsigned>(d)}};
    if (!date.ok() || h < 0 || h > 23 || mi < 0 || mi > 59) return std::nullopt;
    const auto at = localInstants(y, static_cast<unsigned>(mo), static_cast<unsigned>(d), h * 60 + mi);
    if (at.empty()) return std::nullopt;
    return at.front();
}

std::string localTimeText(EpochSeconds t) {
    const LocalDateTime l = localDateTime(t);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02u %s", l.year, l.month, l.day, clockText(l.minute).c_str());
    return buf;
}

std::optional<EpochSeconds> nextRunAtOrAfter(const PatrolSchedule& s, EpochSeconds t) {
    if (!scheduleProblem(s).empty()) return std::nullopt;
    const LocalDateTime l = localDateTime(t);
    // From the day before: a run of yesterday's local date cannot be after t, but a day's runs
    // are found whole whatever the offset.
    ch::sys_days day = ch::sys_days{ch::year{l.year} / ch::month{l.month} / ch::day{l.day}} - ch::days{1};
    for (int i = 0; i < 10; ++i, day += ch::days{1})
        for (const EpochSeconds run : runsOfDay(s, ch::year_month_day{day}))
            if (run >= t) return run;
    return std::nullopt;
}

std::vector<EpochSeconds> runsBetween(const PatrolSchedule& s, EpochSeconds from, EpochSeconds to) {
    std::vector<EpochSeconds> out;
    for (auto next = nextRunAtOrAfter(s, from); next && *next < to; next = nextRunAtOrAfter(s, *next + 1)) out.push_back(*next);
    return out;
}

const char* toString(PatrolOutcome o) {
    switch (o) {
        case PatrolOutcome::Ran: return "ran";
        case PatrolOutcome::Failed: return "failed";
        case PatrolOutcome::SkippedBusy: return "skipped_busy";
        case PatrolOutcome::SkippedLost: return "skipped_lost";
        case PatrolOutcome::SkippedBattery: return "skipped_battery";
    }
    return "ran";
}

std::optional<PatrolOutcome> patrolOutcomeFromString(const std::string& s) {
    for (auto o : {PatrolOutcome::Ran, PatrolOutcome::Failed, PatrolOutcome::SkippedBusy, PatrolOutcome::SkippedLost,
                   PatrolOutcome::SkippedBattery})
        if (s == toString(o)) return o;
    return std::nullopt;
}

PatrolOutcome decideRun(const PatrolSchedule& s, const RobotCondition& r) {
    if (r.busy) return PatrolOutcome::SkippedBusy;
    if (r.lost) return PatrolOutcome::SkippedLost;
    if (s.min_battery_percent > 0 && (!r.battery_percent || *r.battery_percent <= s.min_battery_percent))
        return PatrolOutcome::SkippedBattery;
    return PatrolOutcome::Ran;
}

}  // namespace sitewalk::core
