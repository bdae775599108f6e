#pragma once
#include "argument_list.hpp"
#include "talus/kinematics/device_profile.hpp"

namespace talus::cli {

/// The profile named by --profile FILE, or the default device profile embedded in the program.
/// Throws kinematics::ProfileError (exit 2) for a file that is missing or malformed.
kinematics::DeviceProfile profile_from_option(const ArgumentList& arguments);

}  // namespace talus::cli
