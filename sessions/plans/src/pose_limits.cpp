#include "pose_limits.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/kinematics/pose_check.hpp"
#include "talus/kinematics/session_leg_force.hpp"
#include "talus/sessions/setpoint_tolerances.hpp"

namespace talus::sessions::detail {
namespace {

/// The limiter judges each setpoint's pose from forward kinematics solved to kSetpointPoseTolerance_m, so
/// the pose it checks may differ from the planned one by that much in the lengths and, through the inverse
/// Jacobian, by about 1e-7 rad in the joints (condition number 50, 0.1 m/rad): the validator checks the
/// stroke and the joints that much inside the profile's limits, so that it is never the looser of the two.
constexpr double kStrokeMargin_m = 2.0 * kSetpointPoseTolerance_m;
constexpr double kJointMargin_rad = 1e-6;
/// The limiter judges the force at the pose it solves by forward kinematics, a hair from the planned one;
/// forces change smoothly away from singular poses (the condition bound keeps them far), so a part in 1e4
/// of the rating (0.03 N of 300 N) is far more than that difference.
constexpr double kForceTightening = 1.0 - 1e-4;

Limit from_pose_limit(kinematics::PoseLimit limit) {
    switch (limit) {
        case kinematics::PoseLimit::kNotFinite:
            return Limit::kNotFinite;
        case kinematics::PoseLimit::kStrokeMin:
            return Limit::kStrokeMin;
        case kinematics::PoseLimit::kStrokeMax:
            return Limit::kStrokeMax;
        case kinematics::PoseLimit::kUniversalJoint:
            return Limit::kUniversalJoint;
        case kinematics::PoseLimit::kSphericalJoint:
            return Limit::kSphericalJoint;
    }
    return Limit::kNotFinite;
}

/// The mechanism with its stroke and joint limits narrowed by the margins above.
kinematics::Mechanism inside_the_limiters_view(const kinematics::Mechanism& mechanism) {
    kinematics::Mechanism narrowed = mechanism;
    narrowed.stroke_min_m += kStrokeMargin_m;
    narrowed.stroke_max_m -= kStrokeMargin_m;
    for (std::optional<double>* limit :
         {&narrowed.universal_joint_max_rad, &narrowed.spherical_joint_max_rad}) {
        if (*limit) {
            **limit -= kJointMargin_rad;
        }
    }
    return narrowed;
}

}  // namespace

double Breach::excess() const {
    return std::abs(value - bound);
}

double effective_condition_bound(double asked) {
    return std::min(asked, kinematics::ForwardKinematicsOptions{}.max_condition_number / 3.0);
}

PoseLimits::PoseLimits(const kinematics::Mechanism& mechanism, double condition_bound,
                       double ankle_axis_height_m)
    : mechanism_(mechanism),
      checked_(inside_the_limiters_view(mechanism)),
      condition_bound_(condition_bound),
      ankle_axis_height_m_(ankle_axis_height_m) {}

void PoseLimits::collect(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const {
    const kinematics::Pose pose = kinematics::device_pose(mechanism_, angles_rad);
    if (!pose.is_finite()) {
        breaches.push_back({Limit::kNotFinite, -1, -1, 0.0, 0.0, ""});
        return;
    }
    // The same verdict as check_pose, several times cheaper; the report is built only for a failing pose.
    if (!kinematics::is_pose_reachable(checked_, pose)) {
        const kinematics::PoseCheck check = kinematics::check_pose(checked_, pose);
        for (const kinematics::PoseViolation& violation : check.violations) {
            const Limit limit = from_pose_limit(violation.limit);
            const bool stroke = limit == Limit::kStrokeMin || limit == Limit::kStrokeMax;
            breaches.push_back({limit, violation.leg, -1, violation.value,
                                profile_bound(limit, violation.bound), stroke ? "m" : "deg"});
        }
    }
    collect_force(angles_rad, breaches);
    collect_ankle_shift(angles_rad, breaches);
    const Eigen::Matrix3d jacobian = kinematics::orientation_jacobian(mechanism_, pose);
    if (clearly_within_condition_bound(jacobian)) {
        return;
    }
    const double condition = kinematics::conditioning(jacobian).condition_number;
    if (!(condition <= condition_bound_)) {
        breaches.push_back({Limit::kConditionNumber, -1, -1, std::isfinite(condition) ? condition : 1e300,
                            condition_bound_, ""});
    }
}

void PoseLimits::collect_force(const kinematics::Angles& angles_rad, std::vector<Breach>& breaches) const {
    if (!mechanism_.max_actuator_force_n) {
        return;
    }
    // A pose the statics refuse is singular, which the condition bound has already said.
    if (const auto force = kinematics::session_leg_force(mechanism_, angles_rad)) {
        const double rating_n = *mechanism_.max_actuator_force_n;
        if (!(force->max_abs_leg_force_n <= rating_n * kForceTightening)) {
            breaches.push_back(
                {Limit::kActuatorForce, force->leg, -1, force->max_abs_leg_force_n, rating_n, "N"});
        }
    }
}

void PoseLimits::collect_ankle_shift(const kinematics::Angles& angles_rad,
                                     std::vector<Breach>& breaches) const {
    // A clinical limit (what the strapped foot tolerates), not the device's: the driver-side limiter does
    // not check it, and need not, since it can only make validation stricter than the limiter, never looser.
    if (!mechanism_.ankle_shift_max_m) {
        return;
    }
    const double shift_m =
        kinematics::ankle_axis_shift(mechanism_, angles_rad, ankle_axis_height_m_).shift_norm_m();
    if (!(shift_m <= *mechanism_.ankle_shift_max_m)) {
        breaches.push_back({Limit::kAnkleShift, -1, -1, shift_m, *mechanism_.ankle_shift_max_m, "m"});
    }
}

bool PoseLimits::passes(const Eigen::Vector3d& angles_deg) const {
    std::vector<Breach> breaches;
    collect(angles_deg * (std::numbers::pi / 180.0), breaches);
    return breaches.empty();
}

/// The profile's own limit for a violation found against the narrowed mechanism (what the user set).
double PoseLimits::profile_bound(Limit limit, double narrowed_bound) const {
    switch (limit) {
        case Limit::kStrokeMin:
            return mechanism_.stroke_min_m;
        case Limit::kStrokeMax:
            return mechanism_.stroke_max_m;
        case Limit::kUniversalJoint:
            return kinematics::degrees(mechanism_.universal_joint_max_rad.value_or(0.0));
        case Limit::kSphericalJoint:
            return kinematics::degrees(mechanism_.spherical_joint_max_rad.value_or(0.0));
        default:
            return narrowed_bound;
    }
}

/// The closed-form eigenvalues of J^T J are far cheaper than the SVD behind kinematics::conditioning and
/// accurate for well-conditioned matrices; only poses that come within a factor of two of the bound (or
/// are ill-conditioned enough for that estimate to lose precision) get the exact SVD.
bool PoseLimits::clearly_within_condition_bound(const Eigen::Matrix3d& jacobian) const {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(jacobian.transpose() * jacobian, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d& squared = solver.eigenvalues();  // ascending
    const double screening_bound = 0.5 * condition_bound_;
    return squared[0] > 0.0 && std::isfinite(squared[2]) &&
           squared[2] < screening_bound * screening_bound * squared[0];
}

}  // namespace talus::sessions::detail
