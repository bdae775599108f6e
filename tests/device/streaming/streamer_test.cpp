// The streamer against the simulated device in this process (LoopbackLink: the whole protocol, no tty),
// time-scaled so that a run takes a fraction of its length.
#include "talus/device/streaming/streamer.hpp"

#include <functional>
#include <thread>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "support/loopback_host.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/scratch_run.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/validation_report_json.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 4.0;

class StreamerTest : public ::testing::Test {
  protected:
    testing::LoopbackHost sim{kTimeScale};
    const kinematics::Mechanism& mechanism = sim.mechanism;
    StreamerOptions options;

    void SetUp() override {
        options.time_scale = kTimeScale;
        // Generous for the runs that must complete on a busy 2-core machine; the fault tests tighten it.
        options.watchdog_bound = std::chrono::milliseconds(400);
    }

    sessions::Trajectory trajectory(int repetitions = 1, double rate_hz = 100.0) {
        const sessions::SessionPlan plan = testing::dorsiflexion_sweep_plan(repetitions, rate_hz);
        sessions::Trajectory expanded = sessions::expand_plan(plan, mechanism, kinematics::FootSide::kRight);
        const auto report =
            sessions::validate_trajectory(plan, expanded, testing::default_profile(), mechanism);
        EXPECT_TRUE(report.valid()) << sessions::validation_report_to_json(report);
        return expanded;
    }
};

/// Everything a finished run left in the store.
struct Logged {
    std::vector<sessions::LoggedSample> samples;
    std::vector<sessions::StoredEvent> events;
    std::string integrity;
    bool has_event(sessions::EventKind kind, const std::string& containing = "") const {
        for (const auto& stored : events) {
            if (stored.event.kind == kind && stored.event.message.find(containing) != std::string::npos) {
                return true;
            }
        }
        return false;
    }
};

Logged read_back(testing::ScratchRun& scratch) {
    sessions::SessionStore& store = scratch.finish();
    return {store.samples(scratch.run_id()), store.events(scratch.run_id()), store.integrity_check()};
}

void expect_nothing_lost(const Logged& logged, const StreamOutcome& outcome) {
    EXPECT_EQ(logged.integrity, "ok");
    ASSERT_EQ(static_cast<std::int64_t>(logged.samples.size()), outcome.progress.setpoints_sent);
    for (std::size_t i = 0; i < logged.samples.size(); ++i) {
        ASSERT_EQ(logged.samples[i].sequence, static_cast<std::int64_t>(i));
    }
    std::size_t measured = 0;
    for (const auto& sample : logged.samples) {
        measured += sample.measured_lengths_m.has_value();
    }
    // Every answered setpoint has its measurement; only those still in flight at the end may lack one: with
    // a version 2 device that is the queue's lead (0.1 s, kTimeScale session seconds per second, at the
    // trajectories' 100 Hz) besides the few a version 1 device leaves unanswered.
    const std::size_t in_flight = 5 + static_cast<std::size_t>(0.1 * kTimeScale * 100.0);
    EXPECT_GE(measured + in_flight, logged.samples.size());
}

/// One whole run of `plan` in a scratch database of its own, and what it left there.
struct Played {
    StreamOutcome outcome;
    Logged logged;
};
Played play(Driver& driver, const sessions::Trajectory& plan, const StreamerOptions& options,
            const std::string& name) {
    testing::ScratchRun scratch(name);
    Streamer streamer(driver, plan, scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    return {outcome, read_back(scratch)};
}

TEST_F(StreamerTest, PlaysAWholePlanAndLogsWhatItSentAndMeasured) {
    const sessions::Trajectory plan = trajectory();
    const auto [outcome, logged] = play(*sim.driver, plan, options, "complete");
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    EXPECT_TRUE(outcome.reason.empty());
    expect_nothing_lost(logged, outcome);

    // After the lead-in, the setpoints are the plan's samples, one per tick, in order.
    double playing_at_s = -1.0;
    for (const auto& stored : logged.events) {
        if (stored.event.message.rfind("playing", 0) == 0) {
            playing_at_s = stored.event.t_s;
        }
    }
    ASSERT_GE(playing_at_s, 0.0);
    std::size_t first = 0;
    while (first < logged.samples.size() && logged.samples[first].commanded.t_s <= playing_at_s + 1e-9) {
        ++first;
    }
    ASSERT_GE(logged.samples.size(), first + plan.samples.size());
    for (std::size_t i = 0; i < plan.samples.size(); ++i) {
        const auto& sent = logged.samples[first + i].commanded;
        ASSERT_LT((sent.lengths_m - plan.samples[i].lengths_m).cwiseAbs().maxCoeff(), 1e-9) << "sample " << i;
        ASSERT_EQ(sent.exercise_index, plan.samples[i].exercise_index);
        ASSERT_EQ(sent.repetition, plan.samples[i].repetition);
    }
    // And the platform followed them, saying of itself that it was moving, with no fault, on a clock
    // that only goes forward.
    double last_device_time_s = -1.0;
    for (std::size_t i = first; i < first + plan.samples.size(); ++i) {
        const auto& sample = logged.samples[i];
        if (sample.measured_lengths_m) {
            ASSERT_LT((*sample.measured_lengths_m - sample.commanded.lengths_m).cwiseAbs().maxCoeff(),
                      options.tracking_error_max_m);
            ASSERT_TRUE(sample.device) << "sample " << i;
            EXPECT_EQ(sample.device->state, "moving");
            EXPECT_EQ(sample.device->fault_bits, 0u);
            EXPECT_GT(sample.device->device_time_s, last_device_time_s);
            last_device_time_s = sample.device->device_time_s;
        }
    }
    EXPECT_TRUE(logged.has_event(sessions::EventKind::kNote, "completed"));
}

TEST_F(StreamerTest, PauseRampsToAHoldAndResumeRampsBack) {
    testing::ScratchRun scratch("pause");
    Streamer streamer(*sim.driver, trajectory(2), scratch.log(), options);
    streamer.start();
    while (streamer.progress().state != StreamerState::kPlaying && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    streamer.pause();
    while (streamer.progress().state != StreamerState::kPaused && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const double held_at_s = streamer.progress().plan_time_s;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    EXPECT_EQ(streamer.progress().plan_time_s, held_at_s);  // holding
    streamer.resume();
    const StreamOutcome outcome = streamer.wait();
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    const Logged logged = read_back(scratch);
    expect_nothing_lost(logged, outcome);
    EXPECT_TRUE(logged.has_event(sessions::EventKind::kPause));
    EXPECT_TRUE(logged.has_event(sessions::EventKind::kResume));
    // Smooth: no setpoint-to-setpoint speed step larger than a plan's own could make.
    double worst_jump_m_s2 = 0.0;
    for (std::size_t i = 2; i < logged.samples.size(); ++i) {
        const auto& a = logged.samples[i - 2].commanded;
        const auto& b = logged.samples[i - 1].commanded;
        const auto& c = logged.samples[i].commanded;
        const double dt = 0.01;
        worst_jump_m_s2 = std::max(
            worst_jump_m_s2,
            ((c.lengths_m - b.lengths_m) - (b.lengths_m - a.lengths_m)).cwiseAbs().maxCoeff() / (dt * dt));
    }
    EXPECT_LT(worst_jump_m_s2, 2.0);  // m/s^2: a hold reached by a ramp, not a stop
}

TEST_F(StreamerTest, StopDeceleratesToNeutral) {
    testing::ScratchRun scratch("stop");
    Streamer streamer(*sim.driver, trajectory(3), scratch.log(), options);
    streamer.start();
    while (streamer.progress().plan_time_s < 1.0 && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    streamer.stop();
    const StreamOutcome outcome = streamer.wait();
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kStopped) << outcome.reason;
    const Logged logged = read_back(scratch);
    expect_nothing_lost(logged, outcome);
    EXPECT_TRUE(logged.has_event(sessions::EventKind::kStop, "at neutral"));
    EXPECT_LT(logged.samples.back().commanded.angles_rad.cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(StreamerTest, EmergencyStopHaltsAtOnce) {
    testing::ScratchRun scratch("estop");
    Streamer streamer(*sim.driver, trajectory(3), scratch.log(), options);
    streamer.start();
    while (streamer.progress().plan_time_s < 1.0 && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    streamer.emergency_stop();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kEmergencyStop);
    EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
    const Logged logged = read_back(scratch);
    expect_nothing_lost(logged, outcome);
    // Nothing is sent after the halt: no setpoint is later than the emergency stop in the run's time.
    // (Counting setpoints around the call instead would measure how long this thread waited for a core.)
    std::optional<double> halted_at_s;
    for (const auto& stored : logged.events) {
        if (stored.event.kind == sessions::EventKind::kEmergencyStop) {
            halted_at_s = stored.event.t_s;
        }
    }
    ASSERT_TRUE(halted_at_s);
    ASSERT_FALSE(logged.samples.empty());
    EXPECT_LE(logged.samples.back().commanded.t_s, *halted_at_s);
}

/// What a clinician presses, at the n-th measurement the run log is given (0 for the first): the presses
/// land while the streamer reads the device's answers, after the tick looked for an emergency stop and
/// before it takes that tick's other commands.
struct PressScript {
    const char* name;
    std::vector<std::pair<int, std::function<void(Streamer&)>>> presses;  // the last is the emergency stop
};

/// The run's own log, which carries out a PressScript as the measurements arrive.
class PressesWhileAnswersAreRead : public RunLog {
  public:
    PressesWhileAnswersAreRead(RunLog& log, const PressScript& script) : log_(log), script_(script) {}
    Streamer* streamer = nullptr;
    std::size_t pressed = 0;  // only the streamer's thread touches it

    void push(const sessions::LoggedSample& sample) override { log_.push(sample); }
    void push(const sessions::RunEvent& event) override { log_.push(event); }
    void push(const sessions::Measurement& measurement) override {
        log_.push(measurement);
        while (pressed < script_.presses.size() && script_.presses[pressed].first <= measurements_) {
            script_.presses[pressed++].second(*streamer);
        }
        ++measurements_;
    }
    std::optional<std::string> error() const override { return log_.error(); }

  private:
    RunLog& log_;
    const PressScript& script_;
    int measurements_ = 0;
};

const std::vector<PressScript>& press_scripts() {
    static const std::vector<PressScript> scripts{
        {"WithASpeedChange",
         {{0, [](Streamer& s) { s.set_speed(0.5); }}, {0, [](Streamer& s) { s.emergency_stop(); }}}},
        {"WithAPause", {{0, [](Streamer& s) { s.pause(); }}, {0, [](Streamer& s) { s.emergency_stop(); }}}},
        {"WithAStop", {{0, [](Streamer& s) { s.stop(); }}, {0, [](Streamer& s) { s.emergency_stop(); }}}},
        {"DuringTheStopsRamp",
         {{3, [](Streamer& s) { s.stop(); }}, {10, [](Streamer& s) { s.emergency_stop(); }}}},
        {"AfterAResume",
         {{2, [](Streamer& s) { s.pause(); }},
          {2, [](Streamer& s) { s.resume(); }},
          {6, [](Streamer& s) { s.resume(); }},
          {6, [](Streamer& s) { s.emergency_stop(); }}}},
    };
    return scripts;
}

class EmergencyStopMidTick : public StreamerTest,
                             public ::testing::WithParamInterface<std::tuple<int, std::size_t>> {};

TEST_P(EmergencyStopMidTick, APressWhileTheAnswersAreReadIsNeverLost) {
    const auto [version, script_index] = GetParam();
    const PressScript& script = press_scripts()[script_index];
    testing::LoopbackHost host(kTimeScale, [version = version](SimulatedDeviceConfig& config) {
        config.protocol_version = version;
    });
    testing::ScratchRun scratch("estop-mid-tick");
    PressesWhileAnswersAreRead log(scratch.log(), script);
    Streamer streamer(*host.driver, trajectory(3), log, options);
    log.streamer = &streamer;
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    ASSERT_EQ(log.pressed, script.presses.size()) << "the run ended before the emergency stop was pressed";
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kEmergencyStop) << outcome.reason;
    EXPECT_EQ(host.link->device().state(), DeviceState::kEmergencyStopped);
    expect_nothing_lost(read_back(scratch), outcome);
}

INSTANTIATE_TEST_SUITE_P(ProtocolVersionsAndPresses, EmergencyStopMidTick,
                         ::testing::Combine(::testing::Values(1, 2),
                                            ::testing::Range<std::size_t>(0, press_scripts().size())),
                         [](const ::testing::TestParamInfo<std::tuple<int, std::size_t>>& info) {
                             return "Version" + std::to_string(std::get<0>(info.param)) +
                                    press_scripts()[std::get<1>(info.param)].name;
                         });

struct FaultCase {
    const char* name;
    SimulatedFaultKind kind;
    double argument;
    const char* reason;  // in the outcome's reason
    const char* cause;   // the fault's cause, as the clinician is told it (run_event_code.hpp)
    /// Whether the device can still confirm the halt the fault makes: one that answers nothing (or too late)
    /// cannot, and the fault is then halt_unconfirmed, for `cause`.
    bool halt_confirmed = true;
};

class StreamerFaultTest : public StreamerTest, public ::testing::WithParamInterface<FaultCase> {};

TEST_P(StreamerFaultTest, EndsInAFaultWithEverythingLogged) {
    const FaultCase& fault = GetParam();
    testing::ScratchRun scratch(fault.name);
    options.watchdog_bound = std::chrono::milliseconds(100);
    sim.link->device().schedule({fault.kind, fault.argument, 1.0});
    Streamer streamer(*sim.driver, trajectory(2), scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault);
    EXPECT_NE(outcome.reason.find(fault.reason), std::string::npos) << outcome.reason;
    EXPECT_GT(outcome.progress.setpoints_sent, 50);
    const Logged logged = read_back(scratch);
    EXPECT_EQ(logged.integrity, "ok");
    EXPECT_EQ(static_cast<std::int64_t>(logged.samples.size()), outcome.progress.setpoints_sent);
    EXPECT_TRUE(logged.has_event(sessions::EventKind::kFault, fault.reason));
    // The same fault as data: its cause in the outcome and in its event.
    if (fault.halt_confirmed) {
        EXPECT_EQ(outcome.fault.at("cause"), fault.cause) << outcome.reason;
    } else {
        EXPECT_EQ(outcome.fault.at("cause"), "halt_unconfirmed") << outcome.reason;
        EXPECT_EQ(outcome.fault.at("halted_for_cause"), fault.cause) << outcome.reason;
        EXPECT_NE(outcome.reason.find("use the hardware stop"), std::string::npos) << outcome.reason;
    }
    bool coded = false;
    for (const sessions::StoredEvent& stored : logged.events) {
        coded = coded || (stored.event.kind == sessions::EventKind::kFault &&
                          stored.event.code == "device_fault" && stored.event.args == outcome.fault);
    }
    EXPECT_TRUE(coded);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, StreamerFaultTest,
    ::testing::Values(
        FaultCase{"stall", SimulatedFaultKind::kStall, 1, "stalled actuator", "not_following"},
        FaultCase{"drift", SimulatedFaultKind::kDrift, 0.02, "drifting sensor", "not_following"},
        FaultCase{"silence", SimulatedFaultKind::kSilence, 0, "no feedback", "no_answer", false},
        FaultCase{"garble", SimulatedFaultKind::kGarble, 0, "corrupted frames", "link", false},
        FaultCase{"delay", SimulatedFaultKind::kDelay, 0.6, "feedback", "no_answer", false},
        FaultCase{"disconnect", SimulatedFaultKind::kDisconnect, 0, "disconnected", "link", false}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(StreamerTest, ASetpointTheLimiterRefusesNeverLeavesAndHalts) {
    testing::ScratchRun scratch("limiter");
    sessions::Trajectory bad = trajectory();
    // A planner bug: one sample jumps 5 mm in one tick (0.5 m/s).
    bad.samples[bad.samples.size() / 2].lengths_m[1] += 0.005;
    Streamer streamer(*sim.driver, bad, scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault);
    EXPECT_NE(outcome.reason.find("safety limiter"), std::string::npos) << outcome.reason;
    EXPECT_NE(outcome.reason.find("leg 2"), std::string::npos) << outcome.reason;
    EXPECT_EQ(outcome.fault.at("cause"), "limiter");
    // The device never saw it: it did not latch its own speed fault, it was halted by the host.
    EXPECT_EQ(sim.link->device().fault_bits() & fault_bit::kSpeedLimit, 0u);
    EXPECT_EQ(sim.link->device().state(), DeviceState::kEmergencyStopped);
    const Logged logged = read_back(scratch);
    expect_nothing_lost(logged, outcome);
}

TEST_F(StreamerTest, AFaultedDeviceIsNotResumedWithoutANewRun) {
    {
        testing::ScratchRun scratch("latched");
        sim.link->device().schedule({SimulatedFaultKind::kStall, 1, 0.5});
        Streamer streamer(*sim.driver, trajectory(), scratch.log(), options);
        streamer.start();
        ASSERT_EQ(streamer.wait().outcome, sessions::RunOutcome::kDeviceFault);
    }
    // Reconnecting alone moves nothing: the device stays halted until a run resets and homes it.
    sim.driver->connect();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    sim.driver->heartbeat();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const FeedbackBatch batch = sim.driver->poll_feedback();
    ASSERT_FALSE(batch.feedback.empty());
    EXPECT_TRUE(is_halted(batch.feedback.back().state));
    sim.driver->send_setpoint(10.0, batch.feedback.back().measured_m);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const FeedbackBatch refused = sim.driver->poll_feedback();
    ASSERT_TRUE(refused.failure);
    EXPECT_NE(refused.failure->find("STATE"), std::string::npos) << *refused.failure;
    sim.driver->disconnect();
}

TEST_F(StreamerTest, ProgressCarriesWhatWasLastCommandedAndThePoseMeasured) {
    const sessions::Trajectory plan = trajectory();
    const StreamOutcome outcome = play(*sim.driver, plan, options, "progress").outcome;
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kCompleted) << outcome.reason;
    ASSERT_TRUE(outcome.progress.commanded);
    EXPECT_LT((outcome.progress.commanded->lengths_m - plan.samples.back().lengths_m).cwiseAbs().maxCoeff(),
              1e-9);
    ASSERT_TRUE(outcome.progress.measured_angles_rad);
    ASSERT_TRUE(outcome.progress.measured_m);
    // The measured pose is forward kinematics of the measured lengths, so it reproduces them.
    const kinematics::LegLengths from_pose = kinematics::inverse_kinematics_geometric(
        mechanism, kinematics::device_pose(mechanism, *outcome.progress.measured_angles_rad));
    EXPECT_LT((from_pose - *outcome.progress.measured_m).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((*outcome.progress.measured_angles_rad - plan.samples.back().angles_rad).norm(), 0.02);
}

TEST_F(StreamerTest, TheGlideBackToNeutralIsWhatProgressReportsAsCommanded) {
    testing::ScratchRun scratch("progress-stop");
    const sessions::Trajectory plan = trajectory(3);
    Streamer streamer(*sim.driver, plan, scratch.log(), options);
    streamer.start();
    // A run that ends before a third of the plan (a fault on a loaded machine) fails here, never hangs.
    while (streamer.progress().fraction() < 0.3 && !streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    streamer.stop();
    const StreamOutcome outcome = streamer.wait();
    ASSERT_EQ(outcome.outcome, sessions::RunOutcome::kStopped) << outcome.reason;
    // The plan was left a third of the way in; the last setpoint is the end of the glide, at neutral.
    ASSERT_TRUE(outcome.progress.commanded);
    EXPECT_LT(outcome.progress.commanded->angles_rad.norm(), 1e-9);
    EXPECT_LT(outcome.progress.fraction(), 0.9);
}

/// What the run screen's Home button does: connect, home, wait for ready, disconnect.
void home_and_disconnect(Driver& driver) {
    driver.connect();
    driver.home();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    bool ready = false;
    while (!ready && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        for (const Feedback& feedback : driver.poll_feedback().feedback) {
            ready = ready || feedback.state == DeviceState::kReady;
        }
        driver.heartbeat();
    }
    driver.disconnect();
    ASSERT_TRUE(ready) << "the simulated device did not home";
}

TEST_F(StreamerTest, ADeviceHomedBeforeTheRunIsNotHomedAgain) {
    home_and_disconnect(*sim.driver);
    // Ready outlasts the host's silence (0.5 s of wall time would time out a moving device).
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    const Played played = play(*sim.driver, trajectory(), options, "homed");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_TRUE(played.logged.has_event(sessions::EventKind::kDevice, "already homed"));
    EXPECT_FALSE(played.logged.has_event(sessions::EventKind::kDevice, "homing: "));
    expect_nothing_lost(played.logged, played.outcome);
}

TEST_F(StreamerTest, HomeEvenWhenReadyHomesAReadyDevice) {
    home_and_disconnect(*sim.driver);
    options.home_even_when_ready = true;
    const Played played = play(*sim.driver, trajectory(), options, "rehome");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_TRUE(played.logged.has_event(sessions::EventKind::kDevice, "homing: "));
    EXPECT_FALSE(played.logged.has_event(sessions::EventKind::kDevice, "already homed"));
}

TEST_F(StreamerTest, ADeviceLeftMovingAfterARunIsResetAndHomedForTheNext) {
    // A version 1 device: one of version 2 holds once it has executed the plan's last setpoint, marked
    // last, and is ready for the next run.
    testing::LoopbackHost v1(kTimeScale, [](SimulatedDeviceConfig& config) { config.protocol_version = 1; });
    ASSERT_EQ(play(*v1.driver, trajectory(), options, "left-moving").outcome.outcome,
              sessions::RunOutcome::kCompleted);
    // Silent after its last setpoint, the device latches a host timeout (after 0.5 s of wall time): the
    // next run clears it and homes.
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    const Played played = play(*v1.driver, trajectory(), options, "after-moving");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_TRUE(played.logged.has_event(sessions::EventKind::kDevice, "host_timeout"));
    EXPECT_TRUE(played.logged.has_event(sessions::EventKind::kDevice, "homing: "));
}

TEST_F(StreamerTest, AVersionTwoDeviceHoldsAfterARunAndIsNotHomedAgainForTheNext) {
    ASSERT_EQ(play(*sim.driver, trajectory(), options, "held").outcome.outcome,
              sessions::RunOutcome::kCompleted);
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // longer than the device's host timeout
    const Played played = play(*sim.driver, trajectory(), options, "after-held");
    ASSERT_EQ(played.outcome.outcome, sessions::RunOutcome::kCompleted) << played.outcome.reason;
    EXPECT_TRUE(played.logged.has_event(sessions::EventKind::kDevice, "already homed"));
    EXPECT_FALSE(played.logged.has_event(sessions::EventKind::kDevice, "host_timeout"));
}

TEST_F(StreamerTest, ARateAboveTheDevicesIsRefusedBeforeAnythingMoves) {
    testing::ScratchRun scratch("rate");
    options.max_rate_hz = 150.0;
    Streamer streamer(*sim.driver, trajectory(1, 200.0), scratch.log(), options);
    streamer.start();
    const StreamOutcome outcome = streamer.wait();
    EXPECT_EQ(outcome.outcome, sessions::RunOutcome::kDeviceFault);
    EXPECT_NE(outcome.reason.find("200 Hz"), std::string::npos) << outcome.reason;
    EXPECT_EQ(outcome.progress.setpoints_sent, 0);
}

}  // namespace
}  // namespace talus::device
