#pragma once
// Every combination of a clinical range on a grid (corners included): how the ROM check, the singularity
// margin and the geometry searches walk the box psi x theta x phi.
#include <Eigen/Core>

#include "talus/kinematics/device_profile.hpp"

namespace talus::kinematics {

/// Calls visit(pose_deg) for every (psi, theta, phi) of the range, at most step_deg apart on each axis.
template <typename Visit>
void for_each_pose_in(const RangeOfMotion& range, double step_deg, Visit&& visit) {
    const auto psi_values = range.abduction.samples(step_deg);
    const auto theta_values = range.dorsiflexion.samples(step_deg);
    const auto phi_values = range.eversion.samples(step_deg);
    for (double psi : psi_values) {
        for (double theta : theta_values) {
            for (double phi : phi_values) {
                visit(Eigen::Vector3d(psi, theta, phi));
            }
        }
    }
}

}  // namespace talus::kinematics
