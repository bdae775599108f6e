#include "talus/kinematics/statics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/leg_vectors.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

/// Below this condition number the closed-form route (eigenvalues of J^T J, cofactor inverse) is several
/// times cheaper than the SVD: the leg forces agree with it to a part in 1e9, the condition number to a part
/// in 1e7 (the closed-form cubic loses digits where two eigenvalues nearly coincide, and the smallest one's
/// error grows as eps * condition^2), far finer than any bound it is compared with. Plans are held to a
/// condition number of 50, so every sample of a valid plan is solved this way.
constexpr double kClosedFormConditionLimit = 1e2;

/// The condition number of J from the closed-form eigenvalues of J^T J; nothing when they give no
/// trustworthy answer (a zero or negative smallest eigenvalue, a NaN) or it is beyond
/// kClosedFormConditionLimit.
std::optional<double> closed_form_condition(const Eigen::Matrix3d& jacobian) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(jacobian.transpose() * jacobian, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
    if (!lambda.allFinite() || !(lambda[0] > 0.0)) {
        return std::nullopt;
    }
    const double condition = std::sqrt(lambda[2] / lambda[0]);
    return condition < kClosedFormConditionLimit ? std::optional<double>(condition) : std::nullopt;
}

bool is_finite(const PlatformLoad& load) {
    return load.force_n.allFinite() && load.point_m.allFinite() && load.couple_n_m.allFinite();
}

}  // namespace

const char* describe(StaticsRefusal refusal) {
    switch (refusal) {
        case StaticsRefusal::kSingularPose:
            return "singular pose: the legs cannot balance a moment in every direction (the angular-velocity "
                   "Jacobian's condition number exceeds the bound), so no finite leg forces hold the "
                   "platform";
        case StaticsRefusal::kNonFiniteInput:
            return "an angle, force, point or couple is not a finite number";
    }
    return "refused";
}

Eigen::Vector3d moment_about_pivot(const Eigen::Matrix3d& rotation, const PlatformLoad& load) {
    return (rotation * load.point_m).cross(load.force_n) + load.couple_n_m;
}

StaticsMap statics_map(const Mechanism& mechanism, const Angles& angles_rad, double singular_condition) {
    StaticsMap map;
    if (!angles_rad.allFinite()) {
        map.condition_number = std::numeric_limits<double>::quiet_NaN();
        map.refusal = StaticsRefusal::kNonFiniteInput;
        return map;
    }
    // J_w row by row as jacobian.cpp builds it, keeping the unit vectors the force balance needs again.
    map.rotation = rotation_matrix(angles_rad);
    map.leg_units = leg_vectors(mechanism, device_pose(mechanism, angles_rad)).colwise().normalized();
    const Eigen::Matrix3d arms = map.rotation * mechanism.platform_joints_m;
    Eigen::Matrix3d jacobian;
    for (int i = 0; i < 3; ++i) {
        jacobian.row(i) = arms.col(i).cross(map.leg_units.col(i)).transpose();
    }
    if (const std::optional<double> condition = closed_form_condition(jacobian)) {
        map.condition_number = *condition;
        if (!(map.condition_number <= singular_condition)) {
            map.refusal = StaticsRefusal::kSingularPose;
            return map;
        }
        map.leg_forces_per_moment = -jacobian.transpose().inverse();
        return map;
    }
    // Near a singular pose: J_w = U S V^T, so J_w^T f = b is solved by f = U S^-1 V^T b; the same
    // decomposition gives the condition number (fixed-size: no allocation).
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sigma = svd.singularValues();
    map.condition_number = sigma[2] > 0.0 ? sigma[0] / sigma[2] : std::numeric_limits<double>::infinity();
    // Written so that a NaN condition number (a degenerate leg of zero length) is refused too.
    if (!(map.condition_number <= singular_condition)) {
        map.refusal = StaticsRefusal::kSingularPose;
        return map;
    }
    map.leg_forces_per_moment =
        -(svd.matrixU() * sigma.cwiseInverse().asDiagonal() * svd.matrixV().transpose());
    return map;
}

StaticBalance StaticsMap::balance(const PlatformLoad& load) const {
    StaticBalance out;
    out.leg_forces_n = leg_forces_per_moment * moment_about_pivot(rotation, load);
    out.pivot_force_n = -load.force_n - leg_units * out.leg_forces_n;
    return out;
}

StaticsResult solve_statics(const Mechanism& mechanism, const Angles& angles_rad, const PlatformLoad& load,
                            double singular_condition) {
    StaticsResult result;
    if (!is_finite(load)) {
        result.condition_number = std::numeric_limits<double>::quiet_NaN();
        result.refusal = StaticsRefusal::kNonFiniteInput;
        return result;
    }
    const StaticsMap map = statics_map(mechanism, angles_rad, singular_condition);
    result.condition_number = map.condition_number;
    result.refusal = map.refusal;
    if (!map.refusal) {
        result.balance = map.balance(load);
    }
    return result;
}

}  // namespace talus::kinematics
