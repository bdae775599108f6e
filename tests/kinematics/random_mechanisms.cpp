#include "random_mechanisms.hpp"

#include <string>

#include "talus/kinematics/device_profile_json.hpp"

namespace talus::testing {

kinematics::DeviceProfile shipped_profile(const char* name) {
    return kinematics::load_device_profile(std::string(TALUS_RESOURCE_DIR) + "/devices/" + name + ".json");
}

kinematics::DeviceProfile RandomMechanisms::profile() {
    kinematics::DeviceProfile p;
    p.name = "random";
    p.base_radius_m = uniform(0.05, 0.25);
    p.platform_radius_m = uniform(0.05, 0.25);
    p.pivot_height_m = uniform(0.15, 0.35);
    p.stroke_min_m = p.pivot_height_m * uniform(0.5, 0.9);
    p.stroke_max_m = p.pivot_height_m * uniform(1.2, 1.8);
    p.platform_joint_offset_deg = uniform(-50.0, 50.0);
    return p;
}

kinematics::Pose RandomMechanisms::pose(const kinematics::Mechanism& mechanism, double limit_deg) {
    kinematics::Pose pose;
    pose.position_m =
        mechanism.pivot_m + Eigen::Vector3d(uniform(-0.05, 0.05), uniform(-0.05, 0.05), uniform(-0.05, 0.05));
    pose.angles_rad = kinematics::angles_from_degrees(
        uniform(-limit_deg, limit_deg), uniform(-limit_deg, limit_deg), uniform(-limit_deg, limit_deg));
    return pose;
}

}  // namespace talus::testing
