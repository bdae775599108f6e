// The run screen on the simulated device, as the clinician sees it: a plan runs to completion and the
// screen says what was kept; the emergency stop (button, Space, Esc) halts a run mid-way; pause, resume and
// stop are offered when they apply; an invalid plan or a device that cannot be opened is a banner; Home
// says when the device is homed; after an emergency stop Home and Start wait for the acknowledge; the
// measured pose is marked stale once the device stops reporting; the emergency stop stays whole on a
// 1024x768 or 1280x800 screen during a run with the longest texts, in English and Spanish. What the run
// service does underneath (the log, the glides, the kept
// home) is tested in tests/clinic.
#include "run/run_screen.hpp"

#include <sqlite3.h>

#include <filesystem>

#include <QComboBox>
#include <QFontMetrics>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QtTest>

#include "charts/leg_length_chart.hpp"
#include "common/key_bindings.hpp"
#include "common/run_wording.hpp"
#include "run/acknowledge_panel.hpp"
#include "run/fault_banner.hpp"
#include "run/speed_control.hpp"
#include "settings/profile_source.hpp"
#include "settings/waiting_run_logs_panel.hpp"
#include "shell/emergency_stop_keys.hpp"
#include "shell/main_window.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/store_fixtures.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/sessions/plan_json.hpp"
#include "view3d/platform_view.hpp"

using talus::clinic::RunEnding;
using talus::clinic::RunService;
using talus::sessions::RunOutcome;
using talus::ui::RunScreen;
using talus::ui::test::ClinicFixture;

using talus::ui::test::rect_text;

namespace {

constexpr int kRunTimeoutMs = 120'000;
// Faster than real time, within what the simulated actuators and the watchdog allow on a loaded machine.
constexpr double kTimeScale = 4.0;

RunEnding wait_for_ending(QSignalSpy& spy) {
    if (spy.isEmpty() && !spy.wait(kRunTimeoutMs)) {
        return {};
    }
    return spy.takeFirst().at(0).value<RunEnding>();
}

QByteArray told(const RunEnding& ending) {
    return talus::ui::ending_what_happened(ending).toUtf8();
}

bool wait_until_playing(const RunService& runs) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < kRunTimeoutMs) {
        const auto progress = runs.progress();
        if (progress && progress->state == talus::device::StreamerState::kPlaying &&
            progress->plan_time_s > 0.5) {
            return true;
        }
        QTest::qWait(20);
    }
    return false;
}

/// Dorsiflexion held between 10 and 15 degrees: once it plays, the platform is well away from neutral.
talus::sessions::SessionPlan held_dorsiflexion(int repetitions) {
    talus::sessions::SessionPlan plan = talus::testing::gentle_plan(repetitions);
    plan.exercises[0].from_deg = 10.0;
    plan.exercises[0].to_deg = 15.0;
    return plan;
}

/// The longest texts a run shows: a long plan name, and a first exercise whose line ("Exercise 1 of 3:
/// Circumduction: dorsiflexion -10.5° to 15.5°, eversion -5.5° to 10.5°, 100 × at 8.5°/s") is the longest
/// any movement is worded in.
talus::sessions::SessionPlan plan_with_the_longest_texts() {
    talus::sessions::SessionPlan plan = talus::testing::gentle_plan(3);
    plan.name = "Dorsiflexion, eversion and circumduction after a lateral ankle sprain, week three";
    talus::sessions::Exercise around;
    around.movement = talus::sessions::Movement::kCircumduction;
    around.dorsiflexion_range = {-10.5, 15.5};
    around.eversion_range = {-5.5, 10.5};
    around.speed_deg_s = 8.5;
    around.repetitions = 100;
    plan.exercises.insert(plan.exercises.begin(), around);
    talus::sessions::Exercise eversion = plan.exercises.back();
    eversion.movement = talus::sessions::Movement::kEversion;
    plan.exercises.push_back(eversion);
    return plan;
}

/// Start as the clinician presses it: the checklist answered first (each run asks it again).
void start(RunScreen& screen) {
    talus::ui::test::answer_checklist(screen);
    QTest::mouseClick(screen.start_button(), Qt::LeftButton);
}

/// A clinic with one patient whose plan is handed to a shown, time-scaled run screen, with a spy on the
/// end of its runs and the emergency-stop keys the main window would have: what every run on the
/// simulated device starts from.
struct ReadyToRun {
    ClinicFixture fixture;
    talus::sessions::Patient patient;
    RunScreen screen;
    talus::ui::EmergencyStopKeys keys;
    QSignalSpy finished;

    ReadyToRun(const std::string& patient_code, const talus::sessions::SessionPlan& plan)
        : patient(fixture.add_patient(patient_code)),
          screen(fixture.clinic, fixture.runs),
          keys(fixture.runs),
          finished(&fixture.runs, &RunService::finished) {
        fixture.clinic.set_run_plan(plan, std::nullopt);
        screen.set_time_scale(kTimeScale);
        screen.resize(1280, 800);
        screen.show();
        talus::ui::test::answer_checklist(screen);
    }
};

}  // namespace

class RunScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void runs_a_plan_on_the_simulated_device_to_completion() {
        ReadyToRun run("RUN-0001", talus::testing::gentle_plan(1));
        RunScreen& screen = run.screen;
        QCOMPARE(screen.device_choice(), QStringLiteral("sim"));
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());
        start(screen);
        QVERIFY2(screen.banner()->isHidden(), qPrintable(screen.banner()->text()));
        QVERIFY(run.fixture.runs.running());
        const RunEnding ending = wait_for_ending(run.finished);
        QVERIFY2(ending.outcome == RunOutcome::kCompleted && ending.run_id > 0, told(ending).constData());
        QVERIFY(ending.samples_kept > 0);
        QVERIFY(screen.live_chart()->commanded_point_count() > 0);
        QVERIFY2(screen.state_label()->text().contains(QStringLiteral("Completed")),
                 qPrintable(screen.state_label()->text()));
        QVERIFY2(screen.repetition_label()->text().isEmpty(), qPrintable(screen.repetition_label()->text()));
        // The notice reads as the clinician should read it: the outcome in quotes, not "&quot;".
        const auto* banner_label = screen.banner()->findChild<QLabel*>();
        QVERIFY(banner_label != nullptr && banner_label->textFormat() == Qt::RichText);
        QTextDocument shown;
        shown.setHtml(banner_label->text());
        QVERIFY2(shown.toPlainText().contains(QStringLiteral("saved as \"completed\"")),
                 qPrintable(shown.toPlainText()));
        const auto runs = run.fixture.clinic.store()->runs(run.patient.id);
        QCOMPARE(runs.size(), std::size_t{1});
        QVERIFY(runs.front().outcome == RunOutcome::kCompleted);
        QCOMPARE(runs.front().sample_count, ending.samples_kept);
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());
    }

    void emergency_stop_by_space_halts_mid_run_and_keeps_the_log() {
        ReadyToRun run("RUN-0002", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTest::qWait(1500);
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-live"));
        QTest::keyClick(&screen, Qt::Key_Space);
        const RunEnding ending = wait_for_ending(run.finished);
        QVERIFY2(ending.outcome == RunOutcome::kEmergencyStop, told(ending).constData());
        QVERIFY(!screen.banner()->isHidden());
        QVERIFY2(screen.banner()->text().contains(QStringLiteral("Emergency stop")),
                 qPrintable(screen.banner()->text()));
        QVERIFY2(screen.banner()->text().contains(QStringLiteral("Kept")),
                 qPrintable(screen.banner()->text()));
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-emergency-stop"));
        const auto runs = run.fixture.clinic.store()->runs(run.patient.id);
        QCOMPARE(runs.size(), std::size_t{1});
        QVERIFY(runs.front().outcome == RunOutcome::kEmergencyStop);
        QVERIFY(runs.front().sample_count > 0);
        // Far from the whole plan: the stop came mid-run.
        QVERIFY(runs.front().sample_count < static_cast<std::int64_t>(20 * 4 * 100));
    }

    void a_run_log_waiting_outside_the_database_is_not_imported_while_the_device_moves() {
        // An import takes the main thread, which reads the emergency stop's keys: it waits for the run's end.
        ReadyToRun run("RUN-0009", talus::testing::gentle_plan(20));
        talus::sessions::SessionStore& store = *run.fixture.clinic.store();
        const std::int64_t earlier =
            store
                .begin_run({run.patient.id, std::nullopt,
                            talus::sessions::plan_to_json(talus::testing::gentle_plan(1)),
                            talus::kinematics::device_profile_to_json(run.fixture.clinic.profile()), "sim"})
                .id;
        const std::filesystem::path file =
            talus::testing::recovery_file_of_a_full_database(store.location().file(), earlier, 100);
        talus::ui::WaitingRunLogsPanel panel(run.fixture.clinic);
        start(run.screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QCOMPARE(panel.import_all_ready(), 0);
        panel.import_selected();
        QVERIFY2(panel.message()->text().startsWith(QStringLiteral("Not imported now: a run is in progress")),
                 qPrintable(panel.message()->text()));
        QVERIFY(std::filesystem::exists(file));
        QTest::keyClick(run.screen.start_button(), Qt::Key_Escape);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);
        // Stopped, the device still waits for the acknowledge, but nothing moves: the import may go on.
        QCOMPARE(panel.import_all_ready(), 1);
        QVERIFY2(store.sample_count(earlier) == 100, qPrintable(panel.message()->text()));
        QVERIFY(!std::filesystem::exists(file));
    }

    void emergency_stop_answers_esc_and_the_button_too() {
        ReadyToRun run("RUN-0003", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTest::keyClick(screen.start_button(), Qt::Key_Escape);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);

        QTest::mouseClick(screen.acknowledge_panel()->acknowledge_button(), Qt::LeftButton);
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTest::mouseClick(screen.emergency_stop_button(), Qt::LeftButton);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);
    }

    void a_log_the_database_refuses_is_shown_waiting_and_the_run_stops_safely() {
        ReadyToRun run("RUN-0013", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QVERIFY(screen.banner()->isHidden());
        // Another program holds the database's write lock.
        sqlite3* other = nullptr;
        QCOMPARE(sqlite3_open(run.fixture.clinic.database_path().toStdString().c_str(), &other), SQLITE_OK);
        // The log's own commit may hold the lock at this instant: wait for it, as any program would.
        sqlite3_busy_timeout(other, 5000);
        QCOMPARE(sqlite3_exec(other, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
        const auto banner_text = [&screen] { return screen.banner()->findChild<QLabel*>()->text(); };
        QTRY_VERIFY_WITH_TIMEOUT(
            screen.banner()->isVisible() && banner_text().contains(QStringLiteral("rows wait")), 20'000);
        QVERIFY2(banner_text().contains(QStringLiteral("Nothing is lost")), qPrintable(banner_text()));
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-log-waiting"));
        QCOMPARE(sqlite3_exec(other, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(other);
        // The run stops once the log's commits give up waiting (a fast run may have ended first): either
        // way, nothing it logged is lost.
        const RunEnding ending = wait_for_ending(run.finished);
        QVERIFY2(ending.outcome == RunOutcome::kStopped || ending.outcome == RunOutcome::kCompleted,
                 told(ending).constData());
        QCOMPARE(ending.samples_kept, ending.progress.setpoints_sent);
        QVERIFY2(!banner_text().contains(QStringLiteral("rows wait")),
                 qPrintable(banner_text()));  // the ending
    }

    void pause_resume_and_stop_end_the_run_as_stopped() {
        ReadyToRun run("RUN-0004", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTRY_VERIFY(screen.pause_button()->isEnabled());
        QTest::mouseClick(screen.pause_button(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(screen.resume_button()->isEnabled(), 10'000);
        QTest::mouseClick(screen.resume_button(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(screen.pause_button()->isEnabled(), 10'000);
        QTest::mouseClick(screen.stop_button(), Qt::LeftButton);
        const RunEnding ending = wait_for_ending(run.finished);
        QVERIFY2(ending.outcome == RunOutcome::kStopped, told(ending).constData());
        QVERIFY2(screen.state_label()->text().contains(QStringLiteral("Stopped")),
                 qPrintable(screen.state_label()->text()));
        QVERIFY(!screen.pause_button()->isEnabled());
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());
    }

    void the_speed_is_chosen_before_start_changed_by_keys_during_the_run_and_logged() {
        ReadyToRun run("RUN-0014", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        QVERIFY(talus::ui::test::show_active(screen));  // shortcuts go to the active window
        talus::ui::SpeedControl* speed = screen.speed_control();
        QCOMPARE(speed->percent(), 100);
        QVERIFY(!speed->faster_button()->isEnabled());  // never faster than the plan was checked for
        // The keys as a keyboard sends them, to whatever has the focus.
        const auto press = [&screen](const QKeySequence& keys) {
            QWidget* target = QApplication::focusWidget() != nullptr ? QApplication::focusWidget() : &screen;
            QTest::keyClick(target, keys[0].key(), keys[0].keyboardModifiers());
        };
        const QKeySequence slower = talus::ui::key_binding(talus::ui::KeyAction::kSlower).keys;
        const QKeySequence faster = talus::ui::key_binding(talus::ui::KeyAction::kFaster).also;
        for (int pressed = 0; pressed < 20; ++pressed) {  // more presses than steps: it stops at 25 %
            press(slower);
        }
        QCOMPARE(speed->percent(), 25);
        QVERIFY(!speed->slower_button()->isEnabled());
        for (int pressed = 0; pressed < 3; ++pressed) {
            press(faster);
        }
        QCOMPARE(speed->percent(), 40);
        QCOMPARE(speed->value_label()->text(), QStringLiteral("40 %"));

        QTest::mouseClick(screen.start_button(), Qt::LeftButton);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QCOMPARE(run.fixture.runs.progress()->speed_fraction, 0.4);
        press(faster);
        QCOMPARE(run.fixture.runs.speed_percent(), 45);
        QTRY_COMPARE(run.fixture.runs.progress()->speed_fraction, 0.45);
        // What the screen says is what the run is doing: after a change made elsewhere (the CLI, another
        // view) the slider follows the run.
        QVERIFY(run.fixture.runs.set_speed(70).isEmpty());
        QTRY_COMPARE(speed->percent(), 70);
        QTRY_COMPARE(speed->value_label()->text(), QStringLiteral("70 %"));
        QTest::mouseClick(screen.stop_button(), Qt::LeftButton);
        const RunEnding ending = wait_for_ending(run.finished);
        QVERIFY2(ending.outcome == RunOutcome::kStopped, told(ending).constData());
        QStringList changes;
        for (const auto& stored : run.fixture.clinic.store()->events(ending.run_id)) {
            if (stored.event.kind == talus::sessions::EventKind::kSpeed) {
                changes << QString::fromStdString(stored.event.message);
            }
        }
        QCOMPARE(changes.size(), 3);
        QVERIFY2(changes[0].contains(QStringLiteral("40 % of the plan's from the start")),
                 qPrintable(changes[0]));
        QVERIFY2(changes[1].contains(QStringLiteral("45 % of the plan's (was 40 %)")),
                 qPrintable(changes[1]));
        QVERIFY2(changes[2].contains(QStringLiteral("70 % of the plan's (was 45 %)")),
                 qPrintable(changes[2]));
    }

    void a_composer_plan_of_the_same_name_but_other_content_is_pointed_out() {
        const talus::sessions::SessionPlan plan = talus::testing::gentle_plan(2);
        ReadyToRun run("RUN-0015", plan);
        talus::clinic::PlanDocument composer;
        run.screen.watch_composer(composer);
        QLabel* differs = run.screen.composer_differs_label();
        QVERIFY(differs->isHidden());  // the composer's "New plan" is another plan altogether
        composer.replace_plan(plan, QStringLiteral("the same plan"));
        QVERIFY(differs->isHidden());
        talus::sessions::Exercise more = composer.exercise(0);
        more.repetitions = 5;
        composer.edit_exercise(0, more, QStringLiteral("repetitions"), QStringLiteral("more repetitions"));
        QVERIFY(!differs->isHidden());
        QVERIFY2(differs->text().contains(QString::fromStdString(plan.name)), qPrintable(differs->text()));
        composer.undo();
        QVERIFY(differs->isHidden());
        composer.redo();
        QVERIFY(!differs->isHidden());
        run.fixture.clinic.set_run_plan(composer.plan(), std::nullopt);  // "Use this plan for the run"
        QVERIFY(differs->isHidden());
    }

    void the_foot_on_the_platform_is_confirmed_before_start_and_kept_with_the_run() {
        ClinicFixture fixture;
        fixture.add_patient("RUN-FOOT", std::nullopt);  // no injured side recorded
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.set_time_scale(kTimeScale);
        QSignalSpy finished(&fixture.runs, &RunService::finished);
        QVERIFY(!screen.chosen_foot());
        QCOMPARE(screen.foot_box()->currentText(), QStringLiteral("Choose…"));
        QVERIFY2(!screen.start_button()->isEnabled(), "Start waits for the foot");
        screen.foot_box()->setCurrentIndex(screen.foot_box()->findText(QStringLiteral("Left foot")));
        QVERIFY(screen.chosen_foot() == talus::kinematics::FootSide::kLeft);
        QVERIFY(screen.view()->foot() == talus::kinematics::FootSide::kLeft);
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());
        start(screen);
        QVERIFY2(screen.banner()->isHidden(), qPrintable(screen.banner()->text()));
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kCompleted);
        const auto runs = fixture.clinic.store()->runs();
        QCOMPARE(runs.size(), std::size_t{1});
        QVERIFY(runs.front().side == talus::kinematics::FootSide::kLeft);

        // A patient with a recorded side has it preselected; another foot is allowed and the run says so.
        const auto right = fixture.add_patient("RUN-FOOT-R", talus::sessions::Side::kRight);
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);  // set up for them
        QVERIFY(screen.chosen_foot() == talus::kinematics::FootSide::kRight);
        QVERIFY(screen.view()->foot() == talus::kinematics::FootSide::kRight);
        screen.foot_box()->setCurrentIndex(screen.foot_box()->findText(QStringLiteral("Left foot")));
        start(screen);
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kCompleted);
        const auto of_right = fixture.clinic.store()->runs(right.id);
        QCOMPARE(of_right.size(), std::size_t{1});
        QVERIFY(of_right.front().side == talus::kinematics::FootSide::kLeft);
        bool mismatch_noted = false;
        for (const auto& stored : fixture.clinic.store()->events(of_right.front().id)) {
            mismatch_noted = mismatch_noted ||
                             stored.event.message.find("not the patient's recorded injured side (right)") !=
                                 std::string::npos;
        }
        QVERIFY(mismatch_noted);
    }

    void the_state_lines_say_what_is_true_now_not_what_was_once() {
        ReadyToRun run("RUN-LEFT", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        // Nothing is connected before Home or Start: not "Ready".
        QVERIFY2(screen.state_label()->text().startsWith(QStringLiteral("Not connected")),
                 qPrintable(screen.state_label()->text()));
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTRY_VERIFY(screen.exercise_label()->text().startsWith(QStringLiteral("Exercise 1 of")));
        QTRY_VERIFY(screen.stop_button()->isEnabled());
        QTest::mouseClick(screen.stop_button(), Qt::LeftButton);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kStopped);
        // After the stop the run's exercise and time left are gone.
        QVERIFY2(!screen.exercise_label()->text().contains(QStringLiteral("Exercise 1 of")),
                 qPrintable(screen.exercise_label()->text()));
        QVERIFY2(screen.time_left_label()->text().isEmpty(), qPrintable(screen.time_left_label()->text()));

        // An emergency stop, acknowledged, then a Start refused: the state is the refusal, not the stop.
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTest::mouseClick(screen.emergency_stop_button(), Qt::LeftButton);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);
        QTest::mouseClick(screen.acknowledge_panel()->acknowledge_button(), Qt::LeftButton);
        auto too_far = talus::testing::gentle_plan(1);
        too_far.exercises[0].to_deg = 70.0;
        run.fixture.clinic.set_run_plan(too_far, std::nullopt);
        start(screen);
        QVERIFY(!run.fixture.runs.running());
        QVERIFY(!screen.banner()->isHidden());
        QCOMPARE(screen.state_label()->text(), QStringLiteral("Not started"));
        // The refusal was made under the old profile: a new one takes it away.
        QCOMPARE(run.fixture.clinic.set_profile(talus::ui::load_profile(talus::ui::kBuiltinPaperProfile)),
                 QString());
        QVERIFY2(
            screen.banner()->isHidden() || !screen.banner()->text().contains(QStringLiteral("not valid")),
            qPrintable(screen.banner()->text()));
    }

    void an_invalid_plan_never_moves_and_says_why() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("RUN-0005");
        auto plan = talus::testing::gentle_plan(1);
        plan.exercises[0].to_deg = 70.0;
        fixture.clinic.set_run_plan(plan, std::nullopt);
        RunScreen screen(fixture.clinic, fixture.runs);
        start(screen);
        QVERIFY(!fixture.runs.running());
        QVERIFY(!screen.banner()->isHidden());
        QVERIFY2(screen.banner()->text().contains(QStringLiteral("not valid")),
                 qPrintable(screen.banner()->text()));
        QCOMPARE(fixture.clinic.store()->runs(patient.id).size(), std::size_t{0});
    }

    void a_device_that_cannot_be_opened_is_a_banner_not_a_crash() {
        ClinicFixture fixture;
        fixture.add_patient("RUN-0006");
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.device_box()->setEditText(QStringLiteral("serial:/dev/does-not-exist"));
        QSignalSpy finished(&fixture.runs, &RunService::finished);
        start(screen);
        if (fixture.runs.running()) {
            // The port is opened on the streamer's thread: the run ends in a device fault, logged.
            const RunEnding ending = wait_for_ending(finished);
            QVERIFY(ending.outcome == RunOutcome::kDeviceFault);
        }
        QVERIFY(!screen.banner()->isHidden());
    }

    void after_an_emergency_stop_home_and_start_wait_for_the_acknowledge() {
        ReadyToRun run("RUN-0007", talus::testing::gentle_plan(20));
        RunScreen& screen = run.screen;
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTest::keyClick(&screen, Qt::Key_Space);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);

        // Nothing is offered before somebody has looked at the patient, and the screen says what to check.
        QVERIFY(!screen.start_button()->isEnabled());
        QVERIFY(!screen.home_button()->isEnabled());
        talus::ui::AcknowledgePanel* panel = screen.acknowledge_panel();
        QVERIFY(panel->isVisible());
        QVERIFY2(panel->text().contains(QStringLiteral("Check the patient, then acknowledge")),
                 qPrintable(panel->text()));
        QVERIFY2(panel->text().contains(QStringLiteral("The emergency stop halted the platform at")),
                 qPrintable(panel->text()));
        QVERIFY2(panel->text().contains(QStringLiteral("loosen the straps")), qPrintable(panel->text()));
        QPushButton* acknowledge = panel->acknowledge_button();
        QVERIFY(acknowledge->focusPolicy() & Qt::TabFocus);  // reachable by keyboard
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-acknowledge"));

        // Space again, pressed in alarm with the focus on the button, acknowledges nothing.
        QTest::keyClick(acknowledge, Qt::Key_Space);
        QVERIFY(run.fixture.runs.awaiting_acknowledge());
        QVERIFY(!screen.start_button()->isEnabled());
        // The 3D view's verdict is not a good one while the device is halted.
        QVERIFY2(screen.view()->verdict().startsWith(QStringLiteral("Device halted")),
                 qPrintable(screen.view()->verdict()));
        QVERIFY(!screen.view()->verdict_good());
        QTest::keyClick(acknowledge, Qt::Key_Return);
        QVERIFY(!run.fixture.runs.awaiting_acknowledge());
        QVERIFY2(screen.view()->verdict_good(), qPrintable(screen.view()->verdict()));
        QVERIFY(panel->isHidden());
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());
        QVERIFY(screen.home_button()->isEnabled());
    }

    void the_measured_pose_is_stale_after_an_emergency_stop_and_a_home() {
        ReadyToRun run("RUN-0008", held_dorsiflexion(20));
        RunScreen& screen = run.screen;
        const auto status = [&screen] { return screen.view()->status_text(); };
        const auto measured_now = [&status] {
            return status().contains(QStringLiteral("Measured: ")) &&
                   !status().contains(QStringLiteral("not current"));
        };
        start(screen);
        QVERIFY(wait_until_playing(run.fixture.runs));
        QTRY_VERIFY2_WITH_TIMEOUT(measured_now() && status().contains(QStringLiteral("Measured: 1")),
                                  qPrintable(status()), 10'000);  // 10-15° dorsiflexion, as it plays
        QTest::keyClick(&screen, Qt::Key_Space);
        QCOMPARE(wait_for_ending(run.finished).outcome, RunOutcome::kEmergencyStop);
        QVERIFY2(status().contains(QStringLiteral("Measured: not current")), qPrintable(status()));

        // Homed: the halted, dorsiflexed pose is nowhere; the homing move's last report is neutral.
        QTest::mouseClick(screen.acknowledge_panel()->acknowledge_button(), Qt::LeftButton);
        QSignalSpy homed(&run.fixture.runs, &RunService::homed);
        QTest::mouseClick(screen.home_button(), Qt::LeftButton);
        QVERIFY(homed.wait(30'000));
        QVERIFY2(screen.state_label()->text().contains(QStringLiteral("Homed")),
                 qPrintable(screen.state_label()->text()));
        QVERIFY2(status().contains(QStringLiteral("Measured: not current")), qPrintable(status()));
        QVERIFY2(!status().contains(QStringLiteral("dorsiflexion")), qPrintable(status()));
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-homed-after-stop"));
    }

    void the_emergency_stop_stays_whole_on_screen_during_a_run_with_long_texts_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Spanish") << QStringLiteral("es");
    }

    void the_emergency_stop_stays_whole_on_screen_during_a_run_with_long_texts() {
        QFETCH(QString, language);
        QTemporaryDir dir;
        talus::ui::MainWindow window(
            {dir.filePath(QStringLiteral("talus.sqlite")), talus::ui::kBuiltinDefaultProfile, language},
            talus::testing::default_profile());
        talus::sessions::NewPatient new_patient;
        new_patient.code = "LONG-NAME-0001";
        new_patient.injured_side = talus::sessions::Side::kRight;
        new_patient.name = "María Fernanda de los Ángeles Rodríguez-Villanueva Echeverría";
        const auto patient = window.clinic().store()->add_patient(new_patient);
        window.clinic().select_patient(patient.id);
        window.clinic().set_run_plan(plan_with_the_longest_texts(), std::nullopt);
        RunScreen* screen = window.run_screen();
        screen->set_time_scale(kTimeScale);
        window.screens()->setCurrentWidget(screen);
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy finished(&window.run_service(), &RunService::finished);
        start(*screen);
        QVERIFY(wait_until_playing(window.run_service()));
        QTRY_VERIFY_WITH_TIMEOUT(screen->exercise_label()->text().size() > 70, 10'000);

        QPushButton* stop = screen->emergency_stop_button();
        std::optional<QSize> stop_size;
        for (const QSize screen_size : {QSize(1280, 800), QSize(1024, 768)}) {
            window.resize(screen_size);
            QTest::qWait(200);  // the layout settles, the live lines are said again
            // The window is the whole screen; nothing in it may make it any larger.
            QVERIFY2(window.size() == screen_size,
                     qPrintable(QStringLiteral("the window is %1x%2 on a %3x%4 screen (it needs %5x%6)")
                                    .arg(window.width())
                                    .arg(window.height())
                                    .arg(screen_size.width())
                                    .arg(screen_size.height())
                                    .arg(window.minimumSizeHint().width())
                                    .arg(window.minimumSizeHint().height())));
            const QRect on_screen(window.mapToGlobal(QPoint(0, 0)), screen_size);
            const QRect button(stop->mapToGlobal(QPoint(0, 0)), stop->size());
            QVERIFY(stop->isVisible());
            QVERIFY2(on_screen.contains(button),
                     qPrintable(QStringLiteral("the stop is %1, the screen %2")
                                    .arg(rect_text(button), rect_text(on_screen))));
            // Its words fit inside its border, whatever the language.
            const QSize text = QFontMetrics(stop->font()).size(Qt::TextShowMnemonic, stop->text());
            QVERIFY2(text.width() + 12 <= stop->width() && text.height() + 12 <= stop->height(),
                     qPrintable(QStringLiteral("“%1” needs %2x%3 in a %4x%5 button")
                                    .arg(stop->text())
                                    .arg(text.width())
                                    .arg(text.height())
                                    .arg(stop->width())
                                    .arg(stop->height())));
            if (stop_size) {
                QCOMPARE(stop->size(), *stop_size);  // the same at every width
            }
            stop_size = stop->size();
            talus::ui::test::save_screenshot(
                window, QStringLiteral("run-long-texts-%1-%2").arg(screen_size.width()).arg(language));
        }
        window.run_service().emergency_stop();
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
    }

    void reachable_means_what_validation_allows_for_this_patient() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("RUN-0009");
        talus::kinematics::RangeOfMotion guarded = fixture.clinic.profile().clinical_range();
        guarded.dorsiflexion.max_deg = 15.0;
        fixture.clinic.store()->add_assessment(patient.id, guarded, "guarded");
        fixture.clinic.notify_assessments_changed();
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.view()->set_commanded(Eigen::Vector3d(0.0, 20.0, 0.0));
        const QString verdict = screen.view()->verdict();
        QVERIFY2(!screen.view()->verdict_good(), qPrintable(verdict));
        QVERIFY2(verdict.startsWith(QStringLiteral("Not allowed")), qPrintable(verdict));
        QVERIFY2(
            verdict.contains(QStringLiteral("20.0° dorsiflexion is beyond the patient's pain-free range")),
            qPrintable(verdict));
        screen.view()->set_commanded(Eigen::Vector3d(0.0, 12.0, 0.0));
        QVERIFY2(screen.view()->verdict_good(), qPrintable(screen.view()->verdict()));
        QVERIFY(screen.view()->verdict().startsWith(QStringLiteral("Reachable")));
    }

    void a_profile_change_drops_ready_to_start_and_one_no_plan_can_run_under_says_so() {
        ClinicFixture fixture;
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.set_time_scale(kTimeScale);
        QSignalSpy homed(&fixture.runs, &RunService::homed);
        QTest::mouseClick(screen.home_button(), Qt::LeftButton);
        QVERIFY(homed.wait(30'000));
        QVERIFY(screen.state_label()->text().contains(QStringLiteral("Ready to start")));
        QVERIFY(
            fixture.clinic.set_profile(talus::ui::load_profile(talus::ui::kBuiltinPaperProfile)).isEmpty());
        QVERIFY2(!screen.state_label()->text().contains(QStringLiteral("Ready to start")),
                 qPrintable(screen.state_label()->text()));
        QVERIFY2(screen.state_label()->text().contains(QStringLiteral("Start homes the device")),
                 qPrintable(screen.state_label()->text()));
        QVERIFY(!screen.banner()->isHidden());
        QVERIFY2(
            screen.banner()->text().contains(QStringLiteral("No plan can run with the device profile paper")),
            qPrintable(screen.banner()->text()));
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-profile-no-plan-can-run"));
    }

    void homes_the_simulated_device_on_its_own() {
        ClinicFixture fixture;
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.set_time_scale(kTimeScale);
        QSignalSpy homed(&fixture.runs, &RunService::homed);
        QTest::mouseClick(screen.home_button(), Qt::LeftButton);
        QVERIFY(homed.wait(30'000));
        QVERIFY2(screen.state_label()->text().contains(QStringLiteral("Homed")),
                 qPrintable(screen.state_label()->text()));
    }
};

TALUS_UI_SUITE(run, RunScreenTest);
#include "run_screen_test.moc"
