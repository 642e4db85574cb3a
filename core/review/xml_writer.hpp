#pragma once
// A small writer of XML 1.0 documents for the exports that are XML (BCF). Whatever text it is
// given, the document stays well-formed: & < > " ' are escaped, characters XML 1.0 does not
// allow (C0 controls but tab, LF and CR; U+FFFE, U+FFFF; UTF-16 surrogates) are dropped, and
// bytes that are not UTF-8 become U+FFFD. Element and attribute names are the caller's own
// constants, never user text. One writer per document, any thread.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sitewalk::core::review {

// `text` as XML 1.0 allows it: valid UTF-8 with the forbidden characters dropped (see above),
// and then the controls that could hide or reorder what a reader sees replaced by U+FFFD as
// in the other exports (text_codec.hpp withoutControls: DEL, C1, bidi overrides).
std::string xmlCleanText(std::string_view text);
// xmlCleanText, escaped for element content (& < >, and CR as &#13; so it survives parsing).
std::string xmlEscapeText(std::string_view text);
// xmlCleanText, escaped for a double-quoted attribute value (also " ' and tab, LF, CR as
// character references, which a parser would otherwise turn into spaces).
std::string xmlEscapeAttribute(std::string_view text);

using XmlAttributes = std::vector<std::pair<std::string, std::string>>;

class XmlWriter {
public:
    XmlWriter();  // writes the XML declaration (UTF-8)

    void start(std::string_view name, const XmlAttributes& attributes = {});
    void end();
    // <name attributes>text</name> on one line; an empty text gives <name/>.
    void element(std::string_view name, std::string_view text, const XmlAttributes& attributes = {});
    // <name attributes/>
    void empty(std::string_view name, const XmlAttributes& attributes = {});

    // The document; every started element must have been ended.
    std::string finish();

private:
    void openTag(std::string_view name, const XmlAttributes& attributes);
    void indent();

    std::string out_;
    std::vector<std::string> open_;
};

}  // namespace sitewalk::core::review
