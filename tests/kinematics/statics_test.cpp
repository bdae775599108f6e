// The statics of the device model (kinematics/statics.hpp) against virtual work by finite differences,
// against poses solved by hand, and its refusals.
#include "talus/kinematics/statics.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "random_mechanisms.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

Eigen::Vector3d random_vector(testing::RandomMechanisms& random, double scale) {
    return {random.uniform(-scale, scale), random.uniform(-scale, scale), random.uniform(-scale, scale)};
}

/// The leg lengths after turning the platform by the small rotation `turn` (base frame, radians) about the
/// pivot from orientation R: L_i = p + exp(turn) R B_i - A_i.
LegLengths lengths_after_turn(const Mechanism& m, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& turn) {
    const Eigen::Matrix3d turned =
        Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix() * rotation;
    const Eigen::Matrix3d legs = (turned * m.platform_joints_m - m.base_joints_m).colwise() + m.pivot_m;
    return legs.colwise().norm().transpose();
}

// Virtual work: turn the platform by a small rotation dq about the pivot. The actuators do sum f_i dl_i on
// the platform, the load F . d(R r) + couple . dq; in equilibrium the sum is zero to first order. Central
// differences of the true lengths, not the Jacobian the solver uses.
TEST(Statics, VirtualWorkOfEveryLoadIsZeroOnRandomMechanisms) {
    testing::RandomMechanisms random(23);
    constexpr double kTurn = 1e-6;
    int solved = 0;
    for (int p = 0; p < 40; ++p) {
        const Mechanism mechanism = make_mechanism(random.profile());
        for (int i = 0; i < 25; ++i) {
            const Angles angles = random.pose(mechanism, 40.0).angles_rad;
            const PlatformLoad load{random_vector(random, 300.0), random_vector(random, 0.2),
                                    random_vector(random, 20.0)};
            const StaticsResult result = solve_statics(mechanism, angles, load);
            if (!result.solved()) {
                continue;
            }
            ++solved;
            const Eigen::Matrix3d rotation = rotation_matrix(angles);
            const Eigen::Vector3d arm = rotation * load.point_m;
            const double scale = load.force_n.norm() * (arm.norm() + 0.1) + load.couple_n_m.norm();
            for (int k = 0; k < 3; ++k) {
                const Eigen::Vector3d turn = kTurn * Eigen::Vector3d::Unit(k);
                const LegLengths dl = (lengths_after_turn(mechanism, rotation, turn) -
                                       lengths_after_turn(mechanism, rotation, -turn)) /
                                      2;
                const Eigen::Vector3d d_point = turn.cross(arm);  // first order of exp(turn) R r - R r
                const double work = result.balance->leg_forces_n.dot(dl) + load.force_n.dot(d_point) +
                                    load.couple_n_m.dot(turn);
                ASSERT_NEAR(work / kTurn, 0.0, 1e-6 * scale * result.condition_number)
                    << "mechanism " << p << " pose " << i << " axis " << k;
            }
            // And the force balance: legs, load and pivot sum to zero.
            const Eigen::Matrix3d units =
                (rotation * mechanism.platform_joints_m - mechanism.base_joints_m).colwise() +
                mechanism.pivot_m;
            const Eigen::Vector3d net = units.colwise().normalized() * result.balance->leg_forces_n +
                                        load.force_n + result.balance->pivot_force_n;
            ASSERT_LT(net.norm(), 1e-9 * (load.force_n.norm() + result.balance->max_abs_leg_force_n()));
        }
    }
    EXPECT_GT(solved, 900);
}

// A vertical load through the pivot has no moment about it: the legs carry nothing, the pivot all of it.
TEST(Statics, VerticalLoadThroughThePivotLoadsOnlyThePivot) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    const PlatformLoad load{Eigen::Vector3d(0, 0, -250), Eigen::Vector3d(0, 0, 0.05),
                            Eigen::Vector3d::Zero()};
    const StaticsResult result = solve_statics(mechanism, Angles::Zero(), load);
    ASSERT_TRUE(result.solved());
    EXPECT_LT(result.balance->leg_forces_n.cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_TRUE(result.balance->pivot_force_n.isApprox(Eigen::Vector3d(0, 0, 250), 1e-12));
}

// A pure moment about the vertical axis at neutral, solved by hand. Base and platform joints on the same
// radius r, the platform's turned by an angle d, the pivot at height h: each leg spans a chord of length
// c = 2 r sin(d / 2) horizontally and h vertically, so |L_i| = l = sqrt(c^2 + h^2) for every leg. Its moment
// arm about z is (B_i x S_i)_z = (A_i x B_i)_z / l = r^2 sin(d) / l, the same for every leg; the x and y
// parts of the three rows cancel by the 120-degree symmetry. So equal forces f = -M / (3 r^2 sin(d) / l)
// balance a moment M about z (the legs pull when M > 0), their horizontal parts cancel too, and the pivot
// takes what is left of their vertical parts: -3 f h / l.
TEST(Statics, PureMomentAboutTheVerticalSolvedByHand) {
    DeviceProfile profile;
    profile.name = "hand";
    profile.base_radius_m = 0.1;
    profile.platform_radius_m = 0.1;
    profile.platform_joint_offset_deg = 45.0;
    profile.pivot_height_m = 0.2;
    profile.stroke_min_m = 0.1;
    profile.stroke_max_m = 0.4;
    const Mechanism mechanism = make_mechanism(profile);
    const double r = 0.1, h = 0.2, offset = radians(45.0);
    const double chord = 2 * r * std::sin(offset / 2);
    const double l = std::sqrt(chord * chord + h * h);
    const double arm_z = r * r * std::sin(offset) / l;
    const double moment_z = 6.0;
    const PlatformLoad load{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                            Eigen::Vector3d(0, 0, moment_z)};
    const StaticsResult result = solve_statics(mechanism, Angles::Zero(), load);
    ASSERT_TRUE(result.solved());
    const double f = -moment_z / (3 * arm_z);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(result.balance->leg_forces_n[i], f, 1e-9) << "leg " << i + 1;
    }
    EXPECT_NEAR(result.balance->pivot_force_n.head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(result.balance->pivot_force_n.z(), -3 * f * h / l, 1e-9);
}

// A load on the toes of the default device at neutral: the moment about the pivot is r x F, by hand, and
// the legs balance it (checked through J_w^T f = -moment with the library's own Jacobian).
TEST(Statics, ToeLoadAtNeutralBalancesItsMomentThroughTheJacobianTranspose) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    const PlatformLoad load{Eigen::Vector3d(0, 0, -250), Eigen::Vector3d(-0.10, 0, 0),
                            Eigen::Vector3d::Zero()};
    // (-0.1, 0, 0) x (0, 0, -250) = (0, -25, 0) N m: the load tips the toes down (plantarflexion).
    EXPECT_TRUE(moment_about_pivot(Eigen::Matrix3d::Identity(), load).isApprox(Eigen::Vector3d(0, -25, 0)));
    const StaticsResult result = solve_statics(mechanism, Angles::Zero(), load);
    ASSERT_TRUE(result.solved());
    const Eigen::Matrix3d jacobian =
        angular_velocity_jacobian(mechanism, device_pose(mechanism, Angles::Zero()));
    EXPECT_TRUE(
        (jacobian.transpose() * result.balance->leg_forces_n).isApprox(Eigen::Vector3d(0, 25, 0), 1e-12));
    EXPECT_NEAR(result.condition_number, conditioning(jacobian).condition_number, 1e-9);
    // However the legs share it, their vertical parts and the pivot's carry the 250 N.
    const Eigen::Matrix3d units =
        (mechanism.platform_joints_m - mechanism.base_joints_m).colwise() + mechanism.pivot_m;
    const double legs_up = (units.colwise().normalized() * result.balance->leg_forces_n).z();
    EXPECT_NEAR(legs_up + result.balance->pivot_force_n.z(), 250.0, 1e-9);
}

// The paper's layout is mirror-symmetric at psi = phi = 0: a moment about z cannot be balanced.
TEST(Statics, SingularPoseIsRefusedWithItsReasonAndNoForces) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("paper"));
    const PlatformLoad load{Eigen::Vector3d(0, 0, -250), Eigen::Vector3d(-0.1, 0, 0),
                            Eigen::Vector3d::Zero()};
    const StaticsResult result = solve_statics(mechanism, angles_from_degrees(0, -5, 0), load);
    EXPECT_FALSE(result.solved());
    EXPECT_FALSE(result.balance.has_value());
    ASSERT_TRUE(result.refusal.has_value());
    EXPECT_EQ(*result.refusal, StaticsRefusal::kSingularPose);
    EXPECT_GT(result.condition_number, kStaticsSingularCondition);
    EXPECT_NE(std::string(describe(*result.refusal)).find("singular"), std::string::npos);
    // Off the mirror plane the same device holds the load.
    EXPECT_TRUE(solve_statics(mechanism, angles_from_degrees(5, -5, 5), load).solved());
}

TEST(Statics, NonFiniteInputIsRefused) {
    const Mechanism mechanism = make_mechanism(testing::shipped_profile("default"));
    PlatformLoad load;
    load.force_n = Eigen::Vector3d(0, std::nan(""), 0);
    EXPECT_EQ(solve_statics(mechanism, Angles::Zero(), load).refusal, StaticsRefusal::kNonFiniteInput);
    EXPECT_EQ(solve_statics(mechanism, Angles(0, INFINITY, 0), PlatformLoad{}).refusal,
              StaticsRefusal::kNonFiniteInput);
}

// The map for many loads at one pose agrees with one solve per load.
TEST(Statics, MapAndSolveAgree) {
    testing::RandomMechanisms random(5);
    const Mechanism mechanism = make_mechanism(random.profile());
    const Angles angles = angles_from_degrees(7, -12, 9);
    const StaticsMap map = statics_map(mechanism, angles);
    ASSERT_FALSE(map.refusal);
    for (int i = 0; i < 20; ++i) {
        const PlatformLoad load{random_vector(random, 100), random_vector(random, 0.2),
                                random_vector(random, 5)};
        const StaticsResult one = solve_statics(mechanism, angles, load);
        ASSERT_TRUE(one.solved());
        EXPECT_TRUE(map.balance(load).leg_forces_n.isApprox(one.balance->leg_forces_n, 1e-12));
        EXPECT_TRUE(map.balance(load).pivot_force_n.isApprox(one.balance->pivot_force_n, 1e-12));
    }
}

TEST(Statics, TheCheapRouteAndTheSvdAgreeFromWellConditionedPosesToNearSingularOnes) {
    // statics_map solves well-conditioned poses in closed form and the rest by SVD; both must give the
    // SVD's answer. The paper's layout is singular at neutral, so walking abduction away from it passes
    // every condition number from the singular pose to well-conditioned ones.
    const Mechanism paper = make_mechanism(testing::shipped_profile("paper"));
    const Mechanism device = make_mechanism(testing::shipped_profile("default"));
    int closed_form = 0;
    int by_svd = 0;
    for (const Mechanism* mechanism : {&paper, &device}) {
        std::vector<double> psis_deg;
        for (double near_zero = 1e-7; near_zero < 0.1; near_zero *= 1.5) {
            psis_deg.push_back(near_zero);  // from the paper's singular neutral outwards
        }
        for (double psi_deg = 0.1; psi_deg <= 20.0; psi_deg += 0.05) {
            psis_deg.push_back(psi_deg);
        }
        for (const double psi_deg : psis_deg) {
            const Angles angles = angles_from_degrees(psi_deg, 0.3 * psi_deg, -0.2 * psi_deg);
            const Eigen::Matrix3d jacobian =
                angular_velocity_jacobian(*mechanism, device_pose(*mechanism, angles));
            const double svd_condition = conditioning(jacobian).condition_number;
            const StaticsMap map = statics_map(*mechanism, angles);
            if (!(svd_condition <= kStaticsSingularCondition)) {
                EXPECT_TRUE(map.refusal) << psi_deg;
                continue;
            }
            ASSERT_FALSE(map.refusal) << psi_deg << " condition " << svd_condition;
            (svd_condition < 1e2 ? closed_form : by_svd) += 1;
            // The closed-form cubic loses digits where two eigenvalues nearly coincide (the default layout
            // near neutral), and near a singular pose two SVDs of J differ in the smallest singular value's
            // last digits: a part in 1e7 is far finer than any bound it is compared with (50, 1e8).
            EXPECT_NEAR(map.condition_number / svd_condition, 1.0, 1e-7) << psi_deg;
            const Eigen::Matrix3d expected =
                -Eigen::Matrix3d(jacobian.transpose()
                                     .jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV)
                                     .solve(Eigen::Matrix3d::Identity()));
            EXPECT_LT((map.leg_forces_per_moment - expected).norm(), 1e-9 * expected.norm()) << psi_deg;
        }
    }
    EXPECT_GT(closed_form, 100);
    EXPECT_GT(by_svd, 5);
}

}  // namespace
}  // namespace talus::kinematics
