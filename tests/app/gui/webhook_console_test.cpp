// The console's webhook: Edit ▸ Webhook sets it with the runtime's rules, the open inspection's
// events go out on the delivery's own thread, and the status bar says how they stand.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>

#include "app/gui/main_window.hpp"
#include "app/gui/status_indicators.hpp"
#include "app/gui/webhook_dialog.hpp"
#include "gui_test_support.hpp"
#include "test_inspection.hpp"
#include "tests/runtime/webhook_receiver.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;
namespace gt = sitewalk::gui::test;

TEST(ConsoleWebhook, the_dialog_sets_it_and_the_open_inspection_sends_its_status_changes) {
    gt::app();
    const std::string secret = "a-secret-the-site-office-shares";
    sitewalk::test::WebhookReceiver receiver(secret);
    ASSERT_TRUE(receiver.listen());
    auto insp = gt::makeInspection(24);
    MainWindowServices services;
    services.ask_on_start = false;
    MainWindow w(services);
    QSignalSpy opened(&w, &MainWindow::inspectionOpened);
    w.openInspection(QString::fromStdString(insp.dir.string()));
    ASSERT_TRUE(gt::waitFor([&] { return opened.count() > 0; }));
    EXPECT_TRUE(w.indicators()->webhookText().isEmpty());  // none set: nothing shown

    const auto secrets = w.webhookDelivery()->secretsDir();
    WebhookDialog dialog(insp.dir, secrets, runtime::inspectionWebhookStatus(insp.dir, secrets));
    // The report of makeInspection was stored before any webhook: its event is held.
    EXPECT_TRUE(dialog.sendHeldBox()->isVisibleTo(&dialog));
    dialog.urlEdit()->setText("http://10.1.2.3/hook");
    dialog.secretEdit()->setText(QString::fromStdString(secret));
    EXPECT_FALSE(dialog.save());
    EXPECT_TRUE(dialog.problemLabel()->text().contains("unencrypted")) << dialog.problemLabel()->text().toStdString();
    EXPECT_TRUE(dialog.secretEdit()->text().isEmpty());  // never left on screen
    dialog.urlEdit()->setText(QString::fromStdString(receiver.url("/console")));
    dialog.secretEdit()->setText(QString::fromStdString(secret));
    ASSERT_TRUE(dialog.save()) << dialog.problemLabel()->text().toStdString();
    w.webhookDelivery()->sendNow();

    // An edit on the GUI thread returns at once; the event leaves from the delivery's thread.
    {
        auto store = core::InspectionStore::open(insp.dir);
        auto f = *store->finding(insp.finding_ids.at(0));
        f.status = core::FindingStatus::Confirmed;
        QElapsedTimer edit;
        edit.start();
        store->updateFinding(f, "inspector");
        EXPECT_LT(edit.elapsed(), 300);
    }
    w.webhookDelivery()->wake();
    ASSERT_TRUE(gt::waitFor([&] { return receiver.count() >= 1; }, 15000));
    ASSERT_TRUE(gt::waitFor([&] { return w.indicators()->webhookText().contains("1 sent, 0 waiting"); }, 15000))
        << w.indicators()->webhookText().toStdString();
    const auto seen = receiver.seen().at(0);
    EXPECT_EQ(seen.event, "finding.status_changed");
    EXPECT_EQ(seen.path, "/console");
    EXPECT_TRUE(seen.signature_ok && seen.fresh);
    EXPECT_NE(seen.body.find("\"by\":\"inspector\""), std::string::npos) << seen.body;
    EXPECT_EQ(receiver.count(), 1);  // the held report was not sent: nobody asked for it

    // Saved again with the held events: the secret field left empty keeps the secret.
    WebhookDialog again(insp.dir, secrets, runtime::inspectionWebhookStatus(insp.dir, secrets));
    EXPECT_EQ(again.urlEdit()->text().toStdString(), receiver.url("/console"));
    again.sendHeldBox()->setChecked(true);
    ASSERT_TRUE(again.save()) << again.problemLabel()->text().toStdString();
    w.webhookDelivery()->sendNow();
    ASSERT_TRUE(gt::waitFor([&] { return receiver.count() >= 2; }, 15000));
    EXPECT_EQ(receiver.seen().at(1).event, "report.ready");
    EXPECT_TRUE(receiver.seen().at(1).signature_ok);
}
