// The worst leg force of each load case (kinematics/load_case_forces.hpp): the plate's corners bound the
// whole plate, the mobilising couple is the documented torque, and singular poses are counted, not solved.
#include "talus/kinematics/load_case_forces.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "random_mechanisms.hpp"
#include "talus/kinematics/rotation.hpp"
#include "talus/kinematics/statics.hpp"

namespace talus::kinematics {
namespace {

/// Every load point of a 9 x 5 grid over the plate, one solve each: what the corners claim to bound.
double brute_force_support(const Mechanism& mechanism, const RangeOfMotion& range, const LoadCases& cases,
                           double step_deg) {
    double worst = 0.0;
    const FootPlate& plate = cases.foot_plate;
    const auto visit = [&](const Eigen::Vector3d& pose_deg) {
        const Angles angles = angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]);
        const PlatformLoad weight{Eigen::Vector3d(0, 0, -cases.platform_weight_n),
                                  Eigen::Vector3d(cases.platform_centre_of_mass_m.data()),
                                  Eigen::Vector3d::Zero()};
        for (int ix = 0; ix <= 8; ++ix) {
            for (int iy = 0; iy <= 4; ++iy) {
                const Eigen::Vector3d point(plate.x_min_m + (plate.x_max_m - plate.x_min_m) * ix / 8,
                                            plate.y_min_m + (plate.y_max_m - plate.y_min_m) * iy / 4,
                                            plate.surface_height_m);
                const StaticsResult support = solve_statics(
                    mechanism, angles,
                    {Eigen::Vector3d(0, 0, -cases.support_load_n), point, Eigen::Vector3d::Zero()});
                const StaticsResult own = solve_statics(mechanism, angles, weight);
                if (support.solved()) {
                    worst = std::max(
                        worst,
                        (support.balance->leg_forces_n + own.balance->leg_forces_n).cwiseAbs().maxCoeff());
                }
            }
        }
    };
    for (double psi : range.abduction.samples(step_deg)) {
        for (double theta : range.dorsiflexion.samples(step_deg)) {
            for (double phi : range.eversion.samples(step_deg)) {
                visit(Eigen::Vector3d(psi, theta, phi));
            }
        }
    }
    return worst;
}

TEST(LoadCaseForces, ThePlatesCornersBoundEveryLoadPointOnIt) {
    testing::RandomMechanisms random(31);
    LoadCases cases = default_load_cases();
    cases.platform_centre_of_mass_m = {0.01, -0.02, 0.03};  // so that the platform's weight has a moment too
    const RangeOfMotion range{AngleRange{-10, 10}, AngleRange{-20, 30}, AngleRange{-10, 20}};
    for (int p = 0; p < 5; ++p) {
        const Mechanism mechanism = make_mechanism(random.profile());
        const WorstLegForce corners = worst_support_leg_force(mechanism, range, cases, 10.0);
        ASSERT_TRUE(corners.all_solved());
        const double grid = brute_force_support(mechanism, range, cases, 10.0);
        // The grid includes the corners, so the two agree: nothing inside the plate is worse.
        EXPECT_NEAR(corners.max_abs_leg_force_n, grid, 1e-9 * grid) << "mechanism " << p;
        EXPECT_EQ(corners.poses_checked, 3 * 6 * 4);
    }
}

TEST(LoadCaseForces, MobilisationTorqueIsTheLargerOfThePapersAndThePassiveModel) {
    const LoadCases cases = default_load_cases();
    // 20 N at 0.14 m is 2.8 N m; 40 N m/rad reaches it at 4.0 degrees of dorsiflexion.
    EXPECT_DOUBLE_EQ(cases.mobilisation_torque_n_m(1, radians(2.0)), 20.0 * 0.14);
    EXPECT_DOUBLE_EQ(cases.mobilisation_torque_n_m(1, radians(-30.0)), 40.0 * radians(30.0));
    EXPECT_DOUBLE_EQ(cases.mobilisation_torque_n_m(2, 0.0), 20.0 * 0.05);
}

// With no weights and no stiffness, holding neutral against the paper's torque is one couple: the worst
// leg force is the largest entry of the map times that couple.
TEST(LoadCaseForces, MobilisationAtNeutralIsTheCoupleThroughTheMap) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    LoadCases cases = default_load_cases();
    cases.platform_weight_n = 0.0;
    cases.foot_weight_n = 0.0;
    cases.passive_stiffness_n_m_per_rad = {0.0, 0.0, 0.0};
    const RangeOfMotion neutral{AngleRange{0, 0}, AngleRange{0, 0}, AngleRange{0, 0}};
    for (int axis = 0; axis < 3; ++axis) {
        Eigen::Vector3d couple = Eigen::Vector3d::Zero();
        couple[2 - axis] =
            -cases.mobilisation_force_n * cases.mobilisation_lever_arm_m[static_cast<std::size_t>(axis)];
        const StaticsResult expected = solve_statics(
            mechanism, Angles::Zero(), {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), couple});
        const WorstLegForce worst = worst_mobilisation_leg_force(mechanism, neutral, cases, axis, +1, 1.0);
        EXPECT_EQ(worst.poses_checked, 1);
        EXPECT_NEAR(worst.max_abs_leg_force_n, expected.balance->max_abs_leg_force_n(), 1e-9)
            << "axis " << axis;
    }
}

TEST(LoadCaseForces, MobilisationWalksFromNeutralToTheEndOfOneDirection) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    const RangeOfMotion range{AngleRange{-10, 10}, AngleRange{-20, 30}, AngleRange{-10, 20}};
    const WorstLegForce plantar =
        worst_mobilisation_leg_force(mechanism, range, default_load_cases(), 1, -1, 0.5);
    EXPECT_EQ(plantar.poses_checked, 41);  // 0, -0.5, ..., -20
    EXPECT_LE(plantar.pose_deg[1], 0.0);
    EXPECT_EQ(plantar.pose_deg[0], 0.0);
    EXPECT_EQ(plantar.pose_deg[2], 0.0);
}

// The paper's layout is singular at every pure dorsiflexion/plantarflexion pose: those are counted as
// singular, never given forces.
TEST(LoadCaseForces, SingularPosesAreCountedNotSolved) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("paper"));
    const RangeOfMotion range{AngleRange{-10, 10}, AngleRange{-20, 30}, AngleRange{-10, 20}};
    const WorstLegForce support = worst_support_leg_force(mechanism, range, default_load_cases(), 5.0);
    EXPECT_FALSE(support.all_solved());
    ASSERT_TRUE(support.first_singular_deg.has_value());
    EXPECT_EQ((*support.first_singular_deg)[0], 0.0);
    EXPECT_EQ((*support.first_singular_deg)[2], 0.0);
    const WorstLegForce dorsi =
        worst_mobilisation_leg_force(mechanism, range, default_load_cases(), 1, +1, 1.0);
    EXPECT_EQ(dorsi.singular_poses, dorsi.poses_checked);
}

}  // namespace
}  // namespace talus::kinematics

namespace talus::kinematics {
namespace {

TEST(LoadCaseForces, TheSupportForceAlongAnAxisHoldsEachValueAndPeaksAtTheWholeRangesWorst) {
    const DeviceProfile profile = testing::shipped_profile("default");
    const Mechanism mechanism = make_mechanism(profile);
    const LoadCases cases = profile.effective_load_cases();
    const RangeOfMotion range = profile.clinical_range();
    const double step_deg = 5.0;
    const WorstLegForce whole = worst_support_leg_force(mechanism, range, cases, step_deg);
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<AxisSliceForce> slices =
            support_leg_force_along_axis(mechanism, range, cases, axis, step_deg);
        ASSERT_EQ(slices.size(), range.axis(axis).samples(step_deg).size()) << axis;
        EXPECT_DOUBLE_EQ(slices.front().angle_deg, range.axis(axis).min_deg) << axis;
        EXPECT_DOUBLE_EQ(slices.back().angle_deg, range.axis(axis).max_deg) << axis;
        double peak = 0.0;
        std::int64_t poses = 0;
        for (const AxisSliceForce& slice : slices) {
            // The worst of each slice is found with the axis held at the slice's value.
            EXPECT_DOUBLE_EQ(slice.worst.pose_deg[axis], slice.angle_deg) << axis;
            peak = std::max(peak, slice.worst.max_abs_leg_force_n);
            poses += slice.worst.poses_checked;
        }
        // The slices together are the whole grid, once each.
        EXPECT_EQ(poses, whole.poses_checked) << axis;
        EXPECT_DOUBLE_EQ(peak, whole.max_abs_leg_force_n) << axis;
    }
}

}  // namespace
}  // namespace talus::kinematics
