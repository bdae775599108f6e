#pragma once
// The inner test of every sweep, inlined: legs from a rotation already built, squared lengths against the
// squared stroke (no square root on the common path), joint angles only when the profile limits them.
#include <cmath>

#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"

namespace talus::kinematics::detail {

struct StrokeLimits {
    double min_squared_m2;
    double max_squared_m2;
    double universal_cos_min;  // cos(limit): a leg bent further has a smaller cosine
    double spherical_cos_min;
    bool has_joint_limits;

    explicit StrokeLimits(const Mechanism& m)
        : min_squared_m2(m.stroke_min_m * m.stroke_min_m),
          max_squared_m2(m.stroke_max_m * m.stroke_max_m),
          universal_cos_min(m.universal_joint_max_rad ? std::cos(*m.universal_joint_max_rad) : -1.0),
          spherical_cos_min(m.spherical_joint_max_rad ? std::cos(*m.spherical_joint_max_rad) : -1.0),
          has_joint_limits(m.universal_joint_max_rad.has_value() || m.spherical_joint_max_rad.has_value()) {}
};

inline bool reachable(const Mechanism& m, const StrokeLimits& limits, const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& position) {
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d leg = position + rotation * m.platform_joints_m.col(i) - m.base_joints_m.col(i);
        const double squared = leg.squaredNorm();
        if (!(squared >= limits.min_squared_m2 && squared <= limits.max_squared_m2)) {
            return false;  // also rejects NaN
        }
        if (limits.has_joint_limits) {
            const double length = std::sqrt(squared);
            if (leg.z() < limits.universal_cos_min * length ||
                leg.dot(rotation.col(2)) < limits.spherical_cos_min * length) {
                return false;
            }
        }
    }
    return true;
}

}  // namespace talus::kinematics::detail
