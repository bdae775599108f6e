// What keeps the emergency stop where a hand reaches for it, and working, whatever else goes on during a
// run: the window and the stop do not move after an emergency stop or a fault, no window that waits for an
// answer opens while the device can move, the console does not close under a run (and one that goes all
// the same says so in the run's log), and a space typed into a text field is a space while Esc stops.
#include <memory>

#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "composer/composer_screen.hpp"
#include "patients/patient_form.hpp"
#include "patients/patients_screen.hpp"
#include "run/acknowledge_panel.hpp"
#include "run/fault_banner.hpp"
#include "run/pain_panel.hpp"
#include "run/pre_session_checklist.hpp"
#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "shell/corner_emergency_stop.hpp"
#include "shell/main_window.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/sessions/run_event_code.hpp"

using talus::clinic::RunEnding;
using talus::clinic::RunService;
using talus::sessions::RunOutcome;
using talus::ui::MainWindow;

using talus::ui::test::settings_in;

using talus::ui::test::rect_text;
namespace {

constexpr int kRunTimeoutMs = 120'000;

/// A patient and a long plan handed to the run, the checklist answered: Start is ready.
void prepare_a_long_run(MainWindow& window) {
    talus::ui::test::prepare_a_long_run(window, "SAFE-01");
    talus::ui::test::answer_checklist(*window.run_screen());
}

/// Playing the plan (not only connecting).
bool wait_until_playing(MainWindow& window) {
    if (!window.run_service().running()) {
        return false;
    }
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < kRunTimeoutMs) {
        const auto progress = window.run_service().progress();
        if (window.run_service().state() == talus::device::StreamerState::kPlaying && progress &&
            progress->plan_time_s > 0.5) {
            return true;
        }
        QTest::qWait(20);
    }
    return false;
}

/// Started, and playing the plan.
bool start_a_long_run(MainWindow& window) {
    prepare_a_long_run(window);
    QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
    return wait_until_playing(window);
}

RunEnding wait_for_ending(QSignalSpy& finished) {
    if (finished.isEmpty() && !finished.wait(kRunTimeoutMs)) {
        return {};
    }
    return finished.takeFirst().at(0).value<RunEnding>();
}

QRect on_screen(const QWidget& widget) {
    return {widget.mapToGlobal(QPoint(0, 0)), widget.size()};
}

/// The window has the screen's size, and the stop and the status bar lie where they were, inside it.
void expect_nothing_moved(MainWindow& window, const QSize& screen, const QRect& stop_was, const char* when) {
    QTest::qWait(200);  // the banner and the panel lay out
    QVERIFY2(window.size() == screen,
             qPrintable(QStringLiteral("%1: the window grew to %2x%3 (it needs %4x%5)")
                            .arg(QString::fromLatin1(when))
                            .arg(window.width())
                            .arg(window.height())
                            .arg(window.minimumSizeHint().width())
                            .arg(window.minimumSizeHint().height())));
    const QRect stop = on_screen(*window.run_screen()->emergency_stop_button());
    QVERIFY2(stop == stop_was,
             qPrintable(QStringLiteral("%1: the stop moved from %2 to %3")
                            .arg(QString::fromLatin1(when), rect_text(stop_was), rect_text(stop))));
    const QRect whole = on_screen(window);
    for (const QWidget* part : {static_cast<const QWidget*>(window.statusBar()),
                                static_cast<const QWidget*>(window.run_screen()->state_label()),
                                static_cast<const QWidget*>(window.run_screen()->pain_panel())}) {
        QVERIFY2(whole.contains(on_screen(*part)),
                 qPrintable(QStringLiteral("%1: %2 lies at %3, out of the window %4")
                                .arg(QString::fromLatin1(when),
                                     QString::fromLatin1(part->metaObject()->className()),
                                     rect_text(on_screen(*part)), rect_text(whole))));
    }
}

}  // namespace

class ConsoleSafetyTest : public QObject {
    Q_OBJECT
  private slots:
    void after_an_emergency_stop_or_a_fault_nothing_moves_data() {
        QTest::addColumn<QSize>("screen");
        QTest::newRow("1024x768") << QSize(1024, 768);
        QTest::newRow("1280x800") << QSize(1280, 800);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    void after_an_emergency_stop_or_a_fault_nothing_moves() {
        QFETCH(QSize, screen);
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.screens()->setCurrentWidget(window.run_screen());
        window.resize(screen);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTest::qWait(100);
        QCOMPARE(window.size(), screen);
        const QString size_name = QStringLiteral("%1x%2").arg(screen.width()).arg(screen.height());
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-idle-") + size_name);
        const QRect stop = on_screen(*window.run_screen()->emergency_stop_button());

        QSignalSpy finished(&window.run_service(), &RunService::finished);
        QVERIFY(start_a_long_run(window));
        expect_nothing_moved(window, screen, stop, "during the run");
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-running-") + size_name);
        window.run_service().emergency_stop();
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kEmergencyStop);
        QVERIFY(window.run_screen()->acknowledge_panel()->isVisible());
        QVERIFY(window.run_screen()->banner()->isVisible());
        expect_nothing_moved(window, screen, stop, "after the emergency stop");
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-emergency-stop-") + size_name);

        // A fault: a device that cannot be opened.
        window.run_service().acknowledge();
        window.run_screen()->device_box()->setEditText(QStringLiteral("serial:/dev/does-not-exist"));
        window.run_screen()->set_time_scale(1.0);  // a real device plays in real time
        talus::ui::test::answer_checklist(*window.run_screen());
        QVERIFY2(window.run_screen()->start_button()->isEnabled(),
                 qPrintable(window.run_screen()->checklist_panel()->reason_label()->text()));
        QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
        QVERIFY2(window.run_service().running(), qPrintable(window.run_screen()->banner()->text()));
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kDeviceFault);
        QVERIFY(window.run_screen()->acknowledge_panel()->isVisible());
        expect_nothing_moved(window, screen, stop, "after the fault");
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-fault-") + size_name);
    }

    void no_window_that_waits_for_an_answer_opens_while_the_device_can_move() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY(talus::ui::test::show_active(window));
        QVERIFY(start_a_long_run(window));
        window.show_screen(window.composer_screen());
        // Were one to open, it is closed again, and the test says so.
        bool opened = false;
        QTimer closer;
        closer.setInterval(50);
        connect(&closer, &QTimer::timeout, [&opened] {
            if (QWidget* modal = QApplication::activeModalWidget()) {
                opened = true;
                modal->close();
            }
        });
        closer.start();
        QTest::keyClick(window.composer_screen(), Qt::Key_S, Qt::ControlModifier);  // Save the plan to a file
        QTest::qWait(300);
        QVERIFY2(!opened, "a file dialog opened during the run");
        const QString said = window.composer_screen()->validation_status()->text();
        QVERIFY2(said.contains(QStringLiteral("Not while the device can move")), qPrintable(said));
        QVERIFY(window.run_service().running());
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-no-dialog-during-a-run"));

        // Nothing blocks the stop beside the tabs.
        QSignalSpy finished(&window.run_service(), &RunService::finished);
        QTest::mousePress(window.corner_emergency_stop(), Qt::LeftButton);
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kEmergencyStop);
        QTest::mouseRelease(window.corner_emergency_stop(), Qt::LeftButton);
        closer.stop();
        // Once nothing can move, the file dialog opens as before.
        closer.start();
        QTest::mouseClick(window.composer_screen()->save_file_button(), Qt::LeftButton);
        QTest::qWait(100);
        QVERIFY2(opened, "the file dialog opens when nothing moves");
    }

    void the_window_does_not_close_under_a_run_and_says_why_without_blocking_the_stop() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY(talus::ui::test::show_active(window));
        QVERIFY(start_a_long_run(window));
        QVERIFY(!window.close());
        QVERIFY(window.isVisible());
        QVERIFY(window.run_service().running());
        QMessageBox* said = window.close_refusal();
        QVERIFY(said != nullptr);
        QVERIFY(said->isVisible());
        QVERIFY2(said->text().contains(QStringLiteral("does not close while the device can move")),
                 qPrintable(said->text()));
        QVERIFY(QApplication::activeModalWidget() == nullptr);
        talus::ui::test::save_screenshot(window, QStringLiteral("safety-close-refused"));
        QSignalSpy finished(&window.run_service(), &RunService::finished);
        QTest::mousePress(window.run_screen()->emergency_stop_button(), Qt::LeftButton);
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kEmergencyStop);
        QTest::mouseRelease(window.run_screen()->emergency_stop_button(), Qt::LeftButton);
        QVERIFY(window.close());  // nothing can move now
    }

    void a_console_that_goes_during_a_run_logs_that_it_halted_the_platform_itself() {
        QTemporaryDir dir;
        auto window = std::make_unique<MainWindow>(settings_in(dir), talus::testing::default_profile());
        window->show();
        QVERIFY(start_a_long_run(*window));
        const std::int64_t run_id = window->run_service().latest_run()->run_id;
        window.reset();
        talus::sessions::SessionStore store(dir.filePath(QStringLiteral("talus.sqlite")).toStdString());
        QVERIFY(store.run(run_id)->outcome == RunOutcome::kEmergencyStop);
        bool said = false;
        bool blamed_on_a_person = false;
        for (const auto& stored : store.events(run_id)) {
            said = said || stored.event.code == talus::sessions::event_code::kHaltedAsTheProgramClosed;
            blamed_on_a_person =
                blamed_on_a_person || stored.event.code == talus::sessions::event_code::kEmergencyStopByUser;
        }
        QVERIFY2(said, "the run's log says that the program, not a person, halted the platform");
        QVERIFY2(!blamed_on_a_person, "the run's log says someone pressed a stop nobody pressed");
    }

    void a_space_typed_into_a_field_during_a_run_is_a_space_and_esc_stops() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY(talus::ui::test::show_active(window));
        QVERIFY(start_a_long_run(window));
        window.show_screen(window.patients_screen());
        QPlainTextEdit* notes = window.patients_screen()->form()->notes_edit();
        notes->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(notes));
        QTest::keyClicks(notes, QStringLiteral(". Felt ok"));
        QVERIFY2(window.run_service().running(), "a space in the notes stopped the patient");
        QVERIFY2(notes->toPlainText().endsWith(QStringLiteral(". Felt ok")),
                 qPrintable(notes->toPlainText()));
        QLineEdit* search = window.patients_screen()->search_edit();
        search->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(search));
        QTest::keyClicks(search, QStringLiteral("a b"));
        QVERIFY(window.run_service().running());
        QCOMPARE(search->text(), QStringLiteral("a b"));
        // Esc is never typed: it stops from inside the field.
        QSignalSpy finished(&window.run_service(), &RunService::finished);
        QTest::keyClick(search, Qt::Key_Escape);
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kEmergencyStop);

        // Space with the focus on anything but a text field stops, as before.
        window.run_service().acknowledge();
        talus::ui::test::answer_checklist(*window.run_screen());
        window.show_screen(window.run_screen());
        QTest::mouseClick(window.run_screen()->start_button(), Qt::LeftButton);
        QVERIFY(wait_until_playing(window));
        QTRY_VERIFY(window.run_screen()->pause_button()->isEnabled());
        window.run_screen()->pause_button()->setFocus();
        QTRY_COMPARE(QApplication::focusWidget(), static_cast<QWidget*>(window.run_screen()->pause_button()));
        QTest::keyClick(window.run_screen()->pause_button(), Qt::Key_Space);
        QCOMPARE(wait_for_ending(finished).outcome, RunOutcome::kEmergencyStop);
    }
};

TALUS_UI_SUITE(shell, ConsoleSafetyTest);
#include "console_safety_test.moc"
