#pragma once
// A camera frame as it travels between libraries: encoded bytes (JPEG) plus what is
// known about it. Decoding is the consumer's business (OpenCV in ai/, Qt in app/).
#include <cstdint>
#include <string>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::core {

struct EncodedImage {
    Timestamp stamp;
    int width = 0;
    int height = 0;
    std::string encoding = "jpeg";
    std::vector<std::uint8_t> bytes;
};

// A reference to an image stored as a file (e.g. inside an inspection folder).
struct ImageRef {
    std::string path;  // relative to the inspection folder when stored there
    int width = 0;
    int height = 0;
    Timestamp stamp;
};

}  // namespace sitewalk::core
