#pragma once
#include <stdexcept>

namespace sitewalk::ai::video {

// A video that cannot be imported; what() says why and what to do.
class VideoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace sitewalk::ai::video
