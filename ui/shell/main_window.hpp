#pragma once
// The console's main window: one tab per screen, and what they all share, owned here for as long as the
// window lives: the clinic (database, device profile, patient), the run service (the device and its run),
// the plan being composed and the emergency-stop keys. Screens take references to them. Settings choose the
// database, the profile and the language.
#include <filesystem>
#include <optional>

#include <QMainWindow>

#include "common/dialog_guard.hpp"
#include "common/translations.hpp"
#include "common/wording.hpp"
#include "settings/console_settings.hpp"
#include "shell/emergency_stop_keys.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/device_profile.hpp"

class QAction;
class QLabel;
class QMessageBox;
class QTabWidget;
class QToolButton;

namespace talus::ui {

class AccountsPanel;
class ComposerScreen;
class CornerEmergencyStop;
class DeviceActivityIndicator;
class ElidedLabel;
class ConsoleSession;
class KeyboardHelp;
class PatientsScreen;
class ReplayScreen;
class RunScreen;
class SettingsScreen;
class ViewScreen;
class WaitingRunLogsPanel;
class WorkspaceScreen;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// `startup_problem` is shown in a banner when the saved settings could not be used as they are;
    /// a `run_block` keeps Home and Start off until a profile is applied in Settings (clinic::Clinic). Both
    /// are worded once the window has installed the settings' language, and again when it changes.
    MainWindow(const ConsoleSettings& settings, const kinematics::DeviceProfile& profile,
               Wording startup_problem = {}, Wording run_block = {}, QWidget* parent = nullptr);
    /// The screens go first: they hold references to the clinic and the run service.
    ~MainWindow() override;

    QTabWidget* screens() const { return screens_; }
    clinic::Clinic& clinic() { return clinic_; }
    clinic::RunService& run_service() { return run_service_; }
    clinic::PlanDocument& plan_document() { return plan_document_; }
    PatientsScreen* patients_screen() const { return patients_screen_; }
    ComposerScreen* composer_screen() const { return composer_screen_; }
    RunScreen* run_screen() const { return run_screen_; }
    ReplayScreen* replay_screen() const { return replay_screen_; }
    ViewScreen* view_screen() const { return view_screen_; }
    WorkspaceScreen* workspace_screen() const { return workspace_screen_; }
    SettingsScreen* settings_screen() const { return settings_screen_; }
    AccountsPanel* accounts_panel() const { return accounts_panel_; }
    WaitingRunLogsPanel* waiting_run_logs_panel() const { return waiting_run_logs_panel_; }
    /// The clinic's: the one profile every screen uses.
    const kinematics::DeviceProfile& profile() const { return clinic_.profile(); }
    const ConsoleSettings& settings() const { return settings_; }
    QLabel* banner() const { return banner_; }
    /// The status bar's line: the profile and the database in use.
    ElidedLabel* status_line() const { return profile_status_; }
    /// Beside the tabs: whether the device can move now, on every screen.
    DeviceActivityIndicator* device_activity() const { return device_activity_; }
    CornerEmergencyStop* corner_emergency_stop() const { return corner_emergency_stop_; }
    /// The language the console speaks now ("en", "es"); Settings change it in the open window.
    QString language() const { return translations_.language(); }
    /// Help -> Keyboard (F1): null until first shown.
    KeyboardHelp* keyboard_help() const { return keyboard_help_; }
    /// Who is logged in, the lock after idle time and the lock screen (login/console_session.hpp).
    ConsoleSession* console_session() const { return session_; }
    QToolButton* help_button() const { return help_button_; }
    /// Shows a screen and gives the focus to its first control (what Ctrl+1 ... Ctrl+7 do).
    void show_screen(QWidget* screen);
    void show_keyboard_help();

    /// Before the window opens the database of `settings`: where there is no file and it is not the
    /// console's own default (a first start makes that one), asks whether to make a new, empty database
    /// there. False when the user would rather correct the path (--database or the saved settings).
    static bool database_at_start_confirmed(const ConsoleSettings& settings);

    /// Shows a problem (red) or a notice across the top of every screen; an empty text hides it.
    void show_banner(const QString& text, bool problem);

    /// What a close refused while the device can move says (a window that waits for no answer, so that
    /// nothing blocks the emergency stop); null until a close was refused.
    QMessageBox* close_refusal() const { return close_refusal_; }

  protected:
    void changeEvent(QEvent* event) override;
    /// Refused while the device can move: closing would halt a run or a homing move with nobody deciding
    /// it, and the run's log would read as if someone had pressed the emergency stop.
    void closeEvent(QCloseEvent* event) override;

  private:
    /// Sets every text of the window itself (title, tab titles, status bar, banner) in the current language.
    void retranslate();
    void show_banner(Wording wording, bool problem);
    /// Shows the clinic's profile on the screens that are not the clinic's own.
    void show_profile();
    void show_run_plan_in_3d();
    void apply_settings(const ConsoleSettings& settings, const kinematics::DeviceProfile& profile);
    void show_profile_in_status_bar();
    /// A notice across the top while run logs wait outside the database (unless a problem is shown).
    void show_waiting_run_logs(int count);
    /// The spool uploads when the database is back: whenever someone works on the console (logged in, or a
    /// database without accounts), what waits is imported on its own, and the notice says how much.
    void import_waiting_run_logs();
    bool banner_free_for_a_log_notice() const;
    /// Shows a notice of the logs, which the next look for them that finds none takes down.
    void show_log_notice(Wording notice);
    /// Checks the whole audit trail against what this console saw of it (clinic::AuditWitness): a trail cut
    /// or rewritten is said across the top, beside any other problem; otherwise its end is kept.
    void check_audit_trail();
    /// Keeps the trail's end in this console's witness (at a login, as the console closes).
    void keep_audit_end();
    /// Shows `problem` across the top, after the problem shown there already, if any.
    void add_problem_to_banner(Wording problem);
    /// Ctrl+1 ... Ctrl+7 show the screens, from the key table.
    void add_screen_keys();
    /// A profile that allows more than the one in use (clinic::looser_limits) is applied only when the same
    /// choice is applied twice: the first Apply says what gets looser. Returns whether to go on.
    bool looser_profile_confirmed(const kinematics::DeviceProfile& profile);
    /// A database path where no file is asks before a new, empty database is made there. Returns whether
    /// to go on (the file exists, or the user chose to create it).
    bool new_database_confirmed(const QString& path);

    ConsoleSettings settings_;
    // Before every widget, so that each is worded in the saved language from its constructor on.
    InstalledTranslations translations_;
    // Before the clinic, which asks it whether the database and the profile may change.
    clinic::RunService run_service_;
    clinic::Clinic clinic_;
    clinic::PlanDocument plan_document_;
    EmergencyStopKeys emergency_stop_keys_;
    // No window that waits for an answer opens while the device can move (it would block the stop buttons).
    DialogGuard dialog_guard_;
    QTabWidget* screens_;
    QLabel* banner_;
    Wording banner_wording_;
    ElidedLabel* profile_status_;
    QLabel* user_status_ = nullptr;
    ConsoleSession* session_ = nullptr;
    DeviceActivityIndicator* device_activity_;
    CornerEmergencyStop* corner_emergency_stop_;
    QToolButton* help_button_ = nullptr;
    QAction* keyboard_help_action_ = nullptr;
    KeyboardHelp* keyboard_help_ = nullptr;
    QMessageBox* close_refusal_ = nullptr;
    PatientsScreen* patients_screen_;
    ComposerScreen* composer_screen_;
    RunScreen* run_screen_;
    ReplayScreen* replay_screen_;
    ViewScreen* view_screen_;
    WorkspaceScreen* workspace_screen_;
    SettingsScreen* settings_screen_;
    AccountsPanel* accounts_panel_ = nullptr;
    WaitingRunLogsPanel* waiting_run_logs_panel_ = nullptr;
    /// Whether the banner shows the notice of run logs waiting (and so may be taken down when none waits).
    bool banner_says_logs_wait_ = false;
    bool banner_shows_a_problem_ = false;
    /// Where this console keeps its witness of each database's audit trail.
    std::filesystem::path audit_witness_folder_;
    /// The looser profile the last Apply showed; the next Apply of the same one confirms it.
    std::optional<kinematics::DeviceProfile> looser_shown_;
};

}  // namespace talus::ui
