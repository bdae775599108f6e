// The Settings screen's sections: user accounts (the first admin made there, an admin adding a therapist
// and setting passwords, a therapist only their own) and the run logs that wait outside the database
// (announced across the top, listed with their run, imported on a click, the notice gone after).
#include <filesystem>

#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

#include "login/console_session.hpp"
#include "login/first_admin_panel.hpp"
#include "login/lock_screen.hpp"
#include "login/login_panel.hpp"
#include "settings/accounts_panel.hpp"
#include "settings/profile_source.hpp"
#include "settings/settings_screen.hpp"
#include "settings/user_table_model.hpp"
#include "settings/waiting_run_log_model.hpp"
#include "settings/waiting_run_logs_panel.hpp"
#include "shell/main_window.hpp"
#include "support/clinic_fixture.hpp"
#include "support/profiles.hpp"
#include "support/store_fixtures.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/password_hash.hpp"

using talus::ui::MainWindow;

namespace {

constexpr const char* kAdminPassword = "correct horse";
constexpr const char* kTherapistPassword = "battery staple";

talus::ui::ConsoleSettings settings_for(const QString& database) {
    return {database, talus::ui::kBuiltinDefaultProfile, QStringLiteral("en")};
}

/// Admin Ana and therapist Ben, made as talus-cli would.
void add_ana_and_ben(const QString& database) {
    talus::sessions::SessionStore store(database.toStdString());
    talus::clinic::seal_audit_trail(store);
    talus::clinic::Accounts accounts(store);
    const auto ana =
        accounts.add_user("Ana", talus::sessions::UserRole::kAdmin, kAdminPassword, std::nullopt);
    accounts.add_user("Ben", talus::sessions::UserRole::kTherapist, kTherapistPassword, ana);
}

void log_in(MainWindow& window, const QString& name, const char* password) {
    talus::ui::LoginPanel& panel = *window.console_session()->lock_screen()->login_panel();
    panel.name_field()->setText(name);
    panel.password_field()->setText(QString::fromUtf8(password));
    QTest::keyClick(panel.password_field(), Qt::Key_Return);
}

void select_user(talus::ui::AccountsPanel& panel, const QString& name) {
    for (int row = 0; row < panel.user_model()->rowCount(); ++row) {
        if (panel.user_model()->user_name(row) == name) {
            panel.user_table()->selectRow(row);
            return;
        }
    }
    QFAIL(qPrintable(QStringLiteral("no row for ") + name));
}

/// A run of the database in `dir` (made, or added to) whose `samples` rows a full disk sent to a recovery
/// file beside it.
struct RunLogOutside {
    RunLogOutside(const QTemporaryDir& dir, std::size_t samples)
        : database(dir.filePath(QStringLiteral("talus.sqlite"))) {
        const std::filesystem::path path = database.toStdString();
        // A console may have the file open already: the run is then its patient's first.
        run_id = talus::testing::store_with_run(path).run.id;
        file = talus::testing::recovery_file_of_a_full_database(path, run_id, samples);
    }
    QString database;
    std::int64_t run_id = 0;
    std::filesystem::path file;
};

bool password_is(const MainWindow& window, const std::string& name, const char* password) {
    const auto user = const_cast<MainWindow&>(window).clinic().store()->user_by_name(name);
    return user && talus::clinic::password_matches(user->password_hash, password);
}

}  // namespace

class AccountsAndRunLogsTest : public QObject {
    Q_OBJECT
  private slots:
    void the_first_admin_is_made_in_settings_and_adds_a_therapist() {
        QTemporaryDir dir;
        MainWindow window(settings_for(dir.filePath(QStringLiteral("talus.sqlite"))),
                          talus::testing::default_profile());
        window.show();
        window.show_screen(window.settings_screen());
        talus::ui::AccountsPanel& panel = *window.accounts_panel();
        QVERIFY(panel.first_admin_panel()->isVisible());
        QVERIFY2(!panel.first_admin_panel()->without_accounts_button()->isVisible(),
                 "here the offer is the section itself: there is nothing to decline");
        panel.first_admin_panel()->name_field()->setText(QStringLiteral("Ana"));
        panel.first_admin_panel()->password_field()->setText(QString::fromUtf8(kAdminPassword));
        panel.first_admin_panel()->repeat_field()->setText(QString::fromUtf8(kAdminPassword));
        QTest::mouseClick(panel.first_admin_panel()->create_button(), Qt::LeftButton);
        QVERIFY(window.console_session()->user());
        QCOMPARE(window.console_session()->user()->name, std::string("Ana"));
        QVERIFY(panel.user_table()->isVisible());
        QCOMPARE(panel.user_model()->rowCount(), 1);
        QVERIFY(panel.add_user_button()->isVisible());

        // Passwords that differ add nobody; then Ben is added as a therapist.
        panel.new_user_name()->setText(QStringLiteral("Ben"));
        panel.new_user_password()->setText(QString::fromUtf8(kTherapistPassword));
        panel.new_user_password_again()->setText(QStringLiteral("battery stapler"));
        QTest::mouseClick(panel.add_user_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("differ")),
                 qPrintable(panel.message()->text()));
        QCOMPARE(window.clinic().store()->user_count(), 1);
        panel.new_user_password_again()->setText(QString::fromUtf8(kTherapistPassword));
        QTest::keyClick(panel.new_user_password_again(), Qt::Key_Return);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("Ben was added (therapist)")),
                 qPrintable(panel.message()->text()));
        QCOMPARE(panel.user_model()->rowCount(), 2);
        QCOMPARE(window.clinic().store()->user_by_name("Ben")->role, talus::sessions::UserRole::kTherapist);
        QVERIFY(panel.new_user_password()->text().isEmpty());

        // A password too short is refused with the rule; the admin then sets Ben's.
        QVERIFY(panel.set_password_button()->isEnabled());
        panel.password()->setText(QStringLiteral("short"));
        panel.password_again()->setText(QStringLiteral("short"));
        QTest::mouseClick(panel.set_password_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().startsWith(QStringLiteral("The password was not changed")),
                 qPrintable(panel.message()->text()));
        QVERIFY(password_is(window, "Ben", kTherapistPassword));
        panel.password()->setText(QStringLiteral("a new staple"));
        panel.password_again()->setText(QStringLiteral("a new staple"));
        QTest::mouseClick(panel.set_password_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("The password of Ben was changed")),
                 qPrintable(panel.message()->text()));
        QVERIFY(password_is(window, "Ben", "a new staple"));
        const auto audit = window.clinic().store()->audit_entries();
        QVERIFY(audit.size() >= 2);
        QCOMPARE(audit[audit.size() - 2].action, std::string("password_changed"));
        QCOMPARE(audit[audit.size() - 2].user_name, std::optional<std::string>("Ana"));
        QCOMPARE(audit.back().action, std::string("account_sealed"));  // Ben's row as it now is
        talus::ui::test::save_screenshot(window, QStringLiteral("settings-accounts-admin"));
    }

    void a_therapist_sets_only_their_own_password() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_ana_and_ben(database);
        MainWindow window(settings_for(database), talus::testing::default_profile());
        window.show();
        log_in(window, QStringLiteral("Ben"), kTherapistPassword);
        QVERIFY(!window.console_session()->locked());
        window.show_screen(window.settings_screen());
        talus::ui::AccountsPanel& panel = *window.accounts_panel();
        QVERIFY(panel.user_table()->isVisible());
        QVERIFY(!panel.add_user_button()->isVisible());
        select_user(panel, QStringLiteral("Ana"));
        QVERIFY(!panel.set_password_button()->isEnabled());
        select_user(panel, QStringLiteral("Ben"));
        QVERIFY(panel.set_password_button()->isEnabled());
        panel.password()->setText(QStringLiteral("my own staple"));
        panel.password_again()->setText(QStringLiteral("my own staple"));
        QTest::keyClick(panel.password_again(), Qt::Key_Return);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("The password of Ben was changed")),
                 qPrintable(panel.message()->text()));
        QVERIFY(password_is(window, "Ben", "my own staple"));
        QVERIFY(password_is(window, "Ana", kAdminPassword));
        QTest::qWait(50);  // the status bar lays out who is logged in
        talus::ui::test::save_screenshot(window, QStringLiteral("settings-accounts-therapist"));
    }

    void an_admin_disables_a_therapist_who_then_cannot_log_in_and_gives_them_admin_rights() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        add_ana_and_ben(database);
        MainWindow window(settings_for(database), talus::testing::default_profile());
        window.show();
        log_in(window, QStringLiteral("Ana"), kAdminPassword);
        QVERIFY(!window.console_session()->locked());
        window.show_screen(window.settings_screen());
        talus::ui::AccountsPanel& panel = *window.accounts_panel();
        // Her own account: another admin changes it.
        select_user(panel, QStringLiteral("Ana"));
        QVERIFY(panel.access_button()->isVisible());
        QVERIFY(!panel.access_button()->isEnabled());
        QVERIFY(!panel.role_button()->isEnabled());
        select_user(panel, QStringLiteral("Ben"));
        QVERIFY(panel.access_button()->isEnabled());
        QCOMPARE(panel.access_button()->text(), QStringLiteral("Disa&ble account"));
        QTest::mouseClick(panel.access_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("Ben may no longer log in")),
                 qPrintable(panel.message()->text()));
        const int ben = panel.user_model()->row_of(window.clinic().store()->user_by_name("Ben")->id);
        QVERIFY(panel.user_model()
                    ->index(ben, talus::ui::UserTableModel::kAccess)
                    .data()
                    .toString()
                    .startsWith(QStringLiteral("disabled since")));
        QCOMPARE(panel.access_button()->text(), QStringLiteral("Ena&ble account"));
        QVERIFY(!window.clinic().store()->user_by_name("Ben")->may_log_in());
        QTest::qWait(50);
        talus::ui::test::save_screenshot(window, QStringLiteral("settings-accounts-disabled"));

        // Locked, Ben's right password does not let him in, and says why.
        window.console_session()->lock();
        log_in(window, QStringLiteral("Ben"), kTherapistPassword);
        QVERIFY(window.console_session()->locked());
        const QString refusal = window.console_session()->lock_screen()->login_panel()->message()->text();
        QVERIFY2(refusal.contains(QStringLiteral("was disabled by an admin")), qPrintable(refusal));

        log_in(window, QStringLiteral("Ana"), kAdminPassword);
        QVERIFY(!window.console_session()->locked());
        select_user(panel, QStringLiteral("Ben"));
        QTest::mouseClick(panel.access_button(), Qt::LeftButton);
        QVERIFY(window.clinic().store()->user_by_name("Ben")->may_log_in());
        QCOMPARE(panel.role_button()->text(), QStringLiteral("Give admin rig&hts"));
        QTest::mouseClick(panel.role_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().contains(QStringLiteral("Ben is now admin")),
                 qPrintable(panel.message()->text()));
        QCOMPARE(window.clinic().store()->user_by_name("Ben")->role, talus::sessions::UserRole::kAdmin);
        QCOMPARE(panel.role_button()->text(), QStringLiteral("Remove admin rig&hts"));
    }

    void a_run_log_waiting_at_the_start_is_added_to_its_run_on_its_own() {
        QTemporaryDir dir;
        const RunLogOutside outside(dir, 250);
        MainWindow window(settings_for(outside.database), talus::testing::default_profile());
        window.show();
        QTRY_VERIFY2(window.clinic().store()->sample_count(outside.run_id) == 250, "imported on its own");
        QVERIFY(!std::filesystem::exists(outside.file));
        QVERIFY2(window.banner()->text().contains(QStringLiteral("1 run log saved outside the database")) &&
                     window.banner()->text().contains(QStringLiteral("was added to its run")),
                 qPrintable(window.banner()->text()));
        talus::ui::WaitingRunLogsPanel& panel = *window.waiting_run_logs_panel();
        QVERIFY2(panel.message()->text().contains(
                     QStringLiteral("Run %1: 250 samples, 0 measurements and 0 events added.")
                         .arg(outside.run_id)),
                 qPrintable(panel.message()->text()));
        QCOMPARE(panel.model()->rowCount(), 0);
        QCOMPARE(window.clinic().store()->audit_entries().back().action, std::string("run_recovered"));
        window.show_screen(window.settings_screen());
        QVERIFY2(!window.banner()->isVisible(), "the notice goes at the next look for the logs");
    }

    void on_a_database_with_accounts_the_import_waits_for_a_login_and_is_theirs() {
        QTemporaryDir dir;
        const RunLogOutside outside(dir, 120);
        add_ana_and_ben(outside.database);
        MainWindow window(settings_for(outside.database), talus::testing::default_profile());
        window.show();
        QTest::qWait(50);
        QCOMPARE(window.clinic().store()->sample_count(outside.run_id), 0);
        QVERIFY2(window.banner()->text().contains(QStringLiteral("1 run log waits outside the database")),
                 qPrintable(window.banner()->text()));
        log_in(window, QStringLiteral("Ben"), kTherapistPassword);
        QTRY_COMPARE(window.clinic().store()->sample_count(outside.run_id), 120);
        const auto audit = window.clinic().store()->audit_entries();
        QCOMPARE(audit.back().action, std::string("run_recovered"));
        QCOMPARE(audit.back().user_name, std::optional<std::string>("Ben"));
    }

    void a_run_log_found_later_is_listed_and_imported_on_a_click() {
        QTemporaryDir dir;
        const QString database = dir.filePath(QStringLiteral("talus.sqlite"));
        MainWindow window(settings_for(database), talus::testing::default_profile());
        window.show();
        QTest::qWait(50);  // the start's own import, with nothing to import yet
        window.show_screen(window.settings_screen());
        talus::ui::WaitingRunLogsPanel& panel = *window.waiting_run_logs_panel();
        QVERIFY(panel.summary()->text().contains(QStringLiteral("No run log waits")));
        // A run of this database left its log outside it (another console on this PC, a crash).
        const RunLogOutside outside(dir, 250);
        QTest::mouseClick(panel.look_again_button(), Qt::LeftButton);
        QCOMPARE(panel.model()->rowCount(), 1);
        QCOMPARE(panel.model()->index(0, talus::ui::WaitingRunLogModel::kPatient).data().toString(),
                 QStringLiteral("P-001"));
        QCOMPARE(panel.model()->index(0, talus::ui::WaitingRunLogModel::kState).data().toString(),
                 QStringLiteral("Ready to import"));
        QVERIFY(panel.import_button()->isVisible());
        QVERIFY2(window.banner()->text().contains(QStringLiteral("1 run log waits outside the database")),
                 qPrintable(window.banner()->text()));
        QTest::qWait(50);  // the window lays out the notice that appeared
        talus::ui::test::save_screenshot(window, QStringLiteral("settings-run-logs-waiting"));

        QTest::mouseClick(panel.import_button(), Qt::LeftButton);
        QVERIFY2(panel.message()->text().contains(
                     QStringLiteral("Run %1: 250 samples, 0 measurements and 0 events added.")
                         .arg(outside.run_id)),
                 qPrintable(panel.message()->text()));
        QCOMPARE(window.clinic().store()->sample_count(outside.run_id), 250);
        QVERIFY(!std::filesystem::exists(outside.file));
        QCOMPARE(panel.model()->rowCount(), 0);
        QVERIFY(!panel.table()->isVisible());
        QVERIFY2(!window.banner()->isVisible(), qPrintable(window.banner()->text()));
        QVERIFY(panel.summary()->text().contains(QStringLiteral("No run log waits")));
    }
};

#include "accounts_and_run_logs_test.moc"
TALUS_UI_SUITE(settings, AccountsAndRunLogsTest);
