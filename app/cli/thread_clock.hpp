#pragma once
// The thread CPU clock (app/common/thread_clock.hpp) under the name nav_motion_driver.cpp uses.
#include "app/common/thread_clock.hpp"

namespace sitewalk::cli {

using app::threadCpuMs;

}  // namespace sitewalk::cli
