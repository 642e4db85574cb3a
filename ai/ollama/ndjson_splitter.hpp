#pragma once
// Splits a byte stream into newline-delimited JSON objects as the bytes arrive.
#include <QByteArray>
#include <nlohmann/json.hpp>
#include <vector>

namespace sitewalk::ai::ollama {

class NdjsonSplitter {
public:
    struct Line {
        nlohmann::json value;   // discarded (null) when !valid
        bool valid = false;
        QByteArray text;        // the raw line, for error messages
    };

    // Appends bytes; returns every complete line (blank lines skipped).
    std::vector<Line> feed(const QByteArray& bytes);
    // The unterminated rest at the end of the stream, as a line (if not blank).
    std::vector<Line> finish();

private:
    static Line parse(const QByteArray& text);
    QByteArray pending_;
};

}  // namespace sitewalk::ai::ollama
