#pragma once
// Switches the interface language at run time: installs our translator (compiled from
// translations/*.ts into the resources) and Qt's own. Widgets retranslate on
// QEvent::LanguageChange, so nothing the user has open is lost. GUI thread only.
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTranslator>

namespace sitewalk::gui {

class LanguageManager : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    static QStringList available();  // language codes, "en" first
    // Returns false (and keeps the current language) when no translation is available.
    bool setLanguage(const QString& code);
    QString language() const { return current_; }

private:
    QTranslator ours_, qt_;
    bool installed_ = false;
    QString current_ = QStringLiteral("en");
};

}  // namespace sitewalk::gui
