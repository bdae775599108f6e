// The language changes in the open window: Settings switch it, every screen words itself again in the
// language chosen (the expected words are looked up in talus_es.ts, not guessed), and nothing else moves:
// the composer's plan, its undo history, the selection, the patient, the tab, what was typed, and a run
// in progress, which keeps running and keeps its screen live.
#include <QAbstractAxis>
#include <QAbstractButton>
#include <QChart>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QtTest>

#include "charts/leg_length_chart.hpp"
#include "charts/violin_chart.hpp"
#include "common/exercise_wording.hpp"
#include "common/run_table.hpp"
#include "common/run_wording.hpp"
#include "composer/composer_screen.hpp"
#include "composer/exercise_editor.hpp"
#include "composer/exercise_list_model.hpp"
#include "composer/plan_checker.hpp"
#include "composer/session_timeline.hpp"
#include "patients/patients_screen.hpp"
#include "replay/replay_screen.hpp"
#include "run/fault_banner.hpp"
#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "settings/settings_screen.hpp"
#include "shell/main_window.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/console_settings_in.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/sessions/plan_json.hpp"
#include "workspace/workspace_screen.hpp"

using talus::ui::MainWindow;

using talus::ui::test::settings_in;

namespace {

constexpr int kRunTimeoutMs = 120'000;
constexpr double kTimeScale = 4.0;

/// The Spanish of one message, as talus_es.ts has it (context, source); empty when it is not there.
QString spanish(const QString& context, const QString& source) {
    QFile file(QStringLiteral(TALUS_SPANISH_TS));
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    QXmlStreamReader xml(&file);
    QString current_context;
    QString current_source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) {
            continue;
        }
        if (xml.name() == QLatin1String("name")) {
            current_context = xml.readElementText();
        } else if (xml.name() == QLatin1String("source")) {
            current_source = xml.readElementText();
        } else if (xml.name() == QLatin1String("translation") && current_context == context &&
                   current_source == source) {
            return xml.readElementText(QXmlStreamReader::IncludeChildElements);
        }
    }
    return {};
}

/// A message's Spanish, failing the test when talus_es.ts does not have it (so no check passes on "").
#define SPANISH(context, source)                                                         \
    [&] {                                                                                \
        const QString found = spanish(QStringLiteral(context), QStringLiteral(source));  \
        if (found.isEmpty()) {                                                           \
            qWarning("talus_es.ts has no translation of \"%s\" in %s", source, context); \
        }                                                                                \
        return found;                                                                    \
    }()

/// Every English source whose Spanish differs, from talus_es.ts (and the Spanish texts, which may
/// coincide with an English source elsewhere).
struct Messages {
    QSet<QString> english;
    QSet<QString> spanish;
};

Messages shipped_messages() {
    Messages messages;
    QFile file(QStringLiteral(TALUS_SPANISH_TS));
    if (!file.open(QIODevice::ReadOnly)) {
        return messages;
    }
    QXmlStreamReader xml(&file);
    QString source;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QLatin1String("source")) {
            source = xml.readElementText();
        } else if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
            const QString translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            if (!translation.isEmpty() && translation != source && !source.contains(QLatin1Char('%'))) {
                messages.english.insert(source);
                messages.spanish.insert(translation);
            }
        }
    }
    return messages;
}

/// The texts on screen still in English after a switch to Spanish: any shown text that is exactly an
/// English message of the .ts (labels, buttons, group boxes, tabs, suffixes, placeholders, combo items).
QStringList english_left(const QWidget& window) {
    const Messages messages = shipped_messages();
    QStringList left;
    const auto check = [&](const QObject* where, const QString& text) {
        const QString plain = QString(text).remove(QLatin1Char('&')).trimmed();
        if (messages.english.contains(text) && !messages.spanish.contains(text)) {
            left << QStringLiteral("%1: %2").arg(QString::fromLatin1(where->metaObject()->className()), text);
        } else if (plain != text && messages.english.contains(plain) && !messages.spanish.contains(plain)) {
            left << QStringLiteral("%1: %2").arg(QString::fromLatin1(where->metaObject()->className()),
                                                 plain);
        }
    };
    for (const QLabel* label : window.findChildren<QLabel*>()) {
        check(label, label->text());
    }
    for (const QAbstractButton* button : window.findChildren<QAbstractButton*>()) {
        check(button, button->text());
    }
    for (const QGroupBox* group : window.findChildren<QGroupBox*>()) {
        check(group, group->title());
    }
    for (const QSpinBox* box : window.findChildren<QSpinBox*>()) {
        check(box, box->suffix());
        check(box, box->specialValueText());
    }
    for (const QDoubleSpinBox* box : window.findChildren<QDoubleSpinBox*>()) {
        check(box, box->suffix());
    }
    for (const QLineEdit* edit : window.findChildren<QLineEdit*>()) {
        check(edit, edit->placeholderText());
    }
    for (const QComboBox* box : window.findChildren<QComboBox*>()) {
        for (int i = 0; i < box->count(); ++i) {
            check(box, box->itemText(i));
        }
    }
    for (const QTabWidget* tabs : window.findChildren<QTabWidget*>()) {
        for (int i = 0; i < tabs->count(); ++i) {
            check(tabs, tabs->tabText(i));
        }
    }
    for (const QTableWidget* table : window.findChildren<QTableWidget*>()) {
        for (int column = 0; column < table->columnCount(); ++column) {
            if (const QTableWidgetItem* header = table->horizontalHeaderItem(column)) {
                check(table, header->text());
            }
        }
    }
    for (const QWidget* widget : window.findChildren<QWidget*>()) {
        check(widget, widget->toolTip());
    }
    return left;
}

/// Chooses a language on the Settings screen and presses Apply, as a therapist would; then lets Qt deliver
/// the LanguageChange it posts to the windows.
void switch_language(MainWindow& window, const QString& language) {
    talus::ui::SettingsScreen* settings = window.settings_screen();
    settings->language_box()->setCurrentIndex(settings->language_box()->findData(language));
    QTest::mouseClick(settings->apply_button(), Qt::LeftButton);
    QCoreApplication::processEvents();
    QCoreApplication::processEvents();
}

talus::sessions::Patient add_patient(MainWindow& window, const std::string& code) {
    talus::sessions::NewPatient fields;
    fields.code = code;
    fields.injured_side = talus::sessions::Side::kRight;
    fields.name = "Test " + code;
    const talus::sessions::Patient patient = window.clinic().store()->add_patient(fields);
    window.clinic().notify_patients_changed();
    window.clinic().select_patient(patient.id);
    return patient;
}

QString tab_text(const MainWindow& window, QWidget* screen) {
    return window.screens()->tabText(window.screens()->indexOf(screen));
}

QString time_axis_title(talus::ui::LegLengthChart* chart) {
    return chart->chart()->axes(Qt::Horizontal).value(0)->titleText();
}

}  // namespace

class LiveLanguageTest : public QObject {
    Q_OBJECT
  private slots:
    void settings_switch_every_screen_to_spanish_and_back_keeping_the_work() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        QCOMPARE(window.language(), QStringLiteral("en"));
        const talus::sessions::Patient patient = add_patient(window, "LIVE-0001");

        // Work in progress: a plan from a template, one more exercise, one pushed too far (a violation),
        // the second row chosen, a search typed on the Patients screen.
        talus::ui::ComposerScreen* composer = window.composer_screen();
        window.screens()->setCurrentWidget(composer);
        QVERIFY(!composer->template_files().isEmpty());
        QCOMPARE(composer->start_from_template(0), QString());
        QTest::mouseClick(composer->add_button(), Qt::LeftButton);
        composer->editor()->to_box()->setValue(70.0);
        composer->checker()->wait_until_idle();
        QCoreApplication::processEvents();
        QVERIFY(composer->timeline()->violation_count() > 0);
        // The violation chosen as a clinician would (a click on its band), then the first row.
        QTest::mouseClick(composer->timeline(), Qt::LeftButton, {},
                          composer->timeline()->violation_rect(0).center());
        composer->select_row(0);  // not the row of the violation
        window.patients_screen()->search_edit()->setText(QStringLiteral("LIVE"));

        const std::string plan_before = talus::sessions::plan_to_json(composer->plan());
        const int undo_count = window.plan_document().step_count();
        const int undo_index = window.plan_document().step_index();
        const int row = composer->current_row();
        const QString english_movement = talus::ui::movement_label(composer->plan().exercises[0].movement);
        const QString english_violation = composer->timeline()->violation_summary(0);
        const QString english_limit = english_violation.section(QStringLiteral(": "), 0, 0);
        QVERIFY(!english_limit.isEmpty());
        QCOMPARE(tab_text(window, composer), QStringLiteral("Composer"));
        window.screens()->setCurrentWidget(window.settings_screen());
        const int tab = window.screens()->currentIndex();

        switch_language(window, QStringLiteral("es"));
        // Whatever the switch set going (a check of the plan) has had its say before anything is compared.
        composer->checker()->wait_until_idle();
        QCoreApplication::processEvents();

        QCOMPARE(window.language(), QStringLiteral("es"));
        // (a) Every screen speaks Spanish: tab titles, buttons, table headers, charts and their axes.
        QCOMPARE(tab_text(window, window.patients_screen()), SPANISH("talus::ui::MainWindow", "Patients"));
        QCOMPARE(tab_text(window, composer), SPANISH("talus::ui::MainWindow", "Composer"));
        QCOMPARE(tab_text(window, window.replay_screen()),
                 SPANISH("talus::ui::MainWindow", "Replay and progress"));
        QCOMPARE(tab_text(window, window.settings_screen()), SPANISH("talus::ui::MainWindow", "Settings"));
        QCOMPARE(composer->add_button()->text(), SPANISH("talus::ui::ComposerScreen", "&Add"));
        QCOMPARE(composer->use_for_run_button()->text(),
                 SPANISH("talus::ui::ComposerScreen", "Use t&his plan for the run"));
        QCOMPARE(window.run_screen()->start_button()->text(), SPANISH("talus::ui::RunScreen", "&Start"));
        QCOMPARE(window.settings_screen()->apply_button()->text(),
                 SPANISH("talus::ui::SettingsScreen", "&Apply"));
        QCOMPARE(window.patients_screen()->new_patient_button()->text(),
                 SPANISH("talus::ui::PatientsScreen", "&New patient"));
        QCOMPARE(window.patients_screen()->patient_list()->model()->headerData(0, Qt::Horizontal).toString(),
                 SPANISH("talus::ui::PatientTableModel", "Code"));
        QCOMPARE(window.replay_screen()->run_list()->model()->headerData(0, Qt::Horizontal).toString(),
                 SPANISH("talus::ui::RunTableModel", "Started"));
        QCOMPARE(time_axis_title(composer->length_chart()), SPANISH("talus::ui::LegLengthChart", "time (s)"));
        QCOMPARE(time_axis_title(window.run_screen()->live_chart()),
                 SPANISH("talus::ui::LegLengthChart", "time (s)"));
        QCOMPARE(window.workspace_screen()->chart()->chart()->title(),
                 SPANISH("talus::ui::ViolinChart", "Reachable orientations per movement"));
        // Texts worded from state are worded again: the Settings notice, the composer's findings.
        QVERIFY2(window.settings_screen()->message()->text().contains(
                     SPANISH("talus::ui::SettingsScreen", "The language was changed.")),
                 qPrintable(window.settings_screen()->message()->text()));
        const QString spanish_limit = spanish(QStringLiteral("talus::ui"), english_limit);
        QVERIFY2(!spanish_limit.isEmpty(), qPrintable(english_limit));
        QVERIFY2(composer->timeline()->violation_summary(0).startsWith(spanish_limit),
                 qPrintable(composer->timeline()->violation_summary(0)));
        QVERIFY2(composer->violation_details()->text().contains(spanish_limit.toHtmlEscaped()),
                 qPrintable(composer->violation_details()->text()));
        const QString first_row =
            composer->model()->data(composer->model()->index(0), Qt::DisplayRole).toString();
        const QString spanish_movement = spanish(QStringLiteral("talus::ui"), english_movement);
        QVERIFY2(!spanish_movement.isEmpty() && first_row.contains(spanish_movement), qPrintable(first_row));

        window.resize(1280, 800);
        window.screens()->setCurrentWidget(composer);
        QCoreApplication::processEvents();
        talus::ui::test::save_screenshot(window, QStringLiteral("composer-es-after-live-switch"));
        window.screens()->setCurrentIndex(tab);

        // Nothing shown is left in English (a text missing from a retranslate() would be).
        const QStringList left = english_left(window);
        QVERIFY2(left.isEmpty(), qPrintable(left.join(QStringLiteral("; "))));

        // (b) Nothing of the work moved.
        QCOMPARE(talus::sessions::plan_to_json(composer->plan()), plan_before);
        QCOMPARE(window.plan_document().step_count(), undo_count);
        QCOMPARE(window.plan_document().step_index(), undo_index);
        QCOMPARE(composer->current_row(), row);
        QCOMPARE(composer->timeline()->selected_violation(), 0);
        QCOMPARE(window.screens()->currentIndex(), tab);
        QVERIFY(window.clinic().patient().has_value());
        QCOMPARE(window.clinic().patient()->id, patient.id);
        QCOMPARE(window.patients_screen()->search_edit()->text(), QStringLiteral("LIVE"));
        QCOMPARE(window.settings().language, QStringLiteral("es"));

        // (c) And back: English again, the work still as it was.
        switch_language(window, QStringLiteral("en"));
        QCOMPARE(window.language(), QStringLiteral("en"));
        QCOMPARE(tab_text(window, composer), QStringLiteral("Composer"));
        QCOMPARE(tab_text(window, window.patients_screen()), QStringLiteral("Patients"));
        QCOMPARE(composer->add_button()->text(), QStringLiteral("&Add"));
        QCOMPARE(window.run_screen()->start_button()->text(), QStringLiteral("&Start"));
        QCOMPARE(window.patients_screen()->patient_list()->model()->headerData(0, Qt::Horizontal).toString(),
                 QStringLiteral("Code"));
        QCOMPARE(time_axis_title(composer->length_chart()), QStringLiteral("time (s)"));
        QCOMPARE(window.workspace_screen()->chart()->chart()->title(),
                 QStringLiteral("Reachable orientations per movement"));
        QCOMPARE(composer->timeline()->violation_summary(0), english_violation);
        QCOMPARE(talus::sessions::plan_to_json(composer->plan()), plan_before);
        QCOMPARE(window.plan_document().step_count(), undo_count);
        QCOMPARE(composer->current_row(), row);
        QCOMPARE(window.clinic().patient()->id, patient.id);
    }

    void a_change_of_language_during_a_run_leaves_the_run_alone() {
        QTemporaryDir dir;
        MainWindow window(settings_in(dir), talus::testing::default_profile());
        window.show();
        add_patient(window, "LIVE-0002");
        window.clinic().set_run_plan(talus::testing::gentle_plan(6), std::nullopt);
        talus::ui::RunScreen* run = window.run_screen();
        run->set_time_scale(kTimeScale);
        window.screens()->setCurrentWidget(run);
        QSignalSpy finished(&window.run_service(), &talus::clinic::RunService::finished);
        talus::ui::test::answer_checklist(*run);
        QTest::mouseClick(run->start_button(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.run_service().progress() &&
                window.run_service().progress()->state == talus::device::StreamerState::kPlaying &&
                run->live_chart()->commanded_point_count() > 0,
            kRunTimeoutMs);
        const std::int64_t run_id = window.run_service().latest_run()->run_id;
        const double plan_time_before = window.run_service().progress()->plan_time_s;

        switch_language(window, QStringLiteral("es"));

        // The same run goes on, and its screen keeps moving, now in Spanish.
        QVERIFY(window.run_service().running());
        QCOMPARE(window.run_service().latest_run()->run_id, run_id);
        QVERIFY(finished.isEmpty());
        QCOMPARE(run->start_button()->text(), SPANISH("talus::ui::RunScreen", "&Start"));
        const QString time_left =
            SPANISH("talus::ui::RunScreen", "Time left: %1").section(QStringLiteral("%1"), 0, 0);
        QVERIFY(!time_left.isEmpty());
        QTRY_VERIFY_WITH_TIMEOUT(run->time_left_label()->text().startsWith(time_left), 5000);
        const int points = run->live_chart()->commanded_point_count();
        QTRY_VERIFY_WITH_TIMEOUT(window.run_service().progress() &&
                                     window.run_service().progress()->plan_time_s > plan_time_before + 0.5,
                                 kRunTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(run->live_chart()->commanded_point_count() != points, 5000);

        // It ends as it would have: completed, and said so in Spanish; in English again after the switch
        // back.
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        const auto ending = finished.takeFirst().at(0).value<talus::clinic::RunEnding>();
        QVERIFY2(ending.outcome == talus::sessions::RunOutcome::kCompleted,
                 qPrintable(talus::ui::ending_what_happened(ending)));
        QCOMPARE(ending.run_id, run_id);
        QVERIFY2(run->banner()->text().contains(SPANISH("talus::ui", "The session is complete.")),
                 qPrintable(run->banner()->text()));
        QCOMPARE(run->state_label()->text(), SPANISH("talus::ui::RunScreen", "Completed"));
        switch_language(window, QStringLiteral("en"));
        QVERIFY2(run->banner()->text().contains(QStringLiteral("The session is complete.")),
                 qPrintable(run->banner()->text()));
        QCOMPARE(run->state_label()->text(), QStringLiteral("Completed"));
        const auto runs = window.clinic().store()->runs(std::nullopt);
        QCOMPARE(runs.size(), std::size_t{1});
        QVERIFY(runs.front().outcome == talus::sessions::RunOutcome::kCompleted);
    }
};

TALUS_UI_SUITE(shell, LiveLanguageTest);
#include "live_language_test.moc"
