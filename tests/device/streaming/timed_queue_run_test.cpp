// Runs with a protocol version 2 device in this process (LoopbackLink: the whole protocol, no tty): the
// motion queued ahead on the device's clock, a version 1 device still played setpoint by setpoint, a pause
// that replaces the queued future, and host stalls, made on purpose by a child process that stops this one,
// judged on what the simulated actuators executed.
#include <thread>

#include <gtest/gtest.h>

#include "support/executed_motion.hpp"
#include "support/host_staller.hpp"
#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/played_run.hpp"
#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::device {
namespace {

using Played = testing::PlayedRun;

Played play(Driver& driver, const sessions::Trajectory& plan, const StreamerOptions& options,
            const std::string& name, const std::function<void(Streamer&)>& during = {}) {
    return testing::play_run(driver, plan, options, name, during);
}

void ideal_recording_drive(SimulatedDeviceConfig& config) {
    config.actuators.lag_time_constant_s = 0.0;
    config.actuators.noise_sd_m = 0.0;
    config.record_execution = true;
}

class TimedQueueRunTest : public ::testing::Test {
  protected:
    StreamerOptions options;

    sessions::Trajectory trajectory(const kinematics::Mechanism& mechanism,
                                    const sessions::SessionPlan& plan) {
        return testing::validated_trajectory(mechanism, plan);
    }
};

TEST_F(TimedQueueRunTest, PlaysOnTheDevicesClockAndLogsItsEstimate) {
    testing::LoopbackHost sim(4.0);
    options.time_scale = 4.0;
    options.watchdog_bound = std::chrono::milliseconds(400);
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(1));
    const Played played = play(*sim.driver, plan, options, "timed");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_TRUE(played.has_event("setpoints queued 100 ms ahead")) << "no queue note";
    EXPECT_TRUE(played.has_event("device clock: offset")) << "no clock estimate";
    // Logged when due: one sample a period, in order, each measured once the device executes it.
    ASSERT_EQ(static_cast<std::int64_t>(played.samples.size()), played.outcome.progress.setpoints_sent);
    std::size_t measured = 0;
    for (std::size_t i = 0; i < played.samples.size(); ++i) {
        ASSERT_EQ(played.samples[i].sequence, static_cast<std::int64_t>(i));
        if (i > 0) {
            ASSERT_NEAR(played.samples[i].commanded.t_s - played.samples[i - 1].commanded.t_s, 0.01, 1e-9)
                << i;
        }
        measured += played.samples[i].measured_lengths_m.has_value();
    }
    EXPECT_GT(measured, played.samples.size() * 8 / 10);
    EXPECT_FALSE(sim.link->device().queue().active());  // the last one was marked last: nothing left
    EXPECT_EQ(sim.link->device().fault_bits(), 0u);
}

TEST_F(TimedQueueRunTest, AVersionOneDeviceStillPlaysSetpointsAsTheyArrive) {
    testing::LoopbackHost sim(4.0, [](SimulatedDeviceConfig& config) { config.protocol_version = 1; });
    options.time_scale = 4.0;
    options.watchdog_bound = std::chrono::milliseconds(400);
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(1));
    const Played played = play(*sim.driver, plan, options, "v1");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_FALSE(played.has_event("setpoints queued"));
    EXPECT_FALSE(played.has_event("device clock"));
    EXPECT_EQ(sim.driver->capabilities().protocol_version, 1);
    EXPECT_GE(played.samples.size(), plan.samples.size());
}

TEST_F(TimedQueueRunTest, AHostThatAsksForVersionOneGetsItFromAVersionTwoDevice) {
    testing::LoopbackHost sim(4.0);
    ProtocolDriverOptions v1;
    v1.max_protocol_version = 1;
    ProtocolDriver driver(std::make_unique<LoopbackLink>(simulated_device_for(sim.mechanism, 4.0), 4.0),
                          sim.mechanism, v1);
    options.time_scale = 4.0;
    options.watchdog_bound = std::chrono::milliseconds(400);
    const Played played =
        play(driver, trajectory(sim.mechanism, testing::gentle_plan(1)), options, "asked-v1");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_FALSE(played.has_event("setpoints queued"));
}

TEST_F(TimedQueueRunTest, APauseReplacesTheQueuedFutureWithTheRampToAHold) {
    testing::LoopbackHost sim(2.0);
    options.time_scale = 2.0;
    options.watchdog_bound = std::chrono::milliseconds(400);
    options.queue_lead_s = 0.3;  // long, so that a pause that waited for the queue would show
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::dorsiflexion_sweep_plan(2));
    double asked_at_s = 0.0;
    const Played played = play(*sim.driver, plan, options, "pause", [&](Streamer& streamer) {
        while (streamer.progress().state != StreamerState::kPlaying && !streamer.finished()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(600));
        asked_at_s = streamer.progress().run_time_s;
        streamer.pause();
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        streamer.resume();
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        streamer.stop();
    });
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kStopped) << played.outcome.reason;
    double paused_at_s = -1.0;
    for (const auto& stored : played.events) {
        if (stored.event.kind == sessions::EventKind::kPause) {
            paused_at_s = stored.event.t_s;
        }
    }
    ASSERT_GE(paused_at_s, 0.0);
    // The ramp starts a cut margin after the pause was asked for, not a lead (0.3 s) later.
    EXPECT_LT(paused_at_s - asked_at_s, 0.1) << "asked at " << asked_at_s << " s, paused at " << paused_at_s;
    // What was logged is what the device executed: one sample a period, never two for one time.
    for (std::size_t i = 1; i < played.samples.size(); ++i) {
        ASSERT_NEAR(played.samples[i].commanded.t_s - played.samples[i - 1].commanded.t_s, 0.01, 1e-9) << i;
        ASSERT_EQ(played.samples[i].sequence, static_cast<std::int64_t>(i));
    }
    EXPECT_TRUE(played.has_event("at neutral"));
}

TEST_F(TimedQueueRunTest, HostStallsShorterThanTheLeadNeverReachTheMotors) {
    testing::LoopbackHost sim(1.0, ideal_recording_drive);
    options.watchdog_bound = std::chrono::milliseconds(300);
    options.realtime_priority = 0;
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::gentle_plan(1));
    Played played;
    {
        testing::HostStaller staller(std::chrono::milliseconds(50), std::chrono::milliseconds(150));
        played = play(*sim.driver, plan, options, "stalled-v2");
    }
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_GT(played.outcome.progress.max_lateness_ms, 40.0);  // the stalls did happen
    const testing::MotionMatch match =
        testing::match_motion(testing::executed_ticks(sim.link->device().take_executed()), played.samples);
    EXPECT_GT(match.ticks, 2000u);
    EXPECT_LT(match.max_error_m, 10e-6) << "offset " << match.offset_s;
    EXPECT_LE(match.max_timing_error_s, 0.001);  // one device tick
    EXPECT_LE(match.longest_standstill_s, 0.0021);
}

TEST_F(TimedQueueRunTest, UnderVersionOneTheSameStallsShowInTheMotion) {
    testing::LoopbackHost sim(1.0, [](SimulatedDeviceConfig& config) {
        ideal_recording_drive(config);
        config.protocol_version = 1;
    });
    options.watchdog_bound = std::chrono::milliseconds(300);
    options.realtime_priority = 0;
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::gentle_plan(1));
    Played played;
    {
        testing::HostStaller staller(std::chrono::milliseconds(50), std::chrono::milliseconds(150));
        played = play(*sim.driver, plan, options, "stalled-v1");
    }
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    const testing::MotionMatch match =
        testing::match_motion(testing::executed_ticks(sim.link->device().take_executed()), played.samples);
    EXPECT_GT(match.max_error_m, 50e-6);
    EXPECT_GE(match.longest_standstill_s, 0.040);  // the 50 ms stalls, in the motion
}

TEST_F(TimedQueueRunTest, AStallLongerThanTheLeadRunsTheQueueDryAndFaults) {
    testing::LoopbackHost sim(1.0, ideal_recording_drive);
    options.watchdog_bound = std::chrono::milliseconds(2000);  // so that the queue, not the watchdog, trips
    options.realtime_priority = 0;
    options.queue_lead_s = 0.05;
    const sessions::Trajectory plan = trajectory(sim.mechanism, testing::gentle_plan(1));
    Played played;
    {
        testing::HostStaller staller(std::chrono::milliseconds(250), std::chrono::milliseconds(700));
        played = play(*sim.driver, plan, options, "dry");
    }
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kDeviceFault);
    // Which the host reads first when it wakes is a race it cannot win: its own check of the queue ("ran
    // dry"), the feedback carrying the latched fault, or the device's refusal of the first frame it sent
    // after the device halted. Each ends the run in a fault; the device's latched bit says why.
    EXPECT_TRUE(played.outcome.reason.find("queue_underrun") != std::string::npos ||
                played.outcome.reason.find("ran dry") != std::string::npos ||
                played.outcome.reason.find("halted") != std::string::npos)
        << played.outcome.reason;
    EXPECT_TRUE(sim.link->device().fault_bits() & fault_bit::kQueueUnderrun);
}

}  // namespace
}  // namespace talus::device
