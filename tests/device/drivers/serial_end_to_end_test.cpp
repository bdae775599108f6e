// The serial driver end to end: QSerialPort on the pseudo-terminal that talus-devsim plays the device on.
#include <csignal>
#include <thread>

#include <gtest/gtest.h>

#include "support/child_process.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "support/scratch_run.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/drivers/serial_link.hpp"
#include "talus/device/protocol/protocol_frames.hpp"
#include "talus/device/streaming/streamer.hpp"

namespace talus::device {
namespace {

constexpr double kTimeScale = 2.0;

struct SerialRun {
    StreamOutcome outcome;
    std::vector<sessions::LoggedSample> samples;
    std::vector<sessions::StoredEvent> events;
    std::string integrity;
};

SerialRun run_through_devsim(const std::string& name, const std::vector<std::string>& devsim_faults,
                             int repetitions, std::chrono::milliseconds watchdog) {
    testing::ScratchRun scratch("serial-" + name);
    std::vector<std::string> arguments{"--time-scale", std::to_string(kTimeScale), "--status-interval",
                                       "100"};
    for (const std::string& fault : devsim_faults) {
        arguments.push_back("--fault");
        arguments.push_back(fault);
    }
    std::string pty;
    const auto devsim = testing::start_devsim(arguments, scratch.directory() / "devsim.log", pty);
    const kinematics::Mechanism mechanism = testing::default_mechanism();
    ProtocolDriver driver(std::make_unique<SerialLink>(pty), mechanism);
    StreamerOptions options;
    options.time_scale = kTimeScale;
    options.watchdog_bound = watchdog;
    Streamer streamer(driver,
                      sessions::expand_plan(testing::dorsiflexion_sweep_plan(repetitions), mechanism,
                                            kinematics::FootSide::kRight),
                      scratch.log(), options);
    streamer.start();
    SerialRun run;
    run.outcome = streamer.wait();
    sessions::SessionStore& store = scratch.finish();
    run.samples = store.samples(scratch.run_id());
    run.events = store.events(scratch.run_id());
    run.integrity = store.integrity_check();
    return run;
}

void expect_nothing_lost(const SerialRun& run) {
    EXPECT_EQ(run.integrity, "ok");
    EXPECT_EQ(static_cast<std::int64_t>(run.samples.size()), run.outcome.progress.setpoints_sent);
    std::size_t measured = 0;
    for (const auto& sample : run.samples) {
        measured += sample.measured_lengths_m.has_value();
    }
    EXPECT_GT(measured, run.samples.size() / 2);
}

TEST(SerialEndToEnd, AWholePlanCompletesThroughAPty) {
    const SerialRun run = run_through_devsim("complete", {}, 1, std::chrono::milliseconds(400));
    ASSERT_EQ(run.outcome.outcome, sessions::RunOutcome::kCompleted) << run.outcome.reason;
    expect_nothing_lost(run);
    std::size_t measured = 0;
    for (const auto& sample : run.samples) {
        measured += sample.measured_lengths_m.has_value();
    }
    EXPECT_GE(measured + 3, run.samples.size());
    const sessions::Trajectory plan = sessions::expand_plan(
        testing::dorsiflexion_sweep_plan(1), testing::default_mechanism(), kinematics::FootSide::kRight);
    EXPECT_GE(run.samples.size(), plan.samples.size());
}

struct SerialFault {
    const char* name;
    const char* devsim_fault;
    /// What the reason must say; "a|b" accepts either, where two of the host's checks can catch the fault
    /// first depending on when the host reads (answers held back are late, or not there at all yet).
    const char* reason;
};

bool says_one_of(const std::string& reason, const std::string& alternatives) {
    std::size_t start = 0;
    while (true) {
        const std::size_t bar = alternatives.find('|', start);
        if (reason.find(alternatives.substr(start, bar - start)) != std::string::npos) {
            return true;
        }
        if (bar == std::string::npos) {
            return false;
        }
        start = bar + 1;
    }
}

class SerialFaultTest : public ::testing::TestWithParam<SerialFault> {};

TEST_P(SerialFaultTest, EndsInAFaultWithNothingLost) {
    const SerialFault& fault = GetParam();
    const SerialRun run =
        run_through_devsim(fault.name, {fault.devsim_fault}, 2, std::chrono::milliseconds(100));
    EXPECT_EQ(run.outcome.outcome, sessions::RunOutcome::kDeviceFault);
    EXPECT_TRUE(says_one_of(run.outcome.reason, fault.reason)) << run.outcome.reason;
    EXPECT_GT(run.outcome.progress.setpoints_sent, 50);
    expect_nothing_lost(run);
    bool fault_logged = false;
    for (const auto& stored : run.events) {
        fault_logged |= stored.event.kind == sessions::EventKind::kFault;
    }
    EXPECT_TRUE(fault_logged);
}

INSTANTIATE_TEST_SUITE_P(Faults, SerialFaultTest,
                         ::testing::Values(SerialFault{"disconnect", "disconnect@1", "disconnected"},
                                           SerialFault{"garbled_checksum", "garble@1", "corrupted frames"},
                                           SerialFault{
                                               "late_feedback", "delay:0.5@1",
                                               "feedback|no answer to setpoint|no answer to timed setpoint"},
                                           SerialFault{"stalled_actuator", "stall:2@1", "stalled actuator"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SerialEndToEnd, AFloodThroughAPtyIsAFailureAndTheHostsBuffersStayBounded) {
    testing::ScratchRun scratch("serial-flood");
    std::string pty;
    const auto devsim =
        testing::start_devsim({"--fault", "flood@0"}, scratch.directory() / "devsim.log", pty);
    auto serial = std::make_unique<SerialLink>(pty);
    const SerialLink* link = serial.get();
    ProtocolDriver driver(std::move(serial), testing::default_mechanism());
    driver.connect();
    driver.home();
    std::optional<kinematics::LegLengths> homed_m;
    const auto homing_until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!homed_m && std::chrono::steady_clock::now() < homing_until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        for (const Feedback& feedback : driver.poll_feedback().feedback) {
            if (feedback.state == DeviceState::kReady) {
                homed_m = feedback.measured_m;
            }
        }
        driver.heartbeat();
    }
    ASSERT_TRUE(homed_m) << "talus-devsim did not home";
    driver.send_setpoint(1.0, *homed_m);  // the flood starts with the first setpoint
    // Three seconds of it, polled as the streamer polls (a frame a tick), after the failure too.
    bool failed = false;
    std::size_t most_in_port = 0;
    std::size_t most_in_framer = 0;
    std::size_t most_unanswered = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    while (std::chrono::steady_clock::now() < until) {
        driver.heartbeat();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const FeedbackBatch batch = driver.poll_feedback();
        failed = failed || (batch.failure && batch.failure->find("flood") != std::string::npos);
        most_in_port = std::max(most_in_port, link->buffered_bytes());
        most_in_framer = std::max(most_in_framer, driver.buffered_bytes());
        most_unanswered = std::max(most_unanswered, driver.unanswered());
    }
    EXPECT_TRUE(failed);
    EXPECT_GT(driver.excess_lines(), 1000);
    EXPECT_LE(most_in_port, Link::kMaxReadBytes);
    EXPECT_LE(most_in_framer, protocol::kMaxFrameBytes);
    EXPECT_LE(most_unanswered, PendingAnswers::kMaxPending);
    driver.disconnect();
}

TEST(SerialEndToEnd, APortThatIsNotThereIsAClearError) {
    ProtocolDriver driver(std::make_unique<SerialLink>("/dev/talus-no-such-port"),
                          testing::default_mechanism());
    try {
        driver.connect();
        FAIL() << "connected to nothing";
    } catch (const DeviceError& error) {
        EXPECT_NE(std::string(error.what()).find("/dev/talus-no-such-port"), std::string::npos)
            << error.what();
    }
}

TEST(SerialEndToEnd, ADeviceThatWentAwayIsAClearErrorOnReconnect) {
    testing::ScratchRun scratch("serial-gone");
    std::string pty;
    const auto devsim = testing::start_devsim({}, scratch.directory() / "devsim.log", pty);
    ProtocolDriver driver(std::make_unique<SerialLink>(pty), testing::default_mechanism(), {300, 3});
    const Capabilities capabilities = driver.connect();
    EXPECT_GT(capabilities.max_speed_m_s, 0.0);
    driver.disconnect();
    devsim->signal(SIGTERM);
    EXPECT_EQ(devsim->wait(), 0);
    EXPECT_THROW(driver.connect(), DeviceError);
}

}  // namespace
}  // namespace talus::device
