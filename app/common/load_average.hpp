#pragma once
// The one-minute load average (/proc/loadavg), printed beside timings so a reader can judge
// them on a shared machine; -1 where it cannot be read. Header only: the benches and the
// console's tests both use it.
#include <fstream>

namespace sitewalk::app {

inline double loadAverage() {
    double one = -1;
    std::ifstream("/proc/loadavg") >> one;
    return one;
}

}  // namespace sitewalk::app
