#include "app/common/program_language.hpp"

#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <cstdio>

namespace sitewalk::app {

QString systemLanguageCode() {
    QString code = qEnvironmentVariable("SITEWALK_LANG").trimmed().toLower();
    if (code.isEmpty()) {
        // QLocale::system() reads LC_ALL / LC_MESSAGES / LANG; LANGUAGE's first entry wins if set.
        const QString language = qEnvironmentVariable("LANGUAGE").section(':', 0, 0);
        code = (language.isEmpty() ? QLocale::system().name() : language).section('_', 0, 0).toLower();
    }
    if (code.isEmpty() || code == "c" || code == "posix") return QStringLiteral("en");
    return code;
}

QString installProgramTranslator(QCoreApplication& app, const QString& catalogue, const char* program) {
    const QString asked = qEnvironmentVariable("SITEWALK_LANG").trimmed().toLower();
    const QString code = systemLanguageCode();
    if (code == "en") return QStringLiteral("en");
    auto* ours = new QTranslator(&app);
    if (!ours->load(QStringLiteral(":/i18n/%1_%2.qm").arg(catalogue, code))) {
        delete ours;
        // Only say so when the user asked by name: a French locale just gets English quietly.
        if (!asked.isEmpty())
            std::fprintf(stderr, "%s: no '%s' translation (SITEWALK_LANG); using English. Available: en, es.\n", program,
                         qPrintable(asked));
        return QStringLiteral("en");
    }
    QCoreApplication::installTranslator(ours);
    // Qt's own words (the option parser's "Usage:", "Options:"), from qt6-translations-l10n when installed.
    auto* qt = new QTranslator(&app);
    if (qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return code;
}

}  // namespace sitewalk::app
