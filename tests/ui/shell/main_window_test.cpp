// The main window: its screens, clinical words throughout, settings that change the profile everywhere,
// and a banner for a start that could not use the saved settings.
#include "shell/main_window.hpp"

#include <QAbstractButton>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "common/elided_label.hpp"
#include "composer/composer_screen.hpp"
#include "replay/replay_screen.hpp"
#include "run/fault_banner.hpp"
#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "settings/settings_screen.hpp"
#include "shell/corner_emergency_stop.hpp"
#include "shell/device_activity_indicator.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/store_backends.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/resources/embedded_resources.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/view_screen.hpp"

using talus::ui::MainWindow;

using talus::ui::test::settings_in;

namespace {
constexpr int kRunTimeoutMs = 120'000;

/// A patient, a long plan handed to the run, and the run started on the simulated device (time-scaled).
bool start_a_long_run(MainWindow& window) {
    talus::ui::test::prepare_a_long_run(window, "LONG-01");
    talus::ui::test::answer_checklist(*window.run_screen());
    QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
    return window.run_service().running();
}
}  // namespace

class MainWindowTest : public QObject {
    Q_OBJECT
  private slots:
    void has_its_screens_as_tabs() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        QStringList tabs;
        for (int i = 0; i < window.screens()->count(); ++i) {
            tabs << window.screens()->tabText(i);
        }
        for (const char* screen : {"Patients", "Composer", "3D view", "Run", "Replay and progress"}) {
            QVERIFY2(tabs.contains(QString::fromUtf8(screen)), screen);
        }
        QVERIFY(tabs.contains(QStringLiteral("Workspace")));
        QVERIFY(tabs.contains(QStringLiteral("Settings")));
        QVERIFY(window.banner()->isHidden());
    }

    void speaks_in_clinical_words_not_symbols() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        const QRegularExpression symbols(QStringLiteral("\\b(psi|theta|phi)\\b"),
                                         QRegularExpression::CaseInsensitiveOption);
        for (const auto* label : window.findChildren<QLabel*>()) {
            QVERIFY2(!symbols.match(label->text()).hasMatch(), qPrintable(label->text()));
        }
        for (const auto* button : window.findChildren<QAbstractButton*>()) {
            QVERIFY2(!symbols.match(button->text()).hasMatch(), qPrintable(button->text()));
        }
        window.view_screen()->angle_box(talus::kinematics::kTheta)->setValue(-10.0);
        QVERIFY(window.view_screen()
                    ->findChild<QLabel*>(QStringLiteral("platform_view_status"))
                    ->text()
                    .contains(QStringLiteral("10.0° plantarflexion")));
    }

    void applied_settings_change_the_profile_of_every_screen() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        auto* settings = window.settings_screen();
        settings->profile_box()->setCurrentIndex(
            settings->profile_box()->findData(talus::ui::kBuiltinPaperProfile));
        QVERIFY(settings->apply());
        const auto paper = talus::ui::load_profile(talus::ui::kBuiltinPaperProfile);
        QCOMPARE(window.profile().name, paper.name);
        QCOMPARE(window.settings().device_profile, talus::ui::kBuiltinPaperProfile);
        const auto& frame = window.view_screen()->view()->commanded_frame();
        QCOMPARE(frame.pivot_m.z(), paper.pivot_height_m);
    }

    void a_start_that_could_not_use_the_settings_says_so_and_opens_settings() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile(),
                          talus::ui::fixed_wording(QStringLiteral(
                              "The saved device profile /gone.json cannot be used (missing).")));
        window.show();
        QVERIFY(window.banner()->isVisible());
        QVERIFY(window.banner()->text().contains(QStringLiteral("/gone.json")));
        QCOMPARE(window.screens()->currentWidget(), static_cast<QWidget*>(window.settings_screen()));
    }

    void a_saved_profile_that_no_longer_loads_keeps_the_device_still_until_one_is_chosen() {
        QTemporaryDir dir;
        const QString gone = dir.filePath(QStringLiteral("moved-away.json"));
        const talus::ui::SavedProfile saved = talus::ui::load_saved_profile(gone);
        QCOMPARE(saved.source, talus::ui::kBuiltinDefaultProfile);
        QVERIFY(saved.problem && saved.run_block);
        QVERIFY2(saved.problem().contains(gone), qPrintable(saved.problem()));
        MainWindow window(settings_in(dir), saved.profile, saved.problem, saved.run_block);
        window.show();
        // A patient and a plan, so that only the block holds the device back.
        talus::sessions::NewPatient new_patient;
        new_patient.code = "BLOCK-01";
        new_patient.injured_side = talus::sessions::Side::kRight;
        const auto patient = window.clinic().store()->add_patient(new_patient);
        window.clinic().select_patient(patient.id);
        window.clinic().set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        talus::ui::RunScreen* run = window.run_screen();
        talus::ui::test::answer_checklist(*run);
        QVERIFY(!run->home_button()->isEnabled());
        QVERIFY(!run->start_button()->isEnabled());
        QVERIFY(!run->banner()->isHidden());
        QVERIFY2(run->banner()->text().contains(QStringLiteral("Settings")),
                 qPrintable(run->banner()->text()));
        QCOMPARE(run->state_label()->text(), QStringLiteral("Blocked"));
        // Planning goes on meanwhile, on the stand-in profile.
        QCOMPARE(window.clinic().profile().name, talus::testing::default_profile().name);

        QVERIFY(window.settings_screen()->apply());
        QVERIFY(!window.clinic().run_blocked());
        QVERIFY(run->home_button()->isEnabled());
        QVERIFY(run->start_button()->isEnabled());
        QVERIFY(run->banner()->isHidden());
        QVERIFY2(run->state_label()->text().startsWith(QStringLiteral("Not connected")),
                 qPrintable(run->state_label()->text()));
    }

    void the_start_up_problem_is_said_in_the_saved_language() {
        QTemporaryDir dir;
        const talus::ui::SavedProfile saved =
            talus::ui::load_saved_profile(dir.filePath(QStringLiteral("x.json")));
        talus::ui::ConsoleSettings spanish = settings_in(dir);
        spanish.language = QStringLiteral("es");
        MainWindow window(spanish, saved.profile, saved.problem, saved.run_block);
        window.show();
        QVERIFY2(window.banner()->text().contains(QStringLiteral("Configuración")),
                 qPrintable(window.banner()->text()));
        QVERIFY2(window.run_screen()->banner()->text().contains(QStringLiteral("Configuración")),
                 qPrintable(window.run_screen()->banner()->text()));
    }

    void a_saved_profile_that_loads_blocks_nothing() {
        const talus::ui::SavedProfile saved = talus::ui::load_saved_profile(talus::ui::kBuiltinPaperProfile);
        QCOMPARE(saved.source, talus::ui::kBuiltinPaperProfile);
        QVERIFY(!saved.problem);
        QVERIFY(!saved.run_block);
        QCOMPARE(saved.profile.name, talus::ui::load_profile(talus::ui::kBuiltinPaperProfile).name);
    }

    void space_halts_the_device_from_any_tab() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        QVERIFY(start_a_long_run(window));
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        // Tabs change under the run; the keys stay with the window.
        window.screens()->setCurrentWidget(window.composer_screen());
        window.screens()->setCurrentWidget(window.view_screen());
        QTest::keyClick(window.view_screen(), Qt::Key_Space);
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QVERIFY(finished.takeFirst().at(0).value<talus::clinic::RunEnding>().outcome ==
                talus::sessions::RunOutcome::kEmergencyStop);
        // With nothing moving, Space is an ordinary key again.
        QVERIFY(!window.run_service().device_active());
    }

    void the_emergency_stop_beside_the_tabs_is_whole_on_every_screen_and_halts_a_run_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Spanish") << QStringLiteral("es");
    }

    void the_emergency_stop_beside_the_tabs_is_whole_on_every_screen_and_halts_a_run() {
        QFETCH(QString, language);
        QTemporaryDir dir;
        talus::ui::ConsoleSettings settings = settings_in(dir);
        settings.language = language;
        MainWindow window(settings, talus::testing::default_profile());
        window.show();
        talus::ui::CornerEmergencyStop* stop = window.corner_emergency_stop();
        QVERIFY(stop->isHidden());  // nothing can move
        QVERIFY(start_a_long_run(window));
        for (int i = 0; i < window.screens()->count(); ++i) {
            window.screens()->setCurrentIndex(i);
            QTest::qWait(20);  // the corner lays out
            // Whole: inside the window, and never narrower than its words.
            QVERIFY2(stop->isVisible(), qPrintable(window.screens()->tabText(i)));
            const QRect in_window(stop->mapTo(&window, QPoint(0, 0)), stop->size());
            QVERIFY2(window.rect().contains(in_window), qPrintable(window.screens()->tabText(i)));
            QVERIFY2(stop->width() >= stop->sizeHint().width(), qPrintable(window.screens()->tabText(i)));
        }
        talus::ui::test::save_screenshot(window, QStringLiteral("shell-corner-emergency-stop-") + language);
        window.screens()->setCurrentWidget(window.replay_screen());
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        QTest::mousePress(stop, Qt::LeftButton);
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QVERIFY(finished.takeFirst().at(0).value<talus::clinic::RunEnding>().outcome ==
                talus::sessions::RunOutcome::kEmergencyStop);
        QTest::mouseRelease(stop, Qt::LeftButton);
        QVERIFY(stop->isHidden());
        QVERIFY(window.run_service().awaiting_acknowledge());
    }

    void an_audit_trail_cut_since_this_console_saw_it_is_said_once_across_the_top() {
        QTemporaryDir dir;
        const std::string database = dir.filePath(QStringLiteral("talus.sqlite")).toStdString();
        {
            MainWindow window(settings_in(dir), talus::testing::default_profile());
            talus::sessions::NewPatient patient;
            patient.code = "CUT-1";
            window.clinic().store()->add_patient(patient);
            patient.code = "CUT-2";
            window.clinic().store()->add_patient(patient);
        }  // closing keeps the trail's end
        const std::int64_t end = talus::sessions::SessionStore(database).last_audit_entry()->id;
        QCOMPARE(talus::testing::sql_error(
                     database, "DROP TRIGGER audit_refuses_delete; DELETE FROM audit WHERE id = " +
                                   std::to_string(end)),
                 std::string());
        {
            MainWindow window(settings_in(dir), talus::testing::default_profile());
            window.show();
            QVERIFY(window.banner()->isVisible());
            QVERIFY2(window.banner()->text().contains(QStringLiteral("is not as this console saw it")),
                     qPrintable(window.banner()->text()));
            QVERIFY2(window.banner()->text().contains(QStringLiteral("entries were cut off its end")),
                     qPrintable(window.banner()->text()));
            QTest::qWait(50);
            talus::ui::test::save_screenshot(window, QStringLiteral("shell-audit-trail-cut"));
        }
        // Said once: recorded in the trail, and the witness starts again from it.
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY2(window.banner()->isHidden(), qPrintable(window.banner()->text()));
        int reported = 0;
        for (const talus::sessions::AuditEntry& entry : window.clinic().store()->audit_entries()) {
            reported += entry.action == "audit_trail_not_as_seen" ? 1 : 0;
        }
        QCOMPARE(reported, 1);
    }

    void every_tab_shows_that_the_device_can_move_and_that_a_stop_waits_for_the_acknowledge() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        talus::ui::DeviceActivityIndicator* indicator = window.device_activity();
        QVERIFY(indicator->isHidden());  // nothing can move
        QVERIFY(start_a_long_run(window));
        for (int i = 0; i < window.screens()->count(); ++i) {
            window.screens()->setCurrentIndex(i);
            QVERIFY2(indicator->isVisible(), qPrintable(window.screens()->tabText(i)));
            QVERIFY2(indicator->text().contains(QStringLiteral("Run in progress")),
                     qPrintable(indicator->text()));
        }
        talus::ui::test::save_screenshot(window, QStringLiteral("shell-device-active"));
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        window.run_service().emergency_stop();
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QVERIFY(indicator->isVisible());
        QVERIFY2(indicator->text().contains(QStringLiteral("check the patient")),
                 qPrintable(indicator->text()));
        QTest::mouseClick(indicator, Qt::LeftButton);
        QCOMPARE(window.screens()->currentWidget(), window.run_screen());
        window.run_service().acknowledge();
        QVERIFY(indicator->isHidden());
    }

    void a_looser_profile_says_what_gets_looser_and_is_used_only_when_applied_again() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        QString loose =
            QString::fromUtf8(talus::resources::default_device_profile_json().data(),
                              static_cast<qsizetype>(talus::resources::default_device_profile_json().size()));
        loose.replace(QStringLiteral("\"talus-default\""), QStringLiteral("\"loose\""));
        loose.replace(QStringLiteral("\"max_actuator_speed_m_s\": 0.05"),
                      QStringLiteral("\"max_actuator_speed_m_s\": 0.5"));
        loose.replace(QStringLiteral("[-20, 30]"), QStringLiteral("[-60, 60]"));
        QVERIFY(loose.contains(QStringLiteral("[-60, 60]")) && loose.contains(QStringLiteral("\"loose\"")));
        QFile file(dir.filePath(QStringLiteral("loose.json")));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(loose.toUtf8());
        file.close();
        auto* settings = window.settings_screen();
        settings->profile_box()->setCurrentIndex(settings->profile_box()->findData(QStringLiteral("file")));
        settings->profile_file_edit()->setText(file.fileName());

        settings->apply();
        const QString said = settings->message()->text();
        QCOMPARE(window.profile().name, talus::testing::default_profile().name);  // not yet
        QVERIFY2(said.contains(QStringLiteral("allows more")), qPrintable(said));
        QVERIFY2(said.contains(QStringLiteral("actuator speed 0.05 → 0.5 m/s")), qPrintable(said));
        QVERIFY2(said.contains(QStringLiteral("Dorsiflexion / plantarflexion up to 60.0° dorsiflexion (30.0° "
                                              "dorsiflexion in use)")),
                 qPrintable(said));
        talus::ui::test::save_screenshot(window, QStringLiteral("settings-looser-profile"));

        settings->apply();
        QCOMPARE(window.profile().name, std::string("loose"));
        QCOMPARE(window.clinic().notes_for_next_run().size(), std::size_t{1});
        const std::string& note = window.clinic().notes_for_next_run().front().message;
        QVERIFY2(note.find("actuator speed 0.05 -> 0.5 m/s") != std::string::npos, note.c_str());
        QCOMPARE(window.clinic().notes_for_next_run().front().code,
                 std::string(talus::sessions::event_code::kProfileLoosened));
    }

    void a_database_path_with_no_file_asks_before_an_empty_database_is_made() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        const QString database = window.clinic().database_path();
        talus::sessions::NewPatient kept;
        kept.code = "KEPT-01";
        window.clinic().store()->add_patient(kept);
        QVERIFY(window.status_line()->full_text().contains(database));

        auto* settings = window.settings_screen();
        const QString mistyped = dir.filePath(QStringLiteral("talsu.sqlite"));
        settings->database_edit()->setText(mistyped);
        int asked = 0;
        talus::ui::test::answer_next_question(QMessageBox::No, asked);
        settings->apply();
        QCOMPARE(asked, 1);
        QVERIFY(!QFile::exists(mistyped));
        QCOMPARE(window.clinic().database_path(), database);
        QCOMPARE(window.settings().database_path, database);
        QCOMPARE(window.clinic().store()->patients().size(), std::size_t{1});
        QVERIFY2(settings->message()->text().contains(QStringLiteral("Not applied")) &&
                     settings->message()->text().contains(mistyped),
                 qPrintable(settings->message()->text()));
        QVERIFY2(window.status_line()->full_text().contains(database) &&
                     !window.status_line()->full_text().contains(mistyped),
                 qPrintable(window.status_line()->full_text()));

        // Asked to, it makes the new one, and the status bar names the database now open.
        talus::ui::test::answer_next_question(QMessageBox::Yes, asked);
        settings->apply();
        QCOMPARE(asked, 2);
        QVERIFY(QFile::exists(mistyped));
        QCOMPARE(window.clinic().database_path(), mistyped);
        QVERIFY(window.clinic().store()->patients().empty());
        QVERIFY2(window.status_line()->full_text().contains(mistyped),
                 qPrintable(window.status_line()->full_text()));

        // Back to the one that exists: no question, and the status bar follows.
        settings->database_edit()->setText(database);
        QVERIFY(settings->apply());
        QCOMPARE(asked, 2);
        QCOMPARE(window.clinic().database_path(), database);
        QCOMPARE(window.clinic().store()->patients().size(), std::size_t{1});
        QVERIFY2(window.status_line()->full_text().contains(database) &&
                     !window.status_line()->full_text().contains(mistyped),
                 qPrintable(window.status_line()->full_text()));
    }

    void a_start_on_a_database_path_with_no_file_asks_first() {
        QTemporaryDir dir;
        talus::ui::ConsoleSettings settings = settings_in(dir);
        int asked = 0;
        talus::ui::test::answer_next_question(QMessageBox::No, asked);
        QVERIFY(!MainWindow::database_at_start_confirmed(settings));
        QCOMPARE(asked, 1);
        talus::ui::test::answer_next_question(QMessageBox::Yes, asked);
        QVERIFY(MainWindow::database_at_start_confirmed(settings));
        QCOMPARE(asked, 2);
        QVERIFY(!QFile::exists(settings.database_path));  // the window makes it, once it opens
        { MainWindow window(settings, talus::testing::default_profile()); }
        QVERIFY(QFile::exists(settings.database_path));
        QVERIFY(MainWindow::database_at_start_confirmed(settings));  // there now: no question
        QCOMPARE(asked, 2);
    }

    void settings_refuse_another_database_or_profile_while_a_run_plays() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        QVERIFY(start_a_long_run(window));
        auto* settings = window.settings_screen();
        const QString database = window.clinic().database_path();
        settings->database_edit()->setText(dir.filePath(QStringLiteral("other.sqlite")));
        settings->apply();
        QVERIFY2(settings->message()->text().contains(QStringLiteral("Not applied")),
                 qPrintable(settings->message()->text()));
        QVERIFY2(settings->message()->text().contains(QStringLiteral("run is in progress")),
                 qPrintable(settings->message()->text()));
        QCOMPARE(window.clinic().database_path(), database);
        QCOMPARE(window.settings().database_path, database);

        // A language chosen with the refused profile is not applied either.
        settings->database_edit()->setText(database);
        settings->profile_box()->setCurrentIndex(
            settings->profile_box()->findData(talus::ui::kBuiltinPaperProfile));
        settings->language_box()->setCurrentIndex(settings->language_box()->findData(QStringLiteral("es")));
        settings->apply();
        QVERIFY2(settings->message()->text().contains(QStringLiteral("run is in progress")),
                 qPrintable(settings->message()->text()));
        QCOMPARE(window.profile().name, talus::testing::default_profile().name);
        QCOMPARE(window.language(), QStringLiteral("en"));
        QVERIFY(window.run_service().running());

        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        window.run_service().emergency_stop();
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        settings->language_box()->setCurrentIndex(settings->language_box()->findData(QStringLiteral("en")));
        QVERIFY(settings->apply());
        QCOMPARE(window.profile().name, talus::ui::load_profile(talus::ui::kBuiltinPaperProfile).name);
        // What is in use is what the screen compares the next choice with: English all along.
        QVERIFY2(!settings->message()->text().contains(QStringLiteral("The language was changed.")),
                 qPrintable(settings->message()->text()));
    }

    void hand_controls_move_the_platform_and_flag_a_pose_out_of_reach() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        auto* view = window.view_screen();
        view->angle_box(talus::kinematics::kTheta)->setValue(12.0);
        QCOMPARE(view->view()->commanded_frame().angles_deg.y(), 12.0);
        QVERIFY(view->view()->commanded_frame().check.valid());
        view->angle_box(talus::kinematics::kTheta)->setValue(70.0);
        QVERIFY(!view->view()->commanded_frame().check.valid());
        QVERIFY(view->view()->verdict().startsWith(QStringLiteral("Not reachable")));
    }
};

TALUS_UI_SUITE(shell, MainWindowTest);
#include "main_window_test.moc"
