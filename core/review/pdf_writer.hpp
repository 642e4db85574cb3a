#pragma once
// A small PDF 1.4 writer: pages of text in the base-14 Helvetica fonts (WinAnsi),
// lines, rectangles, JPEG images embedded as they are (/DCTDecode), drawings reused across
// pages (form XObjects), an outline (bookmarks) and links to places in the document.
// Enough for our inspection report, with no dependency beyond the standard library.
// One writer builds one document; not thread-safe (use one per thread).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/review/helvetica_metrics.hpp"
#include "core/review/jpeg_info.hpp"

namespace sitewalk::core::review {

// A PDF literal string body: ( ) and \ escaped, bytes outside printable ASCII as \ddd.
std::string pdfEscape(std::string_view winansi);

struct PdfMetadata {
    std::string title, author, subject, creator;  // UTF-8; stored as WinAnsi
    std::string creation_date;                    // "D:20261213034232Z" or ""
};

class PdfWriter {
public:
    static constexpr double kA4Width = 595.276;
    static constexpr double kA4Height = 841.89;

    // Adds an image for later pages; returns its handle. The bytes are copied.
    int addJpeg(std::span<const std::uint8_t> jpeg, const JpegInfo& info);

    // Starts a new page; the drawing calls below go to it. Origin bottom-left, points.
    void beginPage(double width = kA4Width, double height = kA4Height);
    int pageCount() const { return static_cast<int>(pages_.size()); }
    // Sends the drawing calls to an earlier page (0-based), e.g. to write "Page N of M" once
    // the count is known; beginPage() goes on after the last page again.
    void selectPage(int index);
    int currentPage() const { return current_; }

    // A drawing made once and placed many times (a form XObject): the calls between
    // beginForm and endForm go into it, in its own coordinates, clipped to its box.
    int beginForm(double x0, double y0, double x1, double y1);
    void endForm();
    // Places form `handle` with its coordinates scaled by (sx, sy) and moved by (tx, ty).
    void drawForm(int handle, double sx, double sy, double tx, double ty);

    void setFillColor(double r, double g, double b);
    void setStrokeColor(double r, double g, double b);
    void setLineWidth(double w);
    void setDash(double on, double off);  // on = 0 turns dashing off
    // `winansi` is already encoded (toWinAnsi); (x, y) is the baseline start.
    void text(double x, double y, PdfFont font, double size, std::string_view winansi);
    void line(double x1, double y1, double x2, double y2);
    void polyline(std::span<const double> xy);  // x0 y0 x1 y1 ...
    void rect(double x, double y, double w, double h, bool fill, bool stroke);
    void circle(double cx, double cy, double r, bool fill, bool stroke);
    // Many rectangles filled as one path: x y w h for each.
    void fillRects(std::span<const double> xywh);
    // A closed polygon (x0 y0 x1 y1 ...), filled and/or stroked.
    void polygon(std::span<const double> xy, bool fill, bool stroke);
    void image(int handle, double x, double y, double w, double h);
    // Saves the graphics state and clips what follows to the rectangle, until restore().
    void clipRect(double x, double y, double w, double h);
    void restore();

    // An outline (bookmark) entry to `y` on page `page`; `parent` is another entry's number or
    // -1 for the top level. Returns this entry's number. `title` is UTF-8.
    int addOutline(const std::string& title, int page, double y, int parent = -1);
    // A link on the current page over (x, y, w, h) that jumps to `y_target` on `page`.
    void addLink(double x, double y, double w, double h, int page, double y_target);

    // The whole file. The writer can't be drawn on afterwards.
    std::string finish(const PdfMetadata& meta);

private:
    struct Page {
        double width = 0, height = 0;
        std::string content;
        std::vector<int> images, forms;
        struct Link {
            double x, y, w, h;
            int page;
            double y_target;
        };
        std::vector<Link> links;
    };
    struct Form {
        double x0, y0, x1, y1;
        std::string content;
    };
    struct Outline {
        std::string title;
        int page;
        double y;
        int parent;
    };
    struct Image {
        std::vector<std::uint8_t> bytes;
        JpegInfo info;
    };
    Page& page();
    void op(std::string_view s);

    std::vector<Page> pages_;
    std::vector<Image> images_;
    std::vector<Form> forms_;
    std::vector<Outline> outlines_;
    int current_ = -1;
    int form_ = -1;  // the form being drawn, or -1
};

}  // namespace sitewalk::core::review
