#pragma once
// The host's check of the timed queue (protocol version 2), beside the limiter's check of each setpoint
// as it would be checked now: what the host has queued on the device must be executable as queued.
//
// - times increase from one timed setpoint to the next (the limiter's speed check needs it too);
// - each is in the device's future (the host's estimate of the device's clock) and no further ahead than
//   the lead allows: a setpoint already due would be executed late or not at all, one far ahead means the
//   host's clock estimate has gone wrong;
// - no gap between two neighbours longer than max_gap_s: the device interpolates across a gap, so a long
//   one would be a straight line the plan never validated;
// - never more setpoints ahead of the device's clock than the queue's depth.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>

#include "talus/device/drivers/setpoint.hpp"

namespace talus::device {

struct QueueLimits {
    double max_ahead_s = 0.0;  // the lead, with the clock estimate's slack
    double max_gap_s = 0.0;
    std::size_t depth = 0;
};

class QueueInvariants {
  public:
    QueueInvariants() = default;
    explicit QueueInvariants(QueueLimits limits) : limits_(limits) {}

    /// nullopt when the setpoint (time_s in device time) may be queued, otherwise one sentence saying which
    /// invariant it breaks. device_now_s: the host's estimate of the device's clock now.
    std::optional<std::string> check(const Setpoint& setpoint, double device_now_s);
    /// The setpoint has been queued on the device.
    void queued(const Setpoint& setpoint);
    /// Every queued setpoint after after_s is discarded; returns the last one kept, if any.
    std::optional<Setpoint> cut_after(double after_s);
    /// Nothing is queued any more (emergency stop, reset, home, the end of a motion).
    void forget() { queued_.clear(); }
    const QueueLimits& limits() const { return limits_; }
    /// Setpoints queued and not yet due at device_now_s.
    std::size_t ahead_of(double device_now_s) const;

  private:
    QueueLimits limits_;
    std::deque<Setpoint> queued_;  // the last one due and every one after it
};

}  // namespace talus::device
