#pragma once
// The console speaks English and Spanish; the translations are compiled in as :/i18n/talus_<lang>.qm.
#include <memory>

#include <QString>
#include <QStringList>

class QTranslator;

namespace talus::ui {

QStringList available_languages();  // "en", "es"
/// "English", "Español": each language named in itself.
QString language_name(const QString& language);

/// The console's translator and Qt's own (qtbase: file choosers, message boxes) installed in the running
/// application. Choosing another language replaces both, and Qt then sends QEvent::LanguageChange to every
/// widget, which words its texts again: the language changes in the open window, nothing is rebuilt.
/// Whoever owns this object (the main window) owns the translators; they are removed when it goes.
class InstalledTranslations {
  public:
    InstalledTranslations();
    /// Installs `language` at once (see use()), so that widgets built next are worded in it from the start.
    explicit InstalledTranslations(const QString& language);
    ~InstalledTranslations();
    InstalledTranslations(const InstalledTranslations&) = delete;
    InstalledTranslations& operator=(const InstalledTranslations&) = delete;

    /// Installs `language` in place of the one installed; false (and nothing changes) when it is not shipped.
    bool use(const QString& language);
    /// The language installed, or an empty string before the first use().
    QString language() const { return language_; }

  private:
    void remove_installed();

    std::unique_ptr<QTranslator> console_;
    std::unique_ptr<QTranslator> qt_base_;
    QString language_;
};

}  // namespace talus::ui
