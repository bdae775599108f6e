// The host must not trust the device: a simulated platform that lies on the wire (acknowledges frames it was
// never sent, repeats an old acknowledgement, floods, skips answers, hides latched faults behind "moving",
// runs its clock backwards or far ahead, reports lengths no leg can have) is a real peer speaking the
// protocol through the LoopbackLink. Whatever it does, the run ends in a fault, with an emergency stop and a
// reason that says what was wrong, and never hangs.
#include <thread>

#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/scratch_run.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 4.0;
/// Far more than any of these runs takes (a run that has not ended by then never will): it only turns a
/// hang into a failure.
constexpr auto kHangLimit = std::chrono::seconds(30);

struct Lie {
    const char* name;
    SimulatedFaultKind kind;
    double argument;
    const char* reason;  // in the outcome's reason
};

class LyingDeviceTest : public ::testing::TestWithParam<Lie> {
  protected:
    testing::LoopbackHost sim{kTimeScale};
    const kinematics::Mechanism& mechanism = sim.mechanism;
    StreamerOptions options;

    void SetUp() override {
        options.time_scale = kTimeScale;
        options.watchdog_bound = std::chrono::milliseconds(200);
    }

    sessions::Trajectory trajectory(int repetitions) {
        const sessions::SessionPlan plan = testing::dorsiflexion_sweep_plan(repetitions);
        return sessions::expand_plan(plan, mechanism, kinematics::FootSide::kRight);
    }
};

/// The run's outcome, or a failure when it did not end: then it is ended by an emergency stop.
StreamOutcome finish(Streamer& streamer) {
    const auto deadline = std::chrono::steady_clock::now() + kHangLimit;
    while (!streamer.finished() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const bool ended = streamer.finished();
    const StreamProgress at_the_limit = streamer.progress();
    if (!ended) {
        streamer.emergency_stop();
    }
    EXPECT_TRUE(ended) << "the run did not end by itself within " << kHangLimit.count()
                       << " s: " << streamer_state_name(at_the_limit.state) << " at plan time "
                       << at_the_limit.plan_time_s << " of " << at_the_limit.plan_duration_s << " s";
    return streamer.wait();
}

bool has_fault_event(const std::vector<sessions::StoredEvent>& events, const std::string& containing) {
    for (const auto& stored : events) {
        if (stored.event.kind == sessions::EventKind::kFault &&
            stored.event.message.find(containing) != std::string::npos) {
            return true;
        }
    }
    return false;
}

TEST_P(LyingDeviceTest, EndsInAFaultWithAnEmergencyStop) {
    const Lie& lie = GetParam();
    testing::ScratchRun scratch(std::string("lie-") + lie.name);
    sim.link->device().schedule({lie.kind, lie.argument, 1.0});
    Streamer streamer(*sim.driver, trajectory(2), scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault) << outcome.reason;
    EXPECT_NE(outcome.reason.find(lie.reason), std::string::npos) << outcome.reason;
    // It ended because of the lie (which came 1 s of device time after the first setpoint), not before it.
    EXPECT_GT(outcome.progress.setpoints_sent, 50);
    EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
    sessions::SessionStore& store = scratch.finish();
    EXPECT_EQ(store.integrity_check(), "ok");
    EXPECT_TRUE(has_fault_event(store.events(scratch.run_id()), lie.reason));
}

INSTANTIATE_TEST_SUITE_P(
    Lies, LyingDeviceTest,
    ::testing::Values(
        // ACK one ahead of the frame sent, lengths honest: the old host matched nothing and completed.
        Lie{"ack_ahead", SimulatedFaultKind::kAckAhead, 0, "never sent"},
        // ACK the same old frame over and over: the old host's watchdog was fed and the run never ended.
        Lie{"ack_stale", SimulatedFaultKind::kAckStale, 0, "stale"},
        // Hundreds of copies of an old frame a millisecond, besides honest answers.
        Lie{"flood", SimulatedFaultKind::kFlood, 0, "flood"},
        // Answers every other setpoint only: the old host dropped the unanswered ones unchecked.
        Lie{"skip_every_other_setpoint", SimulatedFaultKind::kSkipSetpoints, 2, "in order"},
        // Latched fault bits while still saying "moving".
        Lie{"fault_bits_while_moving", SimulatedFaultKind::kFaultBitsWhileMoving, 0, "actuator_stall"},
        Lie{"clock_backwards", SimulatedFaultKind::kClockBackwards, 0, "backwards"},
        Lie{"clock_jump", SimulatedFaultKind::kClockJump, 5.0, "jumped forward"},
        Lie{"absurd_lengths", SimulatedFaultKind::kAbsurdLengths, 0, "no leg can be"}),
    [](const auto& info) { return std::string(info.param.name); });

/// A version 2 device that announces a queue no controller has: refused at connect, naming the number.
struct AbsurdQueue {
    std::int64_t depth;
    double control_rate_hz;
    const char* reason;
};

class AbsurdQueueTest : public ::testing::TestWithParam<AbsurdQueue> {};

TEST_P(AbsurdQueueTest, IsRefusedAtConnectNamingWhatIsWrong) {
    const AbsurdQueue& absurd = GetParam();
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    SimulatedDeviceConfig config = simulated_device_for(mechanism);
    config.queue_depth = absurd.depth;
    config.control_rate_hz = absurd.control_rate_hz;
    ProtocolDriver driver(std::make_unique<LoopbackLink>(config), mechanism);
    try {
        driver.connect();
        FAIL() << "connected to a device announcing a queue of " << absurd.depth << " at "
               << absurd.control_rate_hz << " Hz";
    } catch (const DeviceError& error) {
        EXPECT_NE(std::string(error.what()).find(absurd.reason), std::string::npos) << error.what();
    }
    EXPECT_FALSE(driver.is_connected());
}

INSTANTIATE_TEST_SUITE_P(Depths, AbsurdQueueTest,
                         ::testing::Values(AbsurdQueue{0, 1000.0, "a queue of 0 timed setpoints"},
                                           AbsurdQueue{1, 1000.0, "a queue of 1 timed setpoints"},
                                           AbsurdQueue{-5, 1000.0, "a queue of -5 timed setpoints"},
                                           AbsurdQueue{1'000'000'000'000, 1000.0,
                                                       "a queue of 1000000000000 timed setpoints"},
                                           AbsurdQueue{256, 1e9, "a control rate of 1000000000 Hz"}));

TEST_F(LyingDeviceTest, AQueueTooShortForOnePeriodEndsTheRunSayingSo) {
    testing::LoopbackHost shallow(kTimeScale, [](SimulatedDeviceConfig& config) { config.queue_depth = 2; });
    testing::ScratchRun scratch("lie-shallow");
    Streamer streamer(*shallow.driver, trajectory(1), scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault) << outcome.reason;
    EXPECT_NE(outcome.reason.find("holds 2 setpoints"), std::string::npos) << outcome.reason;
}

TEST_F(LyingDeviceTest, ADeviceThatAnswersHeartbeatsButNotTheLastSetpointsFaults) {
    // Stops answering setpoints shortly before the plan ends, well within the watchdog bound, and answers
    // the heartbeats the host sends while it waits for those answers. The old host took a heartbeat's
    // answer as the end of the wait and called the run completed, with the last setpoints never checked.
    testing::ScratchRun scratch("lie-skip-last");
    options.watchdog_bound = std::chrono::milliseconds(400);
    const sessions::Trajectory plan = trajectory(1);
    // The lead-in from the homed pose (neutral) to the plan's first (neutral) takes its shortest, 0.2 s.
    const double last_setpoint_s = 0.2 + plan.duration_s();
    sim.link->device().schedule({SimulatedFaultKind::kSkipSetpoints, 1, last_setpoint_s - 0.3});
    Streamer streamer(*sim.driver, plan, scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault) << outcome.reason;
    EXPECT_NE(outcome.reason.find("setpoint"), std::string::npos) << outcome.reason;
    EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
}

TEST_F(LyingDeviceTest, StopEndsTheRunAgainstADeviceThatRepeatsAnOldAnswer) {
    // The old host waited at the plan's end for answers that never came, and its stop waited on the same.
    testing::ScratchRun scratch("lie-stop");
    sim.link->device().schedule({SimulatedFaultKind::kAckStale, 0, 1.0});
    Streamer streamer(*sim.driver, trajectory(1), scratch.log(), options);
    streamer.start();
    while (streamer.progress().fraction() < 1.0 && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    streamer.stop();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault) << outcome.reason;
}

/// A host that always wakes late: every read of the link takes longer than half the watchdog bound, as on
/// a machine too busy to give the streamer's thread its core. Its answers are then never held against the
/// device for lateness, but a device that does not answer at all must fault all the same.
class SluggishHostLink : public Link {
  public:
    SluggishHostLink(std::unique_ptr<Link> inner, std::chrono::milliseconds per_read)
        : inner_(std::move(inner)), per_read_(per_read) {}
    void open() override { inner_->open(); }
    void close() override { inner_->close(); }
    bool is_open() const override { return inner_->is_open(); }
    void write(std::string_view bytes) override { inner_->write(bytes); }
    std::string read_available() override {
        std::this_thread::sleep_for(per_read_);
        return inner_->read_available();
    }
    std::string read_waiting(int timeout_ms) override { return inner_->read_waiting(timeout_ms); }
    std::string name() const override { return inner_->name(); }

  private:
    std::unique_ptr<Link> inner_;
    std::chrono::milliseconds per_read_;
};

/// The streamer over a host that reads the link every `per_read` at best, the device doing `lie` (if any).
struct Sluggish {
    std::unique_ptr<ProtocolDriver> driver;
    SimulatedDevice* device;
};
Sluggish sluggish_driver(const kinematics::Mechanism& mechanism, std::chrono::milliseconds per_read) {
    auto loopback = std::make_unique<LoopbackLink>(simulated_device_for(mechanism, kTimeScale), kTimeScale);
    SimulatedDevice* device = &loopback->device();
    return {std::make_unique<ProtocolDriver>(
                std::make_unique<SluggishHostLink>(std::move(loopback), per_read), mechanism),
            device};
}

TEST_F(LyingDeviceTest, ATickWokenLateExcusesTheLatenessOfAnswers) {
    // Every answer is read 120 ms after its setpoint left, beyond the 100 ms bound: the host's fault.
    options.watchdog_bound = std::chrono::milliseconds(100);
    // Version 2: a queue longer than two of the host's reads (480 ms of session time each) apart.
    options.queue_lead_s = 1.5;
    Sluggish host = sluggish_driver(mechanism, std::chrono::milliseconds(120));
    testing::ScratchRun scratch("sluggish-honest");
    Streamer streamer(*host.driver, trajectory(2), scratch.log(), options);
    streamer.start();
    while (streamer.progress().setpoints_sent < 10 && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    streamer.stop();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kStopped) << outcome.reason;
    EXPECT_GE(outcome.progress.max_lateness_ms, 50.0);  // it really was late
}

TEST_F(LyingDeviceTest, ATickWokenLateDoesNotExcuseADeviceThatNeverAnswers) {
    options.watchdog_bound = std::chrono::milliseconds(100);
    options.queue_lead_s = 1.5;
    Sluggish host = sluggish_driver(mechanism, std::chrono::milliseconds(120));
    host.device->schedule({SimulatedFaultKind::kSkipSetpoints, 1, 2.0});
    testing::ScratchRun scratch("sluggish-silent");
    Streamer streamer(*host.driver, trajectory(2), scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = finish(streamer);
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault) << outcome.reason;
    EXPECT_TRUE(outcome.reason.find("no feedback") != std::string::npos ||
                outcome.reason.find("no answer") != std::string::npos)
        << outcome.reason;
    EXPECT_GE(outcome.progress.setpoints_sent, 3);  // it was playing when the device stopped answering
}

}  // namespace
}  // namespace talus::device
