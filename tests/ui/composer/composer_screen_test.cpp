// The composer driven through its widgets: compose a plan, see a violation appear on the timeline and go
// away (by the suggested fix and by undo), reorder/duplicate/remove with undo and redo, start from a
// template, save and reopen as a file and in the database, and stay responsive on a 30-minute plan.
#include "composer/composer_screen.hpp"

#include <algorithm>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListView>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QtTest>

#include "charts/leg_length_chart.hpp"
#include "common/exercise_wording.hpp"
#include "composer/exercise_editor.hpp"
#include "composer/exercise_list_model.hpp"
#include "composer/plan_checker.hpp"
#include "composer/session_timeline.hpp"
#include "support/clinic_fixture.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/violation_stretch.hpp"
#include "talus/sessions/plan_json.hpp"
#include "view3d/playback_bar.hpp"
#include "view3d/pose_playback.hpp"

using talus::ui::ComposerScreen;
using talus::ui::test::ClinicFixture;

namespace {
void settle(ComposerScreen& composer) {
    composer.checker()->wait_until_idle();
    QCoreApplication::processEvents();
}

void click_band(ComposerScreen& composer, int index) {
    QTest::mouseClick(composer.timeline(), Qt::LeftButton, {},
                      composer.timeline()->violation_rect(index).center());
}
}  // namespace

class ComposerScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void composes_a_valid_plan_with_the_widgets() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        QCOMPARE(composer.model()->exercise_count(), 1);
        QCOMPARE(composer.current_row(), 0);
        composer.editor()->to_box()->setValue(15.0);
        composer.editor()->repetitions_box()->setValue(3);
        QCOMPARE(composer.plan().exercises[0].to_deg, 15.0);
        QCOMPARE(composer.plan().exercises[0].repetitions, 3);
        settle(composer);
        QVERIFY2(composer.plan_is_valid(), qPrintable(composer.validation_status()->text()));
        QCOMPARE(composer.timeline()->violation_count(), 0);
        QVERIFY(composer.timeline()->duration_s() > 0.0);
        QVERIFY(composer.length_chart()->commanded_point_count() > 0);
        QCOMPARE(composer.playback()->duration_s(), composer.timeline()->duration_s());
        QVERIFY(composer.use_for_run_button()->isEnabled());
        QTest::mouseClick(composer.use_for_run_button(), Qt::LeftButton);
        QVERIFY(fixture.clinic.run_plan().has_value());
        QCOMPARE(fixture.clinic.run_plan()->exercises.size(), std::size_t{1});
    }

    void a_violation_appears_says_why_and_goes_away() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        settle(composer);
        QVERIFY(composer.plan_is_valid());

        // 70 degrees of dorsiflexion is beyond the clinical range and the stroke.
        composer.editor()->to_box()->setValue(70.0);
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        QVERIFY(composer.timeline()->violation_count() > 0);
        QVERIFY(!composer.use_for_run_button()->isEnabled());

        // A click on the red band says which limit, by how much, and what to change.
        const QRect band = composer.timeline()->violation_rect(0);
        QVERIFY(band.isValid());
        QTest::mouseClick(composer.timeline(), Qt::LeftButton, {}, band.center());
        QCOMPARE(composer.timeline()->selected_violation(), 0);
        const QString details = composer.violation_details()->text();
        QVERIFY2(details.contains(QStringLiteral("Beyond the limit by")), qPrintable(details));
        QVERIFY2(details.contains(QStringLiteral("Suggested fix")), qPrintable(details));
        // In the console's words, not the sessions library's: the fix names the form's own field.
        QVERIFY2(details.contains(QStringLiteral("Set “To” of exercise 1 from 70°")), qPrintable(details));
        QVERIFY2(!details.contains(QStringLiteral("to_deg")), qPrintable(details));
        talus::ui::test::save_screenshot(composer, QStringLiteral("composer-violation"));

        // Undo takes the edit back, and the plan is valid again.
        QTest::mouseClick(composer.undo_button(), Qt::LeftButton);
        settle(composer);
        QCOMPARE(composer.plan().exercises[0].to_deg, 10.0);
        QVERIFY(composer.plan_is_valid());
        QCOMPARE(composer.timeline()->violation_count(), 0);

        // Redo brings it back; the suggested fixes, applied one after the other, clear it.
        QTest::mouseClick(composer.redo_button(), Qt::LeftButton);
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        for (int attempt = 0; attempt < 6 && !composer.plan_is_valid(); ++attempt) {
            QVERIFY(!composer.apply_fix_button()->isEnabled());  // until a violation is chosen
            click_band(composer, 0);
            QVERIFY2(composer.apply_fix_button()->isEnabled(),
                     qPrintable(composer.violation_details()->text()));
            QTest::mouseClick(composer.apply_fix_button(), Qt::LeftButton);
            settle(composer);
        }
        QVERIFY2(composer.plan_is_valid(), qPrintable(composer.validation_status()->text()));
        QVERIFY(composer.plan().exercises[0].to_deg < 70.0);
        talus::ui::test::save_screenshot(composer, QStringLiteral("composer-valid"));
    }

    void a_check_keeps_the_exercise_being_edited_and_a_click_goes_to_a_violation() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        composer.editor()->to_box()->setValue(70.0);  // exercise 1 breaks the limits
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        QCOMPARE(composer.current_row(),
                 1);  // the check found exercise 1 invalid, and left the new one chosen
        composer.editor()->movement_box()->setCurrentIndex(1);  // eversion / inversion
        settle(composer);
        QVERIFY(composer.plan().exercises[1].movement == talus::sessions::Movement::kEversion);
        QVERIFY(composer.plan().exercises[0].movement == talus::sessions::Movement::kDorsiflexion);
        QCOMPARE(composer.current_row(), 1);
        QCOMPARE(composer.timeline()->selected_violation(), -1);

        // Only a click on a violation goes there.
        click_band(composer, 0);
        QCOMPARE(composer.timeline()->selected_violation(), 0);
        QCOMPARE(composer.current_row(), 0);
    }

    void a_stretch_that_breaks_several_limits_is_one_band_with_every_cause() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        composer.editor()->to_box()->setValue(70.0);  // beyond the clinical range, a joint and the stroke
        settle(composer);
        const auto& report = composer.checker()->latest()->report;
        QVERIFY(!report.valid());
        QVERIFY2(composer.timeline()->violation_count() < static_cast<int>(report.violations.size()),
                 qPrintable(QStringLiteral("%1 bands for %2 violations")
                                .arg(composer.timeline()->violation_count())
                                .arg(report.violations.size())));
        QVERIFY(composer.timeline()->violation_count() >= 2);  // the repetitions go too far, each once

        // Chosen by keys: the timeline takes the focus, and the arrows go from band to band.
        composer.timeline()->setFocus();
        QTest::keyClick(composer.timeline(), Qt::Key_Right);
        QCOMPARE(composer.timeline()->selected_violation(), 0);
        const QString details = composer.violation_details()->text();
        QVERIFY2(details.contains(QStringLiteral("broken at once")), qPrintable(details));
        QVERIFY2(details.contains(talus::ui::limit_label(talus::sessions::Limit::kClinicalRange)),
                 qPrintable(details));
        int causes_named = 0;
        for (const auto& violation : report.violations) {
            causes_named += violation.start_s < composer.timeline()->duration_s() / 5 &&
                            details.contains(talus::ui::limit_label(violation.limit));
        }
        QVERIFY2(causes_named >= 2, qPrintable(details));
        QVERIFY(composer.apply_fix_button()->isEnabled());
        QTest::keyClick(composer.timeline(), Qt::Key_Right);
        QCOMPARE(composer.timeline()->selected_violation(), 1);
        QTest::keyClick(composer.timeline(), Qt::Key_Home);
        QCOMPARE(composer.timeline()->selected_violation(), 0);
        talus::ui::test::save_screenshot(composer, QStringLiteral("composer-stretch-causes"));
    }

    void a_singular_pose_is_said_in_clinical_words_and_its_numbers_are_behind_details() {
        ClinicFixture fixture;
        // The paper's geometry is singular at every pure dorsiflexion pose.
        QCOMPARE(fixture.clinic.set_profile(talus::testing::paper_profile()), QString());
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        settle(composer);
        const auto& report = composer.checker()->latest()->report;
        int singular_band = -1;
        for (const auto& stretch : talus::clinic::violation_stretches(report.violations)) {
            ++singular_band;
            if (std::any_of(stretch.causes.begin(), stretch.causes.end(), [&](std::size_t cause) {
                    return report.violations[cause].limit == talus::sessions::Limit::kConditionNumber;
                })) {
                break;
            }
        }
        QVERIFY(singular_band >= 0 && singular_band < composer.timeline()->violation_count());
        click_band(composer, singular_band);
        const QString clinical = composer.violation_details()->text();
        QVERIFY2(clinical.contains(QStringLiteral("lose control of its movement")), qPrintable(clinical));
        QVERIFY2(!clinical.contains(QStringLiteral("Condition number")) &&
                     !clinical.contains(QStringLiteral("e+")),
                 qPrintable(clinical));

        // The Details link shows the checker's numbers, and hides them again.
        QVERIFY(clinical.contains(QStringLiteral("href=\"details\"")));
        QMetaObject::invokeMethod(composer.violation_details(), "linkActivated",
                                  Q_ARG(QString, QStringLiteral("details")));
        const QString engineering = composer.violation_details()->text();
        QVERIFY2(engineering.contains(QStringLiteral("Condition number of the orientation Jacobian")),
                 qPrintable(engineering));
        QMetaObject::invokeMethod(composer.violation_details(), "linkActivated",
                                  Q_ARG(QString, QStringLiteral("details")));
        QVERIFY(!composer.violation_details()->text().contains(QStringLiteral("Condition number")));
    }

    void asks_before_discarding_edits_and_saves_one_entry_per_name() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("SV-0001");
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.show();
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan *"));
        QCOMPARE(composer.save_to_database(), QString());
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan"));  // saved: no marker
        composer.editor()->repetitions_box()->setValue(3);
        QTest::mouseClick(composer.save_for_patient_button(), Qt::LeftButton);
        QCOMPARE(fixture.clinic.store()->plans(patient.id).size(), std::size_t{1});  // replaced, not added
        QCOMPARE(composer.stored_plans_box()->count(), 1);
        QCOMPARE(talus::sessions::parse_plan(fixture.clinic.store()->plans(patient.id)[0].plan_json)
                     .exercises[0]
                     .repetitions,
                 3);

        // Edits are not dropped without asking: Cancel keeps them.
        composer.editor()->repetitions_box()->setValue(4);
        int asked = 0;
        talus::ui::test::answer_next_question(QMessageBox::Cancel, asked);
        QTest::mouseClick(composer.new_empty_plan_button(), Qt::LeftButton);
        QCOMPARE(asked, 1);
        QCOMPARE(composer.plan().exercises.size(), std::size_t{1});
        QCOMPARE(composer.plan().exercises[0].repetitions, 4);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan *"));

        // Discard drops them; the plan just opened from the database carries no marker.
        talus::ui::test::answer_next_question(QMessageBox::Discard, asked);
        QTest::mouseClick(composer.open_stored_button(), Qt::LeftButton);
        QCOMPARE(asked, 2);
        QCOMPARE(composer.plan().exercises[0].repetitions, 3);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan"));

        // Save keeps them (for the patient: the plan has no file), then the new empty plan has no preview.
        composer.editor()->repetitions_box()->setValue(6);
        talus::ui::test::answer_next_question(QMessageBox::Save, asked);
        QTest::mouseClick(composer.start_from_template_button(), Qt::LeftButton);
        QCOMPARE(asked, 3);
        QCOMPARE(talus::sessions::parse_plan(fixture.clinic.store()->plans(patient.id)[0].plan_json)
                     .exercises[0]
                     .repetitions,
                 6);
        QVERIFY(composer.plan().name != "New plan");  // the template's
        settle(composer);
        QVERIFY(!composer.playback()->empty());
        QVERIFY(composer.playback_bar()->play_button()->isEnabled());
        talus::ui::test::answer_next_question(QMessageBox::Discard, asked);
        QTest::mouseClick(composer.new_empty_plan_button(), Qt::LeftButton);
        QCOMPARE(asked, 4);
        settle(composer);
        QCOMPARE(composer.model()->exercise_count(), 0);
        QVERIFY(composer.playback()->empty());
        QVERIFY(!composer.playback_bar()->play_button()->isEnabled());
        QCOMPARE(composer.timeline()->duration_s(), 0.0);
    }

    void save_file_adds_the_plan_extension_and_an_opened_file_is_unchanged() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        QCOMPARE(composer.save_plan_file(fixture.path(QStringLiteral("week 1"))), QString());
        const QString saved = fixture.path(QStringLiteral("week 1.json"));
        QVERIFY(QFile::exists(saved));
        QVERIFY(!QFile::exists(fixture.path(QStringLiteral("week 1"))));
        QCOMPARE(composer.title()->toolTip(), saved);
        QVERIFY2(composer.validation_status()->text().contains(saved),
                 qPrintable(composer.validation_status()->text()));
        QCOMPARE(composer.save_plan_file(saved), QString());  // already named so: kept as it is
        QVERIFY(!QFile::exists(saved + QStringLiteral(".json")));

        fixture.document.start_empty(QStringLiteral("blank"));
        QCOMPARE(composer.open_plan_file(saved), QString());
        QCOMPARE(composer.model()->exercise_count(), 1);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan"));
    }

    void reorders_duplicates_and_removes_with_undo_and_redo() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        composer.editor()->to_box()->setValue(11.0);
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        composer.editor()->movement_box()->setCurrentIndex(1);  // eversion / inversion
        composer.editor()->to_box()->setValue(8.0);
        QTest::mouseClick(composer.duplicate_button(), Qt::LeftButton);
        QCOMPARE(composer.model()->exercise_count(), 3);
        QCOMPARE(composer.current_row(), 2);
        QVERIFY(composer.plan().exercises[2].movement == talus::sessions::Movement::kEversion);

        composer.select_row(0);
        QTest::mouseClick(composer.down_button(), Qt::LeftButton);
        QCOMPARE(composer.current_row(), 1);
        QCOMPARE(composer.plan().exercises[1].to_deg, 11.0);
        QVERIFY(composer.plan().exercises[0].movement == talus::sessions::Movement::kEversion);
        QTest::mouseClick(composer.undo_button(), Qt::LeftButton);
        QCOMPARE(composer.plan().exercises[0].to_deg, 11.0);
        QCOMPARE(composer.model()->data(composer.model()->index(0)).toString().left(3),
                 QStringLiteral("1. "));
        QTest::mouseClick(composer.redo_button(), Qt::LeftButton);
        QCOMPARE(composer.plan().exercises[1].to_deg, 11.0);

        composer.select_row(1);
        QTest::mouseClick(composer.remove_button(), Qt::LeftButton);
        QCOMPARE(composer.model()->exercise_count(), 2);
        QCOMPARE(composer.exercise_list()->model()->rowCount(), 2);
        QVERIFY(composer.undo_button()->toolTip().contains(QStringLiteral("Remove exercise 2")));
        QTest::mouseClick(composer.undo_button(), Qt::LeftButton);
        QCOMPARE(composer.model()->exercise_count(), 3);
        QCOMPARE(composer.exercise_list()->model()->rowCount(), 3);
        QCOMPARE(composer.plan().exercises[1].to_deg, 11.0);

        // Every step can be taken back to the empty plan, and then there is nothing left to undo.
        while (composer.undo_button()->isEnabled()) {
            QTest::mouseClick(composer.undo_button(), Qt::LeftButton);
        }
        QCOMPARE(composer.model()->exercise_count(), 0);
        QVERIFY(!fixture.document.can_undo());
        QVERIFY(composer.redo_button()->isEnabled());
    }

    void the_title_marks_a_plan_changed_since_it_was_saved_and_a_bad_file_is_a_message() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan"));
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan *"));
        const QString file = fixture.path(QStringLiteral("plan.json"));
        QCOMPARE(composer.save_plan_file(file), QString());
        QCOMPARE(composer.title()->text(), QStringLiteral("New plan"));
        QCOMPARE(composer.title()->toolTip(), file);
        QVERIFY2(composer.validation_status()->text().contains(file),
                 qPrintable(composer.validation_status()->text()));

        // A malformed file is refused with the reason (the document's words), and the plan on screen stays.
        const std::string saved = talus::sessions::plan_to_json(composer.plan());
        const QString broken = fixture.path(QStringLiteral("broken.json"));
        QFile out(broken);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(
            R"({"format": "talus-plan", "version": 1, "name": "x", "exercises": [{"movement": "twist"}]})");
        out.close();
        const QString problem = composer.open_plan_file(broken);
        QVERIFY2(problem.contains(QStringLiteral("exercises[0]")), qPrintable(problem));
        QCOMPARE(talus::sessions::plan_to_json(composer.plan()), saved);
        QCOMPARE(composer.model()->exercise_count(), 1);
    }

    void keeps_plans_in_the_database_per_patient() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        QTest::mouseClick(composer.add_button(), Qt::LeftButton);
        QVERIFY(!composer.save_to_database().isEmpty());  // no patient chosen yet
        const auto patient = fixture.add_patient("DB-0001");
        QCOMPARE(composer.save_to_database(), QString());
        const auto stored = fixture.clinic.store()->plans(patient.id);
        QCOMPARE(stored.size(), std::size_t{1});
        QTest::mouseClick(composer.remove_button(), Qt::LeftButton);
        QCOMPARE(composer.model()->exercise_count(), 0);
        QCOMPARE(composer.open_stored_plan(stored.front().id), QString());
        QCOMPARE(composer.model()->exercise_count(), 1);
        QCOMPARE(composer.plan().patient_code.value_or(""), std::string("DB-0001"));
    }

    void starts_from_a_shipped_template() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        QVERIFY2(!composer.template_files().isEmpty(), "no protocol template compiled in");
        for (int index = 0; index < composer.template_files().size(); ++index) {
            QCOMPARE(composer.start_from_template(index), QString());
            QVERIFY(composer.model()->exercise_count() > 0);
            settle(composer);
            QVERIFY2(composer.checker()->latest() && composer.checker()->latest()->expanded(),
                     qPrintable(composer.validation_status()->text()));
        }
        QTest::mouseClick(composer.undo_button(),
                          Qt::LeftButton);  // starting from a template is undoable too
        QVERIFY(composer.model()->exercise_count() > 0);
    }

    void a_30_minute_plan_is_checked_without_freezing_the_window() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        talus::sessions::SessionPlan plan =
            talus::testing::gentle_plan(500);  // 500 x 3.75 s: over 30 minutes
        fixture.document.replace_plan(plan, QStringLiteral("30 minutes"));
        composer.select_row(0);
        settle(composer);
        QVERIFY(composer.timeline()->duration_s() >= 1800.0);
        // An edit does not wait for its check: when it returns, the check of the edited plan is still
        // running on the worker thread and the result on screen is the one from before the edit. (How long
        // each side takes is bench/ui/talus_composer_bench's to measure, not a test's.)
        const std::uint64_t before = composer.checker()->newest_generation();
        composer.editor()->to_box()->setValue(6.0);
        QVERIFY(composer.checker()->newest_generation() > before);
        QVERIFY(composer.checker()->busy());
        QVERIFY(composer.checker()->latest()->generation < composer.checker()->newest_generation());
        settle(composer);
        QCOMPARE(composer.checker()->latest()->generation, composer.checker()->newest_generation());
        QVERIFY(composer.plan_is_valid());
        QVERIFY(composer.length_chart()->commanded_point_count() <= 2000);
    }
};

TALUS_UI_SUITE(composer, ComposerScreenTest);
#include "composer_screen_test.moc"
