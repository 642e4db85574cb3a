#pragma once
// Reads what a PDF needs to embed a JPEG as-is (/DCTDecode): size, components, bit depth.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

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

// The largest image the exports embed. An 8K video frame (7680 x 4320) fits; a header that
// claims 65535 x 65535 (4.3 gigapixels, some 13 GB for a reader to decode) does not.
inline constexpr int kMaxEmbeddedSide = 8192;
inline constexpr long long kMaxEmbeddedPixels = 40'000'000;
bool tooLargeToEmbed(const JpegInfo& info);
// "65535 x 65535 pixels", for the note that says why an image is not shown.
std::string pixelSize(const JpegInfo& info);

}  // namespace sitewalk::core::review
