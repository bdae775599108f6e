// The Run screen's jog panel on the simulated device, as the clinician uses it: Jog starts a jog for the
// patient (the foot confirmed above), a held direction button or arrow key turns the foot and letting go
// holds it, Mark (or Ctrl+M) takes the measured angle where the patient says stop for the direction
// being jogged, even after easing back past the stop, Save as assessment records the range as measured on the
// device; a jog held at the end of the clinical range says so in the clinician's words; End jog ends it, and
// no pain after is asked for a jog.
#include "run/jog_panel.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include "run/pain_panel.hpp"
#include "run/run_screen.hpp"
#include "support/clinic_fixture.hpp"
#include "support/ui_test_support.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/angles.hpp"

using talus::clinic::JogDirection;
using talus::clinic::RunEnding;
using talus::clinic::RunService;
using talus::ui::JogPanel;
using talus::ui::RunScreen;

namespace {

constexpr int kTimeoutMs = 60'000;

struct ReadyToJog {
    talus::ui::test::ClinicFixture fixture;
    talus::sessions::Patient patient;
    RunScreen screen;
    QSignalSpy finished;

    explicit ReadyToJog(const std::string& code)
        : patient(fixture.add_patient(code)),
          screen(fixture.clinic, fixture.runs),
          finished(&fixture.runs, &RunService::finished) {
        screen.set_time_scale(4.0);
        screen.resize(1280, 800);
        screen.show();
    }
    JogPanel& panel() { return *screen.jog_panel(); }
    RunService& runs() { return fixture.runs; }

    bool start_jog() {
        panel().home_first_box()->setChecked(true);  // a fresh simulator is not homed; no foot is on it
        QTest::mouseClick(panel().jog_button(), Qt::LeftButton);
        return QTest::qWaitFor([this] { return runs().state() == talus::device::StreamerState::kJogging; },
                               kTimeoutMs) &&
               QTest::qWaitFor([this] { return runs().measured_pose().fresh(); }, kTimeoutMs);
    }
    /// The foot's measured angle on `axis`, degrees (a right foot).
    double measured_deg(int axis) {
        const auto pose = runs().measured_pose();
        return pose.angles_rad ? talus::kinematics::degrees(talus::kinematics::clinical_angles(
                                     *pose.angles_rad, talus::kinematics::FootSide::kRight)[axis])
                               : 0.0;
    }
    bool end_jog() {
        QTest::mouseClick(panel().jog_button(), Qt::LeftButton);
        return !finished.isEmpty() || finished.wait(kTimeoutMs);
    }
};

}  // namespace

class JogPanelTest : public QObject {
    Q_OBJECT
  private slots:
    void a_held_button_and_a_held_key_jog_and_the_marks_become_the_assessment() {
        ReadyToJog jog("JOG-0001");
        talus::kinematics::RangeOfMotion typed_in = talus::kinematics::paper_clinical_range();
        jog.fixture.clinic.store()->add_assessment(jog.patient.id, typed_in, "goniometer");
        QVERIFY(!jog.panel().direction_button(JogDirection::kDorsiflexion)->isEnabled());  // no jog yet
        QVERIFY(jog.start_jog());
        QVERIFY(jog.panel().jog_button()->text().contains(QStringLiteral("End")));
        QVERIFY(!jog.screen.start_button()->isEnabled());

        QPushButton* up = jog.panel().direction_button(JogDirection::kDorsiflexion);
        QVERIFY(up->isEnabled());
        QTest::mousePress(up, Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return jog.measured_deg(1) > 3.0; }, kTimeoutMs));
        QTest::mouseRelease(up, Qt::LeftButton);
        talus::ui::test::save_screenshot(jog.screen, QStringLiteral("run-jog"));
        // Let go: it holds (a few ticks of lag at most).
        QTest::qWait(300);
        const double held_deg = jog.measured_deg(1);
        QTest::qWait(300);
        QVERIFY2(std::abs(jog.measured_deg(1) - held_deg) < 0.2, qPrintable(QString::number(held_deg)));
        QTest::mouseClick(jog.panel().mark_button(), Qt::LeftButton);
        QVERIFY2(jog.panel().mark_label(JogDirection::kDorsiflexion)->text() != QStringLiteral("—"),
                 qPrintable(jog.panel().status_label()->text()));

        // The keyboard alone: Down held toward plantarflexion, Ctrl+M marks it.
        QVERIFY(talus::ui::test::show_active(jog.screen));
        QWidget* focus = QApplication::focusWidget() ? QApplication::focusWidget() : &jog.screen;
        QTest::keyPress(focus, Qt::Key_Down);
        QVERIFY(QTest::qWaitFor([&] { return jog.measured_deg(1) < -4.0; }, kTimeoutMs));
        QTest::keyRelease(focus, Qt::Key_Down);
        // Eased back a little after the patient said stop: the mark is still plantarflexion's.
        QTest::keyPress(focus, Qt::Key_Up);
        QTest::qWait(60);
        QTest::keyRelease(focus, Qt::Key_Up);
        QTest::qWait(200);
        QVERIFY(jog.measured_deg(1) < 0.0);
        QTest::keyClick(focus, Qt::Key_M, Qt::ControlModifier);
        QVERIFY2(jog.panel().mark_label(JogDirection::kPlantarflexion)->text() != QStringLiteral("—"),
                 qPrintable(jog.panel().status_label()->text()));

        QVERIFY(jog.end_jog());
        const RunEnding ending = jog.finished.takeFirst().at(0).value<RunEnding>();
        QVERIFY(ending.jog);
        QVERIFY(!jog.screen.pain_panel()->pain_after_box()->isEnabled());  // no pain after for a jog
        QVERIFY(jog.panel().save_button()->isEnabled());
        QTest::mouseClick(jog.panel().save_button(), Qt::LeftButton);
        QVERIFY2(jog.panel().status_label()->text().contains(QStringLiteral("measured on the device")),
                 qPrintable(jog.panel().status_label()->text()));
        const auto latest = jog.fixture.clinic.store()->latest_assessment(jog.patient.id);
        QVERIFY(latest && latest->origin.source == talus::sessions::AssessmentSource::kDevice);
        QVERIFY(latest->pain_free.dorsiflexion.max_deg > 3.0);
        QVERIFY(latest->pain_free.dorsiflexion.min_deg < -2.0);
        QCOMPARE(latest->pain_free.eversion, typed_in.eversion);
    }

    void a_jog_held_at_the_clinical_range_says_so() {
        ReadyToJog jog("JOG-0002");
        jog.panel().speed_box()->setValue(10.0);
        QVERIFY(jog.start_jog());
        QPushButton* outward = jog.panel().direction_button(JogDirection::kEversion);
        QTest::mousePress(outward, Qt::LeftButton);
        const bool held = QTest::qWaitFor(
            [&] { return jog.panel().status_label()->text().contains(QStringLiteral("clinical range")); },
            kTimeoutMs);
        QTest::mouseRelease(outward, Qt::LeftButton);
        QVERIFY2(held, qPrintable(jog.panel().status_label()->text()));
        QVERIFY2(jog.panel().status_label()->text().contains(QStringLiteral("eversion")),
                 qPrintable(jog.panel().status_label()->text()));
        const double limit_deg = jog.fixture.clinic.profile().clinical_range().eversion.max_deg;
        QVERIFY2(jog.measured_deg(2) <= limit_deg + 0.2, qPrintable(QString::number(jog.measured_deg(2))));
        QVERIFY(jog.end_jog());
    }

    void arrow_keys_do_nothing_without_a_jog() {
        ReadyToJog jog("JOG-0003");
        QVERIFY(talus::ui::test::show_active(jog.screen));
        QWidget* focus = QApplication::focusWidget() ? QApplication::focusWidget() : &jog.screen;
        QTest::keyPress(focus, Qt::Key_Up);
        QTest::keyRelease(focus, Qt::Key_Up);
        QVERIFY(!jog.runs().device_active());
        QVERIFY(jog.finished.isEmpty());
    }
};

TALUS_UI_SUITE(run, JogPanelTest);
#include "jog_panel_test.moc"
