#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>

#include "bench/bench.hpp"
#include "bench/bench_text.hpp"

namespace sitewalk::bench {

std::optional<int> readOptions(QCommandLineParser& parser, const char* name, const QStringList& args) {
    const QString program = QStringLiteral("sitewalk-bench %1").arg(QLatin1String(name));
    if (!parser.parse(QStringList{program} + args)) {
        std::fprintf(stderr, "%s: %s\n%s\n", qPrintable(program), qPrintable(parser.errorText()),
                     qPrintable(tr("Run '%1 --help' for its options.").arg(program)));
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        // QCommandLineParser names the executable's path in its usage line, not the benchmark.
        QString text = parser.helpText();
        text.replace(QCoreApplication::arguments().constFirst(), program);
        std::printf("%s", qPrintable(text));
        return 0;
    }
    return std::nullopt;
}

}  // namespace sitewalk::bench
