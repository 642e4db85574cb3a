#include "app/gui/theme.hpp"

#include <QApplication>
#include <QFont>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>

namespace sitewalk::gui {

Theme themeFromName(const QString& name) { return name == "daylight" ? Theme::Daylight : Theme::Normal; }
QString themeName(Theme theme) { return theme == Theme::Daylight ? "daylight" : "normal"; }

void applyTheme(QApplication& app, Theme theme, bool large_controls) {
    if (auto* fusion = QStyleFactory::create("Fusion")) app.setStyle(fusion);
    QPalette pal = app.style()->standardPalette();
    QString sheet;
    if (theme == Theme::Daylight) {
        // Maximum contrast: pure black on white, saturated highlight, no greys for text.
        pal.setColor(QPalette::Window, Qt::white);
        pal.setColor(QPalette::WindowText, Qt::black);
        pal.setColor(QPalette::Base, Qt::white);
        pal.setColor(QPalette::AlternateBase, QColor(235, 235, 235));
        pal.setColor(QPalette::Text, Qt::black);
        pal.setColor(QPalette::Button, QColor(245, 245, 245));
        pal.setColor(QPalette::ButtonText, Qt::black);
        pal.setColor(QPalette::Highlight, QColor(0, 60, 200));
        pal.setColor(QPalette::HighlightedText, Qt::white);
        pal.setColor(QPalette::ToolTipBase, QColor(255, 255, 200));
        pal.setColor(QPalette::ToolTipText, Qt::black);
        pal.setColor(QPalette::PlaceholderText, QColor(60, 60, 60));
        pal.setColor(QPalette::Disabled, QPalette::Text, QColor(90, 90, 90));
        pal.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(90, 90, 90));
        sheet += "QWidget:focus { outline: 3px solid #003cc8; }"
                 "QPushButton, QToolButton { border: 2px solid black; border-radius: 3px; padding: 4px 8px; }"
                 "QPushButton:focus, QToolButton:focus { border: 3px solid #003cc8; }"
                 "QDockWidget::title { background: black; color: white; padding: 4px; }";
    }
    QFont font = QApplication::font();
    font.setPointSizeF(large_controls ? 14.0 : 10.0);
    if (theme == Theme::Daylight) font.setWeight(QFont::DemiBold);
    app.setFont(font);
    if (large_controls)
        sheet += "QPushButton, QToolButton, QComboBox, QLineEdit, QSpinBox, QDoubleSpinBox { min-height: 44px; min-width: 44px; }"
                 "QCheckBox::indicator, QRadioButton::indicator { width: 28px; height: 28px; }"
                 "QSlider::handle:horizontal { width: 36px; }"
                 "QScrollBar:horizontal { height: 28px; } QScrollBar:vertical { width: 28px; }";
    // The emergency stop stays red and bold in every theme.
    sheet += "QToolButton#emergencyStop, QPushButton#emergencyStop { background: #c40000; color: white;"
             " font-weight: bold; border: 3px solid #600000; border-radius: 6px; padding: 6px 14px; }";
    app.setPalette(pal);
    app.setStyleSheet(sheet);
}

}  // namespace sitewalk::gui
