// Issue 23.1: an emergency stop the device never confirmed is not a platform stopped. A device that answers
// the stop frame still moving, or never answers it, ends the run in a fault of its own ("the device did not
// confirm the emergency stop: use the hardware stop"), whether the halt was the clinician's or a fault's,
// on every protocol version. Before, the run's outcome said "emergency stop by the user" and the console
// told the clinician that the platform was halted.
#include <thread>

#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/played_run.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 4.0;

struct StopLie {
    const char* name;
    SimulatedFaultKind kind;
    const char* why;  // the halt_unconfirmed fault's why arg
};

class UnconfirmedHaltTest : public ::testing::TestWithParam<std::tuple<StopLie, int>> {
  protected:
    StreamerOptions options;
    void SetUp() override {
        options.time_scale = kTimeScale;
        options.watchdog_bound = std::chrono::milliseconds(200);
    }
};

/// Presses the emergency stop once the run has played half a second of its plan.
void press_stop_while_playing(Streamer& streamer) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (streamer.progress().plan_time_s < 0.5 && !streamer.finished() &&
           std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    streamer.emergency_stop();
}

TEST_P(UnconfirmedHaltTest, AnEmergencyStopTheDeviceDoesNotConfirmIsAFaultOfItsOwn) {
    const auto& [lie, version] = GetParam();
    testing::LoopbackHost sim(kTimeScale, [version = version](SimulatedDeviceConfig& config) {
        config.protocol_version = version;
    });
    sim.link->device().schedule({lie.kind, 0.0, 0.0});
    const sessions::Trajectory plan =
        testing::validated_trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(2));
    const testing::PlayedRun played = testing::play_run(
        *sim.driver, plan, options, std::string("unconfirmed-") + lie.name, press_stop_while_playing);

    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("did not confirm the emergency stop"), std::string::npos)
        << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("use the hardware stop"), std::string::npos);
    EXPECT_NE(played.outcome.reason.find("emergency stop by the user"), std::string::npos)
        << "the reason should keep what the halt was for: " << played.outcome.reason;
    ASSERT_TRUE(played.outcome.fault.contains("cause"));
    EXPECT_EQ(played.outcome.fault.at("cause"), sessions::event_code::fault_cause::kHaltUnconfirmed);
    EXPECT_EQ(played.outcome.fault.at("why"), lie.why);
    EXPECT_EQ(played.outcome.fault.at("halted_for"), "emergency_stop");
    // Both are in the log: the clinician's stop, and the device's failure to confirm it.
    EXPECT_FALSE(played.events_of(sessions::EventKind::kEmergencyStop).empty());
    bool recorded = false;
    for (const sessions::RunEvent& fault : played.events_of(sessions::EventKind::kFault)) {
        recorded = recorded ||
                   (fault.code == sessions::event_code::kDeviceFault && fault.args == played.outcome.fault);
    }
    EXPECT_TRUE(recorded) << "no halt_unconfirmed fault event";
    // The lie is real: the simulated platform did not halt.
    EXPECT_NE(sim.link->device().state(), DeviceState::kEmergencyStopped);
}

INSTANTIATE_TEST_SUITE_P(
    LiesAndVersions, UnconfirmedHaltTest,
    ::testing::Combine(::testing::Values(StopLie{"ignore_stop", SimulatedFaultKind::kIgnoreStop,
                                                 "not_halted"},
                                         StopLie{"mute_stop", SimulatedFaultKind::kMuteStop, "no_answer"}),
                       ::testing::Values(1, 2, 3)),
    [](const auto& info) {
        return std::string(std::get<0>(info.param).name) + "_version" +
               std::to_string(std::get<1>(info.param));
    });

TEST(UnconfirmedHalt, AFaultsHaltTheDeviceDoesNotConfirmSaysSoAndKeepsTheFaultsCause) {
    testing::LoopbackHost sim(kTimeScale);
    StreamerOptions options;
    options.time_scale = kTimeScale;
    options.watchdog_bound = std::chrono::milliseconds(200);
    sim.link->device().schedule({SimulatedFaultKind::kIgnoreStop, 0.0, 0.0});
    sim.link->device().schedule({SimulatedFaultKind::kStall, 2, 0.5});
    const sessions::Trajectory plan =
        testing::validated_trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(2));
    const testing::PlayedRun played = testing::play_run(*sim.driver, plan, options, "unconfirmed-fault");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault);
    EXPECT_EQ(played.outcome.fault.at("cause"), sessions::event_code::fault_cause::kHaltUnconfirmed);
    EXPECT_EQ(played.outcome.fault.at("halted_for"), "device_fault");
    EXPECT_EQ(played.outcome.fault.at("halted_for_cause"), sessions::event_code::fault_cause::kNotFollowing);
    EXPECT_NE(played.outcome.reason.find("stalled actuator"), std::string::npos) << played.outcome.reason;
}

TEST(UnconfirmedHalt, AnHonestDeviceConfirmsAndTheOutcomeStaysTheClinicians) {
    // Guards: the confirmation costs an honest device nothing.
    for (const int version : {1, 2, 3}) {
        testing::LoopbackHost sim(
            kTimeScale, [version](SimulatedDeviceConfig& config) { config.protocol_version = version; });
        StreamerOptions options;
        options.time_scale = kTimeScale;
        const sessions::Trajectory plan =
            testing::validated_trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(2));
        const testing::PlayedRun played =
            testing::play_run(*sim.driver, plan, options, "confirmed", press_stop_while_playing);
        EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kEmergencyStop)
            << "version " << version << ": " << played.outcome.reason;
        EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
    }
}

}  // namespace
}  // namespace talus::device
