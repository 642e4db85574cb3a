#include "core/review/text_codec.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <system_error>

namespace sitewalk::core::review {

namespace {
constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// The length of the control character at text[i] that no export passes on, 0 when there is
// none: C0 controls other than tab, LF and CR, DEL, C1 controls (U+0080-U+009F; a terminal
// takes U+009B for an escape), and the bidi embeddings, overrides and isolates (U+202A-U+202E,
// U+2066-U+2069), which show the text after them in another order than it is written.
std::size_t controlAt(std::string_view text, std::size_t i) {
    const auto b = [&](std::size_t k) { return i + k < text.size() ? static_cast<unsigned char>(text[i + k]) : 0; };
    const unsigned char c = b(0);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return 1;
    if (c == 0xC2 && b(1) >= 0x80 && b(1) <= 0x9F) return 2;
    if (c == 0xE2 && b(1) == 0x80 && b(2) >= 0xAA && b(2) <= 0xAE) return 3;
    if (c == 0xE2 && b(1) == 0x81 && b(2) >= 0xA6 && b(2) <= 0xA9) return 3;
    return 0;
}
}  // namespace

std::string withoutControls(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        if (const std::size_t n = controlAt(text, i)) {
            out += kReplacement;
            i += n;
        } else {
            out += text[i++];
        }
    }
    return out;
}

std::string htmlEscape(std::string_view raw) {
    const std::string text = withoutControls(raw);
    std::string out;
    out.reserve(text.size() + text.size() / 8);
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csvField(std::string_view raw) {
    const std::string cleaned = withoutControls(raw);
    const std::string_view text = cleaned;
    // A spreadsheet runs a cell that starts with = + - @, a tab or a CR as a formula (a finding's
    // text is the model's or someone else's): such a cell starts with ' and is kept as text.
    const bool formula = !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string_view::npos;
    if (!formula && text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string out = formula ? "\"'" : "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
    return out;
}

std::string markdownEscape(std::string_view raw) {
    const std::string text = withoutControls(raw);
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '\\': case '`': case '*': case '_': case '[': case ']': case '#': case '|':
            case '!': case '~':
                out += '\\';
                out += c;
                break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '\r': break;
            case '\n': out += ' '; break;
            default: out += c;
        }
    }
    return out;
}

namespace {
constexpr char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int b64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

// Decodes one UTF-8 sequence at `i`, advancing it; returns U+FFFD for invalid input.
char32_t nextCodePoint(std::string_view s, std::size_t& i) {
    const auto b0 = static_cast<unsigned char>(s[i++]);
    if (b0 < 0x80) return b0;
    int extra = 0;
    char32_t cp = 0;
    if ((b0 & 0xE0) == 0xC0) { extra = 1; cp = b0 & 0x1F; }
    else if ((b0 & 0xF0) == 0xE0) { extra = 2; cp = b0 & 0x0F; }
    else if ((b0 & 0xF8) == 0xF0) { extra = 3; cp = b0 & 0x07; }
    else return 0xFFFD;
    for (int k = 0; k < extra; ++k) {
        if (i >= s.size()) return 0xFFFD;
        const auto b = static_cast<unsigned char>(s[i]);
        if ((b & 0xC0) != 0x80) return 0xFFFD;
        cp = (cp << 6) | (b & 0x3F);
        ++i;
    }
    return cp;
}

// Windows-1252 0x80..0x9F as Unicode (0 = undefined there).
constexpr std::array<char32_t, 32> kCp1252High = {
    0x20AC, 0, 0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021, 0x02C6, 0x2030, 0x0160,
    0x2039, 0x0152, 0, 0x017D, 0, 0, 0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013,
    0x2014, 0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0, 0x017E, 0x0178};
// Symbols models and inspectors type that Windows-1252 lacks, spelled in characters it has
// (a report reading "<= 2 m" beats one reading "? 2 m"). nullptr: no good spelling.
const char* spelledOut(char32_t cp) {
    switch (cp) {
        case 0x2010: case 0x2011: case 0x2012: case 0x2212: return "-";   // hyphens, minus
        case 0x2015: return "\x97";                                       // horizontal bar
        case 0x2009: case 0x200A: case 0x202F: case 0x2002: case 0x2003: return " ";
        case 0x200B: case 0xFEFF: return "";                               // zero-width
        case 0x2032: return "'";
        case 0x2033: return "\"";
        case 0x2264: return "<=";
        case 0x2265: return ">=";
        case 0x2260: return "!=";
        case 0x2248: return "~";
        case 0x2192: return "->";
        case 0x2190: return "<-";
        case 0x2194: return "<->";
        case 0x21D2: return "=>";
        case 0x2713: case 0x2714: return "OK";
        case 0x2717: case 0x2718: return "X";
        case 0x26A0: return "(!)";
        case 0x2116: return "No.";
        case 0x2103: return "\xB0" "C";
        case 0x2109: return "\xB0" "F";
        case 0xFB01: return "fi";
        case 0xFB02: return "fl";
        default: return nullptr;
    }
}
}  // namespace

std::string base64Encode(std::span<const std::uint8_t> bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
        out += kB64[(v >> 18) & 63];
        out += kB64[(v >> 12) & 63];
        out += kB64[(v >> 6) & 63];
        out += kB64[v & 63];
    }
    if (i + 1 == bytes.size()) {
        const std::uint32_t v = bytes[i] << 16;
        out += kB64[(v >> 18) & 63];
        out += kB64[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == bytes.size()) {
        const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8);
        out += kB64[(v >> 18) & 63];
        out += kB64[(v >> 12) & 63];
        out += kB64[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

bool base64Decode(std::string_view text, std::vector<std::uint8_t>& out) {
    out.clear();
    out.reserve(text.size() / 4 * 3);
    std::uint32_t acc = 0;
    int bits = 0;
    std::size_t pad = 0;
    for (char c : text) {
        if (c == '=') { ++pad; continue; }
        if (c == '\n' || c == '\r' || c == ' ') continue;
        const int v = b64Value(c);
        if (v < 0 || pad > 0) return false;
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xFF));
        }
    }
    return pad <= 2;
}

std::string toWinAnsi(std::string_view utf8) {
    std::string out;
    out.reserve(utf8.size());
    std::size_t i = 0;
    while (i < utf8.size()) {
        const char32_t cp = nextCodePoint(utf8, i);
        if (cp == '\t' || cp == '\n' || cp == '\r' || (cp < 0x20) || cp == 0x7F) {
            out += ' ';
        } else if (cp < 0x7F || (cp >= 0xA0 && cp <= 0xFF)) {
            out += static_cast<char>(cp);
        } else {
            char mapped = '?';
            for (std::size_t k = 0; k < kCp1252High.size(); ++k) {
                if (kCp1252High[k] == cp) {
                    mapped = static_cast<char>(0x80 + k);
                    break;
                }
            }
            if (mapped == '?') {
                if (const char* spelled = spelledOut(cp)) {
                    out += spelled;
                    continue;
                }
            }
            out += mapped;
        }
    }
    return out;
}

std::string isoTime(Timestamp t) {
    const std::time_t secs = static_cast<std::time_t>(t.ns / 1'000'000'000);
    std::tm tm{};
    gmtime_r(&secs, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::string isoDate(Timestamp t) { return isoTime(t).substr(0, 10); }

std::string fixed(double value, int decimals) {
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
    // Past about 1e60 the digits do not fit (a pose from a hostile file): say it in powers of ten.
    if (res.ec != std::errc()) res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific, 3);
    std::string out(buf, res.ptr);
    if (out.size() > 1 && out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
    return out;
}

std::string offsetText(double seconds) {
    if (seconds < 60) return fixed(seconds, 1) + " s";
    const int minutes = static_cast<int>(seconds / 60);
    const double rest = seconds - minutes * 60.0;
    return std::to_string(minutes) + ":" + (rest < 10 ? "0" : "") + fixed(rest, 1);
}

}  // namespace sitewalk::core::review
