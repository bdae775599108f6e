// The simulated device's timed queue (protocol version 2): what it executes on its own clock, and what it
// refuses, frame by frame on a clock the test moves by hand.
#include <gtest/gtest.h>

#include "support/profiles.hpp"
#include "talus/device/drivers/device_choice.hpp"
#include "talus/device/protocol/frame_codec.hpp"
#include "talus/device/protocol/micrometres.hpp"
#include "talus/device/sim/simulated_device.hpp"

namespace talus::device {
namespace {

using namespace protocol;

constexpr double kControlPeriod_s = 0.001;

class SimulatedDeviceQueueTest : public ::testing::Test {
  protected:
    kinematics::Mechanism mechanism = testing::default_mechanism();
    SimulatedDeviceConfig config = ideal_drive(simulated_device_for(mechanism));
    SimulatedDevice device{config, 0.0};
    double now_s = 0.0;
    std::uint32_t sequence = 0;
    kinematics::LegLengths home_m = kinematics::LegLengths::Zero();

    static SimulatedDeviceConfig ideal_drive(SimulatedDeviceConfig config) {
        config.actuators.lag_time_constant_s = 0.0;
        config.actuators.noise_sd_m = 0.0;
        config.record_execution = true;
        return config;
    }

    std::vector<Frame> exchange(const Frame& frame, double advance_s = 0.0) {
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
    template <class Reply>
    Reply answer(const Frame& frame, double advance_s = 0.0) {
        const auto replies = exchange(frame, advance_s);
        EXPECT_EQ(replies.size(), 1u);
        const auto* reply = replies.empty() ? nullptr : std::get_if<Reply>(&replies.front());
        EXPECT_NE(reply, nullptr) << "not the answer expected";
        return reply ? *reply : Reply{};
    }
    void home() {
        exchange(QueryFrame{++sequence});
        answer<FeedbackFrame>(HomeFrame{++sequence}, 0.01);
        for (int i = 0; i < 500 && device.state() != DeviceState::kReady; ++i) {
            answer<FeedbackFrame>(HeartbeatFrame{++sequence}, 0.01);
        }
        ASSERT_EQ(device.state(), DeviceState::kReady);
        home_m = device.actuators().positions_m();
        device.take_executed();
    }
    TimedSetpointFrame timed(double at_s, const kinematics::LegLengths& lengths_m, bool last = false) {
        return TimedSetpointFrame{++sequence, to_microseconds(at_s), lengths_to_micrometres(lengths_m), last};
    }
    /// Leg 1 out from home at speed_m_s, one setpoint every period_s from start_s, count of them.
    kinematics::LegLengths ramp_at(double t_s, double start_s, double speed_m_s) const {
        kinematics::LegLengths lengths_m = home_m;
        lengths_m[0] += speed_m_s * std::max(0.0, t_s - start_s);
        return lengths_m;
    }
    void queue_ramp(double start_s, double period_s, int count, double speed_m_s, bool last_marked) {
        for (int i = 0; i < count; ++i) {
            const double at_s = start_s + period_s * i;
            const FeedbackFrame reply = answer<FeedbackFrame>(
                timed(at_s, ramp_at(at_s, start_s, speed_m_s), last_marked && i == count - 1));
            ASSERT_EQ(reply.state, 'M');
        }
    }
};

TEST_F(SimulatedDeviceQueueTest, AnnouncesItsVersionWithItsQueueAndAVersionOneDeviceKnowsNoTimedFrames) {
    const auto capabilities = answer<CapabilitiesFrame>(QueryFrame{++sequence});
    EXPECT_EQ(capabilities.version, kVersion);
    EXPECT_EQ(capabilities.queue_depth, config.queue_depth);
    EXPECT_EQ(capabilities.control_rate_hz, 1000);

    SimulatedDeviceConfig old_config = config;
    old_config.protocol_version = 1;
    SimulatedDevice old_device(old_config, 0.0);
    old_device.receive(encode(QueryFrame{1}) + encode(timed(0.5, home_m)), 0.01);
    LineFramer framer(kMaxFrameBytes);
    const auto lines = framer.feed(old_device.take_output(0.01));
    ASSERT_EQ(lines.size(), 2u);
    const auto old_capabilities = std::get<CapabilitiesFrame>(*decode(lines[0]).frame);
    EXPECT_EQ(old_capabilities.version, 1);
    EXPECT_EQ(encode(old_capabilities).find(",256,"), std::string::npos);  // a version 1 frame, exactly
    EXPECT_EQ(std::get<ErrorFrame>(*decode(lines[1]).frame).code, "TYPE");
}

TEST_F(SimulatedDeviceQueueTest, ExecutesTheQueueOnItsOwnClockHoweverLongTheHostIsSilent) {
    home();
    // 100 ms of a 20 mm/s ramp queued at once, then not a word from the host until it is over.
    const double start_s = now_s + 0.02;
    queue_ramp(start_s, 0.005, 21, 0.02, true);
    device.advance(start_s + 0.2);
    const std::vector<ExecutedSample> executed = device.take_executed();
    ASSERT_GT(executed.size(), 200u);
    double worst_m = 0.0;
    for (const ExecutedSample& sample : executed) {
        const double t_s = from_microseconds(sample.time_us);
        const double expected_m = ramp_at(std::min(t_s, start_s + 0.1), start_s, 0.02)[0];
        worst_m = std::max(worst_m, std::abs(from_micrometres(sample.lengths_um[0]) - expected_m));
    }
    // Linear between setpoints at every control tick, to the micrometre rounding of the wire.
    EXPECT_LE(worst_m, 1.5e-6);
    EXPECT_EQ(device.state(), DeviceState::kReady);  // the last one was marked last: holding, no fault
    EXPECT_EQ(device.fault_bits(), 0u);
    // Ticks at the control rate.
    EXPECT_EQ(executed[1].time_us - executed[0].time_us, to_microseconds(kControlPeriod_s));
}

TEST_F(SimulatedDeviceQueueTest, AQueueThatRunsDryDeceleratesToAHoldAndLatchesAFault) {
    home();
    const double start_s = now_s + 0.02;
    const double speed_m_s = 0.02;
    queue_ramp(start_s, 0.005, 21, speed_m_s, false);  // the host goes quiet mid-motion
    const double end_s = start_s + 0.1;
    device.advance(end_s + 0.3);
    EXPECT_EQ(device.state(), DeviceState::kFaulted);
    EXPECT_TRUE(device.fault_bits() & fault_bit::kQueueUnderrun) << describe_fault_bits(device.fault_bits());
    const std::vector<ExecutedSample> executed = device.take_executed();
    const double last_queued_m = ramp_at(end_s, start_s, speed_m_s)[0];
    const double braking_m = speed_m_s * speed_m_s / (2.0 * config.underrun_deceleration_m_s2);
    double previous_m = 0.0;
    for (const ExecutedSample& sample : executed) {
        const double t_s = from_microseconds(sample.time_us);
        const double length_m = from_micrometres(sample.lengths_um[0]);
        if (t_s > end_s && previous_m > 0.0) {
            // No jump back and no freeze at speed: it goes on the way it went, ever slower, a little way.
            EXPECT_GE(length_m, previous_m - 1e-6) << t_s;
            EXPECT_LE(length_m - previous_m, speed_m_s * kControlPeriod_s + 1.5e-6) << t_s;
            EXPECT_LE(length_m, last_queued_m + braking_m + 2e-6) << t_s;
        }
        previous_m = length_m;
    }
    const double held_m = from_micrometres(executed.back().lengths_um[0]);
    EXPECT_GT(held_m, last_queued_m + 0.5 * braking_m);  // it did slow down, rather than stop dead
    EXPECT_EQ(from_micrometres(executed[executed.size() - 50].lengths_um[0]), held_m);  // and holds
}

TEST_F(SimulatedDeviceQueueTest, AnEmergencyStopFlushesTheQueueAndHaltsAtOnce) {
    home();
    const double start_s = now_s + 0.001;
    queue_ramp(start_s, 0.005, 21, 0.02, true);
    device.advance(start_s + 0.03);
    EXPECT_EQ(answer<FeedbackFrame>(EmergencyStopFrame{++sequence}, 0.0).state, 'E');
    const double stopped_m = device.actuators().positions_m()[0];
    device.advance(start_s + 0.3);
    EXPECT_EQ(device.actuators().positions_m()[0], stopped_m);
    EXPECT_FALSE(device.queue().active());
    EXPECT_EQ(device.fault_bits(), 0u);  // asked for: no fault, and nothing queued runs dry
}

TEST_F(SimulatedDeviceQueueTest, ACutDiscardsTheQueuedFutureAndTheHostQueuesAnotherOne) {
    home();
    const double start_s = now_s + 0.01;
    queue_ramp(start_s, 0.005, 21, 0.02, false);
    const double cut_s = start_s + 0.02;
    answer<FeedbackFrame>(CutFrame{++sequence, to_microseconds(cut_s)}, 0.005);
    EXPECT_EQ(device.queue().size(), 5u);  // start and start + 5, 10, 15, 20 ms are left
    // The new future: a hold where the cut left it, ending the motion.
    const kinematics::LegLengths held_m = ramp_at(cut_s, start_s, 0.02);
    answer<FeedbackFrame>(timed(cut_s + 0.005, held_m));
    answer<FeedbackFrame>(timed(cut_s + 0.010, held_m, true));
    device.advance(start_s + 0.2);
    EXPECT_EQ(device.state(), DeviceState::kReady);
    EXPECT_NEAR(device.actuators().positions_m()[0], held_m[0], 1e-6);
}

TEST_F(SimulatedDeviceQueueTest, RefusesWhatItCannotExecuteAsQueued) {
    home();
    const double start_s = now_s + 0.05;
    answer<FeedbackFrame>(timed(start_s, home_m));
    const ErrorFrame not_after = answer<ErrorFrame>(timed(start_s, home_m));
    EXPECT_EQ(not_after.code, "LIMIT");
    EXPECT_NE(not_after.text.find("does not come after"), std::string::npos) << not_after.text;
    EXPECT_TRUE(device.fault_bits() & fault_bit::kQueueRejected);
    EXPECT_FALSE(device.queue().active());  // halted: the queue is gone

    SimulatedDevice late(config, 0.0);
    late.receive(encode(QueryFrame{1}) + encode(HomeFrame{2}), 0.0);
    late.advance(30.0);
    late.take_output(30.0);
    ASSERT_EQ(late.state(), DeviceState::kReady);
    late.receive(encode(TimedSetpointFrame{3, to_microseconds(29.9),
                                           lengths_to_micrometres(config.home_lengths_m), false}),
                 30.0);
    LineFramer framer(kMaxFrameBytes);
    const auto lines = framer.feed(late.take_output(30.0));
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(std::get<ErrorFrame>(*decode(lines[0]).frame).text.find("too late"), std::string::npos);

    SimulatedDeviceConfig shallow_config = config;
    shallow_config.queue_depth = 3;
    SimulatedDevice shallow(shallow_config, 0.0);
    shallow.receive(encode(QueryFrame{1}) + encode(HomeFrame{2}), 0.0);
    shallow.advance(30.0);
    shallow.take_output(30.0);
    std::string frames;
    for (std::uint32_t i = 0; i < 4; ++i) {
        frames +=
            encode(TimedSetpointFrame{3 + i, to_microseconds(30.1 + 0.005 * i),
                                      lengths_to_micrometres(shallow.actuators().positions_m()), false});
    }
    shallow.receive(frames, 30.0);
    const auto shallow_lines = framer.feed(shallow.take_output(30.0));
    ASSERT_EQ(shallow_lines.size(), 4u);
    EXPECT_NE(std::get<ErrorFrame>(*decode(shallow_lines[3]).frame).text.find("depth"), std::string::npos);
}

TEST_F(SimulatedDeviceQueueTest, ACutIntoThePastIsRefused) {
    home();
    const double start_s = now_s + 0.01;
    queue_ramp(start_s, 0.005, 21, 0.02, false);
    const ErrorFrame refused = answer<ErrorFrame>(CutFrame{++sequence, to_microseconds(start_s)}, 0.05);
    EXPECT_EQ(refused.code, "LIMIT");
    EXPECT_TRUE(device.fault_bits() & fault_bit::kQueueRejected);
}

}  // namespace
}  // namespace talus::device
