// sitewalk-cli retrieve "TEXT" [--k 5] [--json]: the regulation clauses a description retrieves
// (BM25 over regulations/), or, with --cite, the clauses under a citation (the trace view's lookup).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ai/retrieval/retriever.hpp"
#include "app/cli/cli_text.hpp"
#include "app/cli/command.hpp"

namespace sitewalk::cli {

namespace {


nlohmann::json clauseJson(const ai::retrieval::Clause& c) {
    std::string text = c.heading.empty() ? c.text : c.heading + " " + c.text;
    return {{"citation", c.citation}, {"section", c.section}, {"title", c.section_title}, {"context", c.context},
            {"text", text}, {"source", c.source}, {"file", c.file}, {"line", c.line}};
}

}  // namespace

int runRetrieve(const QStringList& args) {
    QCommandLineParser p;
    p.setApplicationDescription(tr("Show the regulation clauses that a hazard description retrieves."));
    p.addHelpOption();
    p.addPositionalArgument("TEXT", tr("A scene or hazard description, e.g. a caption."));
    p.addOption({"k", tr("How many clauses to show (default 5)."), "N", "5"});
    p.addOption({"cite", tr("Show the clauses under a citation instead, e.g. 1926.1053(b)."), "CITATION"});
    p.addOption({"regulations", tr("The regulations folder (default: the installed one)."), "DIR"});
    p.addOption({"json", tr("Print JSON.")});
    p.process(QStringList{"sitewalk-cli retrieve"} + args);

    bool ok = false;
    const int k = p.value("k").toInt(&ok);
    if (!ok || k <= 0 || k > 200) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli retrieve: --k takes a number from 1 to 200.")));
        return 2;
    }
    const QString text = p.positionalArguments().join(' ').trimmed();
    if (text.isEmpty() && !p.isSet("cite")) {
        std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli retrieve: give a description to search for, "
                                                   "e.g. sitewalk-cli retrieve \"worker on a ladder without a hard hat\".")));
        return 2;
    }
    try {
        using namespace ai::retrieval;
        const Corpus corpus = p.isSet("regulations") ? Corpus::loadDirectory(p.value("regulations").toStdString())
                                                     : Corpus::loadDefault();
        if (p.isSet("cite")) {
            const std::string cite = p.value("cite").toStdString();
            const auto found = corpus.findUnder(cite);
            if (found.empty()) {
                std::fprintf(stderr, "%s\n", qPrintable(tr("sitewalk-cli retrieve: no clause %1 in the corpus.")
                                                            .arg(QString::fromStdString(cite))));
                return 1;
            }
            if (p.isSet("json")) {
                nlohmann::json j{{"citation", cite}, {"clauses", nlohmann::json::array()}};
                for (const Clause* c : found) j["clauses"].push_back(clauseJson(*c));
                std::printf("%s\n", jsonOutput(j).c_str());
            } else {
                for (const Clause* c : found) std::printf("%s\n\n", c->displayText().c_str());
            }
            return 0;
        }
        const Bm25Index index(corpus);
        const Retriever retriever(index);
        const std::string query = text.toStdString();
        const auto hits = retriever.retrieve(query, k);
        if (p.isSet("json")) {
            nlohmann::json j{{"query", query}, {"mode", core::toString(retriever.mode())}, {"k", k}, {"results", nlohmann::json::array()}};
            for (const auto& h : hits) {
                auto c = clauseJson(*h.clause);
                c["score"] = h.score;
                j["results"].push_back(std::move(c));
            }
            std::printf("%s\n", jsonOutput(j).c_str());
        } else {
            if (hits.empty()) std::printf("%s\n", qPrintable(tr("No clause shares a word with this description.")));
            int rank = 0;
            for (const auto& h : hits)
                std::printf("%d. [%.2f] %s\n\n", ++rank, h.score, h.clause->displayText().c_str());
        }
        return 0;
    } catch (const ai::retrieval::CorpusError& e) {
        std::fprintf(stderr, "sitewalk-cli retrieve: %s\n", e.what());
        return 1;
    }
}

}  // namespace sitewalk::cli
