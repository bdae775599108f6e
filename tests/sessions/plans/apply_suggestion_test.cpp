// A suggestion names its field by what it is (PlanField), and applying it does what its words say: one
// number, or all the numbers the suggestion's scale stands for, and the plan then passes.
#include "talus/sessions/apply_suggestion.hpp"

#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

using testing::well_conditioned_profile;

SessionPlan circle_and_poses() {
    SessionPlan plan;
    plan.name = "circle and poses";
    plan.exercises.push_back({.movement = Movement::kCircumduction,
                              .dorsiflexion_range = {-10, 12},
                              .eversion_range = {-4, 24},
                              .speed_deg_s = 8});
    plan.exercises.push_back(
        {.movement = Movement::kKeyframes, .keyframes = {{0, 0, 0, 0}, {0, 5, 23, 4}, {0, 0, 0, 8}}});
    return plan;
}

/// Applies the first suggestion until the plan passes; the number of rounds it took (-1: it never did).
int rounds_to_valid(SessionPlan& plan, const kinematics::DeviceProfile& profile, int most = 8) {
    for (int round = 0; round <= most; ++round) {
        const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
        if (report.valid()) {
            return round;
        }
        const auto with_fix = std::find_if(report.violations.begin(), report.violations.end(),
                                           [](const Violation& violation) { return violation.suggestion; });
        if (with_fix == report.violations.end()) {
            ADD_FAILURE() << "no suggestion left:\n" << validation_report_to_json(report);
            return -1;
        }
        plan = apply_suggestion(plan, *with_fix->suggestion);
    }
    return -1;
}

TEST(PlanField, NamesEveryNumberASuggestionCanChangeAsThePlanFileDoes) {
    const SessionPlan plan = circle_and_poses();
    EXPECT_EQ(field_path({PlanSetting::kTransitionSpeed}), "transition_speed_deg_s");
    EXPECT_EQ(field_path({PlanSetting::kTo, 1}), "exercises[1].to_deg");
    EXPECT_EQ(field_path({PlanSetting::kEversionRange, 0, 1}), "exercises[0].eversion_deg[1]");
    EXPECT_EQ(field_path({PlanSetting::kKeyframeAngle, 1, 2, kinematics::kTheta}),
              "exercises[1].keyframes[2].theta_deg");
    EXPECT_EQ(field_name({PlanSetting::kKeyframeTime, 1, 1}), "keyframes[1].time_s");
    EXPECT_DOUBLE_EQ(field_value(plan, {PlanSetting::kEversionRange, 0, 1}), 24.0);
    EXPECT_DOUBLE_EQ(field_value(plan, {PlanSetting::kKeyframeAngle, 1, 1, kinematics::kPhi}), 23.0);
    const SessionPlan changed = with_field_value(plan, {PlanSetting::kKeyframeTime, 1, 2}, 9.5);
    EXPECT_DOUBLE_EQ(changed.exercises[1].keyframes[2].time_s, 9.5);
    EXPECT_DOUBLE_EQ(plan.exercises[1].keyframes[2].time_s, 8.0);  // a copy changed, not the plan
}

TEST(PlanField, AFieldThePlanDoesNotHaveIsRefusedByItsPath) {
    const SessionPlan plan = circle_and_poses();
    for (const PlanField& missing :
         {PlanField{PlanSetting::kTo, 2}, PlanField{PlanSetting::kSpeed, -1},
          PlanField{PlanSetting::kKeyframeTime, 1, 3}, PlanField{PlanSetting::kKeyframeAngle, 1, 0, 3},
          PlanField{PlanSetting::kDorsiflexionRange, 0, 2}}) {
        try {
            with_field_value(plan, missing, 1.0);
            ADD_FAILURE() << field_path(missing) << " was accepted";
        } catch (const PlanError& error) {
            EXPECT_EQ(error.path(), field_path(missing));
            EXPECT_NE(std::string(error.what()).find("no such field"), std::string::npos) << error.what();
        }
    }
}

TEST(ApplySuggestion, RangeSuggestionsForCircumductionAndKeyframesMakeThePlanPass) {
    SessionPlan plan = circle_and_poses();
    const int rounds = rounds_to_valid(plan, well_conditioned_profile());
    EXPECT_GE(rounds, 1);
    EXPECT_LE(rounds, 3) << plan_to_json(plan);
}

TEST(ApplySuggestion, ACircleTooLargeForTheMechanismShrinksBothRangesTogether) {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.rom = kinematics::RangeOfMotion{{-80, 80}, {-80, 80}, {-80, 80}};  // only the mechanism limits
    SessionPlan plan;
    plan.name = "wide circle";
    plan.exercises.push_back({.movement = Movement::kCircumduction,
                              .dorsiflexion_range = {-50, 50},
                              .eversion_range = {-50, 50},
                              .speed_deg_s = 5});
    const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
    const auto scaled =
        std::find_if(report.violations.begin(), report.violations.end(),
                     [](const Violation& v) { return v.suggestion && v.suggestion->scale < 1.0; });
    ASSERT_NE(scaled, report.violations.end()) << validation_report_to_json(report);
    const double scale = scaled->suggestion->scale;
    const SessionPlan fixed = apply_suggestion(plan, *scaled->suggestion);
    const Exercise& circle = fixed.exercises[0];
    EXPECT_NEAR(circle.dorsiflexion_range.from_deg, -50 * scale, 0.05);
    EXPECT_NEAR(circle.dorsiflexion_range.to_deg, 50 * scale, 0.05);
    EXPECT_NEAR(circle.eversion_range.from_deg, -50 * scale, 0.05);
    EXPECT_NEAR(circle.eversion_range.to_deg, 50 * scale, 0.05);
    SessionPlan converging = plan;
    EXPECT_GE(rounds_to_valid(converging, profile), 1);
}

TEST(ApplySuggestion, KeyframesTooFastForTheActuatorsAreAllStretched) {
    SessionPlan plan;
    plan.name = "quick poses";
    plan.exercises.push_back(
        {.movement = Movement::kKeyframes, .keyframes = {{0, 0, 0, 0}, {0, 15, 0, 0.3}, {0, -10, 0, 0.6}}});
    const ValidationReport report =
        validate_plan(plan, well_conditioned_profile(), kinematics::FootSide::kRight);
    const auto speed =
        std::find_if(report.violations.begin(), report.violations.end(),
                     [](const Violation& v) { return v.limit == Limit::kActuatorSpeed && v.suggestion; });
    ASSERT_NE(speed, report.violations.end()) << validation_report_to_json(report);
    const Suggestion& stretch = *speed->suggestion;
    ASSERT_EQ(stretch.field.setting, PlanSetting::kKeyframeTime);
    ASSERT_GT(stretch.scale, 1.0);
    const SessionPlan fixed = apply_suggestion(plan, stretch);
    EXPECT_DOUBLE_EQ(fixed.exercises[0].keyframes[2].time_s, stretch.suggested);
    EXPECT_NEAR(fixed.exercises[0].keyframes[1].time_s, 0.3 * stretch.scale, 1e-3);  // not only the last
    SessionPlan converging = plan;
    EXPECT_GE(rounds_to_valid(converging, well_conditioned_profile()), 1);
}

TEST(ApplySuggestion, AResultOutOfAFieldsRangeIsRefused) {
    SessionPlan plan = circle_and_poses();
    Suggestion absurd{.field = {PlanSetting::kSpeed, 0}, .current = 8, .suggested = -3};
    EXPECT_THROW(apply_suggestion(plan, absurd), PlanError);
}

TEST(Limit, NamesReadBothWays) {
    for (const Limit limit : {Limit::kNotFinite, Limit::kStrokeMin, Limit::kStrokeMax, Limit::kUniversalJoint,
                              Limit::kSphericalJoint, Limit::kActuatorSpeed, Limit::kConditionNumber,
                              Limit::kClinicalRange, Limit::kPatientRange}) {
        EXPECT_EQ(limit_from_name(limit_name(limit)), limit) << limit_name(limit);
    }
    EXPECT_EQ(limit_from_name("speed"), std::nullopt);
}

}  // namespace
}  // namespace talus::sessions
