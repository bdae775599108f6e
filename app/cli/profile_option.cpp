#include "profile_option.hpp"

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::cli {

kinematics::DeviceProfile profile_from_option(const ArgumentList& arguments) {
    if (const auto file = arguments.option("profile")) {
        return kinematics::load_device_profile(*file);
    }
    return kinematics::parse_device_profile(resources::default_device_profile_json());
}

}  // namespace talus::cli
