#include "core/review/xml_writer.hpp"

#include <stdexcept>

#include "core/review/text_codec.hpp"

namespace sitewalk::core::review {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Decodes one UTF-8 sequence at text[i]: its code point and length, or length 0 when the
// bytes there are not UTF-8 (overlong forms, surrogates encoded as UTF-8 count as code points
// here and are dropped by the caller).
std::pair<char32_t, std::size_t> decode(std::string_view text, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
    const unsigned char c = b(0);
    if (c < 0x80) return {c, 1};
    std::size_t n = 0;
    char32_t cp = 0, min = 0;
    if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F, min = 0x80;
    else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F, min = 0x800;
    else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07, min = 0x10000;
    else return {0, 0};
    if (i + n > text.size()) return {0, 0};
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(k) & 0xC0) != 0x80) return {0, 0};
        cp = cp << 6 | (b(k) & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF) return {0, 0};
    return {cp, n};
}

bool allowedInXml(char32_t cp) {
    if (cp < 0x20) return cp == '\t' || cp == '\n' || cp == '\r';
    if (cp >= 0xD800 && cp <= 0xDFFF) return false;
    return cp != 0xFFFE && cp != 0xFFFF;
}

}  // namespace

std::string xmlCleanText(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto [cp, n] = decode(text, i);
        if (n == 0) {
            out += kReplacement;
            ++i;
            continue;
        }
        if (allowedInXml(cp)) out.append(text.substr(i, n));
        i += n;
    }
    return withoutControls(out);
}

namespace {

// The escaped form of cleaned text: markup characters always, and in an attribute also the
// quotes and the white space that attribute-value normalisation would turn into spaces.
std::string xmlEscape(std::string_view raw, bool attribute) {
    const std::string text = xmlCleanText(raw);
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;  // so "]]>" never appears in content
            case '\r': out += "&#13;"; break;
            case '"': out += attribute ? "&quot;" : "\""; break;
            case '\'': out += attribute ? "&apos;" : "'"; break;
            case '\t': out += attribute ? "&#9;" : "\t"; break;
            case '\n': out += attribute ? "&#10;" : "\n"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace

std::string xmlEscapeText(std::string_view raw) { return xmlEscape(raw, false); }

std::string xmlEscapeAttribute(std::string_view raw) { return xmlEscape(raw, true); }

XmlWriter::XmlWriter() { out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"; }

void XmlWriter::indent() { out_.append(2 * open_.size(), ' '); }

void XmlWriter::openTag(std::string_view name, const XmlAttributes& attributes) {
    indent();
    out_ += '<';
    out_ += name;
    for (const auto& [key, value] : attributes) out_ += " " + key + "=\"" + xmlEscapeAttribute(value) + "\"";
}

void XmlWriter::start(std::string_view name, const XmlAttributes& attributes) {
    openTag(name, attributes);
    out_ += ">\n";
    open_.emplace_back(name);
}

void XmlWriter::end() {
    if (open_.empty()) throw std::logic_error("XmlWriter::end without an open element");
    const std::string name = std::move(open_.back());
    open_.pop_back();
    indent();
    out_ += "</" + name + ">\n";
}

void XmlWriter::element(std::string_view name, std::string_view text, const XmlAttributes& attributes) {
    const std::string escaped = xmlEscapeText(text);
    openTag(name, attributes);
    if (escaped.empty()) {
        out_ += "/>\n";
        return;
    }
    out_ += '>';
    out_ += escaped;
    out_ += "</";
    out_ += name;
    out_ += ">\n";
}

void XmlWriter::empty(std::string_view name, const XmlAttributes& attributes) {
    openTag(name, attributes);
    out_ += "/>\n";
}

std::string XmlWriter::finish() {
    if (!open_.empty()) throw std::logic_error("XmlWriter::finish with <" + open_.back() + "> still open");
    return std::move(out_);
}

}  // namespace sitewalk::core::review
