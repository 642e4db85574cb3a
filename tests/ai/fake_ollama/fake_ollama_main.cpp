// fake-ollama --port P [--script FILE]: the test-only Ollama stand-in as a program, for
// end-to-end runs of sitewalk-cli and the GUI. Prints "listening on http://127.0.0.1:P".
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFile>
#include <cstdio>

#include "tests/ai/fake_ollama/fake_ollama_server.hpp"

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser p;
    p.setApplicationDescription("A test-only server that speaks Ollama's protocol with scripted replies.");
    p.addHelpOption();
    p.addOption({"port", "Port on 127.0.0.1 (0 = any free port).", "P", "11434"});
    p.addOption({"script", "JSON script of models and reply rules.", "FILE"});
    p.process(app);

    sitewalk::test::FakeScript script = sitewalk::test::FakeScript::defaults();
    if (p.isSet("script")) {
        QFile f(p.value("script"));
        if (!f.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "fake-ollama: cannot read %s\n", qPrintable(p.value("script")));
            return 2;
        }
        const QByteArray text = f.readAll();
        try {
            script = sitewalk::test::FakeScript::fromJson(nlohmann::json::parse(text.constBegin(), text.constEnd()));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "fake-ollama: bad script: %s\n", e.what());
            return 2;
        }
    }
    sitewalk::test::FakeOllamaServer server(script);
    if (!server.listen(static_cast<quint16>(p.value("port").toUInt()))) {
        std::fprintf(stderr, "fake-ollama: cannot listen on port %s\n", qPrintable(p.value("port")));
        return 1;
    }
    std::printf("listening on %s\n", qPrintable(server.url()));
    std::fflush(stdout);
    return app.exec();
}
