#pragma once
// A pose of the moving platform: its centre p in the base frame and its orientation (psi, theta, phi), the
// platform's own angles about z, y and x: R = Rz(psi) * Ry(theta) * Rx(phi), the order eq. (9)-(11) of the
// paper expand. Each axis carries one clinical movement (psi abduction/adduction, theta dorsiflexion/
// plantarflexion, phi eversion/inversion); which sign is which depends on the foot (foot_side.hpp): +theta
// is dorsiflexion for both, +phi eversion of a right foot, +psi abduction of a left one.
#include <array>

#include <Eigen/Core>

#include "talus/kinematics/angles.hpp"

namespace talus::kinematics {

/// (psi, theta, phi) in radians, in that order.
using Angles = Eigen::Vector3d;
/// l1, l2, l3 in metres.
using LegLengths = Eigen::Vector3d;

enum Axis : int { kPsi = 0, kTheta = 1, kPhi = 2 };
/// Each axis by its movement, in Axis order: the names in files, in JSON and in the CLI's English.
inline constexpr std::array<const char*, 3> kAxisNames{"abduction", "dorsiflexion", "eversion"};

struct Pose {
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Angles angles_rad = Angles::Zero();

    static Pose from_degrees(double x_m, double y_m, double z_m, double psi_deg, double theta_deg,
                             double phi_deg) {
        return {Eigen::Vector3d(x_m, y_m, z_m),
                Angles(radians(psi_deg), radians(theta_deg), radians(phi_deg))};
    }
    Eigen::Vector3d angles_deg() const { return angles_rad * (180.0 / std::numbers::pi); }
    bool is_finite() const { return position_m.allFinite() && angles_rad.allFinite(); }
};

inline Angles angles_from_degrees(double psi_deg, double theta_deg, double phi_deg) {
    return {radians(psi_deg), radians(theta_deg), radians(phi_deg)};
}

}  // namespace talus::kinematics
