// Jogging through the run service on the simulated device, and the range measured with it: each direction
// jogged slowly and marked where the patient says stop becomes the patient's assessment, source device; after
// an emergency stop (acknowledged) a jog brings the foot back from where it stopped, with no homing move; and
// what a jog step may do (jog_step_check), what marks make (range_measurement).
#include <QElapsedTimer>
#include <gtest/gtest.h>

#include "support/checklists.hpp"
#include "support/clinic_scratch.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/clinic/jog_step_check.hpp"
#include "talus/clinic/range_measurement.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::clinic {
namespace {

using sessions::RunOutcome;

class JogServiceTest : public ::testing::Test {
  protected:
    testing::ScratchClinic clinic;
    RunService runs;
    std::optional<RunEnding> ending;

    JogServiceTest() {
        QObject::connect(&runs, &RunService::finished, [this](const RunEnding& ended) { ending = ended; });
    }

    JogRequest jog_request() const {
        JogRequest request;
        request.patient = clinic.patient();
        request.device = testing::simulated_device();
        request.side = kinematics::FootSide::kRight;
        request.home_when_needed = true;  // a fresh simulator is not homed; the foot is not on it here
        return request;
    }
    void start_jog(const JogRequest& request) {
        const std::optional<RunRefusal> refused = runs.start_jog(clinic.store(), request);
        ASSERT_FALSE(refused) << refused->message.toStdString();
        ASSERT_TRUE(testing::wait_until([this] { return runs.state() == device::StreamerState::kJogging; }));
    }
    /// The foot's measured angle on `axis`, degrees.
    double measured_deg(int axis) const {
        const MeasuredPose pose = runs.measured_pose();
        return pose.angles_rad ? kinematics::degrees(kinematics::clinical_angles(
                                     *pose.angles_rad, kinematics::FootSide::kRight)[axis])
                               : 0.0;
    }
    /// Holds `direction` (said again every 50 ms, as the console does) until the measured angle on its axis
    /// passes `target_deg`.
    void jog_until(JogDirection direction, double target_deg) {
        const int axis = jog_axis(direction);
        const int sign = jog_sign(direction);
        ASSERT_TRUE(testing::wait_until(
            [&] {
                EXPECT_TRUE(runs.jog(direction));
                return runs.measured_pose().fresh() && sign * (measured_deg(axis) - target_deg) > 0.0;
            },
            60'000));
        runs.end_jog_move();
    }
    void end_jog() {
        runs.stop();
        ASSERT_TRUE(testing::wait_until([this] { return ending.has_value(); }));
    }
};

TEST_F(JogServiceTest, ARangeMarkedWhileJoggingIsThePatientsAssessmentFromTheDevice) {
    kinematics::RangeOfMotion typed_in = kinematics::paper_clinical_range();
    typed_in.eversion = {-6.0, 12.0};
    clinic.store().add_assessment(clinic.patient().id, typed_in, "goniometer");
    start_jog(jog_request());
    jog_until(JogDirection::kDorsiflexion, 3.0);
    EXPECT_TRUE(runs.mark_range(JogDirection::kDorsiflexion).isEmpty());
    const double dorsiflexion_deg = *runs.range_measurement().mark_deg(JogDirection::kDorsiflexion);
    jog_until(JogDirection::kPlantarflexion, -2.0);
    EXPECT_TRUE(runs.mark_range(JogDirection::kPlantarflexion).isEmpty());
    const double plantarflexion_deg = *runs.range_measurement().mark_deg(JogDirection::kPlantarflexion);
    end_jog();
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted) << ending->reason;
    EXPECT_TRUE(ending->jog);

    // The marks are this patient's ankle: never another patient's assessment (a patient chosen since).
    sessions::NewPatient other;
    other.code = "CLIN-0002";
    const sessions::Patient someone_else = clinic.store().add_patient(other);
    QString problem;
    EXPECT_FALSE(runs.save_range_measurement(clinic.store(), someone_else, {}, &problem));
    EXPECT_TRUE(problem.contains(QStringLiteral("CLIN-0001")) &&
                problem.contains(QStringLiteral("CLIN-0002")))
        << problem.toStdString();
    EXPECT_TRUE(clinic.store().assessments(someone_else.id).empty());

    problem.clear();
    const std::optional<sessions::RomAssessment> saved =
        runs.save_range_measurement(clinic.store(), clinic.patient(), "measured with the patient", &problem);
    ASSERT_TRUE(saved) << problem.toStdString();
    EXPECT_EQ(saved->origin.source, sessions::AssessmentSource::kDevice);
    EXPECT_DOUBLE_EQ(*saved->origin.jog_speed_deg_s, 5.0);
    ASSERT_TRUE(saved->origin.jog_run_id);
    EXPECT_EQ(*saved->origin.jog_run_id, ending->run_id);
    EXPECT_GT(dorsiflexion_deg, 3.0);
    EXPECT_LT(plantarflexion_deg, -2.0);
    EXPECT_DOUBLE_EQ(saved->pain_free.dorsiflexion.max_deg, dorsiflexion_deg);
    EXPECT_DOUBLE_EQ(saved->pain_free.dorsiflexion.min_deg, plantarflexion_deg);
    EXPECT_EQ(saved->pain_free.eversion, typed_in.eversion);  // not measured: kept, and said so
    EXPECT_NE(saved->notes.find("kept from the assessment of"), std::string::npos) << saved->notes;
    EXPECT_EQ(clinic.store().latest_assessment(clinic.patient().id)->id, saved->id);
    // The jog is a run of its own kind, logged like any other, and not a session of the progress plots.
    const std::optional<sessions::RunRecord> jog = clinic.store().run(ending->run_id);
    ASSERT_TRUE(jog);
    EXPECT_EQ(jog->kind, sessions::RunKind::kJog);
    EXPECT_GT(jog->sample_count, 10);
    EXPECT_TRUE(clinic.store().achieved_ranges(clinic.patient().id).empty());
}

TEST_F(JogServiceTest, MarksNeedBothDirectionsOfAnAxisAndAFreshMeasurement) {
    EXPECT_FALSE(runs.mark_range(JogDirection::kEversion).isEmpty());  // no jog
    start_jog(jog_request());
    jog_until(JogDirection::kEversion, 1.0);
    EXPECT_TRUE(runs.mark_range(JogDirection::kEversion).isEmpty());
    end_jog();
    QString problem;
    EXPECT_FALSE(runs.save_range_measurement(clinic.store(), clinic.patient(), {}, &problem));
    EXPECT_TRUE(problem.contains(QStringLiteral("inversion"))) << problem.toStdString();
    EXPECT_TRUE(clinic.store().assessments(clinic.patient().id).empty());
}

TEST_F(JogServiceTest, AfterAnAcknowledgedEmergencyStopAJogBringsTheFootBackWithoutHoming) {
    RunRequest run{clinic.patient(),
                   testing::gentle_plan(20),
                   std::nullopt,
                   testing::simulated_device(),
                   kinematics::FootSide::kRight,
                   testing::complete_checklist()};
    ASSERT_FALSE(runs.start(clinic.store(), run));
    ASSERT_TRUE(testing::wait_until([this] {
        const std::optional<device::StreamProgress> progress = runs.progress();
        return progress && progress->state == device::StreamerState::kPlaying && progress->commanded &&
               std::abs(kinematics::degrees(progress->commanded->angles_rad[1])) > 3.0;
    }));
    runs.emergency_stop();
    ASSERT_TRUE(testing::wait_until([this] { return ending.has_value(); }));
    ASSERT_EQ(ending->outcome, RunOutcome::kEmergencyStop);
    const double stopped_deg = measured_deg(1);  // the last report, stale now
    ASSERT_GT(std::abs(stopped_deg), 2.0) << "the run stopped too near neutral to tell";

    JogRequest request = jog_request();
    request.home_when_needed = false;  // the foot is strapped
    const std::optional<RunRefusal> latched = runs.start_jog(clinic.store(), request);
    ASSERT_TRUE(latched);
    EXPECT_EQ(latched->reason, RunRefusal::Reason::kAwaitingAcknowledge);
    runs.acknowledge();
    ending.reset();
    start_jog(request);
    const std::int64_t jog_run = runs.latest_run()->run_id;
    ASSERT_TRUE(testing::wait_until([this] { return runs.measured_pose().fresh(); }));
    EXPECT_NEAR(measured_deg(1), stopped_deg, 0.5);  // it starts where it stopped
    jog_until(stopped_deg > 0 ? JogDirection::kPlantarflexion : JogDirection::kDorsiflexion, 0.0);
    end_jog();
    EXPECT_EQ(ending->outcome, RunOutcome::kCompleted) << ending->reason;
    EXPECT_FALSE(testing::run_homed_the_device(clinic.store(), jog_run));
}

TEST_F(JogServiceTest, RefusesASpeedAboveTheCap) {
    JogRequest request = jog_request();
    request.speed_deg_s = device::kMaxJogAngularSpeed_deg_s + 1.0;
    const std::optional<RunRefusal> refused = runs.start_jog(clinic.store(), request);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, RunRefusal::Reason::kSpeedOutOfRange);
    EXPECT_TRUE(clinic.store().runs(clinic.patient().id).empty());
}

TEST(JogStepCheck, KeepsToTheClinicalRangeButLetsAFootOutsideItComeBack) {
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    PoseLimits limits;
    limits.clinical_range = kinematics::paper_clinical_range();               // dorsiflexion -20..30
    limits.pain_free = kinematics::RangeOfMotion{{-1, 1}, {-1, 1}, {-1, 1}};  // not a jog's bound
    const auto theta = [](double deg) { return kinematics::Angles(0.0, kinematics::radians(deg), 0.0); };
    const auto right = kinematics::FootSide::kRight;
    EXPECT_FALSE(judge_jog_step(mechanism, limits, right, theta(10.0), theta(10.1)));
    const std::optional<JogHold> out = judge_jog_step(mechanism, limits, right, theta(29.95), theta(30.05));
    ASSERT_TRUE(out);
    EXPECT_EQ(out->cause, JogHold::Cause::kClinicalRange);
    EXPECT_EQ(out->axis, 1);
    EXPECT_DOUBLE_EQ(out->bound_deg, 30.0);
    EXPECT_NE(out->english.find("dorsiflexion 30.0"), std::string::npos) << out->english;
    EXPECT_TRUE(jog_hold_words(*out).contains(QStringLiteral("dorsiflexion 30°")));
    // Beyond the range already (a looser profile's stop): back toward it yes, further out no.
    EXPECT_FALSE(judge_jog_step(mechanism, limits, right, theta(33.0), theta(32.9)));
    EXPECT_TRUE(judge_jog_step(mechanism, limits, right, theta(33.0), theta(33.1)));
}

TEST(RangeMeasurementMarks, MakeARangeFromBothDirectionsAndRefuseCrossedOrHalfMarkedAxes) {
    RangeMeasurement marks;
    for (const JogDirection direction : kJogDirections) {
        marks.mark(direction, jog_sign(direction) * 10.0 + jog_axis(direction));
    }
    const MeasuredRange full = marks.range(std::nullopt);
    ASSERT_TRUE(full.range);
    EXPECT_EQ(full.range->dorsiflexion, (kinematics::AngleRange{-9.0, 11.0}));
    EXPECT_EQ(full.range->abduction, (kinematics::AngleRange{-10.0, 10.0}));

    RangeMeasurement crossed;
    for (const JogDirection direction : kJogDirections) {
        crossed.mark(direction, 5.0);
    }
    crossed.mark(JogDirection::kDorsiflexion, -3.0);
    EXPECT_FALSE(crossed.range(std::nullopt).range);
    EXPECT_EQ(crossed.range(std::nullopt).crossed_axes, std::vector<int>{1});

    RangeMeasurement half;
    half.mark(JogDirection::kAbduction, 4.0);
    const MeasuredRange missing = half.range(std::nullopt);
    EXPECT_FALSE(missing.range);
    EXPECT_EQ(missing.missing.size(), 5u);  // adduction, and both directions of the unmarked axes
}

}  // namespace
}  // namespace talus::clinic
