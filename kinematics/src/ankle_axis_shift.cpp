#include "talus/kinematics/ankle_axis_shift.hpp"

#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {

Eigen::Vector3d ankle_axis_point_m(const Mechanism& mechanism, double ankle_axis_height_m) {
    return {0.0, 0.0, mechanism.load_cases.foot_plate.surface_height_m + ankle_axis_height_m};
}

AnkleAxisShift ankle_axis_shift(const Mechanism& mechanism, const Angles& angles_rad,
                                double ankle_axis_height_m) {
    const Eigen::Vector3d a_platform = ankle_axis_point_m(mechanism, ankle_axis_height_m);
    AnkleAxisShift shift;
    shift.neutral_m = mechanism.pivot_m + a_platform;
    shift.displaced_m = mechanism.pivot_m + rotation_matrix(angles_rad) * a_platform;
    return shift;
}

}  // namespace talus::kinematics
