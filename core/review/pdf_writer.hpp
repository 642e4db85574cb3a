#pragma once
// A small PDF 1.4 writer: pages of text in the base-14 Helvetica fonts (WinAnsi),
// lines, rectangles and JPEG images embedded as they are (/DCTDecode). Enough for our
// inspection report, with no dependency beyond the standard library.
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
    void image(int handle, double x, double y, double w, double h);

    // The whole file. The writer can't be drawn on afterwards.
    std::string finish(const PdfMetadata& meta);

private:
    struct Page {
        double width = 0, height = 0;
        std::string content;
        std::vector<int> images;
    };
    struct Image {
        std::vector<std::uint8_t> bytes;
        JpegInfo info;
    };
    Page& page();
    void op(std::string_view s);

    std::vector<Page> pages_;
    std::vector<Image> images_;
};

}  // namespace sitewalk::core::review
