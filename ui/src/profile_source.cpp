#include "talus/ui/profile_source.hpp"

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::ui {

bool is_builtin_profile(const QString& source) {
    return source == kBuiltinDefaultProfile || source == kBuiltinPaperProfile;
}

kinematics::DeviceProfile load_profile(const QString& source) {
    if (source == kBuiltinDefaultProfile) {
        return kinematics::parse_device_profile(resources::default_device_profile_json());
    }
    if (source == kBuiltinPaperProfile) {
        return kinematics::parse_device_profile(resources::paper_device_profile_json());
    }
    if (source.trimmed().isEmpty()) {
        throw kinematics::ProfileError("", "no device profile file was chosen");
    }
    kinematics::DeviceProfile profile = kinematics::load_device_profile(source.toStdString());
    kinematics::validate_device_profile(profile);
    return profile;
}

}  // namespace talus::ui
