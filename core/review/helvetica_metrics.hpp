#pragma once
// Widths of the PDF base-14 Helvetica fonts (WinAnsi encoding) and text wrapping by them.
// Text here is already WinAnsi bytes (see toWinAnsi). Pure functions, any thread.
#include <string>
#include <string_view>
#include <vector>

namespace sitewalk::core::review {

enum class PdfFont { Helvetica, HelveticaBold };

// Width in points of `text` set in `font` at `size` points.
double textWidth(std::string_view winansi, PdfFont font, double size);
// Breaks `text` into lines no wider than `max_width` points, at spaces where it can and
// inside a word only when the word alone is too wide. Never returns an empty vector.
std::vector<std::string> wrapText(std::string_view winansi, PdfFont font, double size,
                                  double max_width);
// Cuts `text` to fit `max_width`, ending with "..." when it had to cut.
std::string elide(std::string_view winansi, PdfFont font, double size, double max_width);

}  // namespace sitewalk::core::review
