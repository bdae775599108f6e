// Issue 23.2's other half: the tracking bound grows with the device's speed. A drive at its top speed lags
// its command by up to StreamerOptions::tracking_lag_s, so on a device far faster than the shipped one the
// fixed 3 mm bound faulted valid plans (docs/plan-limits.md); on the shipped one the bound stays 3 mm.
#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/played_run.hpp"
#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 2.0;

TEST(TrackingBound, AFastDevicesBoundGrowsWithItsSpeedAndAValidFastPlanCompletes) {
    kinematics::DeviceProfile profile = testing::default_profile();
    profile.max_actuator_speed_m_s = 0.5;
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    SimulatedDeviceConfig config = simulated_device_for(mechanism, kTimeScale);
    config.actuators.lag_time_constant_s = 0.025;  // a drive that lags as far as the bound allows for
    ProtocolDriver driver(std::make_unique<LoopbackLink>(config, kTimeScale), mechanism);
    const sessions::SessionPlan plan =
        testing::single_exercise_plan(sessions::Movement::kDorsiflexion, -15.0, 25.0, 120.0, 3);
    const sessions::Trajectory expanded =
        sessions::expand_plan(plan, mechanism, kinematics::FootSide::kRight);
    ASSERT_TRUE(sessions::validate_trajectory(plan, expanded, profile, mechanism).valid());
    StreamerOptions options;
    options.time_scale = kTimeScale;
    options.watchdog_bound = std::chrono::milliseconds(200);
    const testing::PlayedRun played = testing::play_run(driver, expanded, options, "fast-device");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_NEAR(played.outcome.progress.tracking_bound_m, 0.5 * options.tracking_lag_s, 1e-12);
    EXPECT_TRUE(played.has_event("tracking bound 15.0 mm"));
}

TEST(TrackingBound, TheShippedDevicesBoundStaysThreeMillimetres) {
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    ProtocolDriver driver(
        std::make_unique<LoopbackLink>(simulated_device_for(mechanism, kTimeScale), kTimeScale), mechanism);
    StreamerOptions options;
    options.time_scale = kTimeScale;
    const testing::PlayedRun played = testing::play_run(
        driver, testing::validated_trajectory(mechanism, testing::gentle_plan(1)), options, "shipped-device");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_DOUBLE_EQ(played.outcome.progress.tracking_bound_m, 0.003);
}

}  // namespace
}  // namespace talus::device
