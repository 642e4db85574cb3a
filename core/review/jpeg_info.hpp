#pragma once
// Reads what a PDF needs to embed a JPEG as-is (/DCTDecode): size, components, bit depth.
#include <cstdint>
#include <optional>
#include <span>

namespace sitewalk::core::review {

struct JpegInfo {
    int width = 0;
    int height = 0;
    int components = 0;  // 1 gray, 3 YCbCr/RGB, 4 CMYK
    int bits = 8;
    bool adobe = false;  // an Adobe APP14 marker (CMYK JPEGs from Adobe are inverted)
};

// Scans the markers up to the first start-of-frame. nullopt when `bytes` is not a JPEG
// a PDF reader can decode (e.g. arithmetic coding, truncated file, not a JPEG).
std::optional<JpegInfo> readJpegInfo(std::span<const std::uint8_t> bytes);

}  // namespace sitewalk::core::review
