#pragma once
// The console speaks English and Spanish; the translations are compiled in as :/i18n/talus_<lang>.qm.
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace talus::ui {

QStringList available_languages();  // "en", "es"
/// "English", "Español": each language named in itself.
QString language_name(const QString& language);
/// Installs the console's and Qt's own translations for `language`; false when it is not shipped.
bool install_translations(QCoreApplication& app, const QString& language);

}  // namespace talus::ui
