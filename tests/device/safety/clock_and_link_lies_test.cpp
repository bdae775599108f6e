// Issue 23.7, the device layer's holes: a device clock off by more than 200 ppm faulted every long session
// blaming the host; device times near the top of the 64-bit range overflowed into negative frame times;
// half the answers corrupted for a whole run still completed; faults at set-up left no reason in the
// run's events (the store keeps no outcome's reason).
#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/played_run.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::device {
namespace {

StreamerOptions options_at(double time_scale) {
    StreamerOptions options;
    options.time_scale = time_scale;
    options.watchdog_bound = std::chrono::milliseconds(200);
    return options;
}

testing::PlayedRun play_on(testing::LoopbackHost& sim, const sessions::SessionPlan& plan, double time_scale,
                           const std::string& name) {
    return testing::play_run(*sim.driver, testing::validated_trajectory(sim.mechanism, plan),
                             options_at(time_scale), name);
}

TEST(DeviceClockRate, AVersion2DeviceWhoseClockRuns2000PpmFastPlaysALongSession) {
    // A cheap oscillator, well within what the schedule now follows; it used to fall behind it at 200 ppm.
    constexpr double kScale = 8.0;
    testing::LoopbackHost sim(kScale, [](SimulatedDeviceConfig& config) {
        config.protocol_version = 2;
        config.clock_rate_ppm = 2000.0;
    });
    const testing::PlayedRun played =
        play_on(sim, testing::dorsiflexion_sweep_plan(24), kScale, "clock-2000ppm");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
}

TEST(DeviceClockRate, AClockFurtherOffThanAnyCrystalIsRefusedNamingItsRate) {
    constexpr double kScale = 8.0;
    testing::LoopbackHost sim(kScale, [](SimulatedDeviceConfig& config) {
        config.protocol_version = 2;
        config.clock_rate_ppm = 8000.0;
    });
    const testing::PlayedRun played =
        play_on(sim, testing::dorsiflexion_sweep_plan(24), kScale, "clock-8000ppm");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("ppm from the host's"), std::string::npos) << played.outcome.reason;
}

TEST(DeviceClockRange, AClockNearTheTopOfItsSixtyFourBitsIsRefusedBeforeAnythingIsQueued) {
    testing::LoopbackHost sim(4.0, [](SimulatedDeviceConfig& config) {
        config.protocol_version = 2;
        config.time_stamp_offset_s = 9'223'372'036'800.0;  // 2^63 us is 9 223 372 036 854.775807 s
    });
    const testing::PlayedRun played = play_on(sim, testing::dorsiflexion_sweep_plan(1), 4.0, "clock-top");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("the device's clock reads"), std::string::npos)
        << played.outcome.reason;
    EXPECT_EQ(sim.link->device().setpoints_received(), 0u);
}

TEST(CorruptedLinesRate, HalfTheLinesCorruptedForAWholeRunIsAFault) {
    testing::LoopbackHost sim(4.0);
    sim.link->device().schedule({SimulatedFaultKind::kGarbleEvery, 2.0, 0.5});
    const testing::PlayedRun played = play_on(sim, testing::dorsiflexion_sweep_plan(2), 4.0, "garble-half");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("corrupted"), std::string::npos) << played.outcome.reason;
}

TEST(CorruptedLinesRate, AnOccasionalCorruptedLineIsExcused) {
    // Guards: one line in fifty corrupted (a noisy cable) keeps playing.
    testing::LoopbackHost sim(4.0);
    sim.link->device().schedule({SimulatedFaultKind::kGarbleEvery, 50.0, 0.5});
    const testing::PlayedRun played = play_on(sim, testing::dorsiflexion_sweep_plan(2), 4.0, "garble-rare");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
}

TEST(SetUpFault, ARunTheDeviceCannotPlayAsSetUpSaysWhyInItsEvents) {
    testing::LoopbackHost sim(4.0, [](SimulatedDeviceConfig& config) { config.max_rate_hz = 50.0; });
    const testing::PlayedRun played = play_on(sim, testing::dorsiflexion_sweep_plan(1, 100.0), 4.0, "setup");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    const std::vector<sessions::RunEvent> faults = played.events_of(sessions::EventKind::kFault);
    ASSERT_EQ(faults.size(), 1u);
    EXPECT_NE(faults[0].message.find("above what the device accepts"), std::string::npos)
        << faults[0].message;
    EXPECT_EQ(faults[0].args.at("cause"), sessions::event_code::fault_cause::kSetup);
    // Nothing of it was commanded: not halted, and no halt to confirm.
    EXPECT_NE(sim.link->device().state(), DeviceState::kEmergencyStopped);
}

}  // namespace
}  // namespace talus::device
