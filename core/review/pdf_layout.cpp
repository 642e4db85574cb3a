#include "core/review/pdf_layout.hpp"

#include <algorithm>

#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

PdfLayout::PdfLayout(PdfWriter& writer, std::string running_header)
    : w_(writer), running_header_(toWinAnsi(running_header)) {}

void PdfLayout::newPage() {
    w_.beginPage();
    ++page_;
    header();
    y_ = kTop - 22;
}

void PdfLayout::header() {
    w_.setFillColor(0.35, 0.35, 0.35);
    w_.text(kLeft, 818, PdfFont::Helvetica, 7.5, elide(running_header_, PdfFont::Helvetica, 7.5, kWidth - 80));
    w_.setStrokeColor(0.6, 0.6, 0.6);
    w_.setLineWidth(0.5);
    w_.line(kLeft, 812, kRight, 812);
    w_.text(kLeft, 30, PdfFont::Helvetica, 7, "SiteWalk inspection report. Findings were drafted by AI models and reviewed by the inspector.");
    w_.setFillColor(0, 0, 0);
}

void PdfLayout::numberPages() {
    const int current = w_.currentPage(), count = w_.pageCount();
    for (int i = 0; i < count; ++i) {
        w_.selectPage(i);
        const std::string num = "Page " + std::to_string(i + 1) + " of " + std::to_string(count);
        w_.setFillColor(0.35, 0.35, 0.35);
        w_.text(kRight - textWidth(num, PdfFont::Helvetica, 7.5), 818, PdfFont::Helvetica, 7.5, num);
        w_.text(kRight - textWidth(num, PdfFont::Helvetica, 7), 30, PdfFont::Helvetica, 7, num);
        w_.setFillColor(0, 0, 0);
    }
    if (current >= 0) w_.selectPage(current);
}

void PdfLayout::need(double height) {
    if (page_ == 0 || y_ - height < kBottom) newPage();
}

void PdfLayout::heading(const std::string& text, double size) {
    const auto lines = wrapText(toWinAnsi(text), PdfFont::HelveticaBold, size, kWidth);
    need(size * 1.3 * static_cast<double>(lines.size()) + size * 2.5);  // keep a heading with what follows
    for (const auto& l : lines) {
        y_ -= size * 1.25;
        w_.text(kLeft, y_, PdfFont::HelveticaBold, size, l);
    }
    y_ -= size * 0.4;
}

void PdfLayout::paragraph(const std::string& text, PdfFont font, double size, double indent) {
    const double leading = size * 1.3;
    for (const auto& l : wrapText(toWinAnsi(text), font, size, kWidth - indent)) {
        need(leading);
        y_ -= leading;
        w_.text(kLeft + indent, y_, font, size, l);
    }
    y_ -= size * 0.3;
}

void PdfLayout::field(const std::string& label, const std::string& value, double size) {
    const std::string l = toWinAnsi(label + ": ");
    const double lw = std::max(textWidth(l, PdfFont::HelveticaBold, size), 95.0);
    const double leading = size * 1.3;
    const auto lines = wrapText(toWinAnsi(value.empty() ? "-" : value), PdfFont::Helvetica, size, kWidth - lw);
    need(leading);
    w_.text(kLeft, y_ - leading, PdfFont::HelveticaBold, size, l);
    for (const auto& line : lines) {
        need(leading);
        y_ -= leading;
        w_.text(kLeft + lw, y_, PdfFont::Helvetica, size, line);
    }
}

std::vector<std::string> PdfLayout::cellLines(const std::string& utf8, PdfFont font, double size, double width,
                                              int max_lines) const {
    auto lines = wrapText(toWinAnsi(utf8), font, size, width);
    if (static_cast<int>(lines.size()) > max_lines) {
        lines.resize(static_cast<std::size_t>(max_lines));
        lines.back() = elide(lines.back() + "...", font, size, width);
    }
    return lines;
}

void PdfLayout::tableRow(const std::vector<Column>& columns, const std::vector<std::string>& cells, PdfFont font,
                         double size, int max_lines, bool shaded) {
    const double pad = 3, leading = size * 1.25;
    std::vector<std::vector<std::string>> lines;
    std::size_t most = 1;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        lines.push_back(cellLines(i < cells.size() ? cells[i] : "", font, size, columns[i].width - 2 * pad, max_lines));
        most = std::max(most, lines.back().size());
    }
    const double h = static_cast<double>(most) * leading + 2 * pad;
    const double top = y_;
    if (shaded) {
        w_.setFillColor(0.92, 0.92, 0.92);
        w_.rect(kLeft, top - h, kWidth, h, true, false);
        w_.setFillColor(0, 0, 0);
    }
    w_.setStrokeColor(0.7, 0.7, 0.7);
    w_.setLineWidth(0.4);
    double x = kLeft;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        w_.rect(x, top - h, columns[i].width, h, false, true);
        double ly = top - pad - size;
        for (const auto& l : lines[i]) {
            w_.text(x + pad, ly, font, size, l);
            ly -= leading;
        }
        x += columns[i].width;
    }
    y_ = top - h;
}

void PdfLayout::table(const std::vector<Column>& columns, const std::vector<std::vector<std::string>>& rows,
                      double size, int max_lines) {
    std::vector<std::string> titles;
    for (const auto& c : columns) titles.push_back(c.title);
    const double leading = size * 1.25;
    need(2 * (leading + 6) + 2 * leading);
    tableRow(columns, titles, PdfFont::HelveticaBold, size, 2, true);
    for (const auto& r : rows) {
        std::size_t most = 1;
        for (std::size_t i = 0; i < columns.size() && i < r.size(); ++i)
            most = std::max(most, std::min<std::size_t>(static_cast<std::size_t>(max_lines),
                                   wrapText(toWinAnsi(r[i]), PdfFont::Helvetica, size, columns[i].width - 6).size()));
        const double h = static_cast<double>(most) * leading + 6;
        if (y_ - h < kBottom) {
            newPage();
            tableRow(columns, titles, PdfFont::HelveticaBold, size, 2, true);
        }
        tableRow(columns, r, PdfFont::Helvetica, size, max_lines, false);
    }
    y_ -= 6;
}

}  // namespace sitewalk::core::review
