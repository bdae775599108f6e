#include "talus/device/safety/feedback_judge.hpp"

#include <cmath>
#include <cstdio>

#include "talus/device/protocol/sequence_numbers.hpp"
#include "text_format.hpp"

namespace talus::device {

namespace {

using detail::format;

std::string hex(std::uint32_t bits) {
    return format("0x%X", static_cast<unsigned>(bits));
}

}  // namespace

std::optional<std::string> FeedbackJudge::answer(const Feedback& feedback, Clock::time_point read_at) {
    const std::string in = "in its answer to " + describe_frame(feedback.answered);
    if (std::optional<std::string> problem = implausible_lengths(feedback)) {
        return *problem + " " + in;
    }
    if (std::optional<std::string> problem = clock_problem(feedback, read_at)) {
        return *problem + ", " + in;
    }
    if (judge_faults_after_ && sequence_after(feedback.answered.sequence, *judge_faults_after_)) {
        if (std::optional<std::string> fault = reported_fault(feedback, in)) {
            return fault;
        }
        const bool following =
            feedback.state == DeviceState::kMoving || feedback.state == DeviceState::kReady;
        if (is_setpoint(feedback.answered.kind) && !following) {
            return "the device says it is " + state_name(feedback.state) + " " + in +
                   ": it is not following setpoints";
        }
    }
    return std::nullopt;
}

std::optional<std::string> FeedbackJudge::stale(const Feedback& feedback) const {
    if (!judge_faults_after_) {
        return std::nullopt;
    }
    return reported_fault(feedback, "in a stale frame (acknowledging frame " +
                                        std::to_string(feedback.acknowledged_sequence) +
                                        ", which has no answer pending)");
}

std::optional<std::string> FeedbackJudge::reported_fault(const Feedback& feedback,
                                                         const std::string& in) const {
    if (feedback.fault_bits != 0) {
        return "the device reports latched faults " + describe_fault_bits(feedback.fault_bits) + " (" +
               hex(feedback.fault_bits) + ") while " + state_name(feedback.state) + ", " + in;
    }
    if (is_halted(feedback.state) && !host_halted_) {
        return "the device halted itself (" + state_name(feedback.state) + ", faults: none) " + in;
    }
    return std::nullopt;
}

std::optional<std::string> FeedbackJudge::implausible_lengths(const Feedback& feedback) const {
    const double low_m = settings_.stroke_min_m - settings_.length_margin_m;
    const double high_m = settings_.stroke_max_m + settings_.length_margin_m;
    for (int leg = 0; leg < 3; ++leg) {
        const double length_m = feedback.measured_m[leg];
        if (!std::isfinite(length_m) || length_m < low_m || length_m > high_m) {
            return format(
                "the device measured leg %d at %.6f m, which no leg can be (the stroke is %.4f..%.4f m)",
                leg + 1, length_m, settings_.stroke_min_m, settings_.stroke_max_m);
        }
    }
    return std::nullopt;
}

std::optional<std::string> FeedbackJudge::clock_problem(const Feedback& feedback, Clock::time_point read_at) {
    const double device_time_s = feedback.device_time_s;
    if (!std::isfinite(device_time_s)) {
        return std::string("the device's clock reads no number");
    }
    if (device_time_s < 0.0 || device_time_s > kMaxDeviceTime_s) {
        // Near the top of TIME_US's 64-bit range the host's timed setpoints would overflow into negative
        // frame times; beyond 2^53 us a double no longer holds its microseconds exactly.
        return format(
            "the device's clock reads %.6g s, outside 0..%.6g s (2^53 us, about 285 years): no time "
            "the host can schedule on",
            device_time_s, kMaxDeviceTime_s);
    }
    std::optional<std::string> problem;
    if (previous_device_time_s_) {
        const double advanced_s = device_time_s - *previous_device_time_s_;
        const double host_allows_s =
            std::chrono::duration<double>(read_at - previous_sent_at_).count() * settings_.time_scale +
            settings_.clock_slack_s;
        if (advanced_s < 0.0) {
            problem = format("the device's clock went backwards, from %.6f s to %.6f s",
                             *previous_device_time_s_, device_time_s);
        } else if (advanced_s > host_allows_s) {
            problem = format(
                "the device's clock jumped forward %.6f s between two answers, while the host's "
                "time allows at most %.6f s (its elapsed time plus %.3f s)",
                advanced_s, host_allows_s, settings_.clock_slack_s);
        }
    }
    previous_device_time_s_ = device_time_s;
    previous_sent_at_ = feedback.answered.sent_at;
    return problem;
}

}  // namespace talus::device
