// What the safety limiter checks between consecutive setpoints, the validator checks between consecutive
// samples: a move one sample long has zero analytic speed at both ends, so only the step from one sample
// to the next shows that the legs would jump. And a profile without a speed limit is no reason to skip it.
#include <string>

#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

std::string plan_text(const std::string& exercises, const std::string& plan_fields = "") {
    return R"({"format": "talus-plan", "version": 1, "name": "p", )" + plan_fields +
           (plan_fields.empty() ? "" : ", ") + R"("exercises": [)" + exercises + "]}";
}

kinematics::DeviceProfile default_profile() {
    return testing::default_profile();
}

std::vector<const Violation*> speed_violations(const ValidationReport& report) {
    std::vector<const Violation*> found;
    for (const Violation& violation : report.violations) {
        if (violation.limit == Limit::kActuatorSpeed) {
            found.push_back(&violation);
        }
    }
    return found;
}

TEST(StepSpeedValidation, AOneTickKeyframeMoveIsAnActuatorSpeedViolation) {
    // Minimum jerk over one tick has zero analytic speed at both samples; the limiter sees 20 degrees in
    // 10 ms.
    const SessionPlan plan = parse_plan(plan_text(R"({"movement": "keyframes", "keyframes": [{"time_s": 0},
                                                        {"theta_deg": 20, "time_s": 0.01}]})"));
    const ValidationReport report = validate_plan(plan, default_profile(), kinematics::FootSide::kRight);
    const auto speed = speed_violations(report);
    ASSERT_FALSE(speed.empty()) << validation_report_to_json(report);
    EXPECT_GT(speed.front()->value, 1.0);  // metres per second from one sample to the next
    EXPECT_EQ(speed.front()->exercise_index, 0);
    EXPECT_EQ(speed.front()->repetition, 0);
    EXPECT_EQ(speed.front()->unit, "m/s");
    EXPECT_TRUE(speed.front()->between_samples);
    EXPECT_NE(speed.front()->message.find("from one sample to the next"), std::string::npos)
        << speed.front()->message;
    ASSERT_TRUE(speed.front()->suggestion);
    EXPECT_EQ(field_path(speed.front()->suggestion->field), "exercises[0].keyframes[1].time_s");
    EXPECT_GT(speed.front()->suggestion->suggested, 0.01);
    // Applied, the suggestion leaves a move whose peak (not only its mean) is within the limit.
    SessionPlan stretched = plan;
    stretched.exercises[0].keyframes[1].time_s = speed.front()->suggestion->suggested;
    const ValidationReport after = validate_plan(stretched, default_profile(), kinematics::FootSide::kRight);
    EXPECT_TRUE(after.valid()) << validation_report_to_json(after);
}

TEST(StepSpeedValidation, ATinyKeyframeIntervalIsAnActuatorSpeedViolation) {
    const SessionPlan plan = parse_plan(plan_text(R"({"movement": "keyframes", "keyframes": [{"time_s": 0},
                                                        {"theta_deg": 20, "time_s": 1e-300}]})"));
    EXPECT_FALSE(
        speed_violations(validate_plan(plan, default_profile(), kinematics::FootSide::kRight)).empty());
}

TEST(StepSpeedValidation, AFastShortMoveWithinTheSpeedRangeIsAnActuatorSpeedViolation) {
    // 120 deg/s over half a degree is one sample long: the legs jump from one sample to the next.
    const SessionPlan plan = parse_plan(
        plan_text(R"({"movement": "dorsiflexion", "from_deg": 0, "to_deg": 0.5, "speed_deg_s": 120})"));
    const ValidationReport report = validate_plan(plan, default_profile(), kinematics::FootSide::kRight);
    const auto speed = speed_violations(report);
    ASSERT_FALSE(speed.empty()) << validation_report_to_json(report);
    ASSERT_TRUE(speed.front()->suggestion);
    EXPECT_EQ(field_path(speed.front()->suggestion->field), "exercises[0].speed_deg_s");
}

TEST(StepSpeedValidation, ThePlansOwnGlidesAreCheckedBetweenSamplesToo) {
    // A tiny first move at the highest transition speed: the glide to it is one sample long, so its
    // analytic speed is zero at both samples.
    const SessionPlan plan = parse_plan(
        plan_text(R"({"movement": "dorsiflexion", "from_deg": 0.5, "to_deg": 2, "speed_deg_s": 1})",
                  R"("transition_speed_deg_s": 120)"));
    const ValidationReport report = validate_plan(plan, default_profile(), kinematics::FootSide::kRight);
    const auto speed = speed_violations(report);
    ASSERT_FALSE(speed.empty()) << validation_report_to_json(report);
    EXPECT_EQ(speed.front()->phase, SamplePhase::kGlide);
    ASSERT_TRUE(speed.front()->suggestion);
    EXPECT_EQ(field_path(speed.front()->suggestion->field), "transition_speed_deg_s");
}

TEST(StepSpeedValidation, AProfileWithoutASpeedLimitCannotValidateAPlan) {
    kinematics::DeviceProfile profile = default_profile();
    profile.max_actuator_speed_m_s.reset();
    const SessionPlan plan = testing::single_exercise_plan(Movement::kDorsiflexion, 0, 10, 10);
    try {
        validate_plan(plan, profile, kinematics::FootSide::kRight);
        ADD_FAILURE() << "validated against a profile without a speed limit";
    } catch (const std::exception& error) {
        EXPECT_NE(std::string(error.what()).find("max_actuator_speed_m_s"), std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace talus::sessions
