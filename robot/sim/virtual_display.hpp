#pragma once
// A private Xvfb for headless commands whose camera needs an X display: started only when
// DISPLAY is unset or unusable, stopped (by its own process id) on destruction. Owned by
// the command's main thread.
#include <optional>
#include <string>
#include <sys/types.h>

namespace sitewalk::robot::sim {

class VirtualDisplay {
public:
    // Ensures a usable display; returns an error message when none can be had.
    std::optional<std::string> ensure();
    ~VirtualDisplay();
    bool started() const { return pid_ > 0; }
    const std::string& name() const { return name_; }

private:
    pid_t pid_ = -1;
    std::string name_;
};

}  // namespace sitewalk::robot::sim
