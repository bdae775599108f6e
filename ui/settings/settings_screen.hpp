#pragma once
// Settings: database location, device profile, language, idle lock; below them the sections the main window
// adds (user accounts, run logs waiting outside the database). Apply checks the choice first (a profile that
// does not load is refused with the reason, and nothing changes).
#include <QWidget>

#include "common/wording.hpp"
#include "settings/console_settings.hpp"
#include "talus/kinematics/device_profile.hpp"

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QVBoxLayout;

namespace talus::ui {

class SettingsScreen : public QWidget {
    Q_OBJECT
  public:
    explicit SettingsScreen(const ConsoleSettings& current, QWidget* parent = nullptr);

    /// What the form says now, whether or not it was applied.
    ConsoleSettings edited() const;
    /// Checks the form and emits `applied` when it can be used; false (with the reason shown) otherwise.
    bool apply();
    /// A message in the screen's status line (red for a problem).
    void show_message(const QString& message, bool problem);
    /// The same, worded again when the language changes.
    void show_message(Wording message, bool problem);
    /// Adds a section below the form (the accounts, the run logs that wait), in the order added.
    void add_section(QWidget* section);
    /// What `applied` asked for could not be used after all (a run holds the database): says why, and
    /// goes on comparing the next choice with `in_use`.
    void refuse(const QString& why, const ConsoleSettings& in_use);

    QLineEdit* database_edit() const { return database_; }
    QComboBox* profile_box() const { return profile_; }
    QLineEdit* profile_file_edit() const { return profile_file_; }
    QComboBox* language_box() const { return language_; }
    QSpinBox* lock_after_box() const { return lock_after_; }
    QPushButton* apply_button() const { return apply_; }
    QLabel* message() const { return message_; }

  signals:
    void applied(const talus::ui::ConsoleSettings& settings, const talus::kinematics::DeviceProfile& profile);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language.
    void retranslate();
    QString chosen_profile_source() const;
    QString check_database_path(const QString& path) const;
    /// A postgresql:// address: well formed, and without a password (the settings file would keep it).
    QString check_database_uri(const QString& uri) const;

    ConsoleSettings current_;
    QLineEdit* database_;
    QComboBox* profile_;
    QLineEdit* profile_file_;
    QComboBox* language_;
    QSpinBox* lock_after_;
    QPushButton* apply_;
    QPushButton* browse_database_;
    QPushButton* browse_profile_;
    QFormLayout* form_;
    QVBoxLayout* sections_;
    QLabel* message_;
    WordedLabel message_words_;
};

}  // namespace talus::ui
