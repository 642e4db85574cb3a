#include "ai/ollama/ndjson_splitter.hpp"

namespace sitewalk::ai::ollama {

NdjsonSplitter::Line NdjsonSplitter::parse(const QByteArray& text) {
    Line line;
    line.text = text;
    line.value = nlohmann::json::parse(text.constBegin(), text.constEnd(), nullptr, false);
    line.valid = !line.value.is_discarded();
    if (!line.valid) line.value = nullptr;
    return line;
}

std::vector<NdjsonSplitter::Line> NdjsonSplitter::feed(const QByteArray& bytes) {
    pending_.append(bytes);
    std::vector<Line> lines;
    qsizetype start = 0;
    for (qsizetype nl = pending_.indexOf('\n'); nl >= 0; nl = pending_.indexOf('\n', start)) {
        const QByteArray text = pending_.mid(start, nl - start).trimmed();
        start = nl + 1;
        if (!text.isEmpty()) lines.push_back(parse(text));
    }
    pending_.remove(0, start);
    return lines;
}

std::vector<NdjsonSplitter::Line> NdjsonSplitter::finish() {
    const QByteArray text = pending_.trimmed();
    pending_.clear();
    if (text.isEmpty()) return {};
    return {parse(text)};
}

}  // namespace sitewalk::ai::ollama
