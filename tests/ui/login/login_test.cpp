// The console's accounts: the login (Enter submits, a clear message on failure, the slowdown respected),
// the first admin offered on a database without accounts, and the lock after idle time, which covers the
// screens but never the emergency stop and keeps the plan being composed.
#include <functional>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "common/run_table.hpp"
#include "composer/composer_screen.hpp"
#include "login/console_session.hpp"
#include "login/first_admin_panel.hpp"
#include "login/lock_screen.hpp"
#include "login/login_panel.hpp"
#include "replay/replay_screen.hpp"
#include "run/pre_session_checklist.hpp"
#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "settings/settings_screen.hpp"
#include "shell/corner_emergency_stop.hpp"
#include "shell/main_window.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/resources/embedded_resources.hpp"

using talus::ui::MainWindow;

using talus::ui::test::settings_in;

namespace {

constexpr const char* kPassword = "correct horse";
constexpr int kRunTimeoutMs = 120'000;

/// A clinic database with admin Ana, made as talus-cli would.
void add_admin(const QString& database) {
    talus::sessions::SessionStore store(database.toStdString());
    talus::clinic::seal_audit_trail(store);
    talus::clinic::Accounts(store).add_user("Ana", talus::sessions::UserRole::kAdmin, kPassword,
                                            std::nullopt);
}

/// Therapist Ben, added by admin Ana, with the same password.
void add_therapist_ben(const QString& database) {
    talus::sessions::SessionStore store(database.toStdString());
    talus::clinic::seal_audit_trail(store);
    talus::clinic::Accounts accounts(store);
    accounts.add_user("Ben", talus::sessions::UserRole::kTherapist, kPassword,
                      accounts.log_in("Ana", kPassword));
}

/// A patient chosen and a long plan handed to the run (time-scaled on the simulated device).
/// prepare_a_long_run, the checklist answered, and Start pressed.
void start_a_long_run(MainWindow& window, const std::string& code) {
    talus::ui::test::prepare_a_long_run(window, code);
    talus::ui::test::answer_checklist(*window.run_screen());
    QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
}

void type_login(talus::ui::LoginPanel& panel, const QString& name, const QString& password) {
    if (!panel.name_field()->isReadOnly()) {
        panel.name_field()->setText(name);
    }
    panel.password_field()->setText(password);
    QTest::keyClick(panel.password_field(), Qt::Key_Return);
}

}  // namespace

class LoginTest : public QObject {
    Q_OBJECT
  private slots:
    void a_login_fails_with_a_clear_message_and_succeeds_with_enter() {
        QTemporaryDir dir;
        add_admin(dir.filePath(QStringLiteral("talus.sqlite")));
        talus::sessions::SessionStore store(dir.filePath(QStringLiteral("talus.sqlite")).toStdString());
        talus::ui::LoginPanel panel;
        panel.set_store(&store);
        QSignalSpy logged_in(&panel, &talus::ui::LoginPanel::logged_in);
        type_login(panel, QStringLiteral("Ana"), QStringLiteral("not it"));
        QCOMPARE(logged_in.count(), 0);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("wrong user name or password")),
                 qPrintable(panel.message()->text()));
        QVERIFY(panel.password_field()->text().isEmpty());
        type_login(panel, QStringLiteral("ana"), QString::fromUtf8(kPassword));
        QCOMPARE(logged_in.count(), 1);
        QCOMPARE(logged_in.at(0).at(0).value<talus::sessions::UserAccount>().name, std::string("Ana"));
        QVERIFY(panel.message()->text().isEmpty());
        QVERIFY(store.acting_user());
    }

    void repeated_failures_are_slowed_down_on_screen_too() {
        QTemporaryDir dir;
        add_admin(dir.filePath(QStringLiteral("talus.sqlite")));
        talus::sessions::SessionStore store(dir.filePath(QStringLiteral("talus.sqlite")).toStdString());
        talus::ui::LoginPanel panel;
        panel.set_store(&store);
        QSignalSpy logged_in(&panel, &talus::ui::LoginPanel::logged_in);
        for (int i = 0; i < 3; ++i) {
            type_login(panel, QStringLiteral("Ana"), QStringLiteral("guess %1").arg(i));
        }
        type_login(panel, QStringLiteral("Ana"), QString::fromUtf8(kPassword));
        QCOMPARE(logged_in.count(), 0);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("wait")),
                 qPrintable(panel.message()->text()));
    }

    void a_database_without_accounts_offers_its_admin() {
        QTemporaryDir dir;
        talus::sessions::SessionStore store(dir.filePath(QStringLiteral("talus.sqlite")).toStdString());
        talus::clinic::seal_audit_trail(store);
        talus::ui::FirstAdminPanel panel;
        panel.set_store(&store);
        QSignalSpy created(&panel, &talus::ui::FirstAdminPanel::admin_created);
        QSignalSpy declined(&panel, &talus::ui::FirstAdminPanel::declined);
        panel.name_field()->setText(QStringLiteral("Ana"));
        panel.password_field()->setText(QString::fromUtf8(kPassword));
        panel.repeat_field()->setText(QStringLiteral("correct horsE"));
        QTest::mouseClick(panel.create_button(), Qt::LeftButton);
        QVERIFY(panel.message()->text().contains(QStringLiteral("differ")));
        QCOMPARE(store.user_count(), 0);
        panel.repeat_field()->setText(QString::fromUtf8(kPassword));
        QTest::keyClick(panel.repeat_field(), Qt::Key_Return);
        QCOMPARE(created.count(), 1);
        QCOMPARE(store.user_count(), 1);
        QCOMPARE(store.user_by_name("Ana")->role, talus::sessions::UserRole::kAdmin);
        QTest::mouseClick(panel.without_accounts_button(), Qt::LeftButton);
        QCOMPARE(declined.count(), 1);
    }

    void without_accounts_the_console_says_so_and_never_locks() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        QVERIFY(!session.locked());
        QVERIFY(window.screens()->isEnabled());
        QVERIFY(window.findChild<QLabel*>(QStringLiteral("user_status"))
                    ->text()
                    .contains(QStringLiteral("No user accounts")));
        session.set_lock_after_ms(20);
        QTest::qWait(200);
        QVERIFY(!session.locked());
    }

    void a_database_with_accounts_opens_on_the_login_and_shows_who_is_logged_in() {
        QTemporaryDir dir;
        add_admin(dir.filePath(QStringLiteral("talus.sqlite")));
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        QVERIFY(session.locked());
        QVERIFY(!window.screens()->isEnabled());
        QVERIFY(session.lock_screen()->isVisible());
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        QVERIFY(!session.locked());
        QVERIFY(window.screens()->isEnabled());
        const QString status = window.findChild<QLabel*>(QStringLiteral("user_status"))->text();
        QVERIFY2(status.contains(QStringLiteral("Logged in: Ana (admin)")), qPrintable(status));
        // What is done now carries the user.
        talus::sessions::NewPatient patient;
        patient.code = "WHO-1";
        window.clinic().store()->add_patient(patient);
        QCOMPARE(window.clinic().store()->audit_entries().back().user_name,
                 std::optional<std::string>("Ana"));
        QTest::qWait(50);  // the status bar lays its new words out
        talus::ui::test::save_screenshot(window, QStringLiteral("login-logged-in"));
    }

    void locks_after_the_idle_time_and_keeps_the_plan_being_composed() {
        QTemporaryDir dir;
        add_admin(dir.filePath(QStringLiteral("talus.sqlite")));
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        window.plan_document().replace_plan(talus::testing::gentle_plan(2), QStringLiteral("composed"));
        window.screens()->setCurrentWidget(window.composer_screen());
        const int exercises = window.plan_document().exercise_count();
        QVERIFY(exercises > 0);
        session.set_lock_after_ms(50);  // Settings say minutes; the test drives a short idle time
        QTRY_VERIFY_WITH_TIMEOUT(session.locked(), 5000);
        QVERIFY(!window.screens()->isEnabled());
        const QString title = session.lock_screen()->findChild<QLabel*>(QStringLiteral("lock_title"))->text();
        QVERIFY2(title.contains(QStringLiteral("Ana")), qPrintable(title));
        talus::ui::test::save_screenshot(window, QStringLiteral("login-locked"));
        // Only the same user's password unlocks; the plan is as it was.
        talus::ui::LoginPanel& unlock = *session.lock_screen()->login_panel();
        QVERIFY(unlock.name_field()->isReadOnly());
        type_login(unlock, QString(), QStringLiteral("not it"));
        QVERIFY(session.locked());
        type_login(unlock, QString(), QString::fromUtf8(kPassword));
        QVERIFY(!session.locked());
        QCOMPARE(window.plan_document().exercise_count(), exercises);
        QCOMPARE(window.screens()->currentWidget(), static_cast<QWidget*>(window.composer_screen()));
        session.set_lock_after_ms(0);  // 0: never
        QTest::qWait(200);
        QVERIFY(!session.locked());
    }

    void no_idle_lock_while_the_device_can_move_and_the_stop_stays_on_the_lock_after() {
        QTemporaryDir dir;
        add_admin(dir.filePath(QStringLiteral("talus.sqlite")));
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        start_a_long_run(window, "LOCK-01");
        QVERIFY(window.run_service().running());
        // The clinician watches the patient, touching nothing, for longer than the idle time.
        session.set_lock_after_ms(50);
        QTest::qWait(400);
        QVERIFY2(!session.locked(), "the idle lock covered a run that plays");
        session.lock();
        QVERIFY(!session.locked());
        QVERIFY(window.screens()->isEnabled());
        QVERIFY(session.lock_screen()->isHidden());
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        QTest::mousePress(window.corner_emergency_stop(), Qt::LeftButton);
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QTest::mouseRelease(window.corner_emergency_stop(), Qt::LeftButton);
        QVERIFY(finished.takeFirst().at(0).value<talus::clinic::RunEnding>().outcome ==
                talus::sessions::RunOutcome::kEmergencyStop);
        QCOMPARE(window.clinic().store()->runs().front().user_name, std::optional<std::string>("Ana"));
        // Once nothing moves, the idle time counts again, and the lock keeps a stop button of its own.
        QTRY_VERIFY_WITH_TIMEOUT(session.locked(), 5000);
        QPushButton* stop = session.lock_screen()->emergency_stop_button();
        QVERIFY(stop->isVisible());
        QVERIFY(stop->isEnabled());
        talus::ui::test::save_screenshot(window, QStringLiteral("login-locked-after-a-run"));
        session.set_lock_after_ms(0);
        // The run table says who ran it, once the screens are unlocked again.
        type_login(*session.lock_screen()->login_panel(), QString(), QString::fromUtf8(kPassword));
        talus::ui::RunTableModel* runs = window.replay_screen()->run_list()->runs();
        QTRY_COMPARE_WITH_TIMEOUT(runs->rowCount(), 1, 5000);
        QCOMPARE(runs->index(0, talus::ui::RunTableModel::kUser).data().toString(), QStringLiteral("Ana"));
        QCOMPARE(runs->headerData(talus::ui::RunTableModel::kUser, Qt::Horizontal).toString(),
                 QStringLiteral("Run by"));
    }

    void an_account_disabled_during_a_run_is_logged_out_once_it_ends() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        add_therapist_ben(database);
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QString::fromUtf8(kPassword));
        start_a_long_run(window, "LOCK-02");
        QVERIFY(window.run_service().running());
        {
            talus::sessions::SessionStore store(database.toStdString());
            talus::clinic::seal_audit_trail(store);
            talus::clinic::Accounts accounts(store);
            accounts.set_may_log_in("Ben", false, accounts.log_in("Ana", kPassword));
        }
        session.recheck_user();
        QVERIFY2(!session.locked(), "the lock covered a run that plays");
        QVERIFY(session.user());
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        window.run_service().emergency_stop();
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QVERIFY(session.locked());
        QVERIFY(!session.user());
        const QString said = session.lock_screen()->login_panel()->message()->text();
        QVERIFY2(said.contains(QStringLiteral("The account Ben was disabled by an admin")), qPrintable(said));
    }

    void the_checklist_answered_for_one_user_is_not_another_users() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        add_therapist_ben(database);
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        talus::ui::RunScreen& run = *window.run_screen();
        talus::ui::test::prepare_a_long_run(window, "CHECK-01");
        talus::ui::test::answer_checklist(run);
        QVERIFY(run.start_button()->isEnabled());
        // Ana locked and back: her answers stand.
        session.lock();
        type_login(*session.lock_screen()->login_panel(), QString(), QString::fromUtf8(kPassword));
        QVERIFY(run.start_button()->isEnabled());
        // Ben logs in instead: he has checked nobody.
        session.lock();
        QTest::mouseClick(session.lock_screen()->log_out_button(), Qt::LeftButton);
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QString::fromUtf8(kPassword));
        QCOMPARE(session.user()->name, std::string("Ben"));
        QVERIFY2(!run.start_button()->isEnabled(), "Start for a patient nobody checked");
        QVERIFY(!run.checklist_panel()->strapped_box()->isChecked());
        QVERIFY(!run.checklist_panel()->limits_box()->isChecked());
        QVERIFY2(
            run.checklist_panel()->reason_label()->text().contains(QStringLiteral("the foot is strapped")),
            qPrintable(run.checklist_panel()->reason_label()->text()));
    }

    void an_account_disabled_elsewhere_is_logged_out_here_and_a_new_role_is_taken() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        {
            talus::sessions::SessionStore store(database.toStdString());
            talus::clinic::seal_audit_trail(store);
            talus::clinic::Accounts accounts(store);
            accounts.add_user("Ben", talus::sessions::UserRole::kTherapist, kPassword,
                              accounts.log_in("Ana", kPassword));
        }
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QString::fromUtf8(kPassword));
        QVERIFY(!session.locked());
        // Another console (talus-cli, as Ana) makes Ben an admin: taken at the next look.
        const auto elsewhere = [&](const std::function<void(talus::clinic::Accounts&,
                                                            const talus::sessions::UserAccount&)>& change) {
            talus::sessions::SessionStore store(database.toStdString());
            talus::clinic::seal_audit_trail(store);
            talus::clinic::Accounts accounts(store);
            change(accounts, accounts.log_in("Ana", kPassword));
        };
        elsewhere([](auto& accounts, const auto& ana) {
            accounts.change_role("Ben", talus::sessions::UserRole::kAdmin, ana);
        });
        session.recheck_user();
        QCOMPARE(session.user()->role, talus::sessions::UserRole::kAdmin);
        QVERIFY2(window.statusBar()
                     ->findChild<QLabel*>(QStringLiteral("user_status"))
                     ->text()
                     .contains(QStringLiteral("Ben (admin)")),
                 "the status bar says the role the database gives now");
        // Then disables him: logged out, locked, and told why.
        elsewhere([](auto& accounts, const auto& ana) { accounts.set_may_log_in("Ben", false, ana); });
        session.recheck_user();
        QVERIFY(session.locked());
        QVERIFY(!session.user());
        QVERIFY(!window.clinic().store()->acting_user());
        const QString said = session.lock_screen()->login_panel()->message()->text();
        QVERIFY2(said.contains(QStringLiteral("The account Ben was disabled by an admin")), qPrintable(said));
        QVERIFY2(!session.lock_screen()->login_panel()->name_field()->isReadOnly(), "anyone may log in");
    }

    void log_out_lets_another_user_log_in() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        {
            talus::sessions::SessionStore store(database.toStdString());
            talus::clinic::seal_audit_trail(store);  // as talus-cli does: accounts change only sealed
            talus::clinic::Accounts accounts(store);
            accounts.add_user("Ben", talus::sessions::UserRole::kTherapist, "battery staple",
                              accounts.log_in("Ana", kPassword));
        }
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        session.lock();
        QTest::mouseClick(session.lock_screen()->log_out_button(), Qt::LeftButton);
        QVERIFY(!session.user());
        QVERIFY(session.locked());
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QStringLiteral("battery staple"));
        QVERIFY(!session.locked());
        QCOMPARE(session.user()->name, std::string("Ben"));
    }

    void only_an_admin_changes_the_device_profile() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        {
            talus::sessions::SessionStore store(database.toStdString());
            talus::clinic::seal_audit_trail(store);  // as talus-cli does: accounts change only sealed
            talus::clinic::Accounts accounts(store);
            accounts.add_user("Ben", talus::sessions::UserRole::kTherapist, "battery staple",
                              accounts.log_in("Ana", kPassword));
        }
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QStringLiteral("battery staple"));
        QComboBox* profiles = window.settings_screen()->profile_box();
        profiles->setCurrentIndex(profiles->findData(talus::ui::kBuiltinPaperProfile));
        const std::string before = window.profile().name;
        QTest::mouseClick(window.settings_screen()->apply_button(), Qt::LeftButton);
        QCOMPARE(window.profile().name, before);
        const QString message = window.settings_screen()->message()->text();
        QVERIFY2(message.contains(QStringLiteral("only an admin may change the device profile")),
                 qPrintable(message));
    }

    void a_profile_loosened_on_another_database_is_not_in_force_back_on_the_clinics() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_admin(database);
        add_therapist_ben(database);
        QString loose =
            QString::fromUtf8(talus::resources::default_device_profile_json().data(),
                              static_cast<qsizetype>(talus::resources::default_device_profile_json().size()));
        loose.replace(QStringLiteral("\"talus-default\""), QStringLiteral("\"loose\""));
        loose.replace(QStringLiteral("\"max_actuator_speed_m_s\": 0.05"),
                      QStringLiteral("\"max_actuator_speed_m_s\": 0.5"));
        loose.replace(QStringLiteral("[-20, 30]"), QStringLiteral("[-60, 60]"));
        QFile file(dir.filePath(QStringLiteral("loose.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(loose.toUtf8());
        file.close();

        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::ConsoleSession& session = *window.console_session();
        talus::ui::SettingsScreen& settings = *window.settings_screen();
        // Ana, the admin, applies the shipped profile: this database authorises it.
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ana"),
                   QString::fromUtf8(kPassword));
        QVERIFY(settings.apply());
        session.lock();
        QTest::mouseClick(session.lock_screen()->log_out_button(), Qt::LeftButton);
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QString::fromUtf8(kPassword));

        // Ben: a new file (no accounts), a looser profile applied twice there, then back to the clinic's.
        settings.database_edit()->setText(dir.filePath(QStringLiteral("scratch.sqlite")));
        int asked = 0;
        talus::ui::test::answer_next_question(QMessageBox::Yes, asked);
        QVERIFY(settings.apply());
        QVERIFY(!session.accounts_required());
        settings.profile_box()->setCurrentIndex(settings.profile_box()->findData(QStringLiteral("file")));
        settings.profile_file_edit()->setText(file.fileName());
        settings.apply();
        settings.apply();
        QCOMPARE(window.profile().name, std::string("loose"));
        settings.database_edit()->setText(database);
        settings.apply();
        QCOMPARE(window.clinic().database_path(), database);
        type_login(*session.lock_screen()->login_panel(), QStringLiteral("Ben"),
                   QString::fromUtf8(kPassword));
        QCOMPARE(window.profile().name, talus::testing::default_profile().name);  // Ana's choice
        QVERIFY(window.profile() == talus::testing::default_profile());
        QVERIFY(!window.clinic().run_blocked());
        // Ben's Apply there does not bring it back.
        settings.apply();
        QCOMPARE(window.profile().name, talus::testing::default_profile().name);
    }
};

TALUS_UI_SUITE(login, LoginTest);

#include "login_test.moc"
