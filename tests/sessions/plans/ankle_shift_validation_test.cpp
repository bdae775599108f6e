// The ankle shift limit: every sample's shift of the ankle's axis (kinematics/ankle_axis_shift.hpp) held to
// the profile's ankle_shift_max_m, at the patient's own ankle height when they have one, with a suggestion
// that removes it.
#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/apply_suggestion.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

using testing::single_exercise_plan;
using testing::well_conditioned_profile;

std::vector<const Violation*> ankle_shifts(const ValidationReport& report) {
    std::vector<const Violation*> found;
    for (const Violation& violation : report.violations) {
        if (violation.limit == Limit::kAnkleShift) {
            found.push_back(&violation);
        }
    }
    return found;
}

TEST(AnkleShiftValidation, ThirtyDegreesOfDorsiflexionBreaksATightBoundWithAFixThatPasses) {
    // 8 cm above the 5 mm plate, 30 degrees carry the axis 44.0 mm: a 3 cm bound is broken from about 20.
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.ankle_shift_max_m = 0.03;
    SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, 0, 30, 10);
    const ValidationReport report = validate_plan(plan, profile, kinematics::FootSide::kRight);
    const auto shifts = ankle_shifts(report);
    ASSERT_FALSE(shifts.empty()) << validation_report_to_json(report);
    const Violation& worst = *shifts.front();
    EXPECT_NEAR(worst.value, 0.0440, 5e-5);
    EXPECT_DOUBLE_EQ(worst.bound, 0.03);
    EXPECT_EQ(worst.unit, "m");
    EXPECT_EQ(worst.exercise_index, 0);
    EXPECT_GT(worst.end_s, worst.start_s);
    EXPECT_NE(worst.message.find("ankle's axis would move 44"), std::string::npos) << worst.message;
    ASSERT_TRUE(worst.suggestion);
    EXPECT_EQ(field_path(worst.suggestion->field), "exercises[0].to_deg");
    // 2 r sin(q / 2) = 3 cm at q = 20.4 degrees: the suggestion stops short of it.
    EXPECT_LT(worst.suggestion->suggested, 20.5);
    EXPECT_GT(worst.suggestion->suggested, 15.0);
    plan = apply_suggestion(plan, *worst.suggestion);
    const ValidationReport fixed = validate_plan(plan, profile, kinematics::FootSide::kRight);
    EXPECT_TRUE(fixed.valid()) << validation_report_to_json(fixed);
}

TEST(AnkleShiftValidation, ThePatientsOwnAnkleHeightReplacesTheProfiles) {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    profile.ankle_shift_max_m = 0.03;
    const SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, 0, 30, 10);
    ValidationOptions low_ankle;
    low_ankle.ankle_axis_height_m = 0.04;  // 4.5 cm above the pivot: 2.3 cm at 30 degrees
    EXPECT_TRUE(ankle_shifts(validate_plan(plan, profile, kinematics::FootSide::kRight, low_ankle)).empty());
    ValidationOptions high_ankle;
    high_ankle.ankle_axis_height_m = 0.12;
    const auto shifts = ankle_shifts(validate_plan(plan, profile, kinematics::FootSide::kRight, high_ankle));
    ASSERT_FALSE(shifts.empty());
    EXPECT_NEAR(shifts.front()->value, 2.0 * 0.125 * std::sin(kinematics::radians(15.0)), 5e-5);
}

TEST(AnkleShiftValidation, WithoutABoundNothingIsCheckedAndTheShippedBoundPassesTheClinicalRange) {
    kinematics::DeviceProfile profile = well_conditioned_profile();
    const SessionPlan plan = single_exercise_plan(Movement::kDorsiflexion, -20, 30, 10);
    ASSERT_EQ(profile.ankle_shift_max_m, 0.06);
    EXPECT_TRUE(validate_plan(plan, profile, kinematics::FootSide::kLeft).valid());
    profile.ankle_shift_max_m = 0.001;
    EXPECT_FALSE(ankle_shifts(validate_plan(plan, profile, kinematics::FootSide::kLeft)).empty());
    profile.ankle_shift_max_m.reset();
    EXPECT_TRUE(ankle_shifts(validate_plan(plan, profile, kinematics::FootSide::kLeft)).empty());
}

}  // namespace
}  // namespace talus::sessions
