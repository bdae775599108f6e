#pragma once
// Device profiles and plans the sessions tests build on.
#include <filesystem>
#include <string>

#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::testing {

/// resources/devices/default.json as shipped.
kinematics::DeviceProfile default_profile();
/// The shipped default device: its joints are turned so that no pose of the clinical range is near a
/// singular one, so that every limit but the one a test targets is met.
kinematics::DeviceProfile well_conditioned_profile();
/// resources/devices/paper.json: the paper's layout, singular at neutral (abduction is not driven there).
kinematics::DeviceProfile paper_profile();
/// A plan with one exercise of the given movement, range and speed.
sessions::SessionPlan single_exercise_plan(sessions::Movement movement, double from_deg, double to_deg,
                                           double speed_deg_s, int repetitions = 1);
/// A fresh path under the test temporary directory (nothing created yet).
std::filesystem::path temp_path(const std::string& name);

}  // namespace talus::testing
