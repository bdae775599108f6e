#include "talus/ui/translations.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

namespace talus::ui {

QStringList available_languages() {
    return {QStringLiteral("en"), QStringLiteral("es")};
}

QString language_name(const QString& language) {
    if (language == QLatin1String("es")) {
        return QStringLiteral("Español");
    }
    return QStringLiteral("English");
}

bool install_translations(QCoreApplication& app, const QString& language) {
    if (!available_languages().contains(language)) {
        return false;
    }
    auto* console = new QTranslator(&app);
    if (!console->load(QStringLiteral(":/i18n/talus_%1.qm").arg(language))) {
        delete console;
        return false;
    }
    app.installTranslator(console);
    // Qt's own dialogs (file choosers, message boxes) in the same language, when the system has them.
    auto* qt_base = new QTranslator(&app);
    if (qt_base->load(QStringLiteral("qtbase_%1").arg(language),
                      QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        app.installTranslator(qt_base);
    } else {
        delete qt_base;
    }
    return true;
}

}  // namespace talus::ui
