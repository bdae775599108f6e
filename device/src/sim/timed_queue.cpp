#include "talus/device/sim/timed_queue.hpp"

#include <cstdio>

#include "text_format.hpp"

namespace talus::device {

using detail::format;

const QueuedSetpoint* TimedQueue::latest() const {
    if (!entries_.empty()) {
        return &entries_.back();
    }
    return passed_ ? &*passed_ : nullptr;
}

std::optional<std::string> TimedQueue::refusal(const QueuedSetpoint& setpoint, double now_s) const {
    if (!(setpoint.time_s > now_s)) {
        return format("timed setpoint at %.6f s arrived at %.6f s, too late to execute", setpoint.time_s,
                      now_s);
    }
    if (const QueuedSetpoint* before = latest(); before && !(setpoint.time_s > before->time_s)) {
        return format("timed setpoint at %.6f s does not come after the one queued at %.6f s",
                      setpoint.time_s, before->time_s);
    }
    if (entries_.size() >= depth_) {
        return format("the queue already holds %zu setpoints, its depth", entries_.size());
    }
    return std::nullopt;
}

std::optional<std::string> TimedQueue::cut_after(double after_s, double now_s) {
    if (after_s < now_s) {
        return format("cut after %.6f s reaches into the past (the device is at %.6f s)", after_s, now_s);
    }
    while (!entries_.empty() && entries_.back().time_s > after_s) {
        entries_.pop_back();
    }
    return std::nullopt;
}

void TimedQueue::clear() {
    entries_.clear();
    passed_.reset();
    last_velocity_m_s_.setZero();
}

TimedQueue::Command TimedQueue::at(double t_s) {
    while (!entries_.empty() && entries_.front().time_s <= t_s) {
        if (passed_) {
            const double dt_s = entries_.front().time_s - passed_->time_s;
            last_velocity_m_s_ = (entries_.front().lengths_m - passed_->lengths_m) / dt_s;
        }
        passed_ = entries_.front();
        entries_.pop_front();
    }
    Command command;
    command.velocity_m_s = last_velocity_m_s_;
    if (!passed_) {
        command.kind = entries_.empty() ? Command::Kind::kIdle : Command::Kind::kWait;
        return command;
    }
    if (entries_.empty()) {
        command.kind = passed_->last ? Command::Kind::kEnded : Command::Kind::kDry;
        command.lengths_m = passed_->lengths_m;
        return command;
    }
    const QueuedSetpoint& next = entries_.front();
    const double fraction = (t_s - passed_->time_s) / (next.time_s - passed_->time_s);
    command.kind = Command::Kind::kFollow;
    command.lengths_m = passed_->lengths_m + fraction * (next.lengths_m - passed_->lengths_m);
    return command;
}

}  // namespace talus::device
