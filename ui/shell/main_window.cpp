#include "shell/main_window.hpp"

#include <QAction>
#include <QCloseEvent>
#include <QEvent>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QShortcut>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStringList>
#include <QTabWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "common/clinical_labels.hpp"
#include "common/elided_label.hpp"
#include "common/key_bindings.hpp"
#include "common/run_wording.hpp"
#include "composer/composer_screen.hpp"
#include "login/console_session.hpp"
#include "patients/patients_screen.hpp"
#include "replay/replay_screen.hpp"
#include "run/run_screen.hpp"
#include "settings/accounts_panel.hpp"
#include "settings/settings_screen.hpp"
#include "settings/waiting_run_logs_panel.hpp"
#include "shell/corner_emergency_stop.hpp"
#include "shell/device_activity_indicator.hpp"
#include "shell/keyboard_help.hpp"
#include "talus/clinic/audit_witness.hpp"
#include "talus/clinic/profile_loosening.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "talus/sessions/trajectory.hpp"
#include "view3d/view_screen.hpp"
#include "workspace/workspace_screen.hpp"

namespace talus::ui {

namespace {

/// "actuator speed 0.05 → 5 m/s", "dorsiflexion up to 60° (30° in use)", in the console's language.
QString loosening_in_words(const clinic::Loosening& looser) {
    using What = clinic::Loosening::What;
    const auto axis = static_cast<kinematics::Axis>(looser.axis);
    switch (looser.what) {
        case What::kActuatorSpeed:
            return MainWindow::tr("actuator speed %1 → %2 m/s").arg(looser.from).arg(looser.to);
        case What::kClinicalRangeMin:
            return MainWindow::tr("%1 down to %2 (%3 in use)")
                .arg(movement_name(axis), describe_angle(axis, looser.to), describe_angle(axis, looser.from));
        case What::kClinicalRangeMax:
            return MainWindow::tr("%1 up to %2 (%3 in use)")
                .arg(movement_name(axis), describe_angle(axis, looser.to), describe_angle(axis, looser.from));
        case What::kStrokeMin:
            return MainWindow::tr("shortest leg %1 → %2 mm")
                .arg(looser.from * 1000.0)
                .arg(looser.to * 1000.0);
        case What::kStrokeMax:
            return MainWindow::tr("longest leg %1 → %2 mm").arg(looser.from * 1000.0).arg(looser.to * 1000.0);
    }
    return {};
}

}  // namespace

MainWindow::MainWindow(const ConsoleSettings& settings, const kinematics::DeviceProfile& profile,
                       Wording startup_problem, Wording run_block, QWidget* parent)
    : QMainWindow(parent),
      settings_(settings),
      translations_(settings.language),
      clinic_(run_service_),
      emergency_stop_keys_(run_service_),
      dialog_guard_(run_service_),
      screens_(new QTabWidget(this)),
      banner_(new QLabel(this)),
      profile_status_(new ElidedLabel(this)),
      device_activity_(nullptr),
      corner_emergency_stop_(nullptr),
      patients_screen_(nullptr),
      composer_screen_(nullptr),
      run_screen_(nullptr),
      replay_screen_(nullptr),
      view_screen_(new ViewScreen(this)),
      workspace_screen_(new WorkspaceScreen(this)),
      settings_screen_(new SettingsScreen(settings, this)) {
    setWindowIcon(QIcon(QStringLiteral(":/icons/talus.svg")));

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 6, 6, 6);
    banner_->setObjectName(QStringLiteral("banner"));
    banner_->setWordWrap(true);
    banner_->setTextFormat(Qt::PlainText);
    banner_->hide();
    layout->addWidget(banner_);
    screens_->setObjectName(QStringLiteral("screens"));
    screens_->setDocumentMode(true);
    layout->addWidget(screens_, 1);
    setCentralWidget(central);

    // The clinical screens read the database and the profile as they are built: both come first.
    clinic_.set_profile(profile);  // nothing moves yet: it cannot be refused
    clinic_.set_run_block(std::move(run_block));
    const QString database_problem = clinic_.open_database(settings.database_path);
    patients_screen_ = new PatientsScreen(clinic_, this);
    composer_screen_ = new ComposerScreen(clinic_, plan_document_, this);
    run_screen_ = new RunScreen(clinic_, run_service_, this);
    run_screen_->watch_composer(plan_document_);
    replay_screen_ = new ReplayScreen(clinic_, this);

    patients_screen_->setObjectName(QStringLiteral("patients_screen"));
    composer_screen_->setObjectName(QStringLiteral("composer_screen"));
    run_screen_->setObjectName(QStringLiteral("run_screen"));
    replay_screen_->setObjectName(QStringLiteral("replay_screen"));
    view_screen_->setObjectName(QStringLiteral("view_screen"));
    workspace_screen_->setObjectName(QStringLiteral("workspace_screen"));
    settings_screen_->setObjectName(QStringLiteral("settings_screen"));
    // Titled in retranslate(), in the order added here.
    for (QWidget* screen : {static_cast<QWidget*>(patients_screen_), static_cast<QWidget*>(composer_screen_),
                            static_cast<QWidget*>(view_screen_), static_cast<QWidget*>(run_screen_),
                            static_cast<QWidget*>(replay_screen_), static_cast<QWidget*>(workspace_screen_),
                            static_cast<QWidget*>(settings_screen_)}) {
        screens_->addTab(screen, QString());
    }

    auto* corner = new QWidget(screens_);
    auto* corner_layout = new QHBoxLayout(corner);
    corner_layout->setContentsMargins(0, 0, 0, 0);
    help_button_ = new QToolButton(corner);
    help_button_->setObjectName(QStringLiteral("help"));
    help_button_->setPopupMode(QToolButton::InstantPopup);
    keyboard_help_action_ = new QAction(this);
    keyboard_help_action_->setShortcut(key_binding(KeyAction::kKeyboardHelp).keys);
    keyboard_help_action_->setShortcutContext(Qt::WindowShortcut);
    addAction(keyboard_help_action_);  // F1 from any screen, the menu closed
    auto* help_menu = new QMenu(help_button_);
    help_menu->addAction(keyboard_help_action_);
    help_button_->setMenu(help_menu);
    connect(keyboard_help_action_, &QAction::triggered, this, &MainWindow::show_keyboard_help);
    device_activity_ = new DeviceActivityIndicator(run_service_, corner);
    corner_emergency_stop_ = new CornerEmergencyStop(run_service_, corner);
    corner_layout->addWidget(help_button_);
    corner_layout->addWidget(device_activity_);
    corner_layout->addWidget(corner_emergency_stop_);
    screens_->setCornerWidget(corner, Qt::TopRightCorner);
    add_screen_keys();
    connect(device_activity_, &QPushButton::clicked, this,
            [this] { screens_->setCurrentWidget(run_screen_); });
    statusBar()->addPermanentWidget(profile_status_, 1);
    user_status_ = new QLabel(this);
    statusBar()->insertPermanentWidget(0, user_status_);
    // Last of the central widget's children, so that its lock screen lies on top of the screens.
    session_ = new ConsoleSession(clinic_, run_service_, central, screens_, user_status_,
                                  settings.lock_after_minutes, this);
    accounts_panel_ = new AccountsPanel(clinic_, *session_, settings_screen_);
    settings_screen_->add_section(accounts_panel_);
    waiting_run_logs_panel_ = new WaitingRunLogsPanel(clinic_, settings_screen_);
    settings_screen_->add_section(waiting_run_logs_panel_);
    connect(waiting_run_logs_panel_, &WaitingRunLogsPanel::waiting_changed, this,
            &MainWindow::show_waiting_run_logs);
    // At the start (once the window is up), at each login, and every 30 s: a server back, a log imported.
    auto* import_again = new QTimer(this);
    import_again->setInterval(std::chrono::seconds(30));
    connect(import_again, &QTimer::timeout, this, &MainWindow::import_waiting_run_logs);
    import_again->start();
    connect(session_, &ConsoleSession::user_changed, this, &MainWindow::import_waiting_run_logs);
    QTimer::singleShot(0, this, &MainWindow::import_waiting_run_logs);
    connect(settings_screen_, &SettingsScreen::applied, this, &MainWindow::apply_settings);
    connect(&clinic_, &clinic::Clinic::replay_requested, this,
            [this] { screens_->setCurrentWidget(replay_screen_); });
    connect(&clinic_, &clinic::Clinic::run_plan_changed, this, &MainWindow::show_run_plan_in_3d);
    connect(&clinic_, &clinic::Clinic::patient_changed, this, [this] {
        view_screen_->set_foot(clinic_.planning_side());  // the run plan is mirrored for the patient's foot
        show_run_plan_in_3d();
    });
    connect(&clinic_, &clinic::Clinic::profile_changed, this, &MainWindow::show_profile);
    connect(&clinic_, &clinic::Clinic::database_changed, this, &MainWindow::show_profile_in_status_bar);

    show_profile();
    retranslate();
    if (startup_problem || !database_problem.isEmpty()) {
        show_banner(
            [startup_problem = std::move(startup_problem), database_problem] {
                return ((startup_problem ? startup_problem() : QString()) + QLatin1Char(' ') +
                        database_problem)
                    .trimmed();
            },
            true);
        screens_->setCurrentWidget(settings_screen_);
    }
    audit_witness_folder_ =
        std::filesystem::path(
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
        "audit-witness";
    check_audit_trail();  // beside the start's problems
    // At a login only: a database just opened (which logs out) is checked before its end is kept.
    connect(session_, &ConsoleSession::user_changed, this, [this] {
        if (session_->user()) {
            keep_audit_end();
        }
    });
    waiting_run_logs_panel_->refresh();  // after the start's problems, which the notice gives way to
    // 1280x800, the clinic's screens; on a smaller one the console supports (down to 1024x768) no more than
    // it has, so that nothing (the emergency stop first) opens beyond its edge. Below that nothing is
    // supported (the headless platform's 800x600 among them), and the window keeps 1280x800.
    const QSize clinic_screen(1280, 800);
    const QSize smallest_supported(1024, 768);
    QSize size = clinic_screen;
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
        const QSize available = screen->availableSize();
        if (available.width() >= smallest_supported.width() &&
            available.height() >= smallest_supported.height()) {
            size = size.boundedTo(available);
        }
    }
    resize(size);
}

void MainWindow::add_problem_to_banner(Wording problem) {
    if (banner_wording_ && banner_shows_a_problem_) {
        problem = [before = banner_wording_, problem = std::move(problem)] {
            return before() + QLatin1Char('\n') + problem();
        };
    }
    show_banner(std::move(problem), true);
}

void MainWindow::check_audit_trail() {
    sessions::SessionStore* store = clinic_.store();
    if (store == nullptr) {
        return;
    }
    try {
        clinic::AuditWitness witness(audit_witness_folder_, store->location());
        const clinic::WitnessCheck check = clinic::check_audit_witness(*store, witness);
        if (check.intact()) {
            return;
        }
        const QString reason = QString::fromStdString(check.verdict.reason);
        if (check.not_held) {
            add_problem_to_banner([reason, seen = check.not_held->seen_at] {
                return tr("The audit trail of this database is not as this console saw it on %1: %2. "
                          "Entries were removed or rewritten, or the database was restored from an older "
                          "copy. This is now recorded in the trail; tell the clinic's admin.")
                    .arg(iso_to_local_text(seen), reason);
            });
        } else {
            add_problem_to_banner([reason, entry = *check.verdict.first_broken_id] {
                return tr("The audit trail of this database is broken at entry %1: %2. Tell the "
                          "clinic's admin (talus-cli audit verify says the same).")
                    .arg(entry)
                    .arg(reason);
            });
        }
    } catch (const std::exception& error) {
        add_problem_to_banner([why = QString::fromStdString(error.what())] {
            return tr("The audit trail could not be checked against what this console saw of it: %1")
                .arg(why);
        });
    }
}

void MainWindow::keep_audit_end() {
    sessions::SessionStore* store = clinic_.store();
    if (store == nullptr) {
        return;
    }
    try {
        clinic::AuditWitness witness(audit_witness_folder_, store->location());
        clinic::keep_audit_end(*store, witness);
    } catch (const std::exception&) {
        // Kept at the next login or start; the check at the start says what it cannot read.
    }
}

MainWindow::~MainWindow() {
    keep_audit_end();
    // The clinic's store is destroyed before the run service (which the clinic asks before it changes the
    // database): a run still playing is closed in that store while it lives.
    run_service_.shut_down();
    delete centralWidget();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!run_service_.device_active()) {
        QMainWindow::closeEvent(event);
        return;
    }
    event->ignore();
    if (close_refusal_ == nullptr) {
        // Not modal: a window that waits for an answer would block the EMERGENCY STOP buttons.
        close_refusal_ = new QMessageBox(this);
        close_refusal_->setObjectName(QStringLiteral("close_refused"));
        close_refusal_->setIcon(QMessageBox::Warning);
        close_refusal_->setStandardButtons(QMessageBox::Ok);
        close_refusal_->setWindowModality(Qt::NonModal);
    }
    close_refusal_->setWindowTitle(tr("The console stays open"));
    close_refusal_->setText(tr("The console does not close while the device can move."));
    close_refusal_->setInformativeText(
        tr("Closing now would halt the run or the homing move with the patient on the platform. Stop the "
           "run (Stop, or EMERGENCY STOP) or let it finish, check the patient, then close the console."));
    close_refusal_->button(QMessageBox::Ok)->setText(tr("OK"));  // Qt's own word is not translated here
    close_refusal_->show();
    close_refusal_->raise();
}

void MainWindow::retranslate() {
    setWindowTitle(tr("Talus – ankle rehabilitation console"));
    screens_->setTabText(screens_->indexOf(patients_screen_), tr("Patients"));
    screens_->setTabText(screens_->indexOf(composer_screen_), tr("Composer"));
    screens_->setTabText(screens_->indexOf(view_screen_), tr("3D view"));
    screens_->setTabText(screens_->indexOf(run_screen_), tr("Run"));
    screens_->setTabText(screens_->indexOf(replay_screen_), tr("Replay and progress"));
    screens_->setTabText(screens_->indexOf(workspace_screen_), tr("Workspace"));
    screens_->setTabText(screens_->indexOf(settings_screen_), tr("Settings"));
    help_button_->setText(tr("Help"));
    keyboard_help_action_->setText(tr("Keyboard…"));
    show_profile_in_status_bar();
    if (session_ != nullptr) {
        session_->retranslate();
    }
    if (banner_wording_) {
        banner_->setText(banner_wording_());
    }
}

void MainWindow::add_screen_keys() {
    const std::pair<KeyAction, QWidget*> screens[] = {
        {KeyAction::kShowPatients, patients_screen_}, {KeyAction::kShowComposer, composer_screen_},
        {KeyAction::kShow3dView, view_screen_},       {KeyAction::kShowRun, run_screen_},
        {KeyAction::kShowReplay, replay_screen_},     {KeyAction::kShowWorkspace, workspace_screen_},
        {KeyAction::kShowSettings, settings_screen_},
    };
    for (const auto& [action, screen] : screens) {
        auto* shortcut = new QShortcut(key_binding(action).keys, this);
        connect(shortcut, &QShortcut::activated, this, [this, screen = screen] { show_screen(screen); });
    }
}

void MainWindow::show_screen(QWidget* screen) {
    screens_->setCurrentWidget(screen);
    // The focus goes to the screen's first control, so that the next key is that screen's.
    QWidget* candidate = screen->nextInFocusChain();
    for (int steps = 0; candidate != nullptr && candidate != screen && steps < 2000; ++steps) {
        if (screen->isAncestorOf(candidate) && candidate->isVisible() && candidate->isEnabled() &&
            (candidate->focusPolicy() & Qt::TabFocus) != 0) {
            candidate->setFocus(Qt::TabFocusReason);
            return;
        }
        candidate = candidate->nextInFocusChain();
    }
    screen->setFocus(Qt::TabFocusReason);
}

void MainWindow::show_keyboard_help() {
    if (keyboard_help_ == nullptr) {
        keyboard_help_ = new KeyboardHelp(this);
    }
    keyboard_help_->show();
    keyboard_help_->raise();
    keyboard_help_->activateWindow();
}

void MainWindow::show_banner(const QString& text, bool problem) {
    // What the start could not use arrives already worded (it was said before the window existed).
    show_banner(text.isEmpty() ? Wording() : fixed_wording(text), problem);
}

void MainWindow::show_waiting_run_logs(int count) {
    if (!banner_free_for_a_log_notice()) {
        return;
    }
    if (count == 0) {
        if (banner_says_logs_wait_) {
            show_banner(Wording(), false);
        }
        return;
    }
    show_log_notice([count] {
        return tr(
            "%n run log(s) wait outside the database (saved while it could not take them): import them "
            "in Settings, under “Run logs waiting outside the database”.",
            nullptr, count);
    });
}

void MainWindow::import_waiting_run_logs() {
    if (session_->locked() || (session_->accounts_required() && !session_->user())) {
        return;  // the import is audited as someone's: it waits for the login
    }
    const int imported = waiting_run_logs_panel_->import_all_ready();
    if (imported > 0 && banner_free_for_a_log_notice()) {
        show_log_notice([imported] {
            return tr(
                "%n run log(s) saved outside the database while it could not take them were added "
                "to their runs (Settings says what each held).",
                nullptr, imported);
        });
    }
}

bool MainWindow::banner_free_for_a_log_notice() const {
    // A problem (or the start's notice) is worth more than a notice of the logs.
    return !banner_wording_ || banner_says_logs_wait_;
}

void MainWindow::show_log_notice(Wording notice) {
    show_banner(std::move(notice), false);
    banner_says_logs_wait_ = true;  // gone at the next look for the logs that finds none
}

void MainWindow::show_banner(Wording wording, bool problem) {
    banner_says_logs_wait_ = false;
    banner_shows_a_problem_ = problem && wording;
    banner_wording_ = std::move(wording);
    const QString text = banner_wording_ ? banner_wording_() : QString();
    banner_->setVisible(!text.isEmpty());
    banner_->setText(text);
    banner_->setStyleSheet(problem
                               ? QStringLiteral("QLabel { background: #fbe4e2; color: #8c1d18; padding: 8px; "
                                                "border: 1px solid #e0a39e; font-weight: bold; }")
                               : QStringLiteral("QLabel { background: #e6f0fa; color: #1d3f6b; padding: 8px; "
                                                "border: 1px solid #a7c3e3; }"));
}

void MainWindow::show_profile() {
    view_screen_->set_mechanism(clinic_.mechanism());
    workspace_screen_->set_profile(clinic_.profile());
    show_run_plan_in_3d();
    show_profile_in_status_bar();
}

void MainWindow::show_run_plan_in_3d() {
    const auto& plan = clinic_.run_plan();
    if (!plan) {
        return;
    }
    try {
        view_screen_->set_trajectory(
            timed_poses(sessions::expand_plan(*plan, clinic_.mechanism(), clinic_.planning_side())),
            QString::fromStdString(plan->name));
    } catch (const std::exception& error) {
        view_screen_->show_title_problem(
            [name = QString::fromStdString(plan->name), why = QString::fromStdString(error.what())] {
                return tr("The plan “%1” cannot be played back: %2").arg(name, why);
            });
    }
}

void MainWindow::apply_settings(const ConsoleSettings& settings, const kinematics::DeviceProfile& profile) {
    // The clinic refuses both while the device can move (a run logs into its database and moves with its
    // profile); the language may change at any time.
    // With accounts, the device profile (and the safety limits in it) is an admin's choice.
    if (const auto& user = session_->user();
        user && user->role != sessions::UserRole::kAdmin && !(profile == clinic_.profile())) {
        settings_screen_->refuse(tr("only an admin may change the device profile (%1 is a therapist).")
                                     .arg(QString::fromStdString(user->name)),
                                 settings_);
        return;
    }
    if (!looser_profile_confirmed(profile)) {
        return;  // nothing changes until the same choice is applied again
    }
    const bool database_changed = settings.database_path != clinic_.database_path();
    if (database_changed) {
        if (!new_database_confirmed(settings.database_path)) {
            settings_screen_->refuse(
                tr("there is no database at %1, and no new one was made. The database %2 stays open.")
                    .arg(settings.database_path, clinic_.database_path()),
                settings_);
            return;
        }
        if (const QString problem = clinic_.open_database(settings.database_path); !problem.isEmpty()) {
            // The database that was open stays open, and the settings stay as they were.
            settings_screen_->refuse(problem, settings_);
            return;
        }
    }
    // The same profile again (Apply pressed for the language alone) changes nothing: the composer's plan is
    // not checked again, the 3D view not rewound, the workspace not analysed again. A database with accounts
    // just opened has its own say (the profile its admin chose), and nobody is logged in to it yet.
    const bool database_decides = database_changed && session_->accounts_required();
    const kinematics::DeviceProfile in_use = clinic_.profile();
    if (const QString problem = database_decides ? QString() : clinic_.set_profile(profile);
        !problem.isEmpty()) {
        settings_screen_->refuse(problem, settings_);
        return;
    }
    if (const std::vector<clinic::Loosening> looser = clinic::looser_limits(in_use, profile);
        !database_decides && !looser.empty()) {
        // Confirmed: the next run's log says so, each looser limit in its English message.
        std::string note = "device profile changed from " + in_use.name + " to " + profile.name +
                           ", confirmed although it allows more:";
        for (const clinic::Loosening& item : looser) {
            note += " " + item.event_text() + ";";
        }
        note.pop_back();
        clinic_.note_for_next_run(sessions::RunEvent{
            0.0,
            sessions::EventKind::kNote,
            note,
            std::string(sessions::event_code::kProfileLoosened),
            {{"from", in_use.name}, {"to", profile.name}, {"looser", std::to_string(looser.size())}}});
    }
    looser_shown_.reset();
    settings_ = settings;
    session_->set_lock_after_minutes(settings.lock_after_minutes);
    // Replacing the translators makes Qt send LanguageChange to every widget, which words itself again;
    // nothing is rebuilt, so the plan, the selection and a running session stay as they are.
    translations_.use(settings.language);
    QSettings store;
    save_console_settings(store, settings);
    const std::optional<sessions::UserAccount>& user = session_->user();
    if (user && user->role == sessions::UserRole::kAdmin) {
        clinic_.authorise_profile();  // in force on this database from now on, whatever was open before
    }
    if (!session_->accounts_required() || (user && user->role == sessions::UserRole::kAdmin)) {
        clinic_.set_run_block({});  // the profile is now one chosen by someone with the right to
    }
    show_banner(QString(), false);
    if (database_changed) {
        check_audit_trail();
    }
}

bool MainWindow::database_at_start_confirmed(const ConsoleSettings& settings) {
    const QString& path = settings.database_path;
    if (path.isEmpty() || QFileInfo::exists(path) || path == default_console_settings().database_path) {
        return true;  // what is there, or the clinic's first start
    }
    const InstalledTranslations words(settings.language);  // asked before the window installs its own
    QMessageBox question(QMessageBox::Question, tr("New clinic database?"),
                         tr("There is no clinic database at %1.").arg(path),
                         QMessageBox::Yes | QMessageBox::No);
    question.setInformativeText(
        tr("Create a new, empty database there? If the path is mistyped (--database) or the drive that holds "
           "the clinic's database is not mounted, choose “Quit”, put that right and start again."));
    question.button(QMessageBox::Yes)->setText(tr("Create new database"));
    question.button(QMessageBox::No)->setText(tr("Quit"));
    question.setDefaultButton(QMessageBox::No);
    question.setEscapeButton(QMessageBox::No);
    question.setObjectName(QStringLiteral("new_database_question"));
    return question.exec() == QMessageBox::Yes;
}

bool MainWindow::new_database_confirmed(const QString& path) {
    // Only a change that can happen is asked about: while a run plays the clinic refuses it anyway.
    if (QFileInfo::exists(path) || !clinic_.why_settings_must_wait().isEmpty()) {
        return true;
    }
    // A mistyped path would otherwise open an empty clinic, as if every patient had gone.
    QMessageBox question(QMessageBox::Question, tr("New clinic database?"),
                         tr("There is no clinic database at %1.").arg(path),
                         QMessageBox::Yes | QMessageBox::No, this);
    question.setInformativeText(
        tr("Create a new, empty database there? The patients, plans and runs of %1 will not be in it. To "
           "correct the path, choose “Do not create”.")
            .arg(clinic_.database_path()));
    question.button(QMessageBox::Yes)->setText(tr("Create new database"));
    question.button(QMessageBox::No)->setText(tr("Do not create"));
    question.setDefaultButton(QMessageBox::No);
    question.setEscapeButton(QMessageBox::No);
    question.setObjectName(QStringLiteral("new_database_question"));
    return question.exec() == QMessageBox::Yes;
}

bool MainWindow::looser_profile_confirmed(const kinematics::DeviceProfile& profile) {
    const std::vector<clinic::Loosening> looser = clinic::looser_limits(clinic_.profile(), profile);
    if (looser.empty() || looser_shown_ == profile) {
        return true;
    }
    looser_shown_ = profile;
    QStringList words;
    for (const clinic::Loosening& item : looser) {
        words << loosening_in_words(item);
    }
    settings_screen_->refuse(
        tr("the device profile “%1” allows more than “%2”, the one in use: %3. Make sure the device and the "
           "patients it treats can take that, then press Apply again to use it.")
            .arg(QString::fromStdString(profile.name), QString::fromStdString(clinic_.profile().name),
                 words.join(QStringLiteral("; "))),
        settings_);
    return false;
}

void MainWindow::show_profile_in_status_bar() {
    // The database actually open, which is not the one in the settings when that one could not be opened.
    const QString database =
        clinic_.store() != nullptr ? clinic_.database_path() : tr("none open (see Settings)");
    profile_status_->set_full_text(tr("Device profile: %1 · Database: %2")
                                       .arg(QString::fromStdString(clinic_.profile().name), database));
}

}  // namespace talus::ui
