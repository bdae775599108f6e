// Validation: each limit triggered by a plan built to break it, named with exercise, repetition, time,
// value and bound, with a suggestion that, applied, removes the violation.
#include "talus/sessions/plan_validation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/joint_angles.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/session_leg_force.hpp"
#include "talus/sessions/apply_suggestion.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

using testing::single_exercise_plan;
using testing::well_conditioned_profile;

/// A profile whose clinical range is wide, so that only the limit a test targets can be met first.
kinematics::DeviceProfile wide_range_profile() {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.rom = kinematics::RangeOfMotion{{-80, 80}, {-80, 80}, {-80, 80}};
    return profile;
}

std::vector<const Violation*> of_limit(const ValidationReport& report, Limit limit) {
    std::vector<const Violation*> found;
    for (const Violation& violation : report.violations) {
        if (violation.limit == limit) {
            found.push_back(&violation);
        }
    }
    return found;
}

bool has_limit(const ValidationReport& report, Limit limit) {
    return !of_limit(report, limit).empty();
}

/// Applies a suggestion as the composer does.
void apply(SessionPlan& plan, const Suggestion& suggestion) {
    plan = apply_suggestion(plan, suggestion);
}

TEST(PlanValidation, AComfortablePlanIsValid) {
    const SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -10, 15, 10, 3);
    const ValidationReport report =
        validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight);
    EXPECT_TRUE(report.valid()) << validation_report_to_json(report);
    EXPECT_GT(report.samples_checked, 100u);
}

TEST(PlanValidation, StrokeLimitsAreNamedPerLegWithAReachableSuggestion) {
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -5, 60, 10);
    const ValidationReport report = validate_plan(plan, wide_range_profile(), kinematics::FootSide::kRight);
    const auto stroke = of_limit(report, Limit::kStrokeMin);
    const auto stroke_max = of_limit(report, Limit::kStrokeMax);
    ASSERT_FALSE(stroke.empty() && stroke_max.empty()) << validation_report_to_json(report);
    const Violation& first = stroke.empty() ? *stroke_max.front() : *stroke.front();
    EXPECT_GE(first.leg, 0);
    EXPECT_EQ(first.exercise_index, 0);
    EXPECT_EQ(first.repetition, 0);
    EXPECT_EQ(first.unit, "m");
    EXPECT_GT(first.end_s, first.start_s);
    EXPECT_NE(first.message.find("leg " + std::to_string(first.leg + 1)), std::string::npos) << first.message;
    ASSERT_TRUE(first.suggestion);
    EXPECT_EQ(field_path(first.suggestion->field), "exercises[0].to_deg");
    EXPECT_LT(first.suggestion->suggested, 60.0);
    EXPECT_GT(first.suggestion->suggested, 10.0);
    apply(plan, *first.suggestion);
    const ValidationReport after = validate_plan(plan, wide_range_profile(), kinematics::FootSide::kRight);
    EXPECT_FALSE(has_limit(after, Limit::kStrokeMin) || has_limit(after, Limit::kStrokeMax))
        << validation_report_to_json(after);
}

/// The largest joint angle (degrees) of any leg at neutral and at 20 degrees dorsiflexion.
std::pair<double, double> joint_angles_deg(bool universal) {
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(well_conditioned_profile());
    auto at = [&](double theta_deg) {
        const kinematics::Pose pose =
            kinematics::device_pose(mechanism, kinematics::angles_from_degrees(0, theta_deg, 0));
        const Eigen::Vector3d angles = universal ? kinematics::universal_joint_angles(mechanism, pose)
                                                 : kinematics::spherical_joint_angles(mechanism, pose);
        return kinematics::degrees(angles.maxCoeff());
    };
    return {at(0.0), at(20.0)};
}

TEST(PlanValidation, JointLimitsWhenTheProfileSetsThem) {
    const SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, 0, 20, 10);
    for (const bool universal : {true, false}) {
        const auto [neutral_deg, tilted_deg] = joint_angles_deg(universal);
        ASSERT_GT(tilted_deg, neutral_deg + 0.5) << "the test needs a joint that bends more at 20 degrees";
        // A limit between the two: neutral is fine, the end of the movement is not.
        const double limit_deg = (neutral_deg + tilted_deg) / 2.0;
        kinematics::DeviceProfile profile = well_conditioned_profile();
        (universal ? profile.universal_joint_max_deg : profile.spherical_joint_max_deg) = limit_deg;
        const Limit limit = universal ? Limit::kUniversalJoint : Limit::kSphericalJoint;
        const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
        ASSERT_TRUE(has_limit(report, limit)) << validation_report_to_json(report);
        const Violation& violation = *of_limit(report, limit).front();
        EXPECT_NEAR(violation.value, tilted_deg, 1e-6);
        EXPECT_NEAR(violation.bound, limit_deg, 1e-9);
        EXPECT_EQ(violation.unit, "deg");
        ASSERT_TRUE(violation.suggestion);
        EXPECT_EQ(field_path(violation.suggestion->field), "exercises[0].to_deg");
        EXPECT_LT(violation.suggestion->suggested, 20.0);
        EXPECT_GT(violation.suggestion->suggested, 0.0);
    }
}

TEST(PlanValidation, ActuatorForceUnderTheSessionsLoadsWithAReachableSuggestion) {
    // A rating between what neutral and 20 degrees of dorsiflexion ask: the end of the movement overloads.
    kinematics::DeviceProfile profile = well_conditioned_profile();
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    const double at_neutral_n =
        kinematics::session_leg_force(mechanism, kinematics::Angles::Zero())->max_abs_leg_force_n;
    const double at_20_n = kinematics::session_leg_force(mechanism, kinematics::angles_from_degrees(0, 20, 0))
                               ->max_abs_leg_force_n;
    ASSERT_GT(at_20_n, at_neutral_n + 5.0) << "the test needs a force that grows towards 20 degrees";
    profile.max_actuator_force_n = (at_neutral_n + at_20_n) / 2.0;
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, 0, 20, 10);
    const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
    const auto force = of_limit(report, Limit::kActuatorForce);
    ASSERT_FALSE(force.empty()) << validation_report_to_json(report);
    EXPECT_NEAR(force.front()->value, at_20_n, 0.5);
    EXPECT_DOUBLE_EQ(force.front()->bound, *profile.max_actuator_force_n);
    EXPECT_EQ(force.front()->unit, "N");
    EXPECT_NE(force.front()->message.find("actuators' rating"), std::string::npos) << force.front()->message;
    ASSERT_TRUE(force.front()->suggestion);
    EXPECT_EQ(field_path(force.front()->suggestion->field), "exercises[0].to_deg");
    apply(plan, *force.front()->suggestion);
    EXPECT_TRUE(validate_plan(plan, profile, kinematics::FootSide::kRight).valid())
        << validation_report_to_json(validate_plan(plan, profile, kinematics::FootSide::kRight));
    // Without a rating nothing is checked; the shipped 300 N rating passes this plan.
    profile.max_actuator_force_n.reset();
    EXPECT_FALSE(has_limit(validate_plan(single_exercise_plan(Movement::kDorsiflexion, 0, 20, 10), profile,
                                         kinematics::FootSide::kRight),
                           Limit::kActuatorForce));
    EXPECT_TRUE(validate_plan(single_exercise_plan(Movement::kDorsiflexion, 0, 20, 10),
                              well_conditioned_profile(), kinematics::FootSide::kRight)
                    .valid());
}

TEST(PlanValidation, ActuatorSpeedSuggestsALowerSpeedThatPasses) {
    kinematics::DeviceProfile slow = well_conditioned_profile();
    slow.max_actuator_speed_m_s = 0.004;
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -10, 15, 20, 2);
    plan.transition_speed_deg_s = 2;
    const ValidationReport report = validate_plan(plan, slow, kinematics::FootSide::kRight);
    const auto speed = of_limit(report, Limit::kActuatorSpeed);
    ASSERT_FALSE(speed.empty()) << validation_report_to_json(report);
    EXPECT_EQ(speed.front()->unit, "m/s");
    EXPECT_GT(speed.front()->value, 0.004);
    ASSERT_TRUE(speed.front()->suggestion);
    EXPECT_EQ(field_path(speed.front()->suggestion->field), "exercises[0].speed_deg_s");
    EXPECT_LT(speed.front()->suggestion->suggested, 20.0);
    apply(plan, *speed.front()->suggestion);
    EXPECT_TRUE(validate_plan(plan, slow, kinematics::FootSide::kRight).valid())
        << validation_report_to_json(validate_plan(plan, slow, kinematics::FootSide::kRight));
}

TEST(PlanValidation, FastGlidesAreBlamedOnTheTransitionSpeed) {
    kinematics::DeviceProfile slow = well_conditioned_profile();
    slow.max_actuator_speed_m_s = 0.004;
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, 10, 15, 2);
    plan.transition_speed_deg_s = 30;
    const ValidationReport report = validate_plan(plan, slow, kinematics::FootSide::kRight);
    const auto speed = of_limit(report, Limit::kActuatorSpeed);
    ASSERT_FALSE(speed.empty());
    EXPECT_EQ(speed.front()->phase, SamplePhase::kGlide);
    ASSERT_TRUE(speed.front()->suggestion);
    EXPECT_EQ(field_path(speed.front()->suggestion->field), "transition_speed_deg_s");
    apply(plan, *speed.front()->suggestion);
    EXPECT_TRUE(validate_plan(plan, slow, kinematics::FootSide::kRight).valid());
}

TEST(PlanValidation, SingularPosesBreakTheConditionBound) {
    // The paper's layout is singular at neutral: abduction is not driven there.
    const SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -10, 15, 10);
    const ValidationReport report =
        validate_plan(plan, testing::paper_profile(), kinematics::FootSide::kRight);
    const auto condition = of_limit(report, Limit::kConditionNumber);
    ASSERT_FALSE(condition.empty());
    EXPECT_GT(condition.front()->value, kDefaultConditionBound);
    EXPECT_DOUBLE_EQ(condition.front()->bound, kDefaultConditionBound);
    EXPECT_DOUBLE_EQ(condition.front()->start_s, 0.0);
    EXPECT_NE(condition.front()->message.find("singular"), std::string::npos);
    // A stricter bound catches the well-conditioned device too; a looser one lets it through.
    ValidationOptions strict;
    strict.condition_bound = 1.5;
    EXPECT_TRUE(
        has_limit(validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight, strict),
                  Limit::kConditionNumber));
    EXPECT_FALSE(has_limit(validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight),
                           Limit::kConditionNumber));
}

TEST(PlanValidation, ClinicalRangeOnePerRepetitionWithTheBoundAsSuggestion) {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.rom = kinematics::RangeOfMotion{{-10, 10}, {-20, 18}, {-10, 20}};
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -10, 22, 10, 3);
    const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
    const auto range = of_limit(report, Limit::kClinicalRange);
    ASSERT_EQ(range.size(), 3u) << validation_report_to_json(report);
    for (int repetition = 0; repetition < 3; ++repetition) {
        EXPECT_EQ(range[repetition]->repetition, repetition);
        EXPECT_EQ(range[repetition]->axis, kinematics::kTheta);
        EXPECT_NEAR(range[repetition]->value, 22.0, 1e-9);
        EXPECT_DOUBLE_EQ(range[repetition]->bound, 18.0);
    }
    ASSERT_TRUE(range.front()->suggestion);
    EXPECT_EQ(field_path(range.front()->suggestion->field), "exercises[0].to_deg");
    EXPECT_DOUBLE_EQ(range.front()->suggestion->suggested, 18.0);
    apply(plan, *range.front()->suggestion);
    EXPECT_TRUE(validate_plan(plan, profile, kinematics::FootSide::kRight).valid());
}

TEST(PlanValidation, PatientRangeNarrowsTheClinicalRange) {
    SessionPlan plan = single_exercise_plan(Movement::kEversion, -8, 15, 8);
    ValidationOptions options;
    options.patient_range = kinematics::RangeOfMotion{{-10, 10}, {-20, 30}, {-3, 25}};
    const ValidationReport report =
        validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight, options);
    const auto patient = of_limit(report, Limit::kPatientRange);
    ASSERT_FALSE(patient.empty()) << validation_report_to_json(report);
    for (const Violation* violation : patient) {
        EXPECT_DOUBLE_EQ(violation->bound, -3.0);
        EXPECT_NEAR(violation->value, -8.0, 1e-3);  // the worst sample of each run of samples
    }
    EXPECT_NE(patient.front()->message.find("pain-free"), std::string::npos);
    ASSERT_TRUE(patient.front()->suggestion);
    EXPECT_EQ(field_path(patient.front()->suggestion->field), "exercises[0].from_deg");
    EXPECT_DOUBLE_EQ(patient.front()->suggestion->suggested, -3.0);
    // The patient's 25 is wider than the device's 20: the clinical range stays binding there.
    EXPECT_FALSE(has_limit(report, Limit::kClinicalRange));
    const kinematics::RangeOfMotion allowed = allowed_range(well_conditioned_profile(), options);
    EXPECT_DOUBLE_EQ(allowed.eversion.min_deg, -3.0);
    EXPECT_DOUBLE_EQ(allowed.eversion.max_deg, 20.0);
    apply(plan, *patient.front()->suggestion);
    EXPECT_TRUE(
        validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight, options).valid());
}

TEST(PlanValidation, CircumductionAndKeyframeRangeSuggestionsNameTheirFields) {
    SessionPlan plan;
    plan.name = "c";
    plan.exercises = {
        {.movement = Movement::kCircumduction,
         .dorsiflexion_range = {-10, 12},
         .eversion_range = {-4, 24},
         .speed_deg_s = 8},
        {.movement = Movement::kKeyframes, .keyframes = {{0, 0, 0, 0}, {0, 5, 23, 4}, {0, 0, 0, 8}}}};
    const ValidationReport report =
        validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight);
    const auto range = of_limit(report, Limit::kClinicalRange);
    ASSERT_GE(range.size(), 2u) << validation_report_to_json(report);
    std::vector<std::string> fields;
    for (const Violation* violation : range) {
        ASSERT_TRUE(violation->suggestion) << violation->message;
        fields.push_back(field_path(violation->suggestion->field));
    }
    EXPECT_NE(std::find(fields.begin(), fields.end(), "exercises[0].eversion_deg[1]"), fields.end());
    EXPECT_NE(std::find(fields.begin(), fields.end(), "exercises[1].keyframes[1].phi_deg"), fields.end());
}

TEST(PlanValidation, ReportAsJsonNamesEverything) {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.rom = kinematics::RangeOfMotion{{-10, 10}, {-20, 18}, {-10, 20}};
    const ValidationReport report = validate_plan(single_exercise_plan(Movement::kDorsiflexion, 0, 22, 10),
                                                  profile, kinematics::FootSide::kRight);
    const nlohmann::json out = nlohmann::json::parse(validation_report_to_json(report));
    EXPECT_FALSE(out["valid"].get<bool>());
    ASSERT_EQ(out["violations"].size(), 1u);
    const nlohmann::json& violation = out["violations"][0];
    EXPECT_EQ(violation["limit"], "clinical_range");
    EXPECT_EQ(violation["exercise"], 0);
    EXPECT_EQ(violation["repetition"], 0);
    EXPECT_EQ(violation["axis"], "dorsiflexion");
    EXPECT_DOUBLE_EQ(violation["bound"].get<double>(), 18.0);
    EXPECT_EQ(violation["suggestion"]["field"], "exercises[0].to_deg");
    EXPECT_TRUE(violation["message"].get<std::string>().find("exercise 1 (dorsiflexion), repetition 1") == 0)
        << violation["message"];
}

}  // namespace
}  // namespace talus::sessions
