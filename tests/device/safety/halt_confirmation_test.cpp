// An emergency stop sent is believed only when the device answers that very frame halted, within the bound.
#include "talus/device/safety/halt_confirmation.hpp"

#include <gtest/gtest.h>

namespace talus::device {
namespace {

using namespace std::chrono_literals;
using Clock = HaltConfirmation::Clock;

const Clock::time_point kSent = Clock::time_point{} + 10s;

Feedback answer_to(FrameKind kind, std::uint32_t sequence, DeviceState state) {
    Feedback feedback;
    feedback.acknowledged_sequence = sequence;
    feedback.answered.kind = kind;
    feedback.answered.sequence = sequence;
    feedback.state = state;
    return feedback;
}

TEST(HaltConfirmation, TheStopFramesAnswerSayingHaltedConfirmsIt) {
    HaltConfirmation halt(7, kSent, 100ms);
    EXPECT_TRUE(halt.waiting(kSent + 10ms));
    halt.answer(answer_to(FrameKind::kEmergencyStop, 7, DeviceState::kEmergencyStopped));
    EXPECT_TRUE(halt.confirmed());
    EXPECT_FALSE(halt.waiting(kSent + 10ms));
    EXPECT_FALSE(halt.unconfirmed(kSent + 1s).has_value());
}

TEST(HaltConfirmation, AFaultedStateIsAHaltToo) {
    HaltConfirmation halt(7, kSent, 100ms);
    halt.answer(answer_to(FrameKind::kEmergencyStop, 7, DeviceState::kFaulted));
    EXPECT_TRUE(halt.confirmed());
}

TEST(HaltConfirmation, AnAnswerToTheStopSayingMovingRefutesItAtOnce) {
    HaltConfirmation halt(7, kSent, 100ms);
    halt.answer(answer_to(FrameKind::kEmergencyStop, 7, DeviceState::kMoving));
    EXPECT_FALSE(halt.confirmed());
    EXPECT_FALSE(halt.waiting(kSent + 5ms));  // decided: no point waiting for the bound
    const std::optional<HaltUnconfirmed> why = halt.unconfirmed(kSent + 5ms);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->why, HaltUnconfirmed::Why::kNotHalted);
    EXPECT_EQ(why->state, DeviceState::kMoving);
    EXPECT_NE(describe(*why).find("answered the stop frame moving"), std::string::npos) << describe(*why);
    EXPECT_NE(describe(*why).find("use the hardware stop"), std::string::npos);
}

TEST(HaltConfirmation, AnswersToOtherFramesDecideNothingEvenWhenHalted) {
    HaltConfirmation halt(7, kSent, 100ms);
    halt.answer(answer_to(FrameKind::kSetpoint, 6, DeviceState::kEmergencyStopped));       // an earlier frame
    halt.answer(answer_to(FrameKind::kEmergencyStop, 5, DeviceState::kEmergencyStopped));  // an older stop
    EXPECT_FALSE(halt.confirmed());
    EXPECT_TRUE(halt.waiting(kSent + 50ms));
}

TEST(HaltConfirmation, NoAnswerWithinTheBoundIsUnconfirmedOnlyOnceTheBoundHasPassed) {
    HaltConfirmation halt(7, kSent, 100ms);
    EXPECT_FALSE(halt.unconfirmed(kSent + 100ms).has_value());  // still inside the bound
    const std::optional<HaltUnconfirmed> why = halt.unconfirmed(kSent + 101ms);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->why, HaltUnconfirmed::Why::kNoAnswer);
    EXPECT_DOUBLE_EQ(why->bound_ms, 100.0);
    EXPECT_NEAR(why->waited_ms, 101.0, 1e-9);
}

TEST(HaltConfirmation, AStopThatCouldNotBeSentIsUnconfirmedAtOnce) {
    HaltConfirmation halt(std::nullopt, kSent, 100ms);
    EXPECT_FALSE(halt.waiting(kSent));
    const std::optional<HaltUnconfirmed> why = halt.unconfirmed(kSent);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->why, HaltUnconfirmed::Why::kNotSent);
    EXPECT_EQ(halt_unconfirmed_why_name(why->why), "not_sent");
}

TEST(HaltConfirmation, ALinkThatFailsBeforeTheAnswerLeavesItUnconfirmed) {
    HaltConfirmation halt(7, kSent, 100ms);
    halt.link_failed("the pty closed");
    const std::optional<HaltUnconfirmed> why = halt.unconfirmed(kSent + 1ms);
    ASSERT_TRUE(why.has_value());
    EXPECT_EQ(why->why, HaltUnconfirmed::Why::kLinkLost);
    EXPECT_NE(describe(*why).find("the pty closed"), std::string::npos);
}

}  // namespace
}  // namespace talus::device
