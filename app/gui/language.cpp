#include "app/gui/language.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>

namespace sitewalk::gui {

QStringList LanguageManager::available() { return {"en", "es"}; }

bool LanguageManager::setLanguage(const QString& code) {
    if (code == current_ && (installed_ || code == "en")) return true;
    if (installed_) {
        QCoreApplication::removeTranslator(&ours_);
        QCoreApplication::removeTranslator(&qt_);
        installed_ = false;
    }
    if (code == "en") {
        current_ = code;
        // Removing a translator already posts LanguageChange; make sure it happens once.
        return true;
    }
    if (!ours_.load(QStringLiteral(":/i18n/sitewalk_%1.qm").arg(code))) return false;
    (void)qt_.load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath));
    QCoreApplication::installTranslator(&qt_);
    QCoreApplication::installTranslator(&ours_);
    installed_ = true;
    current_ = code;
    return true;
}

}  // namespace sitewalk::gui
