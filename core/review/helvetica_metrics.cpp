#include "core/review/helvetica_metrics.hpp"

#include <array>
#include <cstdint>

namespace sitewalk::core::review {
namespace {

// Advance widths from Adobe's Helvetica and Helvetica-Bold font metrics, indexed by
// WinAnsi code - 32 (codes 127, 129, 141, 143, 144 and 157 are undefined: 0).
// kHelvetica: widths of WinAnsi codes 32..255 in 1/1000 em
constexpr std::array<std::uint16_t, 224> kHelvetica = {
    278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278, 278,
    556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584, 556,
    1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722, 778,
    667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469, 556,
    333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556, 556,
    556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584, 0,
    556, 0, 222, 556, 333, 1000, 556, 556, 333, 1000, 667, 333, 1000, 0, 611, 0,
    0, 222, 222, 333, 333, 350, 556, 1000, 333, 1000, 500, 333, 944, 0, 500, 667,
    278, 333, 556, 556, 556, 556, 260, 556, 333, 737, 370, 556, 584, 333, 737, 333,
    400, 584, 333, 333, 333, 578, 537, 278, 333, 333, 365, 556, 834, 834, 834, 611,
    667, 667, 667, 667, 667, 667, 1000, 722, 667, 667, 667, 667, 278, 278, 278, 278,
    722, 722, 778, 778, 778, 778, 778, 584, 778, 722, 722, 722, 722, 667, 667, 611,
    556, 556, 556, 556, 556, 556, 889, 500, 556, 556, 556, 556, 278, 278, 278, 278,
    556, 556, 556, 556, 556, 556, 556, 584, 611, 556, 556, 556, 556, 500, 556, 500,
};
// kHelveticaBold: widths of WinAnsi codes 32..255 in 1/1000 em
constexpr std::array<std::uint16_t, 224> kHelveticaBold = {
    278, 333, 474, 556, 556, 889, 722, 238, 333, 333, 389, 584, 278, 333, 278, 278,
    556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 333, 333, 584, 584, 584, 611,
    975, 722, 722, 722, 722, 667, 611, 778, 722, 278, 556, 722, 611, 833, 722, 778,
    667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 333, 278, 333, 584, 556,
    333, 556, 611, 556, 611, 556, 333, 611, 611, 278, 278, 556, 278, 889, 611, 611,
    611, 611, 389, 556, 333, 611, 556, 778, 556, 556, 500, 389, 280, 389, 584, 0,
    556, 0, 278, 556, 500, 1000, 556, 556, 333, 1000, 667, 333, 1000, 0, 611, 0,
    0, 278, 278, 500, 500, 350, 556, 1000, 333, 1000, 556, 333, 944, 0, 500, 667,
    278, 333, 556, 556, 556, 556, 280, 556, 333, 737, 370, 556, 584, 333, 737, 333,
    400, 584, 333, 333, 333, 611, 556, 278, 333, 333, 365, 556, 834, 834, 834, 611,
    722, 722, 722, 722, 722, 722, 1000, 722, 667, 667, 667, 667, 278, 278, 278, 278,
    722, 722, 778, 778, 778, 778, 778, 584, 778, 722, 722, 722, 722, 667, 667, 611,
    556, 556, 556, 556, 556, 556, 889, 556, 556, 556, 556, 556, 278, 278, 278, 278,
    611, 611, 611, 611, 611, 611, 611, 584, 611, 611, 611, 611, 611, 556, 611, 556,
};

double charWidth(unsigned char c, PdfFont font) {
    if (c < 32) return 0;
    const auto& table = font == PdfFont::Helvetica ? kHelvetica : kHelveticaBold;
    return table[c - 32];
}

}  // namespace

double textWidth(std::string_view winansi, PdfFont font, double size) {
    double units = 0;
    for (char c : winansi) units += charWidth(static_cast<unsigned char>(c), font);
    return units * size / 1000.0;
}

std::vector<std::string> wrapText(std::string_view text, PdfFont font, double size,
                                  double max_width) {
    std::vector<std::string> lines;
    std::string line;
    double line_w = 0;
    const double space_w = textWidth(" ", font, size);
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && text[i] == ' ') ++i;
        std::size_t j = i;
        while (j < text.size() && text[j] != ' ') ++j;
        if (j == i) break;
        std::string_view word = text.substr(i, j - i);
        i = j;
        double word_w = textWidth(word, font, size);
        const double needed = line.empty() ? word_w : line_w + space_w + word_w;
        if (needed <= max_width) {
            if (!line.empty()) line += ' ';
            line += word;
            line_w = needed;
            continue;
        }
        if (!line.empty()) {
            lines.push_back(line);
            line.clear();
            line_w = 0;
        }
        // A word wider than the whole line is broken by characters, each measured once (measuring
        // the rest again after each piece made a 3 MB word take a minute).
        if (word_w > max_width) {
            std::size_t start = 0;
            double w = 0;
            for (std::size_t k = 0; k < word.size(); ++k) {
                const double cw = charWidth(static_cast<unsigned char>(word[k]), font) * size / 1000.0;
                if (w + cw > max_width && k > start) {
                    lines.emplace_back(word.substr(start, k - start));
                    start = k;
                    w = 0;
                }
                w += cw;
            }
            word = word.substr(start);
            word_w = w;
        }
        line = std::string(word);
        line_w = word_w;
    }
    if (!line.empty() || lines.empty()) lines.push_back(line);
    return lines;
}

std::string elide(std::string_view text, PdfFont font, double size, double max_width) {
    if (textWidth(text, font, size) <= max_width) return std::string(text);
    const double dots = textWidth("...", font, size);
    std::string out;
    double w = 0;
    for (char c : text) {
        const double cw = charWidth(static_cast<unsigned char>(c), font) * size / 1000.0;
        if (w + cw + dots > max_width) break;
        out += c;
        w += cw;
    }
    return out + "...";
}

}  // namespace sitewalk::core::review
