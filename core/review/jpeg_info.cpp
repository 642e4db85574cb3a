#include "core/review/jpeg_info.hpp"

namespace sitewalk::core::review {

std::optional<JpegInfo> readJpegInfo(std::span<const std::uint8_t> b) {
    if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return std::nullopt;
    JpegInfo info;
    std::size_t i = 2;
    while (i + 4 <= b.size()) {
        if (b[i] != 0xFF) return std::nullopt;
        const std::uint8_t marker = b[i + 1];
        if (marker == 0xFF) {  // fill byte
            ++i;
            continue;
        }
        if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
            i += 2;
            continue;
        }
        const std::size_t len = (static_cast<std::size_t>(b[i + 2]) << 8) | b[i + 3];
        if (len < 2 || i + 2 + len > b.size()) return std::nullopt;
        const std::uint8_t* seg = b.data() + i + 4;
        if (marker == 0xEE && len >= 7 && seg[0] == 'A' && seg[1] == 'd' && seg[2] == 'o' &&
            seg[3] == 'b' && seg[4] == 'e') {
            info.adobe = true;
        }
        // Baseline, extended and progressive Huffman frames; PDF readers decode these.
        if (marker == 0xC0 || marker == 0xC1 || marker == 0xC2) {
            if (len < 8) return std::nullopt;
            info.bits = seg[0];
            info.height = (seg[1] << 8) | seg[2];
            info.width = (seg[3] << 8) | seg[4];
            info.components = seg[5];
            if (info.width <= 0 || info.height <= 0) return std::nullopt;
            if (info.bits != 8) return std::nullopt;  // /DCTDecode in a PDF is 8 bits per component
            if (info.components != 1 && info.components != 3 && info.components != 4)
                return std::nullopt;
            return info;
        }
        if (marker >= 0xC3 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 &&
            marker != 0xCC) {
            return std::nullopt;  // lossless or arithmetic coding
        }
        if (marker == 0xDA || marker == 0xD9) return std::nullopt;  // scan before frame
        i += 2 + len;
    }
    return std::nullopt;
}

bool tooLargeToEmbed(const JpegInfo& info) {
    return info.width > kMaxEmbeddedSide || info.height > kMaxEmbeddedSide ||
           static_cast<long long>(info.width) * info.height > kMaxEmbeddedPixels;
}

std::string pixelSize(const JpegInfo& info) {
    return std::to_string(info.width) + " x " + std::to_string(info.height) + " pixels";
}

}  // namespace sitewalk::core::review
