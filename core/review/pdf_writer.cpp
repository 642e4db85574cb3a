#include "core/review/pdf_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {
namespace {

// Locale-independent number text (Qt may set LC_NUMERIC to a comma locale).
std::string num(double v) {
    if (std::abs(v) < 1e-9) v = 0;
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    std::string s(buf, res.ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

const char* fontName(PdfFont f) { return f == PdfFont::Helvetica ? "/F1" : "/F2"; }

}  // namespace

std::string pdfEscape(std::string_view s) {
    std::string out;
    out.reserve(s.size() + 8);
    for (char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '(' || c == ')' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 32 || c > 126) {
            char buf[5];
            std::snprintf(buf, sizeof buf, "\\%03o", c);
            out += buf;
        } else {
            out += ch;
        }
    }
    return out;
}

int PdfWriter::addJpeg(std::span<const std::uint8_t> jpeg, const JpegInfo& info) {
    images_.push_back({std::vector<std::uint8_t>(jpeg.begin(), jpeg.end()), info});
    return static_cast<int>(images_.size()) - 1;
}

void PdfWriter::beginPage(double width, double height) {
    if (form_ >= 0) throw std::logic_error("PdfWriter: beginPage inside a form");
    pages_.push_back({width, height, {}, {}, {}, {}});
    current_ = static_cast<int>(pages_.size()) - 1;
}

void PdfWriter::selectPage(int index) {
    if (index < 0 || index >= pageCount()) throw std::out_of_range("PdfWriter: no such page");
    current_ = index;
}

PdfWriter::Page& PdfWriter::page() {
    if (current_ < 0) throw std::logic_error("PdfWriter: draw call before beginPage");
    return pages_[static_cast<std::size_t>(current_)];
}

void PdfWriter::op(std::string_view s) {
    auto& c = form_ >= 0 ? forms_[static_cast<std::size_t>(form_)].content : page().content;
    c += s;
    c += '\n';
}

int PdfWriter::beginForm(double x0, double y0, double x1, double y1) {
    if (form_ >= 0) throw std::logic_error("PdfWriter: forms do not nest");
    forms_.push_back({x0, y0, x1, y1, {}});
    form_ = static_cast<int>(forms_.size()) - 1;
    return form_;
}

void PdfWriter::endForm() { form_ = -1; }

void PdfWriter::drawForm(int handle, double sx, double sy, double tx, double ty) {
    if (handle < 0 || handle >= static_cast<int>(forms_.size()) || form_ >= 0)
        throw std::out_of_range("PdfWriter: unknown form");
    auto& p = page();
    if (std::find(p.forms.begin(), p.forms.end(), handle) == p.forms.end()) p.forms.push_back(handle);
    op("q " + num(sx) + " 0 0 " + num(sy) + " " + num(tx) + " " + num(ty) + " cm /Fm" + std::to_string(handle) + " Do Q");
}

void PdfWriter::fillRects(std::span<const double> r) {
    if (r.size() < 4) return;
    std::string s;
    for (std::size_t i = 0; i + 3 < r.size(); i += 4)
        s += num(r[i]) + " " + num(r[i + 1]) + " " + num(r[i + 2]) + " " + num(r[i + 3]) + " re\n";
    op(s + "f");
}

void PdfWriter::polygon(std::span<const double> xy, bool fill, bool stroke) {
    if (xy.size() < 6 || (!fill && !stroke)) return;
    std::string s = num(xy[0]) + " " + num(xy[1]) + " m";
    for (std::size_t i = 2; i + 1 < xy.size(); i += 2) s += " " + num(xy[i]) + " " + num(xy[i + 1]) + " l";
    op(s + " h " + (fill && stroke ? "B" : fill ? "f" : "S"));
}

void PdfWriter::clipRect(double x, double y, double w, double h) {
    op("q " + num(x) + " " + num(y) + " " + num(w) + " " + num(h) + " re W n");
}

void PdfWriter::restore() { op("Q"); }

int PdfWriter::addOutline(const std::string& title, int page, double y, int parent) {
    if (parent >= static_cast<int>(outlines_.size())) throw std::out_of_range("PdfWriter: unknown outline parent");
    outlines_.push_back({toWinAnsi(title), page, y, parent});
    return static_cast<int>(outlines_.size()) - 1;
}

void PdfWriter::addLink(double x, double y, double w, double h, int target, double y_target) {
    page().links.push_back({x, y, w, h, target, y_target});
}

void PdfWriter::setFillColor(double r, double g, double b) {
    op(num(r) + " " + num(g) + " " + num(b) + " rg");
}
void PdfWriter::setStrokeColor(double r, double g, double b) {
    op(num(r) + " " + num(g) + " " + num(b) + " RG");
}
void PdfWriter::setLineWidth(double w) { op(num(w) + " w"); }
void PdfWriter::setDash(double on, double off) {
    op(on <= 0 ? std::string("[] 0 d") : "[" + num(on) + " " + num(off) + "] 0 d");
}

void PdfWriter::text(double x, double y, PdfFont font, double size, std::string_view winansi) {
    op(std::string("BT ") + fontName(font) + " " + num(size) + " Tf " + num(x) + " " + num(y) +
       " Td (" + pdfEscape(winansi) + ") Tj ET");
}

void PdfWriter::line(double x1, double y1, double x2, double y2) {
    op(num(x1) + " " + num(y1) + " m " + num(x2) + " " + num(y2) + " l S");
}

void PdfWriter::polyline(std::span<const double> xy) {
    if (xy.size() < 4) return;
    std::string s = num(xy[0]) + " " + num(xy[1]) + " m";
    for (std::size_t i = 2; i + 1 < xy.size(); i += 2) s += " " + num(xy[i]) + " " + num(xy[i + 1]) + " l";
    op(s + " S");
}

void PdfWriter::rect(double x, double y, double w, double h, bool fill, bool stroke) {
    if (!fill && !stroke) return;
    op(num(x) + " " + num(y) + " " + num(w) + " " + num(h) + " re " +
       (fill && stroke ? "B" : fill ? "f" : "S"));
}

void PdfWriter::circle(double cx, double cy, double r, bool fill, bool stroke) {
    if (!fill && !stroke) return;
    const double k = 0.5523 * r;  // cubic Bezier quarter-circle control distance
    std::string s = num(cx + r) + " " + num(cy) + " m ";
    s += num(cx + r) + " " + num(cy + k) + " " + num(cx + k) + " " + num(cy + r) + " " + num(cx) + " " + num(cy + r) + " c ";
    s += num(cx - k) + " " + num(cy + r) + " " + num(cx - r) + " " + num(cy + k) + " " + num(cx - r) + " " + num(cy) + " c ";
    s += num(cx - r) + " " + num(cy - k) + " " + num(cx - k) + " " + num(cy - r) + " " + num(cx) + " " + num(cy - r) + " c ";
    s += num(cx + k) + " " + num(cy - r) + " " + num(cx + r) + " " + num(cy - k) + " " + num(cx + r) + " " + num(cy) + " c ";
    op(s + (fill && stroke ? "B" : fill ? "f" : "S"));
}

void PdfWriter::image(int handle, double x, double y, double w, double h) {
    if (handle < 0 || handle >= static_cast<int>(images_.size()))
        throw std::out_of_range("PdfWriter: unknown image");
    auto& p = page();
    if (std::find(p.images.begin(), p.images.end(), handle) == p.images.end())
        p.images.push_back(handle);
    op("q " + num(w) + " 0 0 " + num(h) + " " + num(x) + " " + num(y) + " cm /Im" +
       std::to_string(handle) + " Do Q");
}

std::string PdfWriter::finish(const PdfMetadata& meta) {
    // Object numbers: 1 catalog, 2 page tree, 3-4 fonts, 5 info, then images, forms, a
    // page object and its content stream per page, the outline root and its entries, and
    // the link annotations.
    const int first_image = 6;
    const int first_form = first_image + static_cast<int>(images_.size());
    const int first_page = first_form + static_cast<int>(forms_.size());
    const int outline_root = first_page + 2 * static_cast<int>(pages_.size());
    const int first_outline = outline_root + 1;
    const int first_link = first_outline + static_cast<int>(outlines_.size());
    std::size_t links = 0;
    for (const auto& p : pages_) links += p.links.size();
    const int object_count = first_link + static_cast<int>(links) - 1;
    const auto pageRef = [&](int page) {
        return std::to_string(first_page + 2 * std::clamp(page, 0, std::max(0, pageCount() - 1))) + " 0 R";
    };
    std::vector<std::size_t> offsets(static_cast<std::size_t>(object_count) + 1, 0);

    std::string out = "%PDF-1.4\n%\xE2\xE3\xCF\xD3\n";
    auto begin = [&](int n) {
        offsets[static_cast<std::size_t>(n)] = out.size();
        out += std::to_string(n) + " 0 obj\n";
    };
    auto end = [&] { out += "endobj\n"; };

    begin(1);
    out += "<< /Type /Catalog /Pages 2 0 R /Outlines " + std::to_string(outline_root) + " 0 R" +
           (outlines_.empty() ? std::string() : std::string(" /PageMode /UseOutlines")) + " >>\n";
    end();
    begin(2);
    out += "<< /Type /Pages /Count " + std::to_string(pages_.size()) + " /Kids [";
    for (std::size_t i = 0; i < pages_.size(); ++i)
        out += " " + std::to_string(first_page + 2 * static_cast<int>(i)) + " 0 R";
    out += " ] >>\n";
    end();
    begin(3);
    out += "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica /Encoding /WinAnsiEncoding >>\n";
    end();
    begin(4);
    out += "<< /Type /Font /Subtype /Type1 /BaseFont /Helvetica-Bold /Encoding /WinAnsiEncoding >>\n";
    end();
    begin(5);
    out += "<< /Title (" + pdfEscape(toWinAnsi(meta.title)) + ") /Author (" +
           pdfEscape(toWinAnsi(meta.author)) + ") /Subject (" + pdfEscape(toWinAnsi(meta.subject)) +
           ") /Creator (" + pdfEscape(toWinAnsi(meta.creator)) + ") /Producer (SiteWalk)";
    if (!meta.creation_date.empty()) out += " /CreationDate (" + pdfEscape(meta.creation_date) + ")";
    out += " >>\n";
    end();

    for (std::size_t i = 0; i < images_.size(); ++i) {
        const auto& im = images_[i];
        begin(first_image + static_cast<int>(i));
        const char* cs = im.info.components == 1   ? "/DeviceGray"
                         : im.info.components == 4 ? "/DeviceCMYK"
                                                   : "/DeviceRGB";
        out += "<< /Type /XObject /Subtype /Image /Width " + std::to_string(im.info.width) +
               " /Height " + std::to_string(im.info.height) + " /ColorSpace " + cs +
               " /BitsPerComponent " + std::to_string(im.info.bits) + " /Filter /DCTDecode";
        if (im.info.components == 4 && im.info.adobe) out += " /Decode [1 0 1 0 1 0 1 0]";
        out += " /Length " + std::to_string(im.bytes.size()) + " >>\nstream\n";
        out.append(reinterpret_cast<const char*>(im.bytes.data()), im.bytes.size());
        out += "\nendstream\n";
        end();
    }

    for (std::size_t i = 0; i < forms_.size(); ++i) {
        const auto& f = forms_[i];
        begin(first_form + static_cast<int>(i));
        out += "<< /Type /XObject /Subtype /Form /BBox [" + num(f.x0) + " " + num(f.y0) + " " + num(f.x1) + " " +
               num(f.y1) + "] /Length " + std::to_string(f.content.size()) + " >>\nstream\n" + f.content +
               "endstream\n";
        end();
    }

    int link_obj = first_link;
    for (std::size_t i = 0; i < pages_.size(); ++i) {
        const auto& p = pages_[i];
        const int page_obj = first_page + 2 * static_cast<int>(i);
        begin(page_obj);
        out += "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 " + num(p.width) + " " + num(p.height) +
               "] /Resources << /Font << /F1 3 0 R /F2 4 0 R >>";
        if (!p.images.empty() || !p.forms.empty()) {
            out += " /XObject <<";
            for (int h : p.images)
                out += " /Im" + std::to_string(h) + " " + std::to_string(first_image + h) + " 0 R";
            for (int h : p.forms)
                out += " /Fm" + std::to_string(h) + " " + std::to_string(first_form + h) + " 0 R";
            out += " >>";
        }
        out += " >> /Contents " + std::to_string(page_obj + 1) + " 0 R";
        if (!p.links.empty()) {
            out += " /Annots [";
            for (std::size_t k = 0; k < p.links.size(); ++k) out += " " + std::to_string(link_obj + static_cast<int>(k)) + " 0 R";
            out += " ]";
            link_obj += static_cast<int>(p.links.size());
        }
        out += " >>\n";
        end();
        begin(page_obj + 1);
        out += "<< /Length " + std::to_string(p.content.size()) + " >>\nstream\n" + p.content +
               "endstream\n";
        end();
    }

    // The outline: entries in the order added, children under their parent, linked as the
    // PDF reference (section 8.2.2) wants: /First /Last on parents, /Prev /Next among siblings.
    std::vector<std::vector<int>> children(outlines_.size() + 1);  // [0]: the root
    for (std::size_t i = 0; i < outlines_.size(); ++i)
        children[static_cast<std::size_t>(outlines_[i].parent + 1)].push_back(static_cast<int>(i));
    const auto ref = [&](int entry) { return std::to_string(first_outline + entry) + " 0 R"; };
    const auto kids = [&](const std::vector<int>& c) {
        if (c.empty()) return std::string();
        return " /First " + ref(c.front()) + " /Last " + ref(c.back()) + " /Count " + std::to_string(c.size());
    };
    begin(outline_root);
    out += "<< /Type /Outlines" + kids(children[0]) + " >>\n";
    end();
    for (std::size_t i = 0; i < outlines_.size(); ++i) {
        const auto& o = outlines_[i];
        const auto& sib = children[static_cast<std::size_t>(o.parent + 1)];
        const auto at = static_cast<std::size_t>(std::find(sib.begin(), sib.end(), static_cast<int>(i)) - sib.begin());
        begin(first_outline + static_cast<int>(i));
        out += "<< /Title (" + pdfEscape(o.title) + ") /Parent " +
               (o.parent < 0 ? std::to_string(outline_root) + " 0 R" : ref(o.parent));
        if (at > 0) out += " /Prev " + ref(sib[at - 1]);
        if (at + 1 < sib.size()) out += " /Next " + ref(sib[at + 1]);
        out += kids(children[i + 1]) + " /Dest [" + pageRef(o.page) + " /XYZ 0 " + num(o.y) + " null] >>\n";
        end();
    }
    link_obj = first_link;
    for (const auto& p : pages_)
        for (const auto& l : p.links) {
            begin(link_obj++);
            out += "<< /Type /Annot /Subtype /Link /Rect [" + num(l.x) + " " + num(l.y) + " " + num(l.x + l.w) + " " +
                   num(l.y + l.h) + "] /Border [0 0 0] /Dest [" + pageRef(l.page) + " /XYZ 0 " + num(l.y_target) +
                   " null] >>\n";
            end();
        }

    const std::size_t xref = out.size();
    out += "xref\n0 " + std::to_string(object_count + 1) + "\n0000000000 65535 f \n";
    for (int n = 1; n <= object_count; ++n) {
        char buf[24];
        std::snprintf(buf, sizeof buf, "%010zu 00000 n \n", offsets[static_cast<std::size_t>(n)]);
        out += buf;
    }
    out += "trailer\n<< /Size " + std::to_string(object_count + 1) +
           " /Root 1 0 R /Info 5 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
    pages_.clear();
    images_.clear();
    forms_.clear();
    outlines_.clear();
    current_ = form_ = -1;
    return out;
}

}  // namespace sitewalk::core::review
