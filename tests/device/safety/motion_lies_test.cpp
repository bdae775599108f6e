// Issue 23.2 and 23.3: a run completes only if the platform followed the motion, and a version 2 run's end
// is checked. A plan whose whole travel is smaller than the 3 mm tracking bound (a gentle +-1 degree
// warm-up) used to complete on a platform that never moved; a version 2 device that reported a leg 10 mm
// off after the last setpoint was queued completed too, since the answers to heartbeats were logged but
// never judged.
#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/played_run.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/run_event_code.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 4.0;

/// +-1 degree of dorsiflexion at 2 deg/s: each leg moves well under the tracking bound.
sessions::SessionPlan warm_up_plan() {
    sessions::SessionPlan plan =
        testing::single_exercise_plan(sessions::Movement::kDorsiflexion, -1.0, 1.0, 2.0, 2);
    plan.name = "warm-up";
    return plan;
}

StreamerOptions options_at_scale() {
    StreamerOptions options;
    options.time_scale = kTimeScale;
    options.watchdog_bound = std::chrono::milliseconds(200);
    return options;
}

class MotionLiesTest : public ::testing::TestWithParam<int> {};

TEST_P(MotionLiesTest, AWarmUpOnAPlatformThatNeverMovesDoesNotComplete) {
    const int version = GetParam();
    testing::LoopbackHost sim(
        kTimeScale, [version](SimulatedDeviceConfig& config) { config.protocol_version = version; });
    const sessions::Trajectory plan = testing::validated_trajectory(sim.mechanism, warm_up_plan());
    // The plan really is smaller than the tracking bound: the old check alone could never see it.
    double widest_m = 0.0;
    for (const sessions::TrajectorySample& sample : plan.samples) {
        widest_m =
            std::max(widest_m, (sample.lengths_m - plan.samples.front().lengths_m).cwiseAbs().maxCoeff());
    }
    ASSERT_LT(widest_m, 0.003);
    sim.link->device().schedule({SimulatedFaultKind::kFreeze, 0.0, 0.0});
    const testing::PlayedRun played = testing::play_run(*sim.driver, plan, options_at_scale(), "frozen");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    ASSERT_TRUE(played.outcome.fault.contains("cause")) << played.outcome.reason;
    EXPECT_EQ(played.outcome.fault.at("cause"), sessions::event_code::fault_cause::kMotionNotFollowed)
        << played.outcome.reason;
    EXPECT_NE(played.outcome.reason.find("did not follow the motion"), std::string::npos)
        << played.outcome.reason;
    EXPECT_FALSE(played.has_event("completed"));
}

TEST_P(MotionLiesTest, TheSameWarmUpCompletesOnAPlatformThatMoves) {
    // Guards: the following check must not refuse an honest drive with its lag and its sensor noise.
    const int version = GetParam();
    testing::LoopbackHost sim(
        kTimeScale, [version](SimulatedDeviceConfig& config) { config.protocol_version = version; });
    const sessions::Trajectory plan = testing::validated_trajectory(sim.mechanism, warm_up_plan());
    const testing::PlayedRun played = testing::play_run(*sim.driver, plan, options_at_scale(), "warm-up");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
}

INSTANTIATE_TEST_SUITE_P(Versions, MotionLiesTest, ::testing::Values(1, 2, 3),
                         [](const auto& info) { return "Version" + std::to_string(info.param); });

TEST(TimedRunEnd, ALegReportedOffAfterTheLastSetpointWasQueuedIsAFault) {
    testing::LoopbackHost sim(kTimeScale, [](SimulatedDeviceConfig& config) { config.protocol_version = 2; });
    const sessions::Trajectory plan =
        testing::validated_trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(1));
    // Faults are timed from the first setpoint the device takes; the last one is queued the plan's length
    // (after a 0.2 s lead-in) later, a lead ahead of its time. From just after it, only heartbeats are
    // answered.
    const double last_queued_s = 0.2 + plan.duration_s();
    sim.link->device().schedule({SimulatedFaultKind::kOffsetLength, 0.010, last_queued_s + 0.03});
    const testing::PlayedRun played = testing::play_run(*sim.driver, plan, options_at_scale(), "timed-end");
    EXPECT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault) << played.outcome.reason;
    ASSERT_TRUE(played.outcome.fault.contains("cause")) << played.outcome.reason;
    EXPECT_EQ(played.outcome.fault.at("cause"), sessions::event_code::fault_cause::kNotFollowing)
        << played.outcome.reason;
    EXPECT_EQ(played.outcome.fault.at("actuator"), "1");
}

TEST(TimedRunEnd, AnHonestVersion2RunEndsOnlyOnceTheDeviceSaysItHoldsAtTheLastSetpoint) {
    testing::LoopbackHost sim(kTimeScale, [](SimulatedDeviceConfig& config) { config.protocol_version = 2; });
    const sessions::Trajectory plan =
        testing::validated_trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(1));
    const testing::PlayedRun played =
        testing::play_run(*sim.driver, plan, options_at_scale(), "timed-honest");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_EQ(sim.link->device().state(), DeviceState::kReady);
}

}  // namespace
}  // namespace talus::device
