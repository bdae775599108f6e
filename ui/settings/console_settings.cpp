#include "settings/console_settings.hpp"

#include <QDir>
#include <QLocale>
#include <QStandardPaths>

#include "settings/profile_source.hpp"

namespace talus::ui {

namespace {
const QString kDatabaseKey = QStringLiteral("database_path");
const QString kProfileKey = QStringLiteral("device_profile");
const QString kLanguageKey = QStringLiteral("language");
}  // namespace

ConsoleSettings default_console_settings() {
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    const bool spanish = QLocale::system().language() == QLocale::Spanish;
    return {QDir(data).filePath(QStringLiteral("talus.sqlite")), kBuiltinDefaultProfile,
            spanish ? QStringLiteral("es") : QStringLiteral("en")};
}

ConsoleSettings load_console_settings(const QSettings& store) {
    const ConsoleSettings defaults = default_console_settings();
    return {store.value(kDatabaseKey, defaults.database_path).toString(),
            store.value(kProfileKey, defaults.device_profile).toString(),
            store.value(kLanguageKey, defaults.language).toString()};
}

void save_console_settings(QSettings& store, const ConsoleSettings& settings) {
    store.setValue(kDatabaseKey, settings.database_path);
    store.setValue(kProfileKey, settings.device_profile);
    store.setValue(kLanguageKey, settings.language);
    store.sync();
}

}  // namespace talus::ui
