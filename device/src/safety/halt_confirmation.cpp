#include "talus/device/safety/halt_confirmation.hpp"

#include "text_format.hpp"

namespace talus::device {

namespace {

using detail::format;

double milliseconds(HaltConfirmation::Clock::duration duration) {
    return std::chrono::duration<double, std::milli>(duration).count();
}

}  // namespace

std::string halt_unconfirmed_why_name(HaltUnconfirmed::Why why) {
    switch (why) {
        case HaltUnconfirmed::Why::kNoAnswer:
            return "no_answer";
        case HaltUnconfirmed::Why::kNotHalted:
            return "not_halted";
        case HaltUnconfirmed::Why::kNotSent:
            return "not_sent";
        case HaltUnconfirmed::Why::kLinkLost:
            return "link_lost";
    }
    return "no_answer";
}

std::string describe(const HaltUnconfirmed& unconfirmed) {
    std::string detail;
    switch (unconfirmed.why) {
        case HaltUnconfirmed::Why::kNoAnswer:
            detail = format("no answer to the stop frame within %.0f ms", unconfirmed.bound_ms);
            break;
        case HaltUnconfirmed::Why::kNotHalted:
            detail = "it answered the stop frame " +
                     (unconfirmed.state ? state_name(*unconfirmed.state) : std::string("in no known state")) +
                     ", not halted";
            break;
        case HaltUnconfirmed::Why::kNotSent:
            detail = "the stop frame could not be sent";
            break;
        case HaltUnconfirmed::Why::kLinkLost:
            detail = "the link failed before it answered (" + unconfirmed.link_failure + ")";
            break;
    }
    return "the device did not confirm the emergency stop (" + detail + "): use the hardware stop";
}

HaltConfirmation::HaltConfirmation(std::optional<std::uint32_t> stop_sequence, Clock::time_point sent_at,
                                   Clock::duration bound)
    : stop_sequence_(stop_sequence), sent_at_(sent_at), bound_(bound) {
    if (!stop_sequence_) {
        refuted_ =
            HaltUnconfirmed{HaltUnconfirmed::Why::kNotSent, std::nullopt, 0.0, milliseconds(bound_), {}};
    }
}

void HaltConfirmation::answer(const Feedback& feedback) {
    if (confirmed_ || refuted_ || !stop_sequence_ || feedback.answered.kind != FrameKind::kEmergencyStop ||
        feedback.answered.sequence != *stop_sequence_) {
        return;
    }
    if (is_halted(feedback.state)) {
        confirmed_ = true;
        return;
    }
    refuted_ =
        HaltUnconfirmed{HaltUnconfirmed::Why::kNotHalted, feedback.state, 0.0, milliseconds(bound_), {}};
}

void HaltConfirmation::link_failed(const std::string& failure) {
    if (!confirmed_ && !refuted_) {
        refuted_ = HaltUnconfirmed{HaltUnconfirmed::Why::kLinkLost, std::nullopt, 0.0, milliseconds(bound_),
                                   failure};
    }
}

bool HaltConfirmation::waiting(Clock::time_point now) const {
    return !confirmed_ && !refuted_ && now <= deadline();
}

double HaltConfirmation::milliseconds_since_sent(Clock::time_point now) const {
    return milliseconds(now - sent_at_);
}

std::optional<HaltUnconfirmed> HaltConfirmation::unconfirmed(Clock::time_point now) const {
    if (confirmed_) {
        return std::nullopt;
    }
    if (refuted_) {
        HaltUnconfirmed decided = *refuted_;
        decided.waited_ms = stop_sequence_ ? milliseconds_since_sent(now) : 0.0;
        return decided;
    }
    if (now <= deadline()) {
        return std::nullopt;
    }
    return HaltUnconfirmed{HaltUnconfirmed::Why::kNoAnswer,
                           std::nullopt,
                           milliseconds_since_sent(now),
                           milliseconds(bound_),
                           {}};
}

}  // namespace talus::device
