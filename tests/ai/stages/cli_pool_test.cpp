// `sitewalk-cli mission --servers FILE` end to end against a pool that mixes both protocols:
// one fake-ollama on Ollama's API and one on the OpenAI-compatible API behind an API key
// (both processes, real sockets), the key kept with `sitewalk-cli servers key`. Every frame
// gets its verdict, the calls name both servers, and the key appears nowhere: not in the
// configuration beside its own file, the store, an export (md, json, mcap) or the programs'
// output.
#include <gtest/gtest.h>

#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QUrl>
#include <map>
#include <nlohmann/json.hpp>

#include "core/store/inspection_store.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"

using namespace sitewalk;

namespace {

const QByteArray kKey = "sk-pool-test-6f1e2d9c4b7a";

struct Program {
    int exit_code = -1;
    QByteArray out;
};

Program run(const QString& exe, const QStringList& args, const QString& config_home, int timeout_ms = 120000) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("SITEWALK_DATA_DIR", SITEWALK_SOURCE_DIR);
    env.insert("XDG_CONFIG_HOME", config_home);
    env.insert("QT_LOGGING_RULES", "sitewalk.*.debug=true");   // the logs as verbose as they get
    p.setProcessEnvironment(env);
    p.start(exe, args);
    if (!p.waitForFinished(timeout_ms)) return {};
    return {p.exitCode(), p.readAllStandardOutput() + p.readAllStandardError()};
}

Program cli(const QStringList& args, const QString& config_home) {
    return run(QStringLiteral(SITEWALK_BINARY_DIR "/app/cli/sitewalk-cli"), args, config_home);
}

QString startFake(QProcess& fake, const QStringList& extra = {}) {
    fake.setProcessChannelMode(QProcess::SeparateChannels);
    fake.start(QStringLiteral(SITEWALK_BINARY_DIR "/tests/ai/fake_ollama/fake-ollama"), QStringList{"--port", "0"} + extra);
    if (!fake.waitForStarted(5000) || !fake.waitForReadyRead(5000)) return {};
    return QString::fromUtf8(fake.readLine()).trimmed().section(' ', 2);
}

}  // namespace

TEST(CliPool, a_mission_runs_on_a_pool_of_both_protocols_and_the_key_appears_nowhere) {
    test::ensureQtApp();
    QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    QProcess ollama, openai;
    const QString ollama_url = startFake(ollama);
    const QString openai_url = startFake(openai, {"--api-key", QString::fromLatin1(kKey)});
    ASSERT_FALSE(ollama_url.isEmpty());
    ASSERT_FALSE(openai_url.isEmpty());

    const QString config = tmp.filePath("config");
    const QString servers = tmp.filePath("servers.json");
    {
        QFile f(servers);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(nlohmann::json{
            {"servers", {{{"name", "local"}, {"url", ollama_url.toStdString()}, {"protocol", "ollama"}, {"capacity", 2}},
                         {{"name", "engine"}, {"url", openai_url.toStdString()}, {"protocol", "openai"}, {"capacity", 2}}}}}
                                              .dump()));
    }
    const QString key_file = tmp.filePath("key.txt");
    {
        QFile f(key_file);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(kKey + "\n");
    }
    const Program key = cli({"servers", "key", "engine", "--from-file", key_file}, config);
    ASSERT_EQ(key.exit_code, 0) << key.out.toStdString();
    QFile::remove(key_file);

    const QString out_dir = tmp.filePath("insp");
    const Program mission = cli({"mission", "--scene", "A", "--out", out_dir, "--servers", servers, "--speedup", "0",
                                 "--fps", "0.3", "--max-seconds", "30", "--all-frames", "--seed", "1"},
                                config);
    ollama.terminate();
    openai.terminate();
    ollama.waitForFinished(2000);
    openai.waitForFinished(2000);
    // Half a minute of the walk keeps the test short: the route is not completed (exit 1 says so),
    // the analysis of what was walked is.
    ASSERT_TRUE(mission.exit_code == 0 ||
                (mission.exit_code == 1 && mission.out.contains("The route was not completed (time limit reached)")))
        << mission.out.toStdString();
    ASSERT_TRUE(mission.out.contains("analysis: Report written")) << mission.out.toStdString();

    std::map<std::string, int> by_endpoint;
    {
        auto store = core::InspectionStore::open(out_dir.toStdString(), core::InspectionStore::Mode::ReadOnly);
        ASSERT_GT(store->frameCount(), 5) << mission.out.toStdString();
        for (const auto& f : store->frames()) {
            const auto a = store->latestAssessment(f.id);
            ASSERT_TRUE(a) << "frame " << f.index << " has no verdict";
            EXPECT_EQ(a->status, core::AssessmentStatus::Ok) << a->reason;
        }
        for (const auto& m : store->modelCalls()) {
            EXPECT_TRUE(m.error.empty()) << m.error;
            ++by_endpoint[nlohmann::json::parse(m.options_json).value("endpoint", "")];
        }
        EXPECT_TRUE(store->latestReport());
    }
    const auto shown = [](const QString& url) { return QUrl(url).toString(QUrl::RemovePassword).toStdString(); };
    EXPECT_GT(by_endpoint[shown(ollama_url)], 0) << "the Ollama-protocol server answered nothing";
    EXPECT_GT(by_endpoint[shown(openai_url)], 0) << "the OpenAI-compatible server answered nothing";
    EXPECT_EQ(by_endpoint.count(""), 0u) << "a call names no server";

    // The exports a user hands on.
    QByteArray outputs = key.out + mission.out;
    for (const char* format : {"md", "json", "mcap"}) {
        const Program e = cli({"export", out_dir, "--format", format, "--out", tmp.filePath(QStringLiteral("export.%1").arg(format)),
                               "--quiet"},
                              config);
        ASSERT_EQ(e.exit_code, 0) << format << ": " << e.out.toStdString();
        outputs += e.out;
    }
    const Program list = cli({"servers", "list", "--servers", servers, "--json"}, config);
    ASSERT_EQ(list.exit_code, 0) << list.out.toStdString();
    EXPECT_TRUE(list.out.contains("\"has_key\": true")) << list.out.toStdString();
    outputs += list.out;
    EXPECT_FALSE(outputs.contains(kKey)) << "the key is in a program's output or log";

    // Every file written, the store's .sqlite files and the exports among them; only the
    // key's own file holds it.
    int files = 0, sqlite = 0;
    QDirIterator it(tmp.path(), QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (path.endsWith("/api-keys/engine.key")) {
            QFile k(path);
            ASSERT_TRUE(k.open(QIODevice::ReadOnly));
            EXPECT_TRUE(k.readAll().contains(kKey)) << "the key was not kept";
            EXPECT_EQ(k.permissions() & (QFileDevice::ReadGroup | QFileDevice::ReadOther), QFileDevice::Permissions{});
            continue;
        }
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
        EXPECT_FALSE(f.readAll().contains(kKey)) << "the key is in " << path.toStdString();
        ++files;
        sqlite += path.endsWith(".sqlite");
    }
    EXPECT_GT(sqlite, 0);
    EXPECT_GT(files, 10);
}
