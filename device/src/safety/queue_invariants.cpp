#include "talus/device/safety/queue_invariants.hpp"

#include <algorithm>
#include <cstdio>

#include "text_format.hpp"

namespace talus::device {

using detail::format;

std::size_t QueueInvariants::ahead_of(double device_now_s) const {
    return static_cast<std::size_t>(
        std::count_if(queued_.begin(), queued_.end(),
                      [&](const Setpoint& queued) { return queued.time_s > device_now_s; }));
}

std::optional<std::string> QueueInvariants::check(const Setpoint& setpoint, double device_now_s) {
    while (queued_.size() >= 2 && queued_[1].time_s <= device_now_s) {
        queued_.pop_front();  // executed: only the last one due is kept, as the next one's neighbour
    }
    if (!(setpoint.time_s > device_now_s)) {
        return format(
            "timed setpoint for device time %.6f s is already due (the device's clock is at about %.6f s): "
            "the host fell behind its lead",
            setpoint.time_s, device_now_s);
    }
    if (setpoint.time_s - device_now_s > limits_.max_ahead_s) {
        return format(
            "timed setpoint for device time %.6f s is %.3f s ahead of the device's clock, beyond the "
            "lead (%.3f s)",
            setpoint.time_s, setpoint.time_s - device_now_s, limits_.max_ahead_s);
    }
    if (!queued_.empty()) {
        const double gap_s = setpoint.time_s - queued_.back().time_s;
        if (!(gap_s > 0.0)) {
            return format(
                "timed setpoint for device time %.6f s does not come after the one queued for %.6f s",
                setpoint.time_s, queued_.back().time_s);
        }
        if (gap_s > limits_.max_gap_s) {
            return format(
                "timed setpoint for device time %.6f s leaves a gap of %.4f s after the one before it "
                "(at most %.4f s)",
                setpoint.time_s, gap_s, limits_.max_gap_s);
        }
    }
    if (ahead_of(device_now_s) + 1 > limits_.depth) {
        return format(
            "timed setpoint for device time %.6f s would be queue entry %zu, beyond the device's depth "
            "(%zu)",
            setpoint.time_s, ahead_of(device_now_s) + 1, limits_.depth);
    }
    return std::nullopt;
}

void QueueInvariants::queued(const Setpoint& setpoint) {
    queued_.push_back(setpoint);
}

std::optional<Setpoint> QueueInvariants::cut_after(double after_s) {
    while (!queued_.empty() && queued_.back().time_s > after_s) {
        queued_.pop_back();
    }
    if (queued_.empty()) {
        return std::nullopt;
    }
    return queued_.back();
}

}  // namespace talus::device
