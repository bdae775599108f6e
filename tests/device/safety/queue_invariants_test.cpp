#include "talus/device/safety/queue_invariants.hpp"

#include <gtest/gtest.h>

namespace talus::device {
namespace {

Setpoint at(double time_s) {
    return Setpoint{0, time_s, kinematics::LegLengths::Constant(0.215)};
}

class QueueInvariantsTest : public ::testing::Test {
  protected:
    QueueInvariants queue{QueueLimits{0.12, 0.0075, 30}};

    std::optional<std::string> queue_at(double time_s, double device_now_s) {
        std::optional<std::string> refused = queue.check(at(time_s), device_now_s);
        if (!refused) {
            queue.queued(at(time_s));
        }
        return refused;
    }
};

TEST_F(QueueInvariantsTest, ASteadyStreamAheadOfTheDevicePasses) {
    for (int i = 0; i < 200; ++i) {
        ASSERT_FALSE(queue_at(1.1 + 0.005 * i, 1.0 + 0.005 * i)) << i;
    }
}

TEST_F(QueueInvariantsTest, ASetpointAlreadyDueIsRefusedAsTheHostFallingBehind) {
    const auto refused = queue_at(1.0, 1.0);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("already due"), std::string::npos) << *refused;
}

TEST_F(QueueInvariantsTest, OneBeyondTheLeadIsRefused) {
    const auto refused = queue_at(1.2, 1.0);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("beyond the lead"), std::string::npos) << *refused;
}

TEST_F(QueueInvariantsTest, TimesMustIncreaseWithoutAGap) {
    ASSERT_FALSE(queue_at(1.05, 1.0));
    const auto same = queue_at(1.05, 1.0);
    ASSERT_TRUE(same);
    EXPECT_NE(same->find("does not come after"), std::string::npos) << *same;
    const auto gap = queue_at(1.06, 1.0);
    ASSERT_TRUE(gap);
    EXPECT_NE(gap->find("gap of 0.0100 s"), std::string::npos) << *gap;
}

TEST_F(QueueInvariantsTest, NeverMoreAheadThanTheDepth) {
    QueueInvariants shallow(QueueLimits{1.0, 0.0075, 3});
    for (int i = 0; i < 3; ++i) {
        ASSERT_FALSE(shallow.check(at(1.01 + 0.005 * i), 1.0));
        shallow.queued(at(1.01 + 0.005 * i));
    }
    const auto refused = shallow.check(at(1.025), 1.0);
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("beyond the device's depth (3)"), std::string::npos) << *refused;
    EXPECT_FALSE(shallow.check(at(1.025), 1.012));  // once one has been executed there is room again
}

TEST_F(QueueInvariantsTest, ACutKeepsWhatComesBeforeItAndTheNextOneFollowsThat) {
    for (int i = 0; i < 10; ++i) {
        ASSERT_FALSE(queue_at(1.05 + 0.005 * i, 1.0));
    }
    const std::optional<Setpoint> kept = queue.cut_after(1.0625);
    ASSERT_TRUE(kept);
    EXPECT_DOUBLE_EQ(kept->time_s, 1.06);
    EXPECT_FALSE(queue_at(1.065, 1.001));
    EXPECT_EQ(queue.ahead_of(1.001), 4u);
}

}  // namespace
}  // namespace talus::device
