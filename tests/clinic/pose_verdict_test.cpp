// A previewed pose is judged as validation judges a sample: the mechanism, the singularity margin, the
// clinical range and the patient's pain-free range, the tighter of the two binding.
#include "talus/clinic/pose_verdict.hpp"

#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/rotation.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::clinic {
namespace {

// Dorsiflexion is +theta for either foot.
constexpr kinematics::FootSide kRight = kinematics::FootSide::kRight;

PoseLimits within(const kinematics::RangeOfMotion& clinical_range) {
    PoseLimits limits;
    limits.clinical_range = clinical_range;
    return limits;
}

kinematics::Angles dorsiflexed(double theta_deg) {
    return kinematics::angles_from_degrees(0.0, theta_deg, 0.0);
}

TEST(PoseVerdict, NeutralOnTheDefaultDeviceIsAllowed) {
    const kinematics::DeviceProfile profile = testing::default_profile();
    const PoseVerdict verdict = judge_pose(kinematics::make_mechanism(profile),
                                           within(profile.clinical_range()), kRight, dorsiflexed(0.0));
    EXPECT_TRUE(verdict.allowed());
    EXPECT_TRUE(verdict.ranges.empty());
    EXPECT_FALSE(verdict.condition_number);
}

TEST(PoseVerdict, DorsiflexionBeyondThePatientsPainFreeRangeIsNotAllowedThoughReachable) {
    const kinematics::DeviceProfile profile = testing::default_profile();
    PoseLimits limits = within(profile.clinical_range());
    limits.pain_free = profile.clinical_range();
    limits.pain_free->dorsiflexion.max_deg = 15.0;
    const PoseVerdict verdict =
        judge_pose(kinematics::make_mechanism(profile), limits, kRight, dorsiflexed(20.0));
    EXPECT_TRUE(verdict.reachable());
    EXPECT_FALSE(verdict.allowed());
    ASSERT_EQ(verdict.ranges.size(), 1u);
    EXPECT_EQ(verdict.ranges[0].axis, kinematics::kTheta);
    EXPECT_TRUE(verdict.ranges[0].pain_free);
    EXPECT_DOUBLE_EQ(verdict.ranges[0].range.max_deg, 15.0);
    EXPECT_NEAR(verdict.ranges[0].value_deg, 20.0, 1e-9);
    // On the bound itself it is inside, as validation has it.
    EXPECT_TRUE(judge_pose(kinematics::make_mechanism(profile), limits, kRight, dorsiflexed(15.0)).allowed());
}

TEST(PoseVerdict, BeyondTheClinicalRangeIsNamedAsTheClinicalRange) {
    const kinematics::DeviceProfile profile = testing::default_profile();
    PoseLimits limits = within(profile.clinical_range());
    limits.pain_free = profile.clinical_range();  // no tighter
    const PoseVerdict verdict = judge_pose(kinematics::make_mechanism(profile), limits, kRight,
                                           dorsiflexed(profile.clinical_range().dorsiflexion.min_deg - 2.0));
    ASSERT_EQ(verdict.ranges.size(), 1u);
    EXPECT_FALSE(verdict.ranges[0].pain_free);
}

TEST(PoseVerdict, ThePapersGeometryAtNeutralIsTooCloseToASingularPose) {
    const kinematics::DeviceProfile paper =
        kinematics::parse_device_profile(resources::paper_device_profile_json());
    const PoseVerdict verdict = judge_pose(kinematics::make_mechanism(paper), within(paper.clinical_range()),
                                           kRight, dorsiflexed(0.0));
    EXPECT_TRUE(verdict.reachable());  // the legs get there; validation refuses it all the same
    ASSERT_TRUE(verdict.condition_number);
    EXPECT_GT(*verdict.condition_number, verdict.condition_bound);
    EXPECT_FALSE(verdict.allowed());
}

TEST(PoseVerdict, NoPlanCanRunUnderThePapersGeometryForEveryPlanStartsAtNeutral) {
    const kinematics::DeviceProfile paper =
        kinematics::parse_device_profile(resources::paper_device_profile_json());
    EXPECT_FALSE(judge_neutral(kinematics::make_mechanism(paper), within(paper.clinical_range())).allowed());
    const kinematics::DeviceProfile profile = testing::default_profile();
    EXPECT_TRUE(
        judge_neutral(kinematics::make_mechanism(profile), within(profile.clinical_range())).allowed());
}

}  // namespace
}  // namespace talus::clinic
