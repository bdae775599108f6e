// The pieces that decide what the host believes of the device, each on its own: which frame an
// acknowledgement answers, how many lines the device may send, what an answer may say, and what a
// measurement without a pose becomes. No timing is asserted; clocks are given by hand.
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/drivers/loopback_link.hpp"
#include "talus/device/drivers/protocol_driver.hpp"
#include "talus/device/protocol/frame_codec.hpp"
#include "talus/device/safety/feedback_judge.hpp"
#include "talus/device/safety/inbound_allowance.hpp"
#include "talus/device/safety/pending_answers.hpp"
#include "talus/device/streaming/measured_poses.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::device {
namespace {

using Clock = std::chrono::steady_clock;
using Verdict = PendingAnswers::Verdict;

SentFrame frame(std::uint32_t sequence, FrameKind kind = FrameKind::kSetpoint, std::int64_t reference = -1) {
    SentFrame sent;
    sent.sequence = sequence;
    sent.kind = kind;
    sent.reference = reference;
    return sent;
}

// ---- PendingAnswers ---------------------------------------------------------------------------------------

TEST(PendingAnswers, AnAnswerTakesItsFrameAndADuplicateIsStale) {
    PendingAnswers pending;
    pending.sent(frame(7, FrameKind::kHeartbeat));
    pending.sent(frame(8, FrameKind::kSetpoint, 0));
    EXPECT_TRUE(pending.setpoint_pending());
    const auto first = pending.take(7);
    EXPECT_EQ(first.verdict, Verdict::kAnswer);
    EXPECT_EQ(first.frame.kind, FrameKind::kHeartbeat);
    EXPECT_EQ(pending.take(7).verdict, Verdict::kStale);  // already answered
    EXPECT_EQ(pending.take(3).verdict, Verdict::kStale);  // long before anything pending
    const auto second = pending.take(8);
    EXPECT_EQ(second.verdict, Verdict::kAnswer);
    EXPECT_EQ(second.frame.reference, 0);
    EXPECT_FALSE(pending.setpoint_pending());
    EXPECT_EQ(pending.oldest(), nullptr);
    EXPECT_EQ(pending.take(8).verdict, Verdict::kStale);
    EXPECT_EQ(pending.stale(), 3);
}

TEST(PendingAnswers, AnAcknowledgementOfAFrameNeverSentIsAProtocolFaultNamingBoth) {
    PendingAnswers pending;
    pending.sent(frame(41));
    pending.sent(frame(42));
    const auto ahead = pending.take(43);
    EXPECT_EQ(ahead.verdict, Verdict::kAhead);
    EXPECT_NE(ahead.problem.find("43"), std::string::npos) << ahead.problem;
    EXPECT_NE(ahead.problem.find("42"), std::string::npos) << ahead.problem;
    EXPECT_EQ(pending.size(), 2u);  // nothing was taken
}

TEST(PendingAnswers, AheadAndBehindAreDecidedModuloTwoToThe32) {
    PendingAnswers pending;
    const std::uint32_t last = std::numeric_limits<std::uint32_t>::max();
    pending.sent(frame(last - 1));
    pending.sent(frame(last));
    pending.sent(frame(0));  // wrapped
    EXPECT_EQ(pending.take(1).verdict, Verdict::kAhead);
    EXPECT_EQ(pending.take(last - 5).verdict, Verdict::kStale);
    EXPECT_EQ(pending.take(last - 1).verdict, Verdict::kAnswer);
    EXPECT_EQ(pending.take(last).verdict, Verdict::kAnswer);
    EXPECT_EQ(pending.take(0).verdict, Verdict::kAnswer);
    EXPECT_EQ(pending.take(0x80000000u).verdict, Verdict::kStale);  // half the circle away: behind
}

TEST(PendingAnswers, AnAnswerThatSkipsOlderFramesIsAFaultUnlessACorruptedLineTookTheirPlace) {
    PendingAnswers pending;
    pending.sent(frame(10, FrameKind::kSetpoint, 4));
    pending.sent(frame(11, FrameKind::kSetpoint, 5));
    pending.sent(frame(12, FrameKind::kSetpoint, 6));
    const auto skipped = pending.take(11);
    EXPECT_EQ(skipped.verdict, Verdict::kSkipped);
    EXPECT_NE(skipped.problem.find("setpoint 5 (frame 11)"), std::string::npos) << skipped.problem;
    EXPECT_NE(skipped.problem.find("setpoint 4 (frame 10)"), std::string::npos) << skipped.problem;

    pending.corrupted_lines(1);  // the answer to 10 arrived garbled
    EXPECT_EQ(pending.take(11).verdict, Verdict::kAnswer);
    EXPECT_EQ(pending.excused(), 1);
    EXPECT_EQ(pending.take(12).verdict, Verdict::kAnswer);  // in order: nothing to excuse
    // Excuses are banked only up to two: a burst of noise does not license skipping later answers.
    pending.corrupted_lines(10);
    for (std::uint32_t sequence = 13; sequence <= 16; ++sequence) {
        pending.sent(frame(sequence));
    }
    EXPECT_EQ(pending.take(16).verdict, Verdict::kSkipped);
    EXPECT_EQ(pending.take(15).verdict, Verdict::kAnswer);
}

TEST(PendingAnswers, NeverHoldsMoreThanItsBound) {
    PendingAnswers pending;
    for (std::uint32_t sequence = 1; sequence <= PendingAnswers::kMaxPending + 10; ++sequence) {
        pending.sent(frame(sequence, FrameKind::kHeartbeat));
    }
    EXPECT_EQ(pending.size(), PendingAnswers::kMaxPending);
    EXPECT_EQ(pending.overflowed(), 10);
    EXPECT_EQ(pending.oldest()->sequence, 11u);
}

// ---- InboundAllowance -------------------------------------------------------------------------------------

TEST(InboundAllowance, OneLinePerFrameNeverRunsOutAndThreeDo) {
    InboundAllowance honest;
    honest.reset();
    for (int i = 0; i < 100'000; ++i) {
        honest.host_frame_sent();
        ASSERT_TRUE(honest.take_line());
    }
    EXPECT_EQ(honest.excess(), 0);

    InboundAllowance chatty;
    chatty.reset();
    int frames = 0;
    while (!chatty.flooded()) {
        chatty.host_frame_sent();
        ++frames;
        for (int line = 0; line < 3; ++line) {
            chatty.take_line();
        }
    }
    // One line over per frame: the burst, then the flood bound, is used up, a line a frame.
    EXPECT_GT(frames, InboundAllowance::kBurstLines + InboundAllowance::kFloodLines - 5);
    EXPECT_LE(frames, InboundAllowance::kBurstLines + InboundAllowance::kFloodLines + 1);

    InboundAllowance flooded;
    flooded.reset();
    flooded.host_frame_sent();
    for (int line = 0; line < 500; ++line) {
        flooded.take_line();
    }
    EXPECT_TRUE(flooded.flooded());
    EXPECT_EQ(flooded.excess(), 500 - 1 - InboundAllowance::kBurstLines);  // its answer, then the bank
}

TEST(InboundAllowance, ABurstOfFramesEarnsEveryOneItsAnswerHoweverLateTheyAreRead) {
    // Protocol version 2: after a late tick the host queues many timed setpoints at once.
    InboundAllowance burst;
    burst.reset();
    for (int i = 0; i < 500; ++i) {
        burst.host_frame_sent();
    }
    for (int line = 0; line < 500 + InboundAllowance::kBurstLines; ++line) {
        ASSERT_TRUE(burst.take_line()) << line;
    }
    EXPECT_FALSE(burst.take_line());
    EXPECT_EQ(burst.excess(), 1);
}

// ---- FeedbackJudge ----------------------------------------------------------------------------------------

class FeedbackJudgeTest : public ::testing::Test {
  protected:
    FeedbackJudgeSettings settings = [] {
        FeedbackJudgeSettings s;
        s.stroke_min_m = 0.20;
        s.stroke_max_m = 0.35;
        s.clock_slack_s = 0.12;
        return s;
    }();
    FeedbackJudge judge{settings};
    Clock::time_point start = Clock::time_point{} + std::chrono::hours(1);
    std::uint32_t sequence = 100;
    double device_time_s = 5.0;

    /// An answer to a frame sent at `sent_s` (host seconds after start), stamped device_time_s.
    Feedback answer(DeviceState state, std::uint32_t faults, FrameKind kind = FrameKind::kSetpoint,
                    double sent_s = 0.0) {
        Feedback feedback;
        feedback.acknowledged_sequence = ++sequence;
        feedback.device_time_s = device_time_s;
        feedback.measured_m = kinematics::LegLengths::Constant(0.27);
        feedback.state = state;
        feedback.fault_bits = faults;
        feedback.answered = frame(sequence, kind, 3);
        feedback.answered.sent_at = at(sent_s);
        return feedback;
    }
    Clock::time_point at(double seconds) const {
        return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
};

TEST_F(FeedbackJudgeTest, LatchedFaultsInAnyStateAreAFaultOnceTheRunHasStarted) {
    // Before the run has decided how to start, latched faults are the old run's: a reset will clear them.
    EXPECT_FALSE(judge.answer(answer(DeviceState::kFaulted, fault_bit::kHostTimeout, FrameKind::kHeartbeat),
                              at(0.001)));
    judge.judge_faults_after(sequence + 1);  // the reset's answer is the next one
    EXPECT_FALSE(
        judge.answer(answer(DeviceState::kIdle, fault_bit::kHostTimeout, FrameKind::kReset), at(0.001)));
    for (const DeviceState state : {DeviceState::kMoving, DeviceState::kReady, DeviceState::kHoming,
                                    DeviceState::kIdle, DeviceState::kFaulted}) {
        FeedbackJudge fresh(settings);
        fresh.judge_faults_after(0);
        const auto fault =
            fresh.answer(answer(state, fault_bit::kActuatorStall | 0x100, FrameKind::kHeartbeat), at(0.001));
        ASSERT_TRUE(fault) << state_name(state);
        EXPECT_NE(fault->find("actuator_stall"), std::string::npos) << *fault;
        EXPECT_NE(fault->find("0x108"), std::string::npos) << *fault;
        EXPECT_NE(fault->find(state_name(state)), std::string::npos) << *fault;
    }
}

TEST_F(FeedbackJudgeTest, AHaltTheHostDidNotAskForIsAFault) {
    judge.judge_faults_after(0);
    const auto halted =
        judge.answer(answer(DeviceState::kEmergencyStopped, 0, FrameKind::kHeartbeat), at(0.001));
    ASSERT_TRUE(halted);
    EXPECT_NE(halted->find("halted itself"), std::string::npos) << *halted;
    FeedbackJudge asked(settings);
    asked.judge_faults_after(0);
    asked.host_halted();
    EXPECT_FALSE(
        asked.answer(answer(DeviceState::kEmergencyStopped, 0, FrameKind::kEmergencyStop), at(0.001)));
}

TEST_F(FeedbackJudgeTest, ASetpointsAnswerMustSayTheDeviceFollowsSetpoints) {
    judge.judge_faults_after(0);
    EXPECT_FALSE(judge.answer(answer(DeviceState::kMoving, 0), at(0.001)));
    const auto idle = judge.answer(answer(DeviceState::kIdle, 0), at(0.002));
    ASSERT_TRUE(idle);
    EXPECT_NE(idle->find("setpoint 3"), std::string::npos) << *idle;
}

TEST_F(FeedbackJudgeTest, AStaleFrameAnswersNothingButItsFaultsAreBelieved) {
    EXPECT_FALSE(judge.stale(answer(DeviceState::kMoving, fault_bit::kSpeedLimit)));  // not judging yet
    judge.judge_faults_after(0);
    EXPECT_FALSE(judge.stale(answer(DeviceState::kMoving, 0)));
    const auto fault = judge.stale(answer(DeviceState::kMoving, fault_bit::kSpeedLimit));
    ASSERT_TRUE(fault);
    EXPECT_NE(fault->find("stale"), std::string::npos) << *fault;
}

TEST_F(FeedbackJudgeTest, LengthsNoLegCanHaveAreRefused) {
    Feedback absurd = answer(DeviceState::kMoving, 0);
    absurd.measured_m[1] = 10.0;
    const auto refused = judge.answer(absurd, at(0.001));
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("leg 2"), std::string::npos) << *refused;
    Feedback nan = answer(DeviceState::kMoving, 0);
    nan.measured_m[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(judge.answer(nan, at(0.002)));
    Feedback at_the_stop = answer(DeviceState::kMoving, 0);
    at_the_stop.measured_m[2] = settings.stroke_max_m + 0.002;  // within the margin: a leg at its stop
    EXPECT_FALSE(judge.answer(at_the_stop, at(0.003)));
}

TEST_F(FeedbackJudgeTest, TheDevicesClockNeverRunsBackwardsNorAheadOfTheHosts) {
    // Answers every 10 ms of host time, stamped 10 ms apart: fine, however late the host reads them.
    for (int i = 0; i < 10; ++i) {
        device_time_s += 0.010;
        ASSERT_FALSE(judge.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.01 * i),
                                  at(0.01 * i + 0.3)));
    }
    device_time_s -= 0.000001;
    const auto backwards =
        judge.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.1), at(0.101));
    ASSERT_TRUE(backwards);
    EXPECT_NE(backwards->find("backwards"), std::string::npos) << *backwards;

    FeedbackJudge jumping(settings);
    device_time_s = 5.0;
    ASSERT_FALSE(jumping.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.0), at(0.001)));
    // Read 20 ms after the previous frame was sent: the clock may be 20 ms + the slack ahead, no more.
    device_time_s += 0.02 + settings.clock_slack_s - 0.001;
    EXPECT_FALSE(jumping.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.01), at(0.02)));
    device_time_s += 0.5;
    const auto jumped = jumping.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.02), at(0.03));
    ASSERT_TRUE(jumped);
    EXPECT_NE(jumped->find("jumped forward"), std::string::npos) << *jumped;
}

TEST_F(FeedbackJudgeTest, ATimeScaledClockMayRunAsFastAsItsScale) {
    settings.time_scale = 4.0;
    FeedbackJudge scaled(settings);
    ASSERT_FALSE(scaled.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.0), at(0.001)));
    device_time_s += 0.4;  // 100 ms of wall time at 4x
    EXPECT_FALSE(scaled.answer(answer(DeviceState::kMoving, 0, FrameKind::kSetpoint, 0.1), at(0.1)));
}

// ---- MeasuredPoses ----------------------------------------------------------------------------------------

TEST(MeasuredPoses, AMeasurementWithNoPoseIsCountedAndSaidOnce) {
    // The paper's geometry is singular at neutral: forward kinematics refuses to pick one orientation.
    const kinematics::Mechanism paper =
        kinematics::make_mechanism(kinematics::parse_device_profile(resources::paper_device_profile_json()));
    const kinematics::LegLengths neutral_m = kinematics::inverse_kinematics_geometric(
        paper, kinematics::device_pose(paper, kinematics::Angles::Zero()));
    MeasuredPoses poses(paper);
    const MeasuredPoses::Solved first = poses.solve(neutral_m, "the measurement of sample 7");
    EXPECT_FALSE(first.angles_rad);
    ASSERT_TRUE(first.warning);
    EXPECT_NE(first.warning->find("sample 7"), std::string::npos) << *first.warning;
    const MeasuredPoses::Solved second = poses.solve(neutral_m, "the measurement of sample 8");
    EXPECT_FALSE(second.angles_rad);
    EXPECT_FALSE(second.warning);  // counted, not said again
    EXPECT_EQ(poses.unsolved(), 2);
    ASSERT_TRUE(poses.summary());
    EXPECT_NE(poses.summary()->find("2 of 2"), std::string::npos) << *poses.summary();

    const kinematics::Mechanism good = testing::default_mechanism();
    MeasuredPoses solvable(good);
    const kinematics::Angles tilted_rad(0.0, 0.1, 0.05);
    const MeasuredPoses::Solved solved = solvable.solve(
        kinematics::inverse_kinematics_geometric(good, kinematics::device_pose(good, tilted_rad)), "x");
    ASSERT_TRUE(solved.angles_rad);
    EXPECT_LT((*solved.angles_rad - tilted_rad).norm(), 1e-6);
    EXPECT_FALSE(solvable.summary());
}

// ---- the driver against a lying device --------------------------------------------------------------------

class LyingDriverTest : public ::testing::Test {
  protected:
    kinematics::Mechanism mechanism = testing::default_mechanism();
    LoopbackLink* link = nullptr;
    std::unique_ptr<ProtocolDriver> driver;

    void SetUp() override {
        auto loopback = std::make_unique<LoopbackLink>(simulated_device_for(mechanism));
        link = loopback.get();
        driver = std::make_unique<ProtocolDriver>(std::move(loopback), mechanism);
        driver->connect();
    }
    /// Polls until something arrives or fails (the simulated device answers within a millisecond).
    FeedbackBatch poll() {
        FeedbackBatch batch;
        for (int i = 0; i < 200 && batch.feedback.empty() && !batch.failure && batch.stale == 0; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            batch = driver->poll_feedback();
        }
        return batch;
    }
};

TEST_F(LyingDriverTest, OnlyAnswersComeBackEachWithTheFrameItAnswers) {
    const std::uint32_t sent = driver->heartbeat();
    EXPECT_EQ(driver->unanswered(), 1u);
    const FeedbackBatch batch = poll();
    ASSERT_EQ(batch.feedback.size(), 1u);
    EXPECT_EQ(batch.feedback[0].answered.sequence, sent);
    EXPECT_EQ(batch.feedback[0].answered.kind, FrameKind::kHeartbeat);
    EXPECT_EQ(driver->unanswered(), 0u);
    EXPECT_EQ(driver->oldest_unanswered(), nullptr);

    link->device().inject(SimulatedFaultKind::kAckStale, 0);
    driver->heartbeat();
    const FeedbackBatch stale = poll();
    EXPECT_TRUE(stale.feedback.empty());
    EXPECT_EQ(stale.stale, 1);
    EXPECT_FALSE(stale.failure);
    ASSERT_NE(driver->oldest_unanswered(),
              nullptr);  // still waiting, and the streamer's watchdog knows since when
    EXPECT_EQ(driver->oldest_unanswered()->kind, FrameKind::kHeartbeat);
}

TEST_F(LyingDriverTest, AnAcknowledgementAheadOfWhatWasSentIsAFailureNamingTheNumbers) {
    link->device().inject(SimulatedFaultKind::kAckAhead, 0);
    const std::uint32_t sent = driver->heartbeat();
    const FeedbackBatch batch = poll();
    ASSERT_TRUE(batch.failure);
    EXPECT_NE(batch.failure->find(std::to_string(sent + 1)), std::string::npos) << *batch.failure;
    EXPECT_NE(batch.failure->find("never sent"), std::string::npos) << *batch.failure;
    EXPECT_TRUE(batch.feedback.empty());
}

TEST_F(LyingDriverTest, AFloodIsAFailureAndNothingGrowsWhileItLasts) {
    driver->heartbeat();
    poll();
    link->device().inject(SimulatedFaultKind::kFlood, 0);
    // Several seconds of a flood of 200 lines a millisecond, polled as the streamer polls, a heartbeat a
    // tick.
    bool failed = false;
    std::size_t most_buffered = 0;
    std::size_t most_pending_output = 0;
    std::size_t most_unanswered = 0;
    std::size_t most_returned = 0;
    const auto until = Clock::now() + std::chrono::seconds(3);
    while (Clock::now() < until) {
        driver->heartbeat();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const FeedbackBatch batch = driver->poll_feedback();
        failed = failed || (batch.failure && batch.failure->find("flood") != std::string::npos);
        most_returned = std::max(most_returned, batch.feedback.size() + batch.warnings.size());
        most_buffered = std::max(most_buffered, driver->buffered_bytes());
        most_pending_output = std::max(most_pending_output, link->device().pending_output_bytes());
        most_unanswered = std::max(most_unanswered, driver->unanswered());
    }
    EXPECT_TRUE(failed);
    EXPECT_GT(driver->excess_lines(), 10'000);  // dropped unread
    EXPECT_GT(link->device().replies_dropped(), 0u);
    EXPECT_LE(most_buffered, protocol::kMaxFrameBytes);
    EXPECT_LE(most_pending_output, SimulatedDevice::kMaxPendingOutputBytes);
    EXPECT_LE(most_returned, Link::kMaxReadBytes / 40);  // a frame is longer than 40 bytes
    EXPECT_LE(most_unanswered, PendingAnswers::kMaxPending);
}

}  // namespace
}  // namespace talus::device
