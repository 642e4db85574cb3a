// Signed webhooks against a real receiver on 127.0.0.1 (issue 24): events for a report and a
// status change arrive signed; a receiver that is down delays nothing and loses nothing; retries,
// permanent failures and hostile receivers are bounded.
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "runtime/webhook_config.hpp"
#include "runtime/webhook_sender.hpp"
#include "tests/ai/fake_ollama/qt_test_support.hpp"
#include "tests/core/store/test_util.hpp"
#include "tests/runtime/webhook_receiver.hpp"

namespace {

using namespace sitewalk;
using core::DeliveryState;
using core::InspectionStore;
using core::test::TempDir;
using std::chrono::milliseconds;
using test::WebhookReceiver;

const QByteArray kSecret = "0123456789abcdef-site-office";

// Short waits so the retries happen within a test.
runtime::WebhookOptions fast() {
    runtime::WebhookOptions o;
    o.request_timeout = milliseconds(1500);
    o.first_retry = milliseconds(100);
    o.longest_retry = milliseconds(400);
    o.poll = milliseconds(50);
    return o;
}

struct Inspection {
    TempDir tmp;
    std::filesystem::path dir = tmp.path() / "insp";
    std::filesystem::path secrets = tmp.path() / "secrets";
    std::unique_ptr<InspectionStore> store;
    core::Id finding = 0;

    Inspection() {
        test::ensureQtApp();
        store = InspectionStore::create(dir, core::test::sampleInfo());
    }
    void setWebhook(const std::string& url, bool send_held = false) {
        const auto problem = runtime::setInspectionWebhook(dir, QUrl(QString::fromStdString(url)), kSecret, secrets,
                                                           false, send_held);
        ASSERT_FALSE(problem) << problem->toStdString();
    }
    // What B4 does: a report and its findings in one transaction.
    void writeReport() {
        const core::Id frame = store->addFrame(core::test::sampleFrame(1.0), core::test::fakeJpeg(10));
        store->transaction([&] {
            const core::Id report = store->addReport({0, core::ReportFormat::Formal, "text", std::nullopt, core::wallNow()});
            core::FindingRecord f;
            f.report_id = report;
            f.title = "Extension cord lying in standing water";
            f.severity = 4;
            f.category = "electrical";
            f.frame_ids = {frame};
            finding = store->addFinding(f);
            f.title = "Open edge without guardrail";
            f.severity = 5;
            f.category = "falls";
            store->addFinding(f);
        });
    }
    void confirm(core::FindingStatus status = core::FindingStatus::Confirmed) {
        auto f = *store->finding(finding);
        f.status = status;
        store->updateFinding(f, "ana");
    }
    std::vector<core::WebhookEventRecord> events() const {
        return InspectionStore::open(dir, InspectionStore::Mode::ReadOnly)->webhookEvents();
    }
};

// Waits (without an event loop: the sender runs on its own thread) until `done`.
bool waitFor(const std::function<bool()>& done, int timeout_ms = 15000) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeout_ms) std::this_thread::sleep_for(milliseconds(20));
    return done();
}

}  // namespace

TEST(Webhook, ReportReadyAndStatusChangeArriveSignedWithStableIds) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    Inspection in;
    in.setWebhook(receiver.url("/sitewalk"));
    in.writeReport();
    in.confirm();

    const auto r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(10000), fast());
    EXPECT_EQ(r.delivered, 2);
    EXPECT_EQ(r.status.counts.pending, 0);
    const auto seen = receiver.seen();
    ASSERT_EQ(seen.size(), 2u);
    const auto events = in.events();
    ASSERT_EQ(events.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(seen[i].method, "POST");
        EXPECT_EQ(seen[i].path, "/sitewalk");
        EXPECT_TRUE(seen[i].signature_ok) << seen[i].signature;
        EXPECT_TRUE(seen[i].fresh) << seen[i].timestamp;
        EXPECT_EQ(seen[i].body, events[i].body);  // sent as stored
        EXPECT_EQ(seen[i].delivery, events[i].event_id);
        EXPECT_EQ(events[i].state, DeliveryState::Delivered);
        EXPECT_EQ(events[i].attempts, 1);
        EXPECT_EQ(events[i].last_status, 200);
    }
    const auto report = nlohmann::json::parse(seen[0].body);
    EXPECT_EQ(seen[0].event, "report.ready");
    EXPECT_EQ(report["type"], "report.ready");
    EXPECT_EQ(report["id"], seen[0].delivery);
    EXPECT_EQ(report["inspection"]["uuid"], in.store->info().uuid);
    EXPECT_EQ(report["inspection"]["site"], "Test site");
    EXPECT_EQ(report["report"]["findings"], 2);  // counted at commit, with the findings of its transaction
    EXPECT_EQ(report["report"]["highest_severity"], 5);
    EXPECT_EQ(report["report"]["findings_by_status"]["open"], 2);

    const auto status = nlohmann::json::parse(seen[1].body);
    EXPECT_EQ(seen[1].event, "finding.status_changed");
    EXPECT_EQ(status["finding"]["id"], in.finding);
    EXPECT_EQ(status["finding"]["number"], 1);
    EXPECT_EQ(status["finding"]["title"], "Extension cord lying in standing water");
    EXPECT_EQ(status["change"]["from"], "open");
    EXPECT_EQ(status["change"]["to"], "confirmed");
    EXPECT_EQ(status["change"]["by"], "ana");
    EXPECT_GT(status["sequence"].get<int>(), report["sequence"].get<int>());

    // Edits that leave the status alone announce nothing.
    auto f = *in.store->finding(in.finding);
    f.notes = "Pump arrives at 14:00";
    in.store->updateFinding(f, "ana");
    EXPECT_EQ(in.events().size(), 2u);
}

// A receiver with another secret, or an old time stamp, tells a forged or replayed event.
TEST(Webhook, TheSignatureIsOverTheTimestampAndTheBody) {
    const QByteArray body = R"({"id":"x"})";
    const QByteArray sig = runtime::webhookSignature(kSecret, 1766640000, body);
    EXPECT_TRUE(sig.startsWith("sha256="));
    EXPECT_EQ(sig.size(), 7 + 64);
    EXPECT_NE(sig, runtime::webhookSignature(kSecret, 1766640001, body));
    EXPECT_NE(sig, runtime::webhookSignature(kSecret, 1766640000, R"({"id":"y"})"));
    EXPECT_NE(sig, runtime::webhookSignature("another-secret-of-16+", 1766640000, body));

    WebhookReceiver wrong("not-the-secret-at-all");
    ASSERT_TRUE(wrong.listen());
    Inspection in;
    in.setWebhook(wrong.url());
    in.writeReport();
    runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(5000), fast());
    ASSERT_EQ(wrong.count(), 1);
    EXPECT_FALSE(wrong.seen()[0].signature_ok);
    EXPECT_TRUE(wrong.seen()[0].fresh);
}

// The console's case: the delivery runs on its own thread while the inspector edits. With the
// receiver down, a status change returns at once, and the events wait with their attempts and
// back-off in the store; once the receiver is up each arrives exactly once.
TEST(Webhook, AReceiverThatIsDownDelaysNothingAndLosesNothing) {
    const int port = WebhookReceiver::freePort();
    Inspection in;
    in.setWebhook("http://127.0.0.1:" + std::to_string(port) + "/hook");
    in.writeReport();
    runtime::WebhookDelivery delivery(in.secrets, fast());
    delivery.open(in.dir);

    QElapsedTimer edit;
    edit.start();
    in.confirm();
    in.confirm(core::FindingStatus::Resolved);
    EXPECT_LT(edit.elapsed(), 500) << "two status changes took " << edit.elapsed() << " ms";

    ASSERT_TRUE(waitFor([&] {
        const auto e = in.events();
        return e.size() == 3 && std::all_of(e.begin(), e.end(), [](const auto& x) { return x.attempts >= 2; });
    }));
    for (const auto& e : in.events()) {
        EXPECT_EQ(e.state, DeliveryState::Pending);
        EXPECT_NE(e.last_error.find("could not be reached"), std::string::npos) << e.last_error;
        EXPECT_GT(e.next_attempt.ns, e.created_at.ns);
        EXPECT_FALSE(e.last_status);
    }

    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen(port));
    ASSERT_TRUE(waitFor([&] {
        const auto e = in.events();
        return std::all_of(e.begin(), e.end(), [](const auto& x) { return x.state == DeliveryState::Delivered; });
    }));
    std::this_thread::sleep_for(milliseconds(300));  // time for a wrong second send to show
    delivery.close();
    const auto n = receiver.deliveries();
    ASSERT_EQ(n.size(), 3u);
    for (const auto& e : in.events()) EXPECT_EQ(n.at(e.event_id), 1) << e.event_id;
    for (const auto& s : receiver.seen()) EXPECT_TRUE(s.signature_ok && s.fresh);
}

// A receiver that takes the connection and never answers: the edit still returns at once, and
// the attempt is cut at the time-out.
TEST(Webhook, AReceiverThatNeverAnswersHoldsUpNeitherTheEditNorTheSender) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    receiver.script({}, WebhookReceiver::Answer::hang());
    Inspection in;
    in.setWebhook(receiver.url());
    in.writeReport();
    runtime::WebhookDelivery delivery(in.secrets, fast());
    delivery.open(in.dir);
    ASSERT_TRUE(waitFor([&] { return receiver.count() >= 1; }));  // an attempt is under way
    QElapsedTimer edit;
    edit.start();
    in.confirm();
    EXPECT_LT(edit.elapsed(), 300);
    ASSERT_TRUE(waitFor([&] {
        const auto e = in.events();
        return !e.empty() && e[0].last_error.find("no answer within 1.5 s") != std::string::npos;
    }));
    delivery.close();
    for (const auto& e : in.events()) EXPECT_EQ(e.state, DeliveryState::Pending);
}

TEST(Webhook, AServerErrorIsTriedAgainUntilItIsTaken) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    receiver.script({WebhookReceiver::Answer::code(500, "database is down"), WebhookReceiver::Answer::code(503, "")});
    Inspection in;
    in.setWebhook(receiver.url());
    in.writeReport();
    const auto r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(10000), fast());
    EXPECT_EQ(r.delivered, 1);
    const auto e = in.events().at(0);
    EXPECT_EQ(e.state, DeliveryState::Delivered);
    EXPECT_EQ(e.attempts, 3);
    ASSERT_EQ(receiver.count(), 3);
    EXPECT_EQ(receiver.deliveries().at(e.event_id), 3);  // one id on every attempt
    for (const auto& s : receiver.seen()) EXPECT_EQ(s.body, e.body);
}

TEST(Webhook, AClientErrorFailsTheEventForGoodWithItsReason) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    receiver.script({WebhookReceiver::Answer::code(400, "unknown inspection\nsecond line"),
                     WebhookReceiver::Answer::code(429, "slow down")});
    Inspection in;
    in.setWebhook(receiver.url());
    in.writeReport();
    in.confirm();
    const auto r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(10000), fast());
    EXPECT_EQ(r.failed, 1);
    EXPECT_EQ(r.delivered, 1);  // the status change: 429 is tried again, then taken
    const auto events = in.events();
    EXPECT_EQ(events[0].state, DeliveryState::Failed);
    EXPECT_EQ(events[0].attempts, 1);
    EXPECT_EQ(events[0].last_status, 400);
    EXPECT_NE(events[0].last_error.find("refused the event: HTTP 400"), std::string::npos) << events[0].last_error;
    EXPECT_NE(events[0].last_error.find("unknown inspection"), std::string::npos) << events[0].last_error;
    EXPECT_EQ(events[0].last_error.find("second line"), std::string::npos) << events[0].last_error;
    EXPECT_EQ(events[1].state, DeliveryState::Delivered);
    EXPECT_EQ(events[1].attempts, 2);
    EXPECT_EQ(r.status.counts.failed, 1);
    EXPECT_NE(runtime::webhookStatusLine(r.status).toStdString().find("1 refused by the receiver"), std::string::npos);

    // Sending again does not retry it; asking to does.
    runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(3000), fast());
    EXPECT_EQ(receiver.count(), 3);
    EXPECT_EQ(in.store->retryFailedWebhookEvents(), 1);
    const auto again = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(5000), fast());
    EXPECT_EQ(again.delivered, 1);
    EXPECT_EQ(receiver.count(), 4);
}

// Hostile receivers: a status line that trickles in a byte at a time, an answer of 200 MB, a
// redirect to another address. Each attempt ends within its time-out, reads a few kilobytes at
// most, and goes nowhere but the address set.
TEST(Webhook, HostileReceiversAreBoundedAndRedirectsAreNotFollowed) {
    WebhookReceiver elsewhere(kSecret.toStdString());
    ASSERT_TRUE(elsewhere.listen());
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    receiver.script({WebhookReceiver::Answer::trickle(), WebhookReceiver::Answer::huge(500),
                     WebhookReceiver::Answer::redirect(elsewhere.url("/stolen"))});
    Inspection in;
    in.setWebhook(receiver.url());
    in.writeReport();

    auto opts = fast();
    opts.first_retry = milliseconds(20);
    opts.longest_retry = milliseconds(40);
    QElapsedTimer clock;
    clock.start();
    const auto r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(20000), opts);
    const auto took = clock.elapsed();
    EXPECT_LT(took, 1500 + 1500 + 2500) << "three attempts took " << took << " ms";
    EXPECT_EQ(receiver.count(), 3);
    EXPECT_EQ(elsewhere.count(), 0);
    EXPECT_EQ(elsewhere.connections(), 0);
    // Of the 200 MB, what passed before the sender hung up (a few kilobytes read, the rest
    // in socket buffers): the attempt is cut, not read to the end.
    EXPECT_LT(receiver.bytesSent(), 64LL * 1024 * 1024);
    const auto e = in.events().at(0);
    EXPECT_EQ(e.state, DeliveryState::Failed);
    EXPECT_EQ(e.attempts, 3);
    EXPECT_EQ(e.last_status, 302);
    EXPECT_NE(e.last_error.find("redirect (HTTP 302 to " + elsewhere.url("/stolen") + ")"), std::string::npos)
        << e.last_error;
    EXPECT_EQ(r.failed, 1);
}

// Events are recorded whether or not a webhook is set. Without one they are held; setting one
// sends only what happens next unless asked to send the held ones; clearing holds what waits.
TEST(Webhook, EventsWithoutAWebhookAreHeldAndSentOnlyWhenAsked) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    Inspection in;
    in.writeReport();
    ASSERT_EQ(in.events().size(), 1u);
    EXPECT_EQ(in.events()[0].state, DeliveryState::Held);
    in.setWebhook(receiver.url());
    in.confirm();
    auto r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(5000), fast());
    EXPECT_EQ(r.delivered, 1);
    EXPECT_EQ(r.status.counts.held, 1);
    EXPECT_EQ(receiver.seen().at(0).event, "finding.status_changed");

    in.setWebhook(receiver.url(), /*send_held=*/true);
    r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(5000), fast());
    EXPECT_EQ(r.delivered, 1);
    EXPECT_EQ(receiver.seen().at(1).event, "report.ready");

    ASSERT_FALSE(runtime::clearInspectionWebhook(in.dir, in.secrets));
    EXPECT_FALSE(std::filesystem::exists(runtime::webhookSecretFile(in.secrets, in.store->info().uuid)));
    in.confirm(core::FindingStatus::Resolved);
    EXPECT_EQ(in.events().back().state, DeliveryState::Held);
    r = runtime::sendPendingWebhookEvents(in.dir, in.secrets, milliseconds(2000), fast());
    EXPECT_EQ(r.delivered, 0);
    EXPECT_EQ(receiver.count(), 2);
}

// The secret stays with the user: 0600 in the secrets folder, named by the inspection's uuid,
// never in the inspection folder. A copy of the folder without it sends nothing and says why.
TEST(Webhook, TheSecretIsKeptOutsideTheInspectionAndItsLackIsSaid) {
    WebhookReceiver receiver(kSecret.toStdString());
    ASSERT_TRUE(receiver.listen());
    Inspection in;
    in.setWebhook(receiver.url());
    const auto file = runtime::webhookSecretFile(in.secrets, in.store->info().uuid);
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(std::filesystem::status(file).permissions() & std::filesystem::perms::all,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    for (const auto& entry : std::filesystem::recursive_directory_iterator(in.dir)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream f(entry.path(), std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        EXPECT_EQ(bytes.find(kSecret.toStdString()), std::string::npos) << entry.path();
    }
    in.writeReport();
    TempDir other;
    const auto r = runtime::sendPendingWebhookEvents(in.dir, other.path(), milliseconds(2000), fast());
    EXPECT_EQ(r.delivered, 0);
    EXPECT_EQ(receiver.count(), 0);
    EXPECT_NE(r.status.problem.toStdString().find("no secret"), std::string::npos) << r.status.problem.toStdString();
    EXPECT_EQ(in.events().at(0).state, DeliveryState::Pending);
    EXPECT_EQ(in.events().at(0).attempts, 0);
}

TEST(Webhook, OnlyHttpsOrThisMachineUnlessAllowedAndNoShortSecrets) {
    EXPECT_FALSE(runtime::webhookUrlProblem(QUrl("https://hooks.example.com/sitewalk"), false));
    EXPECT_FALSE(runtime::webhookUrlProblem(QUrl("http://127.0.0.1:9000/hook"), false));
    EXPECT_FALSE(runtime::webhookUrlProblem(QUrl("http://localhost/hook"), false));
    EXPECT_FALSE(runtime::webhookUrlProblem(QUrl("http://[::1]:9000/hook"), false));
    EXPECT_TRUE(runtime::webhookUrlProblem(QUrl("http://192.168.1.20/hook"), false));
    EXPECT_FALSE(runtime::webhookUrlProblem(QUrl("http://192.168.1.20/hook"), true));
    EXPECT_TRUE(runtime::webhookUrlProblem(QUrl("ftp://example.com/x"), true));
    EXPECT_TRUE(runtime::webhookUrlProblem(QUrl("https://user:pw@example.com/x"), false));
    EXPECT_TRUE(runtime::webhookUrlProblem(QUrl("not a url"), false));
    EXPECT_TRUE(runtime::webhookSecretProblem("short"));
    EXPECT_FALSE(runtime::webhookSecretProblem(kSecret));
    EXPECT_EQ(runtime::secretFromFileContents("abc\r\n"), "abc");

    Inspection in;
    const auto refused = runtime::setInspectionWebhook(in.dir, QUrl("http://10.0.0.5/hook"), kSecret, in.secrets,
                                                       false, false);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->toStdString().find("unencrypted"), std::string::npos);
    EXPECT_FALSE(in.store->webhook());
    EXPECT_FALSE(std::filesystem::exists(in.secrets));
}

TEST(Webhook, BackoffDoublesUpToItsCapWithJitter) {
    runtime::WebhookOptions o;
    o.first_retry = milliseconds(1000);
    o.longest_retry = milliseconds(8000);
    for (int i = 0; i < 50; ++i) {
        const auto b1 = runtime::webhookBackoff(o, 1).count();
        EXPECT_GE(b1, 500);
        EXPECT_LE(b1, 1000);
        const auto b3 = runtime::webhookBackoff(o, 3).count();
        EXPECT_GE(b3, 2000);
        EXPECT_LE(b3, 4000);
        const auto b30 = runtime::webhookBackoff(o, 30).count();
        EXPECT_GE(b30, 4000);
        EXPECT_LE(b30, 8000);
    }
}
