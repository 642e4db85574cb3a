// `sitewalk-cli webhook` as a site office would use it, against a receiver on 127.0.0.1 that
// checks every signature: set, status, send, clear; a receiver that is down; a process killed
// in the middle of an attempt leaves its event pending, and the next run delivers it once.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/store/inspection_store.hpp"
#include "tests/core/store/test_util.hpp"
#include "tests/program_run.hpp"
#include "tests/runtime/webhook_receiver.hpp"

namespace {

using namespace sitewalk;
using core::InspectionStore;
using core::test::TempDir;
using test::has;
using test::ProgramRun;
using test::WebhookReceiver;

const std::string kSecret = "c3a1f0e8d4b2a6c9e7f1d3b5a8c0e2f4";

struct Site {
    TempDir tmp;
    std::filesystem::path dir = tmp.path() / "insp";
    std::filesystem::path secret_file = tmp.path() / "hook.secret";
    std::string env = "SITEWALK_LANG=en XDG_CONFIG_HOME='" + (tmp.path() / "config").string() + "'";

    Site() {
        InspectionStore::create(dir, core::test::sampleInfo());
        std::ofstream(secret_file) << kSecret << "\n";  // as an editor saves it
    }
    ProgramRun cli(const std::string& args, const std::string& extra_env = "") const {
        return test::runProgram("timeout", env + " " + extra_env,
                                std::string("60 '") + SITEWALK_CLI + "' webhook " + args);
    }
    std::string folder() const { return "'" + dir.string() + "'"; }
    nlohmann::json status() const {
        const auto r = cli("status " + folder() + " --json");
        EXPECT_EQ(r.rc, 0) << r.out;
        return nlohmann::json::parse(r.out);
    }
    void reportAndStatusChange() const {
        auto s = InspectionStore::open(dir);
        core::Id finding = 0;
        s->transaction([&] {
            const core::Id report = s->addReport({0, core::ReportFormat::Formal, "t", std::nullopt, core::wallNow()});
            core::FindingRecord f;
            f.report_id = report;
            f.title = "Missing guardrail at the stair opening";
            finding = s->addFinding(f);
        });
        auto f = *s->finding(finding);
        f.status = core::FindingStatus::Confirmed;
        s->updateFinding(f, "site office");
    }
    std::vector<core::WebhookEventRecord> events() const {
        return InspectionStore::open(dir, InspectionStore::Mode::ReadOnly)->webhookEvents();
    }
};

}  // namespace

TEST(CliWebhook, SetStatusSendAndClearAsASiteOfficeWould) {
    WebhookReceiver receiver(kSecret);
    ASSERT_TRUE(receiver.listen());
    Site site;

    // Refused: a short secret, plain HTTP to another machine, no secret file.
    std::ofstream(site.tmp.path() / "short") << "tooshort\n";
    auto r = site.cli("set " + site.folder() + " --url " + receiver.url() + " --secret-file '" +
                      (site.tmp.path() / "short").string() + "'");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r, "too short (8 characters)")) << r.out;
    r = site.cli("set " + site.folder() + " --url http://192.168.4.7/hook --secret-file '" + site.secret_file.string() +
                 "'");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r, "unencrypted")) << r.out;
    r = site.cli("set " + site.folder() + " --url " + receiver.url());
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_FALSE(site.status()["set"].get<bool>());

    r = site.cli("set " + site.folder() + " --url " + receiver.url() + " --secret-file '" + site.secret_file.string() +
                 "'");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_TRUE(has(r, "Webhook set")) << r.out;
    EXPECT_FALSE(has(r, kSecret)) << "the secret was printed";

    site.reportAndStatusChange();
    auto st = site.status();
    EXPECT_TRUE(st["set"].get<bool>());
    EXPECT_TRUE(st["has_secret"].get<bool>());
    EXPECT_EQ(st["url"], receiver.url());
    EXPECT_EQ(st["pending"], 2);
    EXPECT_EQ(st.dump().find(kSecret), std::string::npos);

    r = site.cli("send " + site.folder() + " --max-time 20");
    EXPECT_EQ(r.rc, 0) << r.out;
    EXPECT_TRUE(has(r, "Delivered 2, refused 0")) << r.out;
    ASSERT_EQ(receiver.count(), 2);
    for (const auto& s : receiver.seen()) EXPECT_TRUE(s.signature_ok && s.fresh) << s.signature;
    EXPECT_EQ(receiver.seen()[0].event, "report.ready");
    EXPECT_EQ(receiver.seen()[1].event, "finding.status_changed");
    EXPECT_EQ(site.status()["delivered"], 2);

    // The receiver goes down: the next event waits, and the exit code says so.
    receiver.close();
    {
        auto s = InspectionStore::open(site.dir);
        auto f = s->findings().at(0);
        f.status = core::FindingStatus::Resolved;
        s->updateFinding(f, "site office");
    }
    r = site.cli("send " + site.folder() + " --max-time 1");
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r, "1 waiting")) << r.out;
    st = site.status();
    EXPECT_EQ(st["pending"], 1);
    EXPECT_NE(st["last_error"].get<std::string>().find("could not be reached"), std::string::npos) << st.dump();

    const auto es = site.cli("status " + site.folder(), "SITEWALK_LANG=es");
    EXPECT_EQ(es.rc, 0) << es.out;
    EXPECT_TRUE(has(es, "1 en espera, 2 entregados")) << es.out;

    r = site.cli("clear " + site.folder());
    EXPECT_EQ(r.rc, 0) << r.out;
    st = site.status();
    EXPECT_FALSE(st["set"].get<bool>());
    EXPECT_EQ(st["pending"], 0);
    EXPECT_EQ(st["held"], 1);  // kept, not sent
    r = site.cli("send " + site.folder());
    EXPECT_EQ(r.rc, 1) << r.out;
    EXPECT_TRUE(has(r, "no webhook is set")) << r.out;
    // No secret was left behind in the user's folder, and none ever went into the inspection.
    const auto secrets = site.tmp.path() / "config" / "SiteWalk" / "sitewalk" / "webhook-secrets";
    EXPECT_TRUE(std::filesystem::is_empty(secrets));
}

// `send` is killed in the middle of an attempt (the receiver took the request and never
// answered): the event stays pending with its attempt counted, and the next run, once the
// attempt's lease has run out, delivers it; the receiver sees its delivery id no more than it
// was sent.
TEST(CliWebhook, AKilledSendLeavesItsEventPendingAndTheNextRunDeliversIt) {
    WebhookReceiver receiver(kSecret);
    ASSERT_TRUE(receiver.listen());
    receiver.script({WebhookReceiver::Answer::hang()});
    Site site;
    auto r = site.cli("set " + site.folder() + " --url " + receiver.url() + " --secret-file '" +
                      site.secret_file.string() + "'");
    ASSERT_EQ(r.rc, 0) << r.out;
    {
        auto s = InspectionStore::open(site.dir);
        s->addReport({0, core::ReportFormat::Formal, "t", std::nullopt, core::wallNow()});
    }

    const std::string config = "XDG_CONFIG_HOME=" + (site.tmp.path() / "config").string();
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        char* const envp[] = {const_cast<char*>(config.c_str()), const_cast<char*>("LANG=C.UTF-8"), nullptr};
        ::execle(SITEWALK_CLI, SITEWALK_CLI, "webhook", "send", site.dir.c_str(), "--timeout", "1", "--max-time", "30",
                 static_cast<char*>(nullptr), envp);
        ::_exit(127);
    }
    for (int i = 0; i < 500 && receiver.count() == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(receiver.count(), 1);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));

    auto events = site.events();
    ASSERT_EQ(events.size(), 1u);
    EXPECT_EQ(events[0].state, core::DeliveryState::Pending);
    EXPECT_EQ(events[0].attempts, 1);
    EXPECT_GT(events[0].lease_until.ns, core::wallNow().ns);  // held for the attempt that died

    std::this_thread::sleep_for(std::chrono::milliseconds(3500));  // the lease: 1 s time-out + 2 s
    r = site.cli("send " + site.folder() + " --max-time 20");
    EXPECT_EQ(r.rc, 0) << r.out;
    events = site.events();
    EXPECT_EQ(events[0].state, core::DeliveryState::Delivered);
    EXPECT_EQ(events[0].attempts, 2);
    ASSERT_EQ(receiver.count(), 2);
    EXPECT_EQ(receiver.deliveries().at(events[0].event_id),
              2);  // the same id: the receiver keeps one
    EXPECT_TRUE(receiver.seen()[1].signature_ok);
}
