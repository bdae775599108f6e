// The Run screen's pre-session checklist and Pain panel on the simulated device: Start stays off, saying
// what is missing, until the checklist is complete (and while the pain before reaches the patient's stop
// rule); the Pain button holds the run, says where it was pressed in the foot's angles, asks the rating,
// and a rating that reaches the stop rule stops the run; the pain after the run is asked when it ends. The
// use case underneath is tested in tests/clinic/pain_during_run_test.cpp.
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include "run/pain_panel.hpp"
#include "run/pre_session_checklist.hpp"
#include "run/run_screen.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/plans.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"

using talus::clinic::RunEnding;
using talus::clinic::RunService;
using talus::ui::RunScreen;
using talus::ui::test::ClinicFixture;

namespace {

constexpr int kRunTimeoutMs = 120'000;
constexpr double kTimeScale = 4.0;

/// Dorsiflexion held between 10 and 15 degrees, long enough to press Pain while it plays.
talus::sessions::SessionPlan held_dorsiflexion() {
    talus::sessions::SessionPlan plan = talus::testing::gentle_plan(20);
    plan.exercises[0].from_deg = 10.0;
    plan.exercises[0].to_deg = 15.0;
    return plan;
}

bool wait_for_state(const RunService& runs, talus::device::StreamerState state) {
    QElapsedTimer clock;
    clock.start();
    while (clock.elapsed() < kRunTimeoutMs) {
        const auto progress = runs.progress();
        if (runs.state() == state &&
            (state != talus::device::StreamerState::kPlaying || (progress && progress->plan_time_s > 1.0))) {
            return true;
        }
        QTest::qWait(20);
    }
    return false;
}

}  // namespace

class PainAndChecklistTest : public QObject {
    Q_OBJECT
  private slots:
    void start_waits_for_the_checklist_and_says_what_is_missing() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("CHK-0001");
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.resize(1024, 768);
        screen.show();
        talus::ui::PreSessionChecklistPanel* checklist = screen.checklist_panel();
        QVERIFY2(!screen.start_button()->isEnabled(), "Start before any answer");
        const QString reason = checklist->reason_label()->text();
        QVERIFY2(reason.contains(QStringLiteral("the foot is strapped")) &&
                     reason.contains(QStringLiteral("confirmed today")) &&
                     reason.contains(QStringLiteral("the pain before the run is rated")),
                 qPrintable(reason));
        QVERIFY2(!reason.contains(QStringLiteral("foot on the platform")),
                 qPrintable(reason));  // preselected
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-checklist-1024x768"));
        checklist->strapped_box()->setChecked(true);
        checklist->limits_box()->setChecked(true);
        QVERIFY(!screen.start_button()->isEnabled());
        QVERIFY2(checklist->reason_label()->text().contains(QStringLiteral("pain before")),
                 qPrintable(checklist->reason_label()->text()));
        checklist->pain_before_box()->setValue(3);
        QVERIFY2(screen.start_button()->isEnabled(), qPrintable(checklist->reason_label()->text()));
        QCOMPARE(checklist->reason_label()->text(), QStringLiteral("Checklist complete."));

        // A pain before that already reaches the patient's stop rule keeps Start off, saying so.
        fixture.clinic.store()->set_pain_stop_rule(patient.id, 3);
        fixture.clinic.notify_patients_changed();
        QVERIFY(!screen.start_button()->isEnabled());
        QVERIFY2(checklist->reason_label()->text().contains(QStringLiteral("stop rule (3)")),
                 qPrintable(checklist->reason_label()->text()));
        checklist->pain_before_box()->setValue(2);
        QVERIFY(screen.start_button()->isEnabled());
        // No foot confirmed: the checklist names it too.
        screen.foot_box()->setCurrentIndex(0);
        QVERIFY(!screen.start_button()->isEnabled());
        QVERIFY2(checklist->reason_label()->text().contains(
                     QStringLiteral("the foot on the platform is confirmed")),
                 qPrintable(checklist->reason_label()->text()));
    }

    void the_checklist_and_the_plan_set_up_for_one_patient_go_with_a_change_of_patient() {
        ClinicFixture fixture;
        fixture.add_patient("CHK-FIRST");
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);  // "Use this plan"
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.resize(1024, 768);
        screen.show();
        talus::ui::test::answer_checklist(screen);
        QVERIFY(screen.start_button()->isEnabled());

        fixture.add_patient("CHK-SECOND");  // chosen on the Patients screen
        QVERIFY2(!screen.start_button()->isEnabled(), "Start for a patient nobody checked");
        talus::ui::PreSessionChecklistPanel* checklist = screen.checklist_panel();
        QVERIFY(!checklist->strapped_box()->isChecked());
        QVERIFY(!checklist->limits_box()->isChecked());
        QCOMPARE(checklist->pain_before_box()->value(), -1);
        QVERIFY(!fixture.clinic.run_plan());
        // Answered again, it still waits for a plan set up for this patient.
        talus::ui::test::answer_checklist(screen);
        QVERIFY(!screen.start_button()->isEnabled());
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        QVERIFY(screen.start_button()->isEnabled());

        // The pain after a run is that run's patient's: another patient chosen, nothing asks it of them.
        screen.set_time_scale(kTimeScale);
        QSignalSpy finished(&fixture.runs, &RunService::finished);
        QTest::mouseClick(screen.start_button(), Qt::LeftButton);
        QVERIFY(fixture.runs.running());
        fixture.runs.stop();
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        talus::ui::PainPanel* pain = screen.pain_panel();
        QVERIFY(pain->record_after_button()->isEnabled());
        fixture.add_patient("CHK-THIRD");
        QVERIFY(!pain->record_after_button()->isEnabled());
        QVERIFY2(!pain->status_label()->text().contains(QStringLiteral("pain after the run")),
                 qPrintable(pain->status_label()->text()));
    }

    void pain_holds_the_run_and_a_rating_at_the_stop_rule_stops_it() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("PAIN-0001");
        fixture.clinic.store()->set_pain_stop_rule(patient.id, 6);
        fixture.clinic.set_run_plan(held_dorsiflexion(), std::nullopt);
        RunScreen screen(fixture.clinic, fixture.runs);
        screen.set_time_scale(kTimeScale);
        screen.resize(1280, 800);
        screen.show();
        QSignalSpy finished(&fixture.runs, &RunService::finished);
        talus::ui::PainPanel* pain = screen.pain_panel();
        QVERIFY2(pain->rule_label()->text().contains(QStringLiteral("reaches 6/10")),
                 qPrintable(pain->rule_label()->text()));
        QVERIFY(!pain->pain_button()->isEnabled());  // no run yet
        talus::ui::test::answer_checklist(screen, 2);
        QTest::mouseClick(screen.start_button(), Qt::LeftButton);
        QVERIFY(fixture.runs.running());
        // The answers were this run's: the next one asks again.
        QVERIFY(!screen.checklist_panel()->strapped_box()->isChecked());
        QVERIFY(wait_for_state(fixture.runs, talus::device::StreamerState::kPlaying));
        QTRY_VERIFY(pain->pain_button()->isEnabled());

        QTest::mouseClick(pain->pain_button(), Qt::LeftButton);
        QVERIFY2(pain->status_label()->text().contains(QStringLiteral("Pain at abduction")) &&
                     pain->status_label()->text().contains(QStringLiteral("slowing to a hold")),
                 qPrintable(pain->status_label()->text()));
        QVERIFY(wait_for_state(fixture.runs, talus::device::StreamerState::kPaused));
        QVERIFY(pain->record_rating_button()->isEnabled());
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-pain-pressed-1280x800"));
        pain->rating_box()->setValue(6);
        QTest::mouseClick(pain->record_rating_button(), Qt::LeftButton);
        QVERIFY2(pain->status_label()->text().contains(QStringLiteral("reaches the stop rule (6)")),
                 qPrintable(pain->status_label()->text()));
        QVERIFY(finished.wait(kRunTimeoutMs) || !finished.isEmpty());
        const RunEnding ending = finished.takeFirst().at(0).value<RunEnding>();
        QCOMPARE(ending.outcome, talus::sessions::RunOutcome::kStopped);

        // The pain after the run, asked when it ended.
        QVERIFY(pain->record_after_button()->isEnabled());
        QVERIFY2(pain->status_label()->text().contains(QStringLiteral("pain after the run")),
                 qPrintable(pain->status_label()->text()));
        pain->pain_after_box()->setValue(4);
        QTest::mouseClick(pain->record_after_button(), Qt::LeftButton);
        const talus::sessions::PainRatings ratings = fixture.clinic.store()->pain_ratings(ending.run_id);
        QCOMPARE(ratings.before, std::optional<int>(2));
        QCOMPARE(ratings.after, std::optional<int>(4));
        const auto events = fixture.clinic.store()->pain_events(ending.run_id);
        QCOMPARE(events.size(), std::size_t{1});
        QCOMPARE(events[0].rating, std::optional<int>(6));
        QVERIFY2(events[0].commanded_deg.y() > 5.0, "pressed while dorsiflexed");
        talus::ui::test::save_screenshot(screen, QStringLiteral("run-pain-after-1280x800"));
    }
};

TALUS_UI_SUITE(run, PainAndChecklistTest);
#include "pain_and_checklist_test.moc"
