// The foot's clinical angles against the platform's: what each sign means physically, in the platform frame
// (x from the toes to the heel, y to the patient's right, z up), for both feet.
#include "talus/kinematics/foot_side.hpp"

#include <random>

#include <gtest/gtest.h>

#include "talus/kinematics/axis_distribution.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

const Eigen::Vector3d kToes{-1.0, 0.0, 0.0};        // from the ankle toward the toes
const Eigen::Vector3d kSoleNormal{0.0, 0.0, -1.0};  // out of the sole, toward the ground
const Eigen::Vector3d kPatientsRight{0.0, 1.0, 0.0};

/// +1 when `direction` points to the foot's lateral side, -1 when to its medial side.
double laterality(const Eigen::Vector3d& direction, FootSide side) {
    const double to_right = direction.dot(kPatientsRight);
    return side == FootSide::kRight ? to_right : -to_right;
}

Eigen::Matrix3d platform_rotation(double abduction_deg, double dorsiflexion_deg, double eversion_deg,
                                  FootSide side) {
    return rotation_matrix(
        platform_angles(angles_from_degrees(abduction_deg, dorsiflexion_deg, eversion_deg), side));
}

class FootSideMeaning : public ::testing::TestWithParam<FootSide> {};

TEST_P(FootSideMeaning, DorsiflexionLiftsTheToes) {
    EXPECT_GT((platform_rotation(0, 10, 0, GetParam()) * kToes).z(), 0.1);
    EXPECT_LT((platform_rotation(0, -10, 0, GetParam()) * kToes).z(), -0.1);
}

TEST_P(FootSideMeaning, EversionTurnsTheSoleOutward) {
    EXPECT_GT(laterality(platform_rotation(0, 0, 10, GetParam()) * kSoleNormal, GetParam()), 0.1);
    EXPECT_LT(laterality(platform_rotation(0, 0, -10, GetParam()) * kSoleNormal, GetParam()), -0.1);
}

TEST_P(FootSideMeaning, AbductionSwingsTheToesOutward) {
    EXPECT_GT(laterality(platform_rotation(10, 0, 0, GetParam()) * kToes, GetParam()), 0.1);
    EXPECT_LT(laterality(platform_rotation(-10, 0, 0, GetParam()) * kToes, GetParam()), -0.1);
}

TEST_P(FootSideMeaning, TheMappingIsItsOwnInverse) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> angle(-1.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const Angles clinical(angle(random), angle(random), angle(random));
        EXPECT_EQ(clinical_angles(platform_angles(clinical, GetParam()), GetParam()), clinical);
    }
}

INSTANTIATE_TEST_SUITE_P(BothFeet, FootSideMeaning, ::testing::Values(FootSide::kLeft, FootSide::kRight),
                         [](const auto& info) { return std::string(kFootSideNames.name(info.param)); });

TEST(FootSide, TheFeetAreMirrorImagesThroughTheFootsLongAxis) {
    // Reflecting through the x-z plane (y -> -y) turns one foot's platform rotation into the other's.
    const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();
    for (const Eigen::Vector3d& clinical : {Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, 0, 15),
                                            Eigen::Vector3d(-7, 20, 12), Eigen::Vector3d(4, -15, -9)}) {
        const Eigen::Matrix3d right =
            platform_rotation(clinical.x(), clinical.y(), clinical.z(), FootSide::kRight);
        const Eigen::Matrix3d left =
            platform_rotation(clinical.x(), clinical.y(), clinical.z(), FootSide::kLeft);
        EXPECT_TRUE((mirror * right * mirror).isApprox(left, 1e-12)) << clinical.transpose();
    }
}

TEST(FootSide, ARangeOnTheRightFootCoversTheNegatedAbductionOnThePlatform) {
    const RangeOfMotion clinical{{-5, 10}, {-20, 30}, {-10, 20}};
    const RangeOfMotion right = platform_range(clinical, FootSide::kRight);
    EXPECT_EQ(right.abduction, (AngleRange{-10, 5}));
    EXPECT_EQ(right.dorsiflexion, clinical.dorsiflexion);
    EXPECT_EQ(right.eversion, clinical.eversion);
    const RangeOfMotion left = platform_range(clinical, FootSide::kLeft);
    EXPECT_EQ(left.abduction, clinical.abduction);
    EXPECT_EQ(left.eversion, (AngleRange{-20, 10}));
    EXPECT_EQ(clinical_range(right, FootSide::kRight), clinical);
}

TEST(FootSide, AMirroredDistributionIsThatOfTheNegatedValues) {
    const std::vector<double> values{-3.0, -1.0, 0.5, 2.0, 2.5, 7.0, 9.0, 9.5};
    std::vector<double> negated;
    for (const double value : values) {
        negated.push_back(-value);
    }
    const AxisDistribution mirror = mirrored(distribution_of(values, 4));
    const AxisDistribution direct = distribution_of(negated, 4);
    EXPECT_DOUBLE_EQ(mirror.min, direct.min);
    EXPECT_DOUBLE_EQ(mirror.max, direct.max);
    for (std::size_t i = 0; i < mirror.quantiles.size(); ++i) {
        EXPECT_NEAR(mirror.quantiles[i], direct.quantiles[i], 1e-12) << i;
    }
    EXPECT_DOUBLE_EQ(mirror.histogram_lo, direct.histogram_lo);
    EXPECT_DOUBLE_EQ(mirror.histogram_hi, direct.histogram_hi);
    ASSERT_EQ(mirror.density.size(), direct.density.size());
    for (std::size_t i = 0; i < mirror.density.size(); ++i) {
        EXPECT_NEAR(mirror.density[i], direct.density[i], 1e-12) << i;
    }
}

TEST(FootSide, NamesReadBothWays) {
    EXPECT_EQ(kFootSideNames.name(FootSide::kLeft), "left");
    EXPECT_EQ(kFootSideNames.from_name("right"), FootSide::kRight);
    EXPECT_FALSE(kFootSideNames.from_name("Right"));
    EXPECT_FALSE(kFootSideNames.from_name(""));
}

}  // namespace
}  // namespace talus::kinematics
