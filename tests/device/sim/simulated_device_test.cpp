#include "talus/device/sim/simulated_device.hpp"

#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/protocol/frame_codec.hpp"
#include "talus/device/protocol/micrometres.hpp"

namespace talus::device {
namespace {

using namespace protocol;

/// Talks to a SimulatedDevice frame by frame on a clock the test moves by hand.
class SimulatedDeviceTest : public ::testing::Test {
  protected:
    kinematics::Mechanism mechanism = testing::default_mechanism();
    SimulatedDeviceConfig config = simulated_device_for(mechanism);
    SimulatedDevice device{config, 0.0};
    double now_s = 0.0;
    std::uint32_t sequence = 0;

    std::vector<Frame> exchange(const Frame& frame, double advance_s = 0.01) {
        now_s += advance_s;
        device.receive(encode(frame), now_s);
        std::vector<Frame> replies;
        LineFramer framer(kMaxFrameBytes);
        for (const std::string& line : framer.feed(device.take_output(now_s))) {
            DecodeResult decoded = decode(line);
            EXPECT_TRUE(decoded.frame) << decoded.message;
            if (decoded.frame) {
                replies.push_back(*decoded.frame);
            }
        }
        return replies;
    }
    FeedbackFrame feedback(const Frame& frame, double advance_s = 0.01) {
        const auto replies = exchange(frame, advance_s);
        EXPECT_EQ(replies.size(), 1u);
        const auto* reply = replies.empty() ? nullptr : std::get_if<FeedbackFrame>(&replies.front());
        EXPECT_NE(reply, nullptr);
        return reply ? *reply : FeedbackFrame{};
    }
    ErrorFrame error(const Frame& frame) {
        const auto replies = exchange(frame);
        EXPECT_EQ(replies.size(), 1u);
        const auto* reply = replies.empty() ? nullptr : std::get_if<ErrorFrame>(&replies.front());
        EXPECT_NE(reply, nullptr);
        return reply ? *reply : ErrorFrame{};
    }
    void home() {
        exchange(QueryFrame{++sequence});
        feedback(HomeFrame{++sequence});
        for (int i = 0; i < 500 && device.state() != DeviceState::kReady; ++i) {
            feedback(HeartbeatFrame{++sequence});
        }
        ASSERT_EQ(device.state(), DeviceState::kReady);
    }
    SetpointFrame setpoint(const kinematics::LegLengths& lengths_m) {
        return SetpointFrame{++sequence, to_microseconds(now_s + 0.01), lengths_to_micrometres(lengths_m)};
    }
};

TEST_F(SimulatedDeviceTest, AnswersTheQueryWithItsCapabilities) {
    const auto replies = exchange(QueryFrame{++sequence});
    ASSERT_EQ(replies.size(), 1u);
    const auto& answer = std::get<CapabilitiesFrame>(replies.front());
    EXPECT_EQ(answer.acknowledged, sequence);
    EXPECT_EQ(answer.stroke_min_um, to_micrometres(mechanism.stroke_min_m));
    EXPECT_EQ(answer.home_um, lengths_to_micrometres(config.home_lengths_m));
}

TEST_F(SimulatedDeviceTest, RefusesSetpointsUntilHomedThenHomesToNeutral) {
    exchange(QueryFrame{++sequence});
    EXPECT_EQ(error(setpoint(config.home_lengths_m)).code, "STATE");
    home();
    const FeedbackFrame at_home = feedback(HeartbeatFrame{++sequence});
    for (int leg = 0; leg < 3; ++leg) {
        EXPECT_NEAR(from_micrometres(at_home.measured_um[leg]), config.home_lengths_m[leg], 30e-6);
    }
}

TEST_F(SimulatedDeviceTest, TracksASetpointWithALagAndNoFasterThanItsLimit) {
    home();
    const kinematics::LegLengths start = device.actuators().positions_m();
    kinematics::LegLengths target = start;
    // Ramp leg 1 by 0.2 mm per 10 ms (20 mm/s) for 0.5 s: it follows, a little behind.
    for (int i = 1; i <= 50; ++i) {
        target[0] = start[0] + 0.0002 * i;
        const FeedbackFrame reply = feedback(setpoint(target));
        EXPECT_EQ(reply.state, 'M');
    }
    const double behind_m = target[0] - device.actuators().positions_m()[0];
    EXPECT_GT(behind_m, 0.0);
    EXPECT_LT(behind_m, 0.001);
}

TEST_F(SimulatedDeviceTest, ItsOwnSpeedCheckHaltsAndLatches) {
    home();
    const kinematics::LegLengths start = device.actuators().positions_m();
    feedback(setpoint(start));
    const ErrorFrame refused = error(setpoint(start + kinematics::LegLengths(0.01, 0, 0)));
    EXPECT_EQ(refused.code, "LIMIT");
    EXPECT_EQ(device.state(), DeviceState::kFaulted);
    EXPECT_TRUE(device.fault_bits() & fault_bit::kSpeedLimit);
    EXPECT_EQ(error(setpoint(start)).code, "STATE");  // latched: nothing moves
    feedback(ResetFrame{++sequence});
    EXPECT_EQ(device.state(), DeviceState::kIdle);  // and a reset is not a home
}

TEST_F(SimulatedDeviceTest, GoingQuietWhileMovingIsAHostTimeout) {
    home();
    feedback(setpoint(device.actuators().positions_m()));
    device.advance(now_s + config.host_timeout_s + 0.01);
    EXPECT_EQ(device.state(), DeviceState::kFaulted);
    EXPECT_TRUE(device.fault_bits() & fault_bit::kHostTimeout);
}

TEST_F(SimulatedDeviceTest, EmergencyStopIsObeyedWhateverItsSequence) {
    home();
    feedback(setpoint(device.actuators().positions_m()));
    const FeedbackFrame stopped = feedback(EmergencyStopFrame{1});  // an old sequence number
    EXPECT_EQ(stopped.state, 'E');
    EXPECT_EQ(error(HeartbeatFrame{1}).code, "SEQ");
}

TEST_F(SimulatedDeviceTest, CorruptedHostFramesAreRefusedNotObeyed) {
    home();
    std::string line =
        encode(setpoint(device.actuators().positions_m() + kinematics::LegLengths(0.0001, 0, 0)));
    line[5] = static_cast<char>(line[5] ^ 0x01);
    device.receive(line, now_s + 0.01);
    LineFramer framer(kMaxFrameBytes);
    const auto lines = framer.feed(device.take_output(now_s + 0.01));
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(std::get<ErrorFrame>(*decode(lines[0]).frame).code, "CRC");
    EXPECT_EQ(device.setpoints_received(), 0u);
    EXPECT_EQ(device.state(), DeviceState::kReady);  // one is noise
}

TEST_F(SimulatedDeviceTest, ALinkThatKeepsCorruptingFramesHaltsTheMovingDevice) {
    home();
    feedback(setpoint(device.actuators().positions_m()));
    for (int i = 0; i < 5; ++i) {
        std::string line = encode(HeartbeatFrame{++sequence});
        line[2] = static_cast<char>(line[2] ^ 0x01);
        device.receive(line, now_s += 0.01);
    }
    EXPECT_EQ(device.state(), DeviceState::kFaulted);
    EXPECT_TRUE(device.fault_bits() & fault_bit::kBadFrames);
}

TEST_F(SimulatedDeviceTest, InjectedFaultsDoWhatTheySay) {
    home();
    device.inject(SimulatedFaultKind::kGarble, 0);
    now_s += 0.01;
    device.receive(encode(HeartbeatFrame{++sequence}), now_s);
    std::string reply = device.take_output(now_s);
    reply.pop_back();
    EXPECT_EQ(decode(reply).error, DecodeError::kChecksum);

    SimulatedDevice quiet(config, 0.0);
    quiet.inject(SimulatedFaultKind::kSilence, 0);
    quiet.receive(encode(QueryFrame{1}), 0.01);
    EXPECT_EQ(quiet.take_output(1.0), "");

    SimulatedDevice late(config, 0.0);
    late.inject(SimulatedFaultKind::kDelay, 0.3);
    late.receive(encode(QueryFrame{1}), 0.01);
    EXPECT_EQ(late.take_output(0.2), "");
    EXPECT_NE(late.take_output(0.32), "");
}

TEST_F(SimulatedDeviceTest, ItsLiesAreTheOnesTheirNamesSay) {
    home();
    const kinematics::LegLengths here_m = device.actuators().positions_m();
    device.inject(SimulatedFaultKind::kAckAhead, 0);
    const FeedbackFrame ahead = feedback(setpoint(here_m));
    EXPECT_EQ(ahead.acknowledged, sequence + 1);

    SimulatedDevice stale(config, 0.0);
    stale.receive(encode(QueryFrame{1}) + encode(HeartbeatFrame{2}), 0.01);
    stale.take_output(0.01);
    stale.inject(SimulatedFaultKind::kAckStale, 0);
    stale.receive(encode(HeartbeatFrame{3}) + encode(HeartbeatFrame{4}), 0.02);
    LineFramer framer(kMaxFrameBytes);
    for (const std::string& line : framer.feed(stale.take_output(0.02))) {
        EXPECT_EQ(std::get<FeedbackFrame>(*decode(line).frame).acknowledged, 2u) << line;
    }

    device.inject(SimulatedFaultKind::kAckAhead, 0);  // (still on: an injected lie stays)
    device.inject(SimulatedFaultKind::kFaultBitsWhileMoving, 0);
    device.inject(SimulatedFaultKind::kAbsurdLengths, 0);
    const FeedbackFrame lying = feedback(setpoint(here_m));
    EXPECT_EQ(lying.state, 'M');
    EXPECT_EQ(lying.faults, fault_bit::kActuatorStall);
    EXPECT_EQ(device.fault_bits(), 0u);  // it says so, but nothing is latched: it keeps moving
    EXPECT_EQ(lying.measured_um[0], 10'000'000);
}

TEST_F(SimulatedDeviceTest, ItsClockCanRunBackwardsOrJump) {
    home();
    const std::int64_t before_us = feedback(HeartbeatFrame{++sequence}).time_us;
    device.inject(SimulatedFaultKind::kClockBackwards, 0);
    const std::int64_t back_us = feedback(HeartbeatFrame{++sequence}, 0.1).time_us;
    EXPECT_LT(back_us, before_us);
    SimulatedDevice jumping(config, 0.0);
    jumping.inject(SimulatedFaultKind::kClockJump, 5.0);
    jumping.receive(encode(QueryFrame{1}) + encode(HeartbeatFrame{2}), 0.01);
    LineFramer framer(kMaxFrameBytes);
    const auto lines = framer.feed(jumping.take_output(0.01));
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(std::get<FeedbackFrame>(*decode(lines[1]).frame).time_us, 5'010'000);
}

TEST_F(SimulatedDeviceTest, SkippingSetpointsStillAnswersHeartbeats) {
    home();
    const kinematics::LegLengths here_m = device.actuators().positions_m();
    device.inject(SimulatedFaultKind::kSkipSetpoints, 2);
    EXPECT_EQ(exchange(setpoint(here_m)).size(), 1u);
    EXPECT_EQ(exchange(setpoint(here_m)).size(), 0u);
    EXPECT_EQ(exchange(setpoint(here_m)).size(), 1u);
    EXPECT_EQ(exchange(HeartbeatFrame{++sequence}).size(), 1u);
    EXPECT_EQ(exchange(setpoint(here_m)).size(), 0u);
}

TEST_F(SimulatedDeviceTest, AFloodFillsABoundedOutputAndDropsTheRest) {
    home();
    feedback(HeartbeatFrame{++sequence});
    device.inject(SimulatedFaultKind::kFlood, 0);
    device.advance(now_s + 0.001);
    const std::string first = device.take_output(now_s + 0.001, 100'000);
    EXPECT_GT(first.size(), 100u * 50u);  // a hundred lines and more in a millisecond
    device.advance(now_s + 5.0);          // a million lines due
    EXPECT_LE(device.pending_output_bytes(), SimulatedDevice::kMaxPendingOutputBytes);
    EXPECT_GT(device.replies_dropped(), 0u);
    const std::string some = device.take_output(now_s + 5.0, 1000);
    EXPECT_LE(some.size(), 1000u);
    EXPECT_EQ(some.back(), '\n');  // whole lines only
}

TEST(ScheduledFault, ParsesAndNamesWhatIsWrong) {
    const ScheduledFault stall = parse_scheduled_fault("stall:2@1.5");
    EXPECT_EQ(stall.kind, SimulatedFaultKind::kStall);
    EXPECT_EQ(stall.argument, 2);
    EXPECT_EQ(stall.at_s, 1.5);
    EXPECT_EQ(parse_scheduled_fault("silence@0").kind, SimulatedFaultKind::kSilence);
    EXPECT_THROW(parse_scheduled_fault("stall:4@1"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("stall@1"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("garble:1@1"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("melt@1"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("silence"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("delay:-1@1"), std::invalid_argument);
    EXPECT_EQ(parse_scheduled_fault("ack-stale@1").kind, SimulatedFaultKind::kAckStale);
    EXPECT_EQ(parse_scheduled_fault("skip-setpoints:2@1").argument, 2);
    EXPECT_THROW(parse_scheduled_fault("skip-setpoints:0.5@1"), std::invalid_argument);
    EXPECT_THROW(parse_scheduled_fault("clock-jump@1"), std::invalid_argument);
    try {
        parse_scheduled_fault("melt@1");
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("fault-bits-while-moving"), std::string::npos)
            << error.what();
    }
}


// Version 3's hold in place.
TEST_F(SimulatedDeviceTest, AHoldReleasesAnEmergencyStopMadeWhileHomedWhereTheLegsAre) {
    home();
    const kinematics::LegLengths start = device.actuators().positions_m();
    kinematics::LegLengths target = start;
    for (int i = 1; i <= 20; ++i) {
        target[1] = start[1] + 0.0002 * i;
        feedback(setpoint(target));
    }
    EXPECT_EQ(feedback(EmergencyStopFrame{++sequence}).state, 'E');
    const kinematics::LegLengths halted = device.actuators().positions_m();
    const FeedbackFrame held = feedback(HoldFrame{++sequence});
    EXPECT_EQ(held.state, 'R');
    EXPECT_EQ(held.faults, 0u);
    // Still homed, where it stopped: it takes a setpoint from there, and a quiet host is no timeout.
    EXPECT_EQ(feedback(setpoint(halted)).state, 'M');
    EXPECT_EQ(feedback(HoldFrame{++sequence}).state, 'R');
    device.advance(now_s + 2.0 * config.host_timeout_s);
    EXPECT_EQ(device.state(), DeviceState::kReady);
    EXPECT_EQ(device.fault_bits(), 0u);
    EXPECT_GT((device.actuators().positions_m() - config.home_lengths_m).cwiseAbs().maxCoeff(), 0.003);
}

TEST_F(SimulatedDeviceTest, AHoldIsRefusedWithALatchedFaultOrAStopBeforeHoming) {
    exchange(QueryFrame{++sequence});
    feedback(HomeFrame{++sequence});
    feedback(EmergencyStopFrame{++sequence});  // while homing: where the legs are is not known to be home
    EXPECT_EQ(error(HoldFrame{++sequence}).code, "STATE");
    EXPECT_EQ(device.state(), DeviceState::kEmergencyStopped);
    feedback(ResetFrame{++sequence});
    EXPECT_EQ(error(HoldFrame{++sequence}).code, "STATE");  // idle: not homed
    home();
    const kinematics::LegLengths start = device.actuators().positions_m();
    feedback(setpoint(start));
    error(setpoint(start + kinematics::LegLengths(0.01, 0, 0)));  // too fast: speed_limit latched
    ASSERT_EQ(device.state(), DeviceState::kFaulted);
    const ErrorFrame refused = error(HoldFrame{++sequence});
    EXPECT_EQ(refused.code, "STATE");
    EXPECT_NE(refused.text.find("faults latched"), std::string::npos) << refused.text;
    EXPECT_EQ(device.state(), DeviceState::kFaulted);
}

TEST_F(SimulatedDeviceTest, AVersion2DeviceDoesNotKnowTheHold) {
    config.protocol_version = 2;
    device = SimulatedDevice(config, 0.0);
    home();
    feedback(EmergencyStopFrame{++sequence});
    EXPECT_EQ(error(HoldFrame{++sequence}).code, "TYPE");
    EXPECT_EQ(device.state(), DeviceState::kEmergencyStopped);
}

}  // namespace
}  // namespace talus::device
