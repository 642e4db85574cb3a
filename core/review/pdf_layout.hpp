#pragma once
// Flowing layout on top of PdfWriter: a cursor that moves down the page, paragraphs
// wrapped by Helvetica widths, tables whose rows break across pages, page headers, and
// "Page N of M" on every page once the document is laid out (numberPages). Text given here
// is UTF-8; it is converted to WinAnsi once, here.
#include <string>
#include <vector>

#include "core/review/pdf_writer.hpp"

namespace sitewalk::core::review {

class PdfLayout {
public:
    static constexpr double kLeft = 50, kRight = 545, kTop = 800, kBottom = 56;
    static constexpr double kWidth = kRight - kLeft;

    PdfLayout(PdfWriter& writer, std::string running_header);

    void newPage();
    // Starts a new page unless `height` points still fit below the cursor.
    void need(double height);
    void gap(double points) { y_ -= points; }
    double y() const { return y_; }
    void setY(double y) { y_ = y; }
    PdfWriter& writer() { return w_; }
    // The page the cursor is on, 0-based (the writer's page index).
    int page() const { return w_.currentPage(); }
    // Writes "Page N of M" on every page; call once, after the last page.
    void numberPages();

    void heading(const std::string& text, double size);
    void paragraph(const std::string& text, PdfFont font = PdfFont::Helvetica, double size = 9.5,
                   double indent = 0);
    // "Label: value" with the label in bold, the value wrapped beside it.
    void field(const std::string& label, const std::string& value, double size = 9.5);

    struct Column {
        std::string title;
        double width;
    };
    // A table with a header row repeated on each page; cells wrap, at most `max_lines`.
    void table(const std::vector<Column>& columns, const std::vector<std::vector<std::string>>& rows,
               double size = 8, int max_lines = 6);

private:
    void header();
    std::vector<std::string> cellLines(const std::string& utf8, PdfFont font, double size, double width,
                                       int max_lines) const;
    void tableRow(const std::vector<Column>& columns, const std::vector<std::string>& cells, PdfFont font,
                  double size, int max_lines, bool shaded);

    PdfWriter& w_;
    std::string running_header_;  // WinAnsi
    double y_ = kTop;
    int page_ = 0;
};

}  // namespace sitewalk::core::review
