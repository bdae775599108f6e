#include "common/translations.hpp"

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

InstalledTranslations::InstalledTranslations() = default;

InstalledTranslations::InstalledTranslations(const QString& language) {
    use(language);
}

InstalledTranslations::~InstalledTranslations() {
    remove_installed();
}

bool InstalledTranslations::use(const QString& language) {
    if (!available_languages().contains(language)) {
        return false;
    }
    if (language == language_) {
        return true;
    }
    // Both are loaded before anything is removed, so that a file that does not load leaves the console as
    // it was rather than half in one language.
    auto console = std::make_unique<QTranslator>();
    if (!console->load(QStringLiteral(":/i18n/talus_%1.qm").arg(language))) {
        return false;
    }
    auto qt_base = std::make_unique<QTranslator>();
    if (!qt_base->load(QStringLiteral("qtbase_%1").arg(language),
                       QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        qt_base.reset();  // not every system ships Qt's own translations; the console's are enough
    }
    remove_installed();
    // Each install makes Qt post LanguageChange to the windows; the posts are merged into one per window.
    QCoreApplication::installTranslator(console.get());
    if (qt_base) {
        QCoreApplication::installTranslator(qt_base.get());
    }
    console_ = std::move(console);
    qt_base_ = std::move(qt_base);
    language_ = language;
    return true;
}

void InstalledTranslations::remove_installed() {
    for (std::unique_ptr<QTranslator>* translator : {&console_, &qt_base_}) {
        if (*translator) {
            QCoreApplication::removeTranslator(translator->get());
            translator->reset();
        }
    }
    language_.clear();
}

}  // namespace talus::ui
