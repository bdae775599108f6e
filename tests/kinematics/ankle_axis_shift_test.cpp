// The ankle's axis carried round the pivot: d(q) = (R(q) - I) a_P, checked against a rotation by hand, the
// chord of the rotation's angle, and the profile fields that feed it.
#include "talus/kinematics/ankle_axis_shift.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "random_mechanisms.hpp"
#include "talus/kinematics/device_profile_json.hpp"

namespace talus::kinematics {
namespace {

TEST(AnkleAxisShift, NothingMovesAtNeutral) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    const AnkleAxisShift shift = ankle_axis_shift(mechanism, Angles::Zero(), 0.08);
    EXPECT_EQ(shift.shift_norm_m(), 0.0);
    // At neutral the axis sits above the pivot by the plate's top and the ankle's height over it.
    EXPECT_NEAR(shift.neutral_m.z(), mechanism.pivot_m.z() + 0.005 + 0.08, 1e-12);
}

TEST(AnkleAxisShift, ThirtyDegreesOfDorsiflexionByHand) {
    // 8 cm above a 5 mm plate: r = 0.085 m above the pivot. Ry(30) carries (0, 0, r) to
    // (r sin 30, 0, r cos 30): 42.5 mm toward the heel (+x) and 11.4 mm down; |d| = 2 r sin 15 = 44.0 mm.
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    const Eigen::Vector3d d = ankle_axis_shift(mechanism, angles_from_degrees(0, 30, 0), 0.08).shift_m();
    const double r = 0.085;
    EXPECT_NEAR(d.x(), r * 0.5, 1e-12);
    EXPECT_NEAR(d.y(), 0.0, 1e-12);
    EXPECT_NEAR(d.z(), r * (std::cos(radians(30.0)) - 1.0), 1e-12);
    EXPECT_NEAR(d.norm(), 0.04400, 5e-6);
}

TEST(AnkleAxisShift, TurningAboutTheVerticalMovesNothing) {
    // Abduction turns the platform about the pivot's vertical, which runs through the ankle axis point.
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    EXPECT_NEAR(ankle_axis_shift(mechanism, angles_from_degrees(10, 0, 0), 0.08).shift_norm_m(), 0.0, 1e-15);
}

TEST(AnkleAxisShift, IsTheChordOfTheRotationAngleOnRandomMechanismsAndPoses) {
    testing::RandomMechanisms random(13);
    for (int trial = 0; trial < 500; ++trial) {
        const Mechanism mechanism = make_mechanism(random.profile());
        const Angles angles(random.uniform(-0.7, 0.7), random.uniform(-0.7, 0.7), random.uniform(-0.7, 0.7));
        const double ankle_m = random.uniform(0.02, 0.2);
        const AnkleAxisShift shift = ankle_axis_shift(mechanism, angles, ankle_m);
        const double r = mechanism.load_cases.foot_plate.surface_height_m + ankle_m;
        const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitX()))
                                             .toRotationMatrix();
        const Eigen::AngleAxisd axis_angle(rotation);
        // Only the part of the rotation about a horizontal axis moves the point: |d| = 2 r sin(alpha/2)
        // with alpha the angle between the point's direction before and after.
        const Eigen::Vector3d before(0, 0, r);
        const Eigen::Vector3d after = rotation * before;
        const double tilt = std::acos(std::clamp(after.normalized().z(), -1.0, 1.0));
        EXPECT_NEAR(shift.shift_norm_m(), 2.0 * r * std::sin(tilt / 2.0), 1e-12) << trial;
        EXPECT_LE(shift.shift_norm_m(), 2.0 * r * std::sin(axis_angle.angle() / 2.0) + 1e-12) << trial;
        EXPECT_NEAR((shift.displaced_m - mechanism.pivot_m).norm(), r, 1e-12) << trial;
    }
}

TEST(AnkleAxisShift, TheProfileCarriesTheAnkleHeightAndTheBound) {
    for (const char* name : {"default", "paper"}) {
        const DeviceProfile profile = testing::shipped_profile(name);
        ASSERT_TRUE(profile.ankle_axis_height_m.has_value()) << name;
        EXPECT_DOUBLE_EQ(*profile.ankle_axis_height_m, kDefaultAnkleAxisHeight_m) << name;
        ASSERT_TRUE(profile.ankle_shift_max_m.has_value()) << name;
        const Mechanism mechanism = make_mechanism(profile);
        EXPECT_DOUBLE_EQ(mechanism.ankle_axis_height_m, 0.08) << name;
        EXPECT_EQ(mechanism.ankle_shift_max_m, profile.ankle_shift_max_m) << name;
    }
    // An older profile: the documented default height, and no bound (nothing is checked).
    const std::string geometry = R"({"name": "t", "base_radius_m": 0.1, "platform_radius_m": 0.12,
      "stroke_min_m": 0.2, "stroke_max_m": 0.3, "pivot_height_m": 0.25, "max_actuator_speed_m_s": 0.05)";
    const DeviceProfile old = parse_device_profile(geometry + "}");
    EXPECT_FALSE(old.ankle_axis_height_m.has_value());
    EXPECT_DOUBLE_EQ(old.effective_ankle_axis_height_m(), 0.08);
    EXPECT_FALSE(make_mechanism(old).ankle_shift_max_m.has_value());
    const DeviceProfile given =
        parse_device_profile(geometry + R"(, "ankle_axis_height_m": 0.1, "ankle_shift_max_m": 0.03})");
    EXPECT_DOUBLE_EQ(*given.ankle_axis_height_m, 0.1);
    EXPECT_DOUBLE_EQ(*given.ankle_shift_max_m, 0.03);
    EXPECT_EQ(parse_device_profile(device_profile_to_json(given)), given);
    // Out of range or not a number: refused, naming the field.
    for (const std::string bad :
         {R"("ankle_axis_height_m": 0)", R"("ankle_axis_height_m": -0.08)", R"("ankle_axis_height_m": 0.31)",
          R"("ankle_axis_height_m": "8 cm")", R"("ankle_shift_max_m": 0)", R"("ankle_shift_max_m": 0.6)",
          R"("ankle_shift_max_m": null)"}) {
        try {
            parse_device_profile(geometry + ", " + bad + "}");
            ADD_FAILURE() << "accepted " << bad;
        } catch (const ProfileError& error) {
            const std::string field = bad.substr(1, bad.find('"', 1) - 1);
            EXPECT_EQ(error.field(), field) << bad;
            EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
        }
    }
}

}  // namespace
}  // namespace talus::kinematics
