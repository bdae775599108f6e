// The console by keys alone: a whole session (a patient added, a plan composed and handed to the run, the run
// played on the simulated device, then replayed) with no mouse at all; Help -> Keyboard lists the very table
// the keys come from, and no key means two things on one screen.
#include <map>
#include <set>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

#include "common/key_bindings.hpp"
#include "common/run_table.hpp"
#include "composer/composer_screen.hpp"
#include "composer/exercise_editor.hpp"
#include "composer/plan_checker.hpp"
#include "patients/patient_form.hpp"
#include "patients/patients_screen.hpp"
#include "replay/replay_screen.hpp"
#include "run/pre_session_checklist.hpp"
#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "shell/keyboard_help.hpp"
#include "shell/main_window.hpp"
#include "support/clinic_scratch.hpp"
#include "support/console_settings_in.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"
#include "view3d/pose_playback.hpp"

using talus::ui::KeyAction;
using talus::ui::MainWindow;

using talus::ui::test::settings_in;

namespace {

constexpr int kRunTimeoutMs = 120'000;

/// The key of an action, pressed where the focus is (as a keyboard would).
void press(MainWindow& window, KeyAction action) {
    const QKeyCombination keys = talus::ui::key_binding(action).keys[0];
    QWidget* target = QApplication::focusWidget() != nullptr ? QApplication::focusWidget() : &window;
    QTest::keyClick(target, keys.key(), keys.keyboardModifiers());
}

void press(MainWindow& window, Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QWidget* target = QApplication::focusWidget() != nullptr ? QApplication::focusWidget() : &window;
    QTest::keyClick(target, key, modifiers);
}

/// Tab until `wanted` has the focus; false when a whole round of the screen's controls never reaches it.
bool tab_to(MainWindow& window, const QWidget* wanted) {
    for (int presses = 0; presses < 80; ++presses) {
        if (QApplication::focusWidget() == wanted) {
            return true;
        }
        press(window, Qt::Key_Tab);
    }
    return QApplication::focusWidget() == wanted;
}

}  // namespace

class KeyboardTest : public QObject {
    Q_OBJECT
  private slots:
    void a_whole_session_by_keys_alone() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY(talus::ui::test::show_active(window));
        window.run_screen()->set_time_scale(talus::testing::kTimeScale);  // the test's clock, not a key

        // Patients: a new patient, typed and saved with Enter.
        press(window, KeyAction::kShowPatients);
        QCOMPARE(window.screens()->currentWidget(), window.patients_screen());
        press(window, KeyAction::kNewPatient);
        QCOMPARE(QApplication::focusWidget(), window.patients_screen()->form()->code_edit());
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("KEY-0001"));
        press(window, Qt::Key_Return);
        QVERIFY(window.clinic().patient().has_value());
        QCOMPARE(window.clinic().patient()->code, std::string("KEY-0001"));

        // Composer: an exercise added, one repetition typed, and the plan handed to the run.
        press(window, KeyAction::kShowComposer);
        talus::ui::ComposerScreen* composer = window.composer_screen();
        QCOMPARE(window.screens()->currentWidget(), composer);
        QVERIFY(composer->isAncestorOf(QApplication::focusWidget()));
        press(window, KeyAction::kAddExercise);
        QCOMPARE(composer->plan().exercises.size(), std::size_t{1});
        QVERIFY(tab_to(window, composer->editor()->repetitions_box()));
        press(window, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("1"));
        press(window, Qt::Key_Return);
        QCOMPARE(composer->plan().exercises[0].repetitions, 1);
        composer->checker()->wait_until_idle();
        QCoreApplication::processEvents();
        QVERIFY(composer->plan_is_valid());
        press(window, KeyAction::kUsePlanForRun);
        QVERIFY(window.clinic().run_plan().has_value());

        // Run: started by its key on the simulated device, to the end.
        press(window, KeyAction::kShowRun);
        QCOMPARE(window.screens()->currentWidget(), window.run_screen());
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        // The new patient has no injured side recorded: the foot on the platform is confirmed first, by
        // its label's mnemonic and an arrow key.
        QVERIFY(!window.run_screen()->start_button()->isEnabled());
        press(window, Qt::Key_O, Qt::AltModifier);
        QCOMPARE(QApplication::focusWidget(), window.run_screen()->foot_box());
        press(window, Qt::Key_Down);
        QVERIFY(window.run_screen()->chosen_foot() == talus::kinematics::FootSide::kLeft);
        // The checklist by its mnemonics: strapped, limits confirmed today, the pain before typed in.
        QVERIFY2(!window.run_screen()->start_button()->isEnabled(), "Start waits for the checklist");
        press(window, Qt::Key_D, Qt::AltModifier);
        press(window, Qt::Key_L, Qt::AltModifier);
        press(window, Qt::Key_B, Qt::AltModifier);
        QCOMPARE(QApplication::focusWidget(), window.run_screen()->checklist_panel()->pain_before_box());
        press(window, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("2"));
        // A check box's mnemonic clicks it as the mouse would, a moment later (animateClick).
        QTRY_VERIFY2(window.run_screen()->start_button()->isEnabled(),
                     qPrintable(window.run_screen()->checklist_panel()->reason_label()->text()));
        press(window, KeyAction::kStart);
        QVERIFY2(window.run_service().running(), "Start (its key) did not start the run");
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        QCOMPARE(window.clinic().store()->runs().size(), std::size_t{1});

        // Replay: the run chosen in the list with the arrows, and played.
        press(window, KeyAction::kShowReplay);
        talus::ui::ReplayScreen* replay = window.replay_screen();
        QCOMPARE(window.screens()->currentWidget(), replay);
        QVERIFY(tab_to(window, replay->run_list()));
        press(window, Qt::Key_Home);
        QVERIFY(replay->playback()->duration_s() > 0.0);
        press(window, KeyAction::kPlayPause);
        QVERIFY(replay->playback()->playing());
        press(window, KeyAction::kPlayPause);
        QVERIFY(!replay->playback()->playing());
    }

    void the_run_controls_take_the_focus_and_tab_passes_the_tables() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        talus::ui::RunScreen* run = window.run_screen();
        for (QPushButton* button : {run->home_button(), run->start_button(), run->pause_button(),
                                    run->resume_button(), run->stop_button()}) {
            QVERIFY2((button->focusPolicy() & Qt::TabFocus) != 0, qPrintable(button->text()));
        }
        QVERIFY(!window.patients_screen()->patient_list()->tabKeyNavigation());
        QVERIFY(!window.replay_screen()->run_list()->tabKeyNavigation());
    }

    void no_underlined_letter_repeats_on_a_screen_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Spanish") << QStringLiteral("es");
    }

    void no_underlined_letter_repeats_on_a_screen() {
        QFETCH(QString, language);
        QTemporaryDir dir;
        talus::ui::ConsoleSettings settings = settings_in(dir);
        settings.language = language;
        MainWindow window(settings, talus::testing::default_profile());
        int underlined = 0;
        for (int tab = 0; tab < window.screens()->count(); ++tab) {
            QWidget* screen = window.screens()->widget(tab);
            std::map<QChar, QString> letters;
            for (const QAbstractButton* button : screen->findChildren<QAbstractButton*>()) {
                const QString text = button->text();
                const qsizetype at = text.indexOf(QLatin1Char('&'));
                if (at < 0 || at + 1 >= text.size()) {
                    continue;
                }
                ++underlined;
                const QChar letter = text.at(at + 1).toLower();
                QVERIFY2(!letters.contains(letter),
                         qPrintable(screen->objectName() + QStringLiteral(": ") + letters[letter] +
                                    QStringLiteral(", ") + text));
                letters[letter] = text;
            }
        }
        QVERIFY(underlined >= 25);
    }

    void help_lists_the_key_table_and_no_key_means_two_things_on_a_screen() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        QVERIFY(talus::ui::test::show_active(window));
        press(window, KeyAction::kKeyboardHelp);
        QVERIFY(window.keyboard_help() != nullptr);
        QVERIFY(window.keyboard_help()->isVisible());
        const QAbstractItemModel* listed = window.keyboard_help()->table()->model();
        const auto table = talus::ui::key_bindings();
        QCOMPARE(listed->rowCount(), static_cast<int>(table.size()));
        for (int row = 0; row < listed->rowCount(); ++row) {
            const talus::ui::KeyBinding& binding = table[static_cast<std::size_t>(row)];
            QVERIFY2(!binding.keys.isEmpty(), binding.what);
            QCOMPARE(listed->index(row, 1).data().toString(), talus::ui::keys_text(binding));
            QCOMPARE(listed->index(row, 2).data().toString(), talus::ui::what_text(binding));
        }
        // A screen's keys and the keys of every screen: each means one thing wherever it works.
        std::map<std::string, std::set<QString>> keys_per_screen;
        std::set<QString> everywhere;
        for (const talus::ui::KeyBinding& binding : table) {
            const QString keys = binding.keys.toString(QKeySequence::PortableText);
            if (std::string(binding.screen) == "Every screen") {
                QVERIFY2(everywhere.insert(keys).second, qPrintable(keys));
                continue;
            }
            // A row for several screens counts on each of them.
            for (const QString& screen : QString::fromLatin1(binding.screen).split(QStringLiteral(", "))) {
                QVERIFY2(keys_per_screen[screen.toStdString()].insert(keys).second,
                         qPrintable(screen + QStringLiteral(": ") + keys));
            }
        }
        for (const auto& [screen, keys] : keys_per_screen) {
            for (const QString& key : keys) {
                QVERIFY2(!everywhere.contains(key),
                         qPrintable(QString::fromStdString(screen) + QStringLiteral(": ") + key));
            }
        }
    }
};

TALUS_UI_SUITE(shell, KeyboardTest);
#include "keyboard_test.moc"
