#pragma once
// Files from resources/ compiled into the programs, so that they start on the shipped defaults wherever
// they are run from. Generated from the files themselves at build time (resources/CMakeLists.txt).
#include <string_view>

namespace talus::resources {

/// resources/devices/default.json: the console's own device.
std::string_view default_device_profile_json();
/// resources/devices/paper.json: the geometry fitted to the paper's workspace.
std::string_view paper_device_profile_json();

}  // namespace talus::resources
