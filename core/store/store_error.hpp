#pragma once
#include <stdexcept>
#include <string>

namespace sitewalk::core {

// What went wrong, in words an inspector can act on. `kind` lets callers react.
class StoreError : public std::runtime_error {
public:
    enum class Kind { NotAnInspection, NewerSchema, ReadOnly, DiskFull, Corrupt, Busy, Io, Invalid };
    StoreError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    Kind kind() const { return kind_; }

private:
    Kind kind_;
};

}  // namespace sitewalk::core
