#pragma once
// CPU time of the calling thread, for figures measured "on one core" on a shared machine.
// Header only: the benchmarks and the CLI's navigation driver both read it.
#include <ctime>

namespace sitewalk::app {

inline double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

}  // namespace sitewalk::app
