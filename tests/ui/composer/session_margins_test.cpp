// The composer's margins along the session: the hardest-working actuator's force against the rating and the
// ankle axis' shift against the profile's bound, each plotted from the check's own per-sample values (the
// functions validation holds every pose to), with the stretches validation finds over the bound marked, and
// the patient's own ankle height used for both the check and the 3D view.
#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QtTest>

#include "charts/bounded_trace_chart.hpp"
#include "composer/composer_screen.hpp"
#include "composer/exercise_editor.hpp"
#include "composer/plan_checker.hpp"
#include "composer/session_timeline.hpp"
#include "support/clinic_fixture.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"
#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/session_leg_force.hpp"
#include "view3d/platform_view.hpp"

using talus::ui::ComposerScreen;
using talus::ui::test::ClinicFixture;

namespace {

void settle(ComposerScreen& composer) {
    composer.checker()->wait_until_idle();
    QCoreApplication::processEvents();
}

int violations_of(const talus::ui::PlanCheck& check, talus::sessions::Limit limit) {
    return static_cast<int>(
        std::count_if(check.report.violations.begin(), check.report.violations.end(),
                      [limit](const auto& violation) { return violation.limit == limit; }));
}

double peak(const std::vector<double>& values) {
    double largest = 0.0;
    for (const double value : values) {
        largest = std::isfinite(value) ? std::max(largest, value) : largest;
    }
    return largest;
}

/// A plan of one exercise: dorsiflexion from neutral to `to_deg`.
void one_dorsiflexion(ComposerScreen& composer, double to_deg) {
    QTest::mouseClick(composer.add_button(), Qt::LeftButton);
    composer.editor()->to_box()->setValue(to_deg);
    settle(composer);
}

}  // namespace

class SessionMarginsTest : public QObject {
    Q_OBJECT
  private slots:
    void the_force_and_the_ankle_shift_are_plotted_from_the_checks_own_values() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        one_dorsiflexion(composer, 30.0);
        QVERIFY2(composer.plan_is_valid(), qPrintable(composer.validation_status()->text()));
        const auto check = composer.checker()->latest();
        QCOMPARE(check->worst_leg_force_n.size(), check->time_s.size());
        QCOMPARE(check->ankle_shift_m.size(), check->time_s.size());
        // The same function validation holds every pose to, at the pose of every sample.
        const talus::kinematics::Mechanism& mechanism = fixture.clinic.mechanism();
        const auto& poses = check->poses;
        for (std::size_t i = 0; i < check->time_s.size(); i += 97) {
            const talus::kinematics::Angles angles = poses[i].angles_deg * (M_PI / 180.0);
            QCOMPARE(check->worst_leg_force_n[i],
                     talus::kinematics::session_leg_force(mechanism, angles)->max_abs_leg_force_n);
            QCOMPARE(check->ankle_shift_m[i],
                     talus::kinematics::ankle_axis_shift(mechanism, angles, 0.08).shift_norm_m());
        }
        // 30 degrees of dorsiflexion, the ankle 8.5 cm above the pivot: 4.4 cm at the end of the movement.
        QVERIFY(std::abs(peak(check->ankle_shift_m) - 0.0440) < 1e-4);
        QCOMPARE(composer.chart_tabs()->count(), 3);
        QCOMPARE(composer.chart_tabs()->tabText(1), QStringLiteral("Actuator force"));
        QCOMPARE(composer.chart_tabs()->tabText(2), QStringLiteral("Ankle shift"));
        talus::ui::BoundedTraceChart* force = composer.force_chart();
        QVERIFY(force->trace_point_count() > 0);
        QCOMPARE(force->bound(), std::optional<double>(300.0));
        QCOMPARE(force->over_bound_stretch_count(), 0);
        QVERIFY(force->value_axis_max() >= 300.0);
        talus::ui::BoundedTraceChart* shift = composer.ankle_shift_chart();
        QCOMPARE(shift->bound(), std::optional<double>(6.0));  // centimetres on screen
        QCOMPARE(shift->over_bound_stretch_count(), 0);
        composer.chart_tabs()->setCurrentWidget(force);
        talus::ui::test::save_screenshot(composer, QStringLiteral("composer-force-margin"));
    }

    void stretches_over_a_bound_are_the_ones_validation_finds() {
        ClinicFixture fixture;
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.resize(1280, 800);
        composer.show();
        one_dorsiflexion(composer, 30.0);
        const double peak_force_n = peak(composer.checker()->latest()->worst_leg_force_n);
        // A rating under the plan's peak force and a tight ankle bound: both are broken towards 30 degrees.
        talus::kinematics::DeviceProfile tight = talus::testing::default_profile();
        tight.max_actuator_force_n = peak_force_n - 10.0;
        tight.ankle_shift_max_m = 0.03;
        QVERIFY(fixture.clinic.set_profile(tight).isEmpty());
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        const auto check = composer.checker()->latest();
        const int force_violations = violations_of(*check, talus::sessions::Limit::kActuatorForce);
        const int shift_violations = violations_of(*check, talus::sessions::Limit::kAnkleShift);
        QVERIFY(force_violations > 0);
        QVERIFY(shift_violations > 0);
        QCOMPARE(composer.force_chart()->over_bound_stretch_count(), force_violations);
        QCOMPARE(composer.force_chart()->bound(), std::optional<double>(peak_force_n - 10.0));
        QCOMPARE(composer.ankle_shift_chart()->over_bound_stretch_count(), shift_violations);
        QCOMPARE(composer.ankle_shift_chart()->bound(), std::optional<double>(3.0));
        QVERIFY(composer.timeline()->violation_count() > 0);
        // The band of the ankle shift says it in clinical words.
        bool worded = false;
        for (int band = 0; band < composer.timeline()->violation_count(); ++band) {
            worded = worded || composer.timeline()->violation_summary(band).contains(
                                   QStringLiteral("Ankle pulled off its axis"));
        }
        QVERIFY(worded);
        composer.chart_tabs()->setCurrentWidget(composer.ankle_shift_chart());
        talus::ui::test::save_screenshot(composer, QStringLiteral("composer-ankle-shift"));
        // A profile without a rating and without an ankle bound: nothing to draw a bound for.
        tight.max_actuator_force_n.reset();
        tight.ankle_shift_max_m.reset();
        QVERIFY(fixture.clinic.set_profile(tight).isEmpty());
        settle(composer);
        QVERIFY(!composer.force_chart()->bound().has_value());
        QVERIFY(!composer.ankle_shift_chart()->bound().has_value());
        QCOMPARE(composer.force_chart()->over_bound_stretch_count(), 0);
    }

    void the_patients_own_ankle_height_is_checked_and_drawn() {
        ClinicFixture fixture;
        talus::kinematics::DeviceProfile tight = talus::testing::default_profile();
        tight.ankle_shift_max_m = 0.03;
        QVERIFY(fixture.clinic.set_profile(tight).isEmpty());
        ComposerScreen composer(fixture.clinic, fixture.document);
        composer.show();
        one_dorsiflexion(composer, 30.0);
        QVERIFY(violations_of(*composer.checker()->latest(), talus::sessions::Limit::kAnkleShift) > 0);
        QCOMPARE(composer.view()->ankle_axis_height_m(), 0.08);
        // A patient whose ankle sits 3 cm above the plate: 3.5 cm from the pivot, 1.8 cm at 30 degrees.
        talus::sessions::NewPatient low;
        low.code = "LOW-1";
        low.ankle_axis_height_m = 0.03;
        const talus::sessions::Patient patient = fixture.clinic.store()->add_patient(low);
        fixture.clinic.notify_patients_changed();
        fixture.clinic.select_patient(patient.id);
        settle(composer);
        QVERIFY2(composer.plan_is_valid(), qPrintable(composer.validation_status()->text()));
        QCOMPARE(composer.checker()->latest()->ankle_axis_height_m, 0.03);
        QCOMPARE(composer.view()->ankle_axis_height_m(), 0.03);
        QVERIFY(std::abs(peak(composer.checker()->latest()->ankle_shift_m) -
                         2 * 0.035 * std::sin(M_PI / 12)) < 1e-4);
        // The patient edited to a higher ankle: checked again at once.
        talus::sessions::Patient changed = *fixture.clinic.store()->patient(patient.id);
        changed.ankle_axis_height_m = 0.1;
        fixture.clinic.store()->update_patient(changed);
        fixture.clinic.notify_patients_changed();
        settle(composer);
        QVERIFY(!composer.plan_is_valid());
        QCOMPARE(composer.view()->ankle_axis_height_m(), 0.1);
    }
};

TALUS_UI_SUITE(composer, SessionMarginsTest);
#include "session_margins_test.moc"
