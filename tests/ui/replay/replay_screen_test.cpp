// The replay screen on a run logged by the run screen: the runs listed, the run replayed with scrubbing,
// commanded against measured, the patient's ranges over time, and exports to CSV and PDF.
#include "replay/replay_screen.hpp"

#include <QFile>
#include <QLabel>
#include <QLegend>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QtTest>

#include "charts/leg_length_chart.hpp"
#include "charts/outcome_progress_chart.hpp"
#include "charts/range_progress_chart.hpp"
#include "common/run_table.hpp"
#include "replay/run_report.hpp"
#include "replay/run_summary_model.hpp"
#include "run/run_screen.hpp"
#include "support/checklist_answers.hpp"
#include "support/clinic_fixture.hpp"
#include "support/file_modes.hpp"
#include "support/plans.hpp"
#include "support/ui_test_support.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/pose_playback.hpp"

using talus::ui::ReplayScreen;
using talus::ui::test::ClinicFixture;

namespace {

/// The clinic's run plan played on the Run screen, as a clinician starts it; whether it ended in time.
bool run_the_plan_to_its_end(ClinicFixture& fixture) {
    talus::ui::RunScreen run(fixture.clinic, fixture.runs);
    run.set_time_scale(4.0);
    QSignalSpy finished(&fixture.runs, &talus::clinic::RunService::finished);
    talus::ui::test::answer_checklist(run);
    QTest::mouseClick(run.start_button(), Qt::LeftButton);
    return finished.wait(120'000);
}

}  // namespace

class ReplayScreenTest : public QObject {
    Q_OBJECT
  private slots:
    void a_legend_goes_beside_a_plot_too_narrow_for_it_below() {
        talus::ui::LegLengthChart lengths;
        QFont large = lengths.chart()->legend()->font();
        large.setPointSize(16);  // as a large system font would make it: five entries no longer fit below
        lengths.chart()->legend()->setFont(large);
        const std::vector<double> time_s{0.0, 1.0};
        const std::vector<talus::kinematics::LegLengths> measured_m(
            2, talus::kinematics::LegLengths::Constant(0.27));
        lengths.set_measured(time_s, measured_m);  // its fifth entry
        talus::ui::RangeProgressChart progress;    // four long entries ("pain-free plantarflexion", ...)
        for (QChartView* chart : std::initializer_list<QChartView*>{&lengths, &progress}) {
            chart->resize(chart->minimumSizeHint().width(), 300);
            chart->show();
            QVERIFY2(chart->chart()->legend()->alignment() == Qt::AlignRight,
                     qPrintable(QStringLiteral("%1 px wide").arg(chart->width())));  // no entry elided
            chart->resize(2000, 300);
            QCOMPARE(chart->chart()->legend()->alignment(), Qt::AlignBottom);
        }
    }

    void replays_a_logged_run_and_exports_it() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("REP-0001");
        fixture.clinic.store()->add_assessment(patient.id, talus::kinematics::paper_clinical_range(),
                                               "baseline");
        fixture.clinic.notify_assessments_changed();
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(2), std::nullopt);
        ReplayScreen replay(fixture.clinic);
        replay.resize(1280, 800);
        replay.show();
        QCOMPARE(replay.run_list()->runs()->rowCount(), 0);
        QVERIFY(run_the_plan_to_its_end(fixture));
        // The new run is listed at once; choosing it loads it.
        QCOMPARE(replay.run_list()->runs()->rowCount(), 1);
        replay.run_list()->setCurrentIndex(replay.run_list()->runs()->index(0, 0));  // as a click does
        QVERIFY2(replay.replay() != nullptr, qPrintable(replay.status_label()->text()));
        QVERIFY(replay.playback()->duration_s() > 3.0);
        QVERIFY(replay.length_chart()->commanded_point_count() > 0);
        QVERIFY(replay.length_chart()->measured_point_count() > 0);
        QCOMPARE(replay.progress_chart()->assessment_count(), 1);
        QCOMPARE(replay.progress_chart()->run_count(), 1);
        // The events are worded from their codes, not shown as the device layer logged them.
        QStringList events;
        for (int i = 0; i < replay.event_list()->count(); ++i) {
            events << replay.event_list()->item(i)->text();
        }
        const QString listed = events.join(QLatin1Char('\n'));
        QVERIFY2(listed.contains(QStringLiteral("The session is complete.")), qPrintable(listed));
        QVERIFY2(listed.contains(QStringLiteral("Foot on the platform: right foot")), qPrintable(listed));
        QVERIFY2(!listed.contains(QStringLiteral("note  completed")), qPrintable(listed));
        // The run went both ways in dorsiflexion and never into eversion or inversion: no "reached 0°".
        const int shown_axis = replay.progress_chart()->axis();
        replay.progress_chart()->set_axis(talus::kinematics::kTheta);
        QCOMPARE(replay.progress_chart()->reached_point_count(), 2);
        replay.progress_chart()->set_axis(talus::kinematics::kPhi);
        QCOMPARE(replay.progress_chart()->reached_point_count(), 0);
        replay.progress_chart()->set_axis(shown_axis);

        // Scrubbing moves the platform: at the top of the first repetition it is dorsiflexed.
        replay.playback()->seek(0.0);
        const double start_theta = replay.view()->commanded_frame().angles_deg.y();
        double highest_theta = start_theta;
        for (double t = 0.0; t < replay.playback()->duration_s(); t += 0.25) {
            replay.playback()->seek(t);
            highest_theta = std::max(highest_theta, replay.view()->commanded_frame().angles_deg.y());
        }
        QVERIFY2(highest_theta > start_theta + 3.0, qPrintable(QString::number(highest_theta)));
        replay.playback()->seek(replay.playback()->duration_s() / 3.0);
        talus::ui::test::save_screenshot(replay, QStringLiteral("replay"));

        // Exports are health data: owner-only whatever the umask, like the database.
        const talus::testing::UmaskGuard umask(022);
        const QString csv = fixture.path(QStringLiteral("run.csv"));
        QCOMPARE(replay.export_csv(csv), QString());
        QCOMPARE(talus::testing::mode_of(csv.toStdString()), 0600u);
        QFile csv_file(csv);
        QVERIFY(csv_file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv_file.readAll().split('\n');
        QVERIFY(lines.front().startsWith("sequence,t_s"));
        QVERIFY(lines.size() > 100);

        const QString pdf = fixture.path(QStringLiteral("report.pdf"));
        QCOMPARE(replay.export_pdf(pdf), QString());
        QCOMPARE(talus::testing::mode_of(pdf.toStdString()), 0600u);
        QFile pdf_file(pdf);
        QVERIFY(pdf_file.open(QIODevice::ReadOnly));
        QVERIFY(pdf_file.read(5) == "%PDF-");
        QVERIFY(pdf_file.size() > 10'000);

        // Exporting where nothing can be written says so and leaves nothing behind.
        const QString nowhere = fixture.path(QStringLiteral("missing-folder/report.pdf"));
        QVERIFY(!replay.export_pdf(nowhere).isEmpty());
        QVERIFY(!QFile::exists(nowhere));
        QVERIFY(!replay.export_csv(fixture.path(QStringLiteral("missing-folder/run.csv"))).isEmpty());
    }

    void the_session_tab_says_what_was_planned_reached_and_what_hurt() {
        ClinicFixture fixture;
        const auto patient = fixture.add_patient("REP-0002");
        talus::sessions::SessionStore& store = *fixture.clinic.store();
        talus::sessions::AssessmentOrigin measured_on_device;
        measured_on_device.source = talus::sessions::AssessmentSource::kDevice;
        measured_on_device.jog_speed_deg_s = 3.0;
        store.add_assessment(patient.id, talus::kinematics::paper_clinical_range(), "jogged", std::nullopt,
                             measured_on_device);
        store.set_pain_stop_rule(patient.id, 6);
        fixture.clinic.notify_patients_changed();
        fixture.clinic.set_run_plan(talus::testing::gentle_plan(1), std::nullopt);
        QVERIFY(run_the_plan_to_its_end(fixture));
        const std::int64_t run_id = store.runs(patient.id).front().id;
        store.record_pain(patient.id, run_id, {2, 3});
        talus::sessions::NewPainEvent pressed;
        pressed.t_s = 1.5;
        pressed.commanded_deg = talus::kinematics::Angles(0.0, 8.0, 0.0);
        store.rate_pain_event(store.add_pain_event(run_id, pressed).id, 4);
        pressed.t_s = 2.5;
        pressed.measured_deg = talus::kinematics::Angles(0.0, 12.0, 0.0);
        store.rate_pain_event(store.add_pain_event(run_id, pressed).id, 7);  // reaches the stop rule
        fixture.clinic.notify_runs_changed();

        ReplayScreen replay(fixture.clinic);
        replay.resize(1280, 800);
        replay.show();
        QCOMPARE(replay.load_run(run_id), QString());
        const talus::ui::RunSummaryModel& table = *replay.summary_model();
        QCOMPARE(table.rowCount(), 6);
        auto cell = [&table](int row, int column) { return table.index(row, column).data().toString(); };
        // gentle_plan: dorsiflexion from plantarflexion into dorsiflexion; nothing else.
        QCOMPARE(cell(0, talus::ui::RunSummaryModel::kDirection), QStringLiteral("Dorsiflexion"));
        QVERIFY2(cell(0, talus::ui::RunSummaryModel::kPlanned).endsWith(QStringLiteral("°")),
                 qPrintable(cell(0, talus::ui::RunSummaryModel::kPlanned)));
        QVERIFY2(cell(0, talus::ui::RunSummaryModel::kReached).contains(QStringLiteral("measured")),
                 qPrintable(cell(0, talus::ui::RunSummaryModel::kReached)));
        QCOMPARE(cell(0, talus::ui::RunSummaryModel::kPainFree), QStringLiteral("30.0°"));  // the paper's
        QCOMPARE(cell(2, talus::ui::RunSummaryModel::kDirection), QStringLiteral("Eversion"));
        QCOMPARE(cell(2, talus::ui::RunSummaryModel::kPlanned), QStringLiteral("not planned"));
        QCOMPARE(cell(2, talus::ui::RunSummaryModel::kReached), QStringLiteral("not reached"));

        const QString notes = replay.summary_notes()->text();
        QVERIFY2(notes.contains(QStringLiteral("measured on the device")), qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("Pain before the run: 2/10; after it: 3/10.")),
                 qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("rated 4/10.")), qPrintable(notes));
        QVERIFY2(notes.contains(QStringLiteral("12.0° dorsiflexion")) &&
                     notes.contains(QStringLiteral("rated 7/10, which reached the stop rule (6/10)")),
                 qPrintable(notes));

        // Over time: the device-measured assessment marked at both ends, the presses and the pain stop.
        replay.progress_chart()->set_axis(talus::kinematics::kTheta);
        QCOMPARE(replay.progress_chart()->measured_on_device_point_count(), 2);
        QCOMPARE(replay.outcome_chart()->pain_before_points(), 1);
        QCOMPARE(replay.outcome_chart()->pain_press_points(), 1);
        QCOMPARE(replay.outcome_chart()->pain_stop_points(), 1);
        replay.progress_tabs()->setCurrentIndex(1);
        talus::ui::test::save_screenshot(replay, QStringLiteral("replay-pain-and-cait"));
        replay.progress_tabs()->setCurrentIndex(2);
        talus::ui::test::save_screenshot(replay, QStringLiteral("replay-this-session"));

        // The report says the same.
        const auto progress = talus::sessions::patient_progress(store, patient.id);
        const QString html = talus::ui::run_report_html(*replay.replay(), progress);
        for (const QString& words :
             {QStringLiteral("Planned and reached"), QStringLiteral("not planned"), QStringLiteral("30.0°"),
              QStringLiteral("Pain before the run: 2/10; after it: 3/10."),
              QStringLiteral("which reached the stop rule (6/10)"), QStringLiteral("chart://outcomes")}) {
            QVERIFY2(html.contains(words), qPrintable(words));
        }
        QVERIFY(talus::ui::run_report_html(*replay.replay(), std::nullopt)
                    .contains(QStringLiteral("could not be read")));
        QVERIFY(!html.contains(QStringLiteral("Audit trail")));
        const QString anchored = talus::ui::run_report_html(
            *replay.replay(), progress, talus::clinic::AuditAnchor{41, "0123456789abcdef"});
        QVERIFY2(anchored.contains(QStringLiteral("audit verify --anchor 41:0123456789abcdef")),
                 qPrintable(anchored.right(400)));
    }

    void a_run_that_does_not_exist_is_a_message() {
        ClinicFixture fixture;
        ReplayScreen replay(fixture.clinic);
        const QString problem = replay.load_run(4242);
        QVERIFY(!problem.isEmpty());
        QVERIFY(replay.replay() == nullptr);
        QVERIFY(!replay.export_csv(fixture.path(QStringLiteral("x.csv"))).isEmpty());
    }
};

TALUS_UI_SUITE(replay, ReplayScreenTest);
#include "replay_screen_test.moc"
