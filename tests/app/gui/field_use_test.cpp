// Field use: every main toolbar action visible at 1366×768 in English and Spanish (the
// Spanish labels used to overflow into the » menu), the high-contrast daylight theme,
// glove-sized controls, and the main actions reachable from the keyboard.
#include <gtest/gtest.h>

#include <QRegularExpression>

#include <iostream>

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>

#include "app/gui/language.hpp"
#include "app/gui/main_window.hpp"
#include "app/gui/map_view.hpp"
#include "app/gui/mission_panel.hpp"
#include "app/gui/trace_panel.hpp"
#include "app/gui/robot_panel.hpp"
#include "app/gui/toolbar_labels.hpp"
#include "app/gui/verdict_timeline.hpp"
#include "app/gui/vtk_view.hpp"
#include "gui_test_support.hpp"

using namespace sitewalk;
using namespace sitewalk::gui;

namespace {

MainWindowServices quietServices() {
    MainWindowServices s;
    s.ask_on_start = false;
    return s;
}

// The actions of `bar` that sit in the » overflow menu instead of on the bar.
QStringList hiddenActions(QToolBar* bar) {
    QStringList hidden;
    for (QAction* a : bar->actions()) {
        if (a->isSeparator() || !a->isVisible()) continue;
        QWidget* w = bar->widgetForAction(a);
        if (!w || !w->isVisible() || !bar->rect().contains(w->geometry())) {
            hidden << a->iconText();
            continue;
        }
        // The whole label shows: not cut to "N…a".
        QString label = a->iconText();
        label.remove('&');
        if (w->fontMetrics().horizontalAdvance(label) > w->width() - 4)
            hidden << QString("%1 (cut: %2 px of %3, hint %4, font %5)")
                          .arg(label)
                          .arg(w->width())
                          .arg(w->fontMetrics().horizontalAdvance(label))
                          .arg(w->sizeHint().width())
                          .arg(w->font().pointSizeF());
    }
    return hidden;
}

void setLanguage(MainWindow& w, const QString& code) {
    AppSettings s = w.settings();
    s.language = code;
    w.applySettings(s);
}

double luminance(QColor c) {
    auto lin = [](double v) { return v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * lin(c.redF()) + 0.7152 * lin(c.greenF()) + 0.0722 * lin(c.blueF());
}
double contrast(QColor a, QColor b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace

class ToolbarAt1366 : public ::testing::TestWithParam<std::tuple<const char*, bool>> {};

TEST_P(ToolbarAt1366, shows_every_main_action_without_the_overflow_menu) {
    test::app();
    const auto [language, large] = GetParam();
    MainWindow w(quietServices());
    AppSettings s = w.settings();
    s.language = language;
    s.large_controls = large;
    w.applySettings(s);
    w.resize(1366, 768);
    w.show();
    QApplication::processEvents();
    ASSERT_EQ(w.languages()->language(), QString(language));
    auto* bar = w.safetyBar();
    // The bar lays its buttons out again after a language or font switch: let it settle.
    test::waitFor([&] { return hiddenActions(bar).isEmpty(); }, 3000);
    EXPECT_LE(w.width(), 1366);
    const QStringList hidden = hiddenActions(bar);
    if (!hidden.isEmpty()) {
        int sum = 0;
        QStringList parts;
        for (QAction* a : bar->actions())
            if (QWidget* b = bar->widgetForAction(a)) {
                sum += b->sizeHint().width();
                parts << QString("%1=%2").arg(a->iconText()).arg(b->sizeHint().width());
            }
        std::cerr << "bar " << bar->width() << " window " << w.width() << " sum " << sum << ": "
                  << parts.join(' ').toStdString() << "\n";
    }
    EXPECT_TRUE(hidden.isEmpty()) << language << (large ? " large" : "") << ": in the » menu: "
                                  << hidden.join(", ").toStdString();
    auto* ext = bar->findChild<QToolButton*>("qt_toolbar_ext_button");
    EXPECT_TRUE(!ext || !ext->isVisible()) << "the » button is showing";
    // The 3D view's own tools, in its dock at this window size.
    for (auto* tools : w.mapView()->findChildren<QToolBar*>()) {
        const QStringList map_hidden = hiddenActions(tools);
        EXPECT_TRUE(map_hidden.isEmpty()) << language << (large ? " large" : "") << ": map tools hidden: "
                                          << map_hidden.join(", ").toStdString();
    }
    // Labels are translated, and the menus keep the full wording.
    if (QString(language) == "es") {
        EXPECT_EQ(ToolbarLabels::text(ToolbarLabels::Label::Open), "Abrir");
        bool full = false;
        for (QAction* a : bar->actions()) full |= a->text().contains("inspección");
        EXPECT_TRUE(full);
    }
    w.grab().save(test::artifactPath(QString("toolbar_%1%2.png").arg(language, large ? "_large" : "")));
    setLanguage(w, "en");
}

INSTANTIATE_TEST_SUITE_P(Languages, ToolbarAt1366,
                         ::testing::Values(std::make_tuple("en", false), std::make_tuple("es", false),
                                           std::make_tuple("es", true)));

TEST(FieldUse, large_controls_are_at_least_44_px_for_gloves) {
    test::app();
    MainWindow w(quietServices());
    AppSettings s = w.settings();
    s.large_controls = true;
    w.applySettings(s);
    w.resize(1366, 768);
    w.show();
    QApplication::processEvents();
    for (QAction* a : w.safetyBar()->actions()) {
        if (a->isSeparator()) continue;
        QWidget* b = w.safetyBar()->widgetForAction(a);
        ASSERT_NE(b, nullptr);
        EXPECT_GE(b->height(), 44) << a->iconText().toStdString();
        EXPECT_GE(b->width(), 44) << a->iconText().toStdString();
    }
    for (auto* b : w.robotPanel()->findChildren<QPushButton*>()) {
        if (!b->isVisibleTo(&w)) continue;
        EXPECT_GE(b->sizeHint().height(), 44) << b->text().toStdString();
    }
    s.large_controls = false;
    w.applySettings(s);
}

TEST(FieldUse, the_daylight_theme_has_high_contrast) {
    test::app();
    MainWindow w(quietServices());
    AppSettings s = w.settings();
    s.theme = "daylight";
    w.applySettings(s);
    const QPalette p = QApplication::palette();
    EXPECT_GE(contrast(p.color(QPalette::WindowText), p.color(QPalette::Window)), 15.0);
    EXPECT_GE(contrast(p.color(QPalette::Text), p.color(QPalette::Base)), 15.0);
    EXPECT_GE(contrast(p.color(QPalette::ButtonText), p.color(QPalette::Button)), 15.0);
    EXPECT_GE(contrast(p.color(QPalette::HighlightedText), p.color(QPalette::Highlight)), 7.0);  // WCAG AAA
    EXPECT_GE(contrast(p.color(QPalette::Disabled, QPalette::ButtonText), p.color(QPalette::Button)), 4.5);
    s.theme = "normal";
    w.applySettings(s);
}

TEST(FieldUse, every_main_action_has_its_own_shortcut) {
    test::app();
    MainWindow w(quietServices());
    QMap<QString, QString> seen;
    int with_shortcut = 0;
    for (QAction* a : w.actions()) {
        const QString key = a->shortcut().toString();
        if (key.isEmpty()) continue;
        ++with_shortcut;
        EXPECT_FALSE(seen.contains(key)) << key.toStdString() << " is used by " << seen[key].toStdString() << " and "
                                         << a->text().toStdString();
        seen[key] = a->text();
    }
    EXPECT_GE(with_shortcut, 18);
    // Every toolbar action can be reached without the mouse: a shortcut or a menu entry.
    QSet<QAction*> in_menus;
    for (QAction* m : w.menuBar()->actions())
        if (m->menu())
            for (QAction* a : m->menu()->actions()) in_menus.insert(a);
    for (QAction* a : w.safetyBar()->actions()) {
        if (a->isSeparator()) continue;
        EXPECT_TRUE(!a->shortcut().isEmpty() || in_menus.contains(a)) << a->text().toStdString();
        EXPECT_TRUE(in_menus.contains(a)) << a->text().toStdString() << " is in no menu";
    }
}

// Help ▸ Keyboard shortcuts lists every key of the Robot and Mission menus, Record route
// (Ctrl+R) among them, and Record route is in the Mission menu.
TEST(FieldUse, the_shortcut_list_names_every_robot_and_mission_key_record_route_included) {
    test::app();
    MainWindow w(quietServices());
    const QString help = w.shortcutsText();
    QAction* record = nullptr;
    int keys = 0;
    for (QAction* m : w.menuBar()->actions()) {
        if (!m->menu() || (m->menu()->objectName() != "robotMenu" && m->menu()->objectName() != "missionMenu")) continue;
        for (QAction* a : m->menu()->actions()) {
            if (a->shortcut().isEmpty()) continue;
            ++keys;
            const QString key = a->shortcut().toString(QKeySequence::NativeText);
            EXPECT_TRUE(help.contains(QRegularExpression("(^|[ >/])" + QRegularExpression::escape(key) + "($|[ <])")))
                << key.toStdString() << " (" << a->text().toStdString() << ") is not in Help > Keyboard shortcuts";
            if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_R)) record = a;
        }
    }
    EXPECT_GE(keys, 9) << "Robot and Mission menu keys (estop, connect, stand, teleop, run, pause, stop, record)";
    ASSERT_NE(record, nullptr) << "Record route (Ctrl+R) is in the Mission menu";
    EXPECT_TRUE(record->isCheckable());
    EXPECT_TRUE(QString(record->text()).remove('&').contains("record", Qt::CaseInsensitive)) << record->text().toStdString();
}

TEST(FieldUse, shortcuts_trigger_the_main_actions) {
    test::app();
    MainWindow w(quietServices());
    w.resize(1366, 768);
    w.show();
    w.activateWindow();
    QApplication::setActiveWindow(&w);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    w.timeline()->setFocus();
    // Toggles that open no dialog: teleop, daylight, large controls, the voxels in the map.
    struct Case {
        QKeySequence key;
        const char* what;
    };
    for (const Case& c : {Case{QKeySequence(Qt::CTRL | Qt::Key_T), "teleop"},
                          Case{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_D), "daylight"},
                          Case{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L), "large"}}) {
        QAction* action = nullptr;
        for (QAction* a : w.actions())
            if (a->shortcut() == c.key) action = a;
        ASSERT_NE(action, nullptr) << c.what;
        QSignalSpy toggled(action, &QAction::toggled);
        QTest::keySequence(&w, c.key);
        EXPECT_EQ(toggled.count(), 1) << c.what;
        QTest::keySequence(&w, c.key);  // and back
        EXPECT_EQ(toggled.count(), 2) << c.what;
    }
    // The map's own keys work once the map has focus (V: voxels, T: top-down).
    w.mapView()->view()->setFocus();
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_V);
    EXPECT_TRUE(w.mapView()->voxelsVisible());
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_V);
    EXPECT_FALSE(w.mapView()->voxelsVisible());
}

TEST(FieldUse, tab_walks_through_the_panels) {
    test::app();
    MainWindow w(quietServices());
    w.resize(1366, 768);
    w.show();
    w.activateWindow();
    QApplication::setActiveWindow(&w);
    ASSERT_TRUE(QTest::qWaitForWindowActive(&w));
    w.mapView()->view()->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), w.mapView()->view());
    bool timeline = false, map_again = false, mission = false, trace = false;
    for (int i = 0; i < 120 && !(timeline && mission && trace && map_again); ++i) {
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
        QWidget* f = QApplication::focusWidget();
        ASSERT_NE(f, nullptr);
        timeline |= f == w.timeline();
        mission |= w.missionPanel()->isAncestorOf(f);
        trace |= w.tracePanel()->isAncestorOf(f) || f == w.tracePanel();
        if (timeline && f == w.mapView()->view()) map_again = true;
    }
    EXPECT_TRUE(timeline) << "Tab never reached the timeline";
    EXPECT_TRUE(mission) << "Tab never reached the mission panel";
    EXPECT_TRUE(trace) << "Tab never reached the trace panel";
    EXPECT_TRUE(map_again) << "Tab does not come back round to the map";
}
