#include "test_profiles.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::testing {

kinematics::DeviceProfile default_profile() {
    return kinematics::parse_device_profile(resources::default_device_profile_json());
}

kinematics::DeviceProfile well_conditioned_profile() {
    return default_profile();
}

kinematics::DeviceProfile paper_profile() {
    return kinematics::parse_device_profile(resources::paper_device_profile_json());
}

sessions::SessionPlan single_exercise_plan(sessions::Movement movement, double from_deg, double to_deg,
                                           double speed_deg_s, int repetitions) {
    sessions::SessionPlan plan;
    plan.name = "test";
    sessions::Exercise exercise;
    exercise.movement = movement;
    exercise.from_deg = from_deg;
    exercise.to_deg = to_deg;
    exercise.speed_deg_s = speed_deg_s;
    exercise.repetitions = repetitions;
    plan.exercises.push_back(exercise);
    return plan;
}

std::filesystem::path temp_path(const std::string& name) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path directory = std::filesystem::temp_directory_path() /
                                            ("talus-sessions-" + std::to_string(::getpid())) /
                                            (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::create_directories(directory);
    const std::filesystem::path path = directory / name;
    std::filesystem::remove(path);
    std::filesystem::remove(path.string() + "-wal");
    std::filesystem::remove(path.string() + "-shm");
    return path;
}

}  // namespace talus::testing
