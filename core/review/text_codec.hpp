#pragma once
// Text helpers the exporters share: escaping for HTML, CSV and PDF, base64, times.
// Pure functions, any thread.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::core::review {

// `text` with U+FFFD for each control character that could hide or reorder what a reader
// sees: C0 controls but tab, LF and CR, DEL, C1 controls, and the bidi embeddings, overrides
// and isolates (U+202A-U+202E, U+2066-U+2069; "invoice\u202Efdp.exe" shows as "invoiceexe.pdf").
// The three escapes below apply it first.
std::string withoutControls(std::string_view text);
// Escapes & < > " ' so model or user text always shows as text.
std::string htmlEscape(std::string_view text);
// One CSV field per RFC 4180: quoted when it holds a comma, quote, CR or LF; a field a
// spreadsheet would take for a formula (starting with = + - @, tab or CR) starts with '.
std::string csvField(std::string_view text);
// Escapes Markdown's inline specials so text cannot become a link, heading or HTML.
std::string markdownEscape(std::string_view text);

std::string base64Encode(std::span<const std::uint8_t> bytes);
// Returns false when `text` is not base64.
bool base64Decode(std::string_view text, std::vector<std::uint8_t>& out);

// UTF-8 to Windows-1252 (PDF WinAnsiEncoding). Common symbols it lacks are spelled out
// (≤ → "<=", → → "->", thin spaces → " ", ✓ → "OK"); anything else it lacks becomes '?';
// invalid UTF-8 bytes become '?' too. Control characters become spaces.
std::string toWinAnsi(std::string_view utf8);

// Fixed-point number text that ignores the C locale (Qt sets it from the environment).
std::string fixed(double value, int decimals);

// "2026-12-13T03:42:32Z" for a wall-clock time stamp.
std::string isoTime(Timestamp t);
// "2026-12-13" from a wall-clock time stamp.
std::string isoDate(Timestamp t);
// "12.5 s" / "1:02.5" style offset of a capture stamp from the start of the walk.
std::string offsetText(double seconds);

}  // namespace sitewalk::core::review
