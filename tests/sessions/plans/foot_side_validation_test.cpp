// A plan for one foot: mirrored onto the platform, checked against the mechanism there and against the
// clinical ranges in the foot's own angles. The default layout is not mirror-symmetric, so one plan can be
// valid for one foot and not for the other.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/apply_suggestion.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/trajectory.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::sessions {
namespace {

using kinematics::FootSide;
using testing::single_exercise_plan;

/// The default device with a clinical range wide enough that only the mechanism's own limits bind.
kinematics::DeviceProfile wide_range_profile() {
    kinematics::DeviceProfile profile = testing::default_profile();
    profile.rom = kinematics::RangeOfMotion{{-40, 40}, {-40, 40}, {-40, 40}};
    return profile;
}

bool has_limit(const ValidationReport& report, Limit limit) {
    for (const Violation& violation : report.violations) {
        if (violation.limit == limit) {
            return true;
        }
    }
    return false;
}

TEST(FootSideValidation, SamplesHoldThePlatformsAnglesMirroredForTheFoot) {
    const SessionPlan plan = single_exercise_plan(Movement::kEversion, -8, 15, 10);
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    const Trajectory right = expand_plan(plan, mechanism, FootSide::kRight);
    const Trajectory left = expand_plan(plan, mechanism, FootSide::kLeft);
    ASSERT_EQ(right.samples.size(), left.samples.size());
    EXPECT_EQ(right.side, FootSide::kRight);
    EXPECT_EQ(left.side, FootSide::kLeft);
    double max_length_difference_m = 0.0;
    for (std::size_t i = 0; i < right.samples.size(); ++i) {
        const TrajectorySample& r = right.samples[i];
        const TrajectorySample& l = left.samples[i];
        // Eversion is +phi for the right foot and -phi for the left one; both come back to the plan's angle.
        EXPECT_DOUBLE_EQ(l.angles_rad[kinematics::kPhi], -r.angles_rad[kinematics::kPhi]);
        EXPECT_DOUBLE_EQ(l.angular_velocity_rad_s[kinematics::kPhi],
                         -r.angular_velocity_rad_s[kinematics::kPhi]);
        EXPECT_EQ(kinematics::clinical_angles(l.angles_rad, FootSide::kLeft),
                  kinematics::clinical_angles(r.angles_rad, FootSide::kRight));
        max_length_difference_m =
            std::max(max_length_difference_m, (l.lengths_m - r.lengths_m).cwiseAbs().maxCoeff());
    }
    // The legs are solved for the mirrored pose, not reused: the platform's joints are not symmetric.
    EXPECT_GT(max_length_difference_m, 1e-3);
    const double peak_rad = kinematics::radians(15);
    double highest_right_phi = 0.0;
    for (const TrajectorySample& sample : right.samples) {
        highest_right_phi = std::max(highest_right_phi, sample.angles_rad[kinematics::kPhi]);
    }
    EXPECT_NEAR(highest_right_phi, peak_rad, 1e-9);
}

TEST(FootSideValidation, APlanCanBeValidForOneFootAndNotTheOther) {
    // Abduction -15..20 degrees: on the platform the right foot's abduction is -psi, the left's +psi, and
    // the default layout's legs carry more load on one side of psi than on the other.
    const SessionPlan plan = single_exercise_plan(Movement::kAbduction, -15, 20, 10);
    const ValidationReport left = validate_plan(plan, wide_range_profile(), FootSide::kLeft);
    const ValidationReport right = validate_plan(plan, wide_range_profile(), FootSide::kRight);
    EXPECT_TRUE(left.valid()) << validation_report_to_json(left);
    EXPECT_FALSE(right.valid());
    EXPECT_TRUE(has_limit(right, Limit::kActuatorForce)) << validation_report_to_json(right);
    EXPECT_EQ(left.side, FootSide::kLeft);
    EXPECT_EQ(nlohmann::json::parse(validation_report_to_json(right))["side"], "right");
}

TEST(FootSideValidation, TheSuggestedFixIsOneForTheSameFoot) {
    SessionPlan plan = single_exercise_plan(Movement::kAbduction, -15, 20, 10);
    const ValidationReport right = validate_plan(plan, wide_range_profile(), FootSide::kRight);
    ASSERT_FALSE(right.valid());
    for (int round = 0; round < 4 && !validate_plan(plan, wide_range_profile(), FootSide::kRight).valid();
         ++round) {
        const ValidationReport report = validate_plan(plan, wide_range_profile(), FootSide::kRight);
        ASSERT_TRUE(report.violations.front().suggestion) << validation_report_to_json(report);
        plan = apply_suggestion(plan, *report.violations.front().suggestion);
    }
    EXPECT_TRUE(validate_plan(plan, wide_range_profile(), FootSide::kRight).valid())
        << validation_report_to_json(validate_plan(plan, wide_range_profile(), FootSide::kRight));
}

TEST(FootSideValidation, ClinicalAndPainFreeRangesAreTheFootsOwnOnEitherSide) {
    // Eversion to 18 degrees against a pain-free eversion of at most 15: the same breach for both feet, in
    // the foot's angle (18, not the left platform's -18).
    const SessionPlan plan = single_exercise_plan(Movement::kEversion, 0, 18, 10);
    ValidationOptions options;
    options.patient_range = kinematics::RangeOfMotion{{-10, 10}, {-20, 30}, {-10, 15}};
    for (const FootSide side : {FootSide::kLeft, FootSide::kRight}) {
        const ValidationReport report = validate_plan(plan, testing::default_profile(), side, options);
        ASSERT_EQ(report.violations.size(), 1u) << validation_report_to_json(report);
        const Violation& violation = report.violations.front();
        EXPECT_EQ(violation.limit, Limit::kPatientRange);
        EXPECT_EQ(violation.axis, kinematics::kPhi);
        EXPECT_NEAR(violation.value, 18.0, 1e-6);
        EXPECT_NEAR(violation.bound, 15.0, 1e-9);
    }
    // Inversion is the other way on both feet: -8 degrees is inside both ranges for either.
    EXPECT_TRUE(validate_plan(single_exercise_plan(Movement::kEversion, -8, 10, 10),
                              testing::default_profile(), FootSide::kLeft, options)
                    .valid());
}

}  // namespace
}  // namespace talus::sessions
