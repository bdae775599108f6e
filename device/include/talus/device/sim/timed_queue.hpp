#pragma once
// The device's queue of timed setpoints (protocol version 2): what the firmware executes on its own clock,
// so that a host that stalls for less than its lead never reaches the motors. Entries are in increasing
// device time; between two of them the position is interpolated linearly at the device's control rate.
//
// The queue refuses what it cannot execute as asked: a setpoint not after the one before it, one whose time
// has already passed, one beyond its depth, a cut that reaches into the past. Running past the last entry
// is the end of the motion when the host marked that entry last, and otherwise an underrun (the host went
// quiet): the device decelerates to a hold and latches a fault.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

struct QueuedSetpoint {
    double time_s = 0.0;  // device time
    kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
    bool last = false;
};

class TimedQueue {
  public:
    /// What the queue asks of the legs at one instant.
    struct Command {
        enum class Kind {
            kIdle,    // nothing queued: hold where the legs are
            kWait,    // entries queued, the first one not due yet: hold
            kFollow,  // between two entries: go to lengths_m
            kEnded,   // past an entry marked last: hold there, the motion is over
            kDry,     // past the last entry, which was not marked last: an underrun
        };
        Kind kind = Kind::kIdle;
        kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
        /// The speed of the last segment executed (for the deceleration after an underrun).
        kinematics::LegLengths velocity_m_s = kinematics::LegLengths::Zero();
    };

    explicit TimedQueue(std::size_t depth) : depth_(depth) {}

    /// Why the queue cannot take this setpoint, if it cannot: not after the last one queued, its time not
    /// after now_s, or one more than depth entries.
    std::optional<std::string> refusal(const QueuedSetpoint& setpoint, double now_s) const;
    /// Queues a setpoint refusal() has nothing against.
    void push(const QueuedSetpoint& setpoint) { entries_.push_back(setpoint); }
    /// Discards every entry timed after after_s; refuses a cut at or before the entry being executed now.
    std::optional<std::string> cut_after(double after_s, double now_s);
    /// Forgets everything (emergency stop, reset, home).
    void clear();
    /// What the legs should do at device time t_s (never earlier than a previous call): entries that have
    /// passed are dropped, keeping the one last passed to interpolate from.
    Command at(double t_s);

    bool active() const { return !entries_.empty() || passed_.has_value(); }
    std::size_t size() const { return entries_.size(); }
    std::size_t depth() const { return depth_; }
    /// The entry the next push must come after, if any.
    const QueuedSetpoint* latest() const;

  private:
    std::size_t depth_;
    std::deque<QueuedSetpoint> entries_;  // not yet reached
    std::optional<QueuedSetpoint> passed_;
    kinematics::LegLengths last_velocity_m_s_ = kinematics::LegLengths::Zero();
};

}  // namespace talus::device
