#include "talus/kinematics/rotation.hpp"

#include <cmath>

namespace talus::kinematics {
namespace {

struct AxisRotations {
    Eigen::Matrix3d z, y, x;     // Rz(psi), Ry(theta), Rx(phi)
    Eigen::Matrix3d dz, dy, dx;  // their derivatives with respect to their own angle
};

AxisRotations axis_rotations(const Angles& q) {
    const double cps = std::cos(q[kPsi]), sps = std::sin(q[kPsi]);
    const double cth = std::cos(q[kTheta]), sth = std::sin(q[kTheta]);
    const double cph = std::cos(q[kPhi]), sph = std::sin(q[kPhi]);
    AxisRotations r;
    r.z << cps, -sps, 0, sps, cps, 0, 0, 0, 1;
    r.y << cth, 0, sth, 0, 1, 0, -sth, 0, cth;
    r.x << 1, 0, 0, 0, cph, -sph, 0, sph, cph;
    r.dz << -sps, -cps, 0, cps, -sps, 0, 0, 0, 0;
    r.dy << -sth, 0, cth, 0, 0, 0, -cth, 0, -sth;
    r.dx << 0, 0, 0, 0, -sph, -cph, 0, cph, -sph;
    return r;
}

}  // namespace

Eigen::Matrix3d rotation_matrix(const Angles& angles_rad) {
    const AxisRotations r = axis_rotations(angles_rad);
    return r.z * r.y * r.x;
}

std::array<Eigen::Matrix3d, 3> rotation_partials(const Angles& angles_rad) {
    const AxisRotations r = axis_rotations(angles_rad);
    return {r.dz * r.y * r.x, r.z * r.dy * r.x, r.z * r.y * r.dx};
}

Eigen::Matrix3d rotation_with_partials(const Angles& angles_rad, std::array<Eigen::Matrix3d, 3>& partials) {
    const AxisRotations r = axis_rotations(angles_rad);
    const Eigen::Matrix3d zy = r.z * r.y;
    partials = {r.dz * r.y * r.x, r.z * r.dy * r.x, zy * r.dx};
    return zy * r.x;
}

}  // namespace talus::kinematics
